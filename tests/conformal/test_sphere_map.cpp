#include "conformal/distortion.h"
#include "conformal/sphere_map.h"
#include "conformal_fixtures.h"
#include "mesh/geometry.h"

#include <doctest.h>

#include <cmath>

using namespace smap;
using namespace smap::conformal;

namespace {

SphereMapResult map_sphere(const Mesh& m, SphereMethod method) {
    const Connectivity c(m);
    SphereMapOptions o;
    o.method = method;
    return sphere_map(m, c, o);
}

double rms_after_rotation(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    const Eigen::Matrix3d R = test::best_rotation(a, b);
    double sum = 0.0;
    for (size_t i = 0; i < a.size(); ++i) sum += (R * a[i] - b[i]).squaredNorm();
    return std::sqrt(sum / double(a.size()));
}

// Distance from the origin of the sphere map's centre of mass, weighted by the mesh's vertex areas.
double centroid_offset(const std::vector<double>& area, const std::vector<Vec3>& positions) {
    Vec3 centre = Vec3::Zero();
    double total = 0.0;
    for (size_t i = 0; i < area.size(); ++i) {
        centre += area[i] * positions[i];
        total += area[i];
    }
    return (centre / total).norm();
}

}  // namespace

TEST_SUITE("conformal") {

TEST_CASE("sphere_map_of_round_sphere_is_a_rotation") {
    // The icosphere's vertices lie on the unit sphere, so the exact conformal map is a rotation
    // of them. The heat flow's discrete harmonic map is within 1e-3 in mean D' already at 2562
    // vertices; the linear fast route carries the usual first-order gradient error of a P1
    // solution, so its D' - 1 must halve with each halving of the edge length.
    double previous_fast = 1.0, previous_rms = 1.0;
    for (int subdivisions : {3, 4}) {
        const Mesh m = make_icosphere(1.0, subdivisions);
        const Connectivity c(m);
        for (SphereMethod method : {SphereMethod::HeatFlow, SphereMethod::Fast}) {
            const SphereMapResult r = map_sphere(m, method);
            const DistortionSummary d = measure_distortion(m, c, r.positions).summary;
            const double rms = rms_after_rotation(m.positions, r.positions);
            CAPTURE(r.method);
            CAPTURE(subdivisions);
            CAPTURE(d.mean_dilatation);
            CAPTURE(rms);
            CHECK(r.converged);
            CHECK(d.bijective);
            if (method == SphereMethod::HeatFlow) {
                CHECK(std::abs(d.mean_dilatation - 1.0) < 1e-3);
                CHECK(rms < 2e-3);
            } else {
                CHECK(d.mean_dilatation - 1.0 < 0.6 * previous_fast);
                previous_fast = d.mean_dilatation - 1.0;
                CHECK(rms < 0.6 * previous_rms);
                previous_rms = rms;
            }
        }
    }
    CHECK(previous_fast < 0.02);
    CHECK(previous_rms < 1e-2);
}

TEST_CASE("sphere_map_of_ellipsoid_and_bumpy_sphere_has_no_flips_and_dilatation_decreasing_under_refinement") {
    for (int shape = 0; shape < 2; ++shape) {
        for (SphereMethod method : {SphereMethod::HeatFlow, SphereMethod::Fast}) {
            double previous = 0.0;
            for (int subdivisions : {3, 4}) {
                Mesh m = shape == 0 ? make_icosphere(1.0, subdivisions) : test::bumpy_sphere(subdivisions);
                if (shape == 0)
                    for (Vec3& p : m.positions) p = Vec3(p.x(), 1.5 * p.y(), 2.0 * p.z());
                const Connectivity c(m);
                const SphereMapResult r = map_sphere(m, method);
                const DistortionSummary d = measure_distortion(m, c, r.positions).summary;
                CAPTURE(shape);
                CAPTURE(r.method);
                CAPTURE(subdivisions);
                CAPTURE(d.mean_dilatation);
                CHECK(r.converged);
                CHECK(d.flipped_count == 0);
                CHECK(d.bijective);
                // D' - 1 halves with h, first order (measured ratios 0.49 to 0.51).
                if (subdivisions > 3) CHECK(d.mean_dilatation - 1.0 < 0.6 * (previous - 1.0));
                previous = d.mean_dilatation;
            }
            CHECK(previous < 1.05);
        }
    }
}

TEST_CASE("heat_flow_and_fast_sphere_maps_agree_up_to_a_rotation") {
    // Both are balanced, so they differ by a rotation (fitted by Kabsch) plus discretization
    // error, which must shrink under refinement.
    double previous = 1.0;
    for (int subdivisions : {3, 4}) {
        Mesh m = make_icosphere(1.0, subdivisions);
        for (Vec3& p : m.positions) p = Vec3(p.x(), 1.5 * p.y(), 2.0 * p.z());
        const SphereMapResult heat = map_sphere(m, SphereMethod::HeatFlow);
        const SphereMapResult fast = map_sphere(m, SphereMethod::Fast);
        const double rms = rms_after_rotation(heat.positions, fast.positions);
        CAPTURE(subdivisions);
        CAPTURE(rms);
        CHECK(rms < 0.6 * previous);
        previous = rms;
    }
    CHECK(previous < 1.5e-2);
}

TEST_CASE("sphere_map_balances_the_area_weighted_centre_of_mass") {
    const Mesh m = test::bumpy_sphere(3);
    const std::vector<double> area = vertex_areas(m);
    for (SphereMethod method : {SphereMethod::HeatFlow, SphereMethod::Fast}) {
        const SphereMapResult r = map_sphere(m, method);
        for (const Vec3& p : r.positions) CHECK(p.norm() == doctest::Approx(1.0).epsilon(1e-12));
        CHECK(centroid_offset(area, r.positions) < 1e-10);
    }
}

TEST_CASE("direct_sphere_routes_set_converged_from_what_they_checked") {
    // The fast and punctured routes are direct solves followed by a balancing; `converged` must
    // say whether the result is centred (measured here from the positions) and the solves held.
    const Mesh m = test::bumpy_sphere(3);
    const std::vector<double> area = vertex_areas(m);
    for (SphereMethod method : {SphereMethod::Fast, SphereMethod::Punctured}) {
        const SphereMapResult r = map_sphere(m, method);
        const double offset = centroid_offset(area, r.positions);
        CAPTURE(r.method);
        CAPTURE(offset);
        CHECK(r.converged == (offset <= 1e-9));  // (the punctured route may also stop at its
                                                 // orientation constraint; not on this smooth mesh)
    }
}

TEST_CASE("sphere_map_three_point_normalization_hits_the_targets") {
    const Mesh m = test::bumpy_sphere(3);
    const Connectivity c(m);
    SphereMapOptions o;
    o.markers = {0, 5, 11};
    const SphereMapResult r = sphere_map(m, c, o);
    for (int k = 0; k < 3; ++k) CHECK((r.positions[size_t(o.markers[size_t(k)])] - o.targets[size_t(k)]).norm() < 1e-12);
    CHECK(measure_distortion(m, c, r.positions).summary.bijective);
}

TEST_CASE("heat_flow_reports_non_convergence_with_its_best_residual") {
    const Mesh m = test::bumpy_sphere(3);
    const Connectivity c(m);
    SphereMapOptions o;
    o.method = SphereMethod::HeatFlow;
    o.max_iterations = 2;
    const SphereMapResult r = sphere_map(m, c, o);
    CHECK_FALSE(r.converged);
    CHECK(r.residual > o.tolerance);
    CHECK(r.iterations <= 2);
    CHECK(r.positions.size() == m.positions.size());
}

TEST_CASE("sphere_map_names_the_topology_of_a_torus") {
    const Mesh m = make_torus(2.0, 0.5, 24);
    const Connectivity c(m);
    try {
        sphere_map(m, c);
        FAIL("a torus was accepted");
    } catch (const Error& e) {
        CHECK(e.status() == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(std::string(e.what()) == "sphere map needs a closed genus-0 surface; got genus 1, 0 boundary loops, 1 component");
    }
}

TEST_CASE("sphere_map_names_several_components") {
    Mesh m = make_icosphere(1.0, 1);
    Mesh other = make_icosphere(1.0, 1);
    for (Vec3& p : other.positions) p.x() += 3.0;
    append_mesh(m, other);
    const Connectivity c(m);
    try {
        sphere_map(m, c);
        FAIL("two spheres were accepted");
    } catch (const Error& e) {
        CHECK(e.status() == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(std::string(e.what()).find("got 0 boundary loops, 2 components") != std::string::npos);
    }
}

TEST_CASE("auto_sphere_method_takes_the_heat_flow_and_falls_back_to_the_fast_route") {
    const Mesh m = make_ellipsoid(1.0, 0.8, 0.6, 24);
    const Connectivity c(m);
    SphereMapOptions o;
    o.method = SphereMethod::Auto;
    const SphereMapResult heat = sphere_map(m, c, o);
    CHECK(heat.method == "heat-flow");
    CHECK(heat.converged);
    CHECK(count_flipped_on_sphere(m, heat.positions) == 0);

    // One heat-flow step cannot reach the tolerance, so the fast route answers instead.
    o.max_iterations = 1;
    o.tolerance = 1e-12;
    const SphereMapResult fallback = sphere_map(m, c, o);
    CHECK(fallback.method == "fast");
    CHECK(fallback.converged);
    CHECK(count_flipped_on_sphere(m, fallback.positions) == 0);
    for (const Vec3& p : fallback.positions) CHECK(std::abs(p.norm() - 1.0) < 1e-12);
}

TEST_CASE("count_flipped_on_sphere_sees_a_reflected_map") {
    const Mesh m = make_icosphere(1.0, 2);
    std::vector<Vec3> mirrored = m.positions;
    CHECK(count_flipped_on_sphere(m, mirrored) == 0);
    for (Vec3& p : mirrored) p.x() = -p.x();
    CHECK(count_flipped_on_sphere(m, mirrored) == m.face_count());
}

}  // TEST_SUITE
