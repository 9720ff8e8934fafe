#include "mesh/primitives.h"
#include "core/numbers.h"
#include "surfacemap/map_quality.h"
#include "surfacemap/torus_map.h"
#include "test_support.h"

#include <doctest.h>

#include <cmath>
#include <memory>

using namespace smap;
using namespace smap::surfacemap;

namespace {


std::shared_ptr<const Mesh> torus(double R, double r, int resolution) {
    return std::make_shared<const Mesh>(make_torus(R, r, resolution));
}

double modulus(double R, double r) { return r / std::sqrt(R * R - r * r); }

}  // namespace

TEST_SUITE("surfacemap") {

TEST_CASE("torus_map_between_two_triangulations_of_one_torus_is_the_identity") {
    // Same conformal class: the affine map is a rotation of the torus onto itself, and with
    // vertex 0 (at angle 0 on both) on vertex 0 it is the identity of the surface.
    const TorusMap m = map_genus1(torus(1.0, 0.5, 32), torus(1.0, 0.5, 48));
    CHECK(std::abs(m.conformal_distortion - 1.0) < 5e-3);
    CHECK(m.basis_change.isApprox(Eigen::Matrix2d::Identity()));
    const std::vector<Vec3> image = m.map.image_positions();
    double worst = 0.0;
    for (int v = 0; v < m.map.source().vertex_count(); ++v)
        worst = std::max(worst, (image[size_t(v)] - m.map.source().positions[size_t(v)]).norm());
    MESSAGE("identity torus map: worst displacement " << worst);
    CHECK(worst < 0.02);
    const MapQuality q = map_quality(m.map);
    CHECK(q.bijective);
    CHECK(q.flipped_triangles == 0);
    CHECK(q.round_trip_error < 1e-6);
}

TEST_CASE("torus_map_of_a_mesh_whose_flat_metric_needs_the_common_subdivision_is_the_identity_onto_itself") {
    // A jittered torus (angles near 180 degrees) with every second face split at a point 0.05%
    // of its height off an edge: the flat metric exists only on the Delaunay triangulation and
    // is drawn on the common subdivision. The map is still one between the input meshes (its
    // tables index them), and onto itself it is the identity.
    Mesh torus_mesh = smap::test::jittered_torus(1.0, 0.4, 60, 20, 0.49, 1);
    const size_t faces = torus_mesh.faces.size();
    for (size_t f = 0; f < faces; f += 2) {
        const Face t = torus_mesh.faces[f];
        const int p = torus_mesh.vertex_count();
        torus_mesh.positions.push_back(0.49975 * (torus_mesh.positions[size_t(t[0])] + torus_mesh.positions[size_t(t[1])]) +
                                       0.0005 * torus_mesh.positions[size_t(t[2])]);
        torus_mesh.faces[f] = {t[0], t[1], p};
        torus_mesh.faces.push_back({t[1], t[2], p});
        torus_mesh.faces.push_back({t[2], t[0], p});
    }
    const auto source = std::make_shared<const Mesh>(torus_mesh);
    const FlatTorus flat(source, {});
    REQUIRE(flat.refinement());
    CHECK(flat.mesh()->vertex_count() > source->vertex_count());
    CHECK(flat.flipped_triangles() == 0);
    const TorusMap m = map_genus1(source, source);
    CHECK(&m.map.source() == source.get());
    CHECK(&m.map.target() == source.get());
    double worst = 0.0;
    for (int v = 0; v < source->vertex_count(); ++v) {
        const SurfacePoint& p = m.map.forward()[size_t(v)];
        const Face& f = source->faces[size_t(p.face)];
        const Vec3 image = p.bary[0] * source->positions[size_t(f[0])] + p.bary[1] * source->positions[size_t(f[1])] +
                           p.bary[2] * source->positions[size_t(f[2])];
        worst = std::max(worst, (image - source->positions[size_t(v)]).norm());
    }
    const MapQuality q = map_quality(m.map);
    MESSAGE("subdivided torus onto itself: " << flat.mesh()->vertex_count() - source->vertex_count()
                                             << " vertices added, worst displacement " << worst);
    CHECK(worst < 1e-9);
    CHECK(q.bijective);
    CHECK(q.flipped_triangles == 0);
    CHECK(q.round_trip_error < 1e-9);
}

TEST_CASE("torus_map_between_different_tori_has_the_teichmueller_distortion_of_their_moduli") {
    // The harmonic map between flat tori is affine, so its conformal distortion is the same at
    // every point: the ratio of the moduli (both rectangular, matched meridian to meridian),
    // the least of any map in its homotopy class.
    const auto source = torus(1.0, 0.5, 40), target = torus(2.0, 0.6, 48);
    const TorusMap m = map_genus1(source, target);
    const double expected = modulus(1.0, 0.5) / modulus(2.0, 0.6);
    // Relative errors: discretization of the moduli at these resolutions (thin tube: coarser).
    CHECK(std::abs(m.source_modulus / modulus(1.0, 0.5) - 1.0) < 5e-3);
    CHECK(std::abs(m.target_modulus / modulus(2.0, 0.6) - 1.0) < 1e-2);
    CHECK(std::abs(m.conformal_distortion / expected - 1.0) < 1e-2);
    const MapQuality q = map_quality(m.map);
    MESSAGE("torus map: D' mean " << q.mean_dilatation << ", max " << q.max_dilatation << ", expected " << expected);
    CHECK(q.bijective);
    CHECK(q.flipped_triangles == 0);
    CHECK(std::abs(q.mean_dilatation / expected - 1.0) < 2e-2);
    CHECK(q.round_trip_error < 1e-6);
    // Meridians go to meridians: by symmetry the azimuth around the axis is kept.
    const std::vector<Vec3> image = m.map.image_positions();
    double worst = 0.0;
    for (int v = 0; v < source->vertex_count(); ++v) {
        const Vec3& p = source->positions[size_t(v)];
        double d = std::atan2(image[size_t(v)].y(), image[size_t(v)].x()) - std::atan2(p.y(), p.x());
        d = std::remainder(d, 2 * kPi);
        worst = std::max(worst, std::abs(d));
    }
    MESSAGE("azimuth error " << worst);
    CHECK(worst < 1e-2);
}

TEST_CASE("torus_map_dilatation_measured_on_its_vertex_tables_converges_to_the_ratio_of_moduli") {
    // D' as a user measures it from the map's tables (the straight image triangles), not the
    // lattice map's own sigma_max / sigma_min: its error against the ratio of the moduli must
    // fall at second order (measured 3.5e-2, 9.9e-3, 2.2e-3 at resolutions 20, 40, 80).
    const double expected = modulus(1.0, 0.5) / modulus(2.0, 0.6);
    double previous = 0.0;
    for (int resolution : {20, 40, 80}) {
        const TorusMap m = map_genus1(torus(1.0, 0.5, resolution), torus(2.0, 0.6, resolution * 6 / 5));
        const double error = std::abs(map_quality(m.map).mean_dilatation / expected - 1.0);
        CAPTURE(resolution);
        CAPTURE(error);
        if (resolution > 20) CHECK(error < previous / 3.0);
        previous = error;
    }
    CHECK(previous < 3e-3);
}

TEST_CASE("torus_map_puts_a_landmark_on_its_partner_and_refuses_other_genera") {
    const auto source = torus(1.0, 0.5, 32), target = torus(1.5, 0.5, 40);
    TorusMapOptions options;
    options.landmarks = {{100, 333}};
    const TorusMap m = map_genus1(source, target, options);
    const Vec3 image = m.map.image_positions()[100];
    CHECK((image - target->positions[333]).norm() < 1e-9);
    try {
        map_genus1(source, std::make_shared<const Mesh>(make_genus_surface(2, 20)));
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.status() == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(std::string(e.what()).find("target: ") == 0);
        CHECK(std::string(e.what()).find("genus 2") != std::string::npos);
    }
    try {
        map_genus1(std::make_shared<const Mesh>(make_icosphere(1.0, 2)), target);
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.status() == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(std::string(e.what()).find("source: ") == 0);
    }
    options.landmarks = {{100, 1 << 20}};
    CHECK_THROWS_AS(map_genus1(source, target, options), Error);
}

}  // TEST_SUITE
