// Implicit surfaces: marching tetrahedra output is closed, manifold and outward for any field;
// relaxation puts vertices on the level set and repairs triangle shape.
#include <doctest.h>

#include "core/error.h"
#include "core/numbers.h"
#include "mesh/connectivity.h"
#include "mesh/implicit_surface.h"
#include "mesh/topology_summary.h"
#include "mesh/validation.h"
#include "test_support.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace {

using namespace smap;
using smap::test::signed_volume;
using smap::test::topology_of;


class Sphere : public ScalarField {
public:
    Sphere(const Vec3& centre, double radius) : centre_(centre), radius_(radius) {}
    double value(const Vec3& p) const override { return (p - centre_).norm() - radius_; }

private:
    Vec3 centre_;
    double radius_;
};

class TwoSpheres : public ScalarField {
public:
    double value(const Vec3& p) const override { return std::min(a_.value(p), b_.value(p)); }

private:
    Sphere a_{Vec3(-1.0, 0.0, 0.0), 0.6}, b_{Vec3(1.0, 0.0, 0.0), 0.6};
};

// Everything below z = 0.3: the surface leaves any box that straddles the plane.
class HalfSpace : public ScalarField {
public:
    double value(const Vec3& p) const override { return p.z() - 0.3; }
};

class NotANumber : public ScalarField {
public:
    double value(const Vec3&) const override { return std::numeric_limits<double>::quiet_NaN(); }
};

double min_angle_degrees(const Mesh& mesh) {
    double smallest = 180.0;
    for (const Face& f : mesh.faces)
        for (int k = 0; k < 3; ++k) {
            const Vec3& p = mesh.positions[size_t(f[size_t(k)])];
            const Vec3 u = mesh.positions[size_t(f[size_t((k + 1) % 3)])] - p;
            const Vec3 v = mesh.positions[size_t(f[size_t((k + 2) % 3)])] - p;
            smallest = std::min(smallest, std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / kPi);
        }
    return smallest;
}

}  // namespace

TEST_SUITE("implicit_surface") {

TEST_CASE("marching_tetrahedra_of_a_sphere_is_a_closed_outward_sphere_near_the_level_set") {
    const Sphere sphere(Vec3(0.1, -0.2, 0.05), 1.0);
    const double h = 0.1;
    const Mesh mesh = polygonize(sphere, Vec3::Constant(-1.5), Vec3::Constant(1.5), h);
    const TopologySummary s = topology_of(mesh);
    CHECK(s.component_count == 1);
    CHECK(s.boundary_loop_count == 0);
    CHECK(s.euler_characteristic == 2);
    // Crossings are linear interpolations along cube edges and diagonals (length <= sqrt(3) h).
    for (const Vec3& p : mesh.positions) CHECK(std::abs(sphere.value(p)) < std::sqrt(3.0) * h);
    CHECK(signed_volume(mesh) == doctest::Approx(4.0 / 3.0 * kPi).epsilon(0.05));
}

TEST_CASE("marching_tetrahedra_keeps_separate_pieces_and_closes_surfaces_at_the_box") {
    const Mesh two = polygonize(TwoSpheres(), Vec3(-2.0, -1.0, -1.0), Vec3(2.0, 1.0, 1.0), 0.1);
    const TopologySummary s = topology_of(two);
    CHECK(s.component_count == 2);
    CHECK(s.euler_characteristic == 4);
    CHECK(signed_volume(two) > 0.0);
    // The half-space is cut off by the box's outer layer: a closed slab, not an open sheet.
    const Mesh slab = polygonize(HalfSpace(), Vec3::Constant(-1.0), Vec3::Constant(1.0), 0.25);
    const TopologySummary t = topology_of(slab);
    CHECK(t.boundary_loop_count == 0);
    CHECK(t.euler_characteristic == 2);
    CHECK(signed_volume(slab) > 0.0);
}

TEST_CASE("relaxation_puts_vertices_on_the_level_set_and_repairs_slivers") {
    const Sphere sphere(Vec3::Zero(), 1.0);
    Mesh mesh = polygonize(sphere, Vec3::Constant(-1.3), Vec3::Constant(1.3), 0.15);
    const double raw_min_angle = min_angle_degrees(mesh);
    const long chi = summarize_topology(mesh, Connectivity(mesh)).euler_characteristic;
    relax_on_surface(mesh, sphere);
    CHECK(topology_of(mesh).euler_characteristic == chi);  // flips keep the topology
    for (const Vec3& p : mesh.positions) CHECK(std::abs(sphere.value(p)) < 1e-12);
    CHECK(raw_min_angle < 10.0);               // marching tetrahedra alone makes slivers
    CHECK(min_angle_degrees(mesh) > 25.0);     // measured 30
    CHECK(signed_volume(mesh) > 0.0);
}

TEST_CASE("central_difference_gradient_matches_the_exact_one") {
    const Sphere sphere(Vec3(0.3, 0.0, 0.0), 1.0);
    for (const Vec3& p : {Vec3(1.0, 2.0, -0.5), Vec3(-0.4, 0.1, 0.9)}) {
        const Vec3 exact = (p - Vec3(0.3, 0.0, 0.0)).normalized();
        CHECK((sphere.gradient(p) - exact).norm() < 1e-8);
    }
}

TEST_CASE("polygonize_and_relax_reject_bad_input") {
    const Sphere sphere(Vec3::Zero(), 1.0);
    auto status_of = [](auto&& call) {
        try {
            call();
        } catch (const Error& e) {
            return e.status();
        }
        return SMAP_OK;
    };
    CHECK(status_of([&] { polygonize(sphere, Vec3::Constant(-1.0), Vec3::Constant(1.0), 0.0); }) ==
          SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(status_of([&] { polygonize(sphere, Vec3::Constant(1.0), Vec3::Constant(-1.0), 0.1); }) ==
          SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(status_of([&] { polygonize(sphere, Vec3::Constant(-1.0), Vec3::Constant(1.0), 1e-9); }) ==
          SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(status_of([&] { polygonize(NotANumber(), Vec3::Constant(-1.0), Vec3::Constant(1.0), 0.5); }) ==
          SMAP_ERROR_NUMERICAL);
    Mesh open;
    open.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
    open.faces = {{0, 1, 2}};
    CHECK(status_of([&] { relax_on_surface(open, sphere); }) == SMAP_ERROR_WRONG_TOPOLOGY);
}

}  // TEST_SUITE
