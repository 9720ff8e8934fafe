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
