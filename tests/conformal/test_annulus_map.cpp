#include "conformal/annulus_map.h"
#include "conformal/distortion.h"
#include "conformal_fixtures.h"

#include <doctest.h>

#include <cmath>

using namespace smap;
using namespace smap::conformal;

TEST_SUITE("conformal") {

TEST_CASE("annulus_map_recovers_modulus_of_planar_annulus_with_shrinking_error") {
    // The annulus {1 <= |z| <= 2} is its own canonical annulus: R = r2 / r1 = 2.
    double previous = 1.0;
    for (int resolution : {96, 192}) {
        const Mesh m = make_annulus(1.0, 2.0, resolution);
        const Connectivity c(m);
        const AnnulusMapResult r = annulus_map(m, c);
        const double error = std::abs(r.modulus / 2.0 - 1.0);
        CAPTURE(resolution);
        CAPTURE(error);
        CHECK(error < 1e-3);
        CHECK(error < previous);
        previous = error;
        // The map is z -> z / r1 up to a rotation, which the marker fixes: compare |z|.
        double radius_error = 0.0;
        for (int v = 0; v < m.vertex_count(); ++v)
            radius_error = std::max(radius_error, std::abs(r.uv[size_t(v)].norm() - m.positions[size_t(v)].head<2>().norm()));
        CHECK(radius_error < 2e-3);
        const DistortionSummary d = measure_distortion(m, c, r.uv).summary;
        CHECK(d.flipped_count == 0);
        CHECK(d.bijective);
        CHECK(d.mean_dilatation < 1.01);
    }
}

TEST_CASE("annulus_map_recovers_modulus_exp_h_over_rho_of_open_cylinder") {
    const double rho = 1.0, h = 1.5;
    const Mesh m = make_cylinder(rho, h, 96);
    const Connectivity c(m);
    const AnnulusMapResult r = annulus_map(m, c);
    CHECK(r.modulus == doctest::Approx(std::exp(h / rho)).epsilon(1e-3));
    // The inner loop lands on |z| = 1 and the outer on |z| = R exactly.
    for (int v : r.inner_loop) CHECK(r.uv[size_t(v)].norm() == doctest::Approx(1.0).epsilon(1e-12));
    for (int v : r.outer_loop) CHECK(r.uv[size_t(v)].norm() == doctest::Approx(r.modulus).epsilon(1e-12));
    CHECK(measure_distortion(m, c, r.uv).summary.bijective);
}

TEST_CASE("annulus_map_puts_the_marker_on_the_positive_real_axis") {
    const Mesh m = make_annulus(0.5, 1.5, 48);
    const Connectivity c(m);
    AnnulusMapOptions o;
    o.marker = c.boundary_vertex_loops()[0][3];
    const AnnulusMapResult r = annulus_map(m, c, o);
    CHECK(std::abs(r.uv[size_t(o.marker)].y()) < 1e-12);
    CHECK(r.uv[size_t(o.marker)].x() > 0.9);
}

TEST_CASE("annulus_map_names_the_topology_of_a_disk") {
    const Mesh m = make_disk(1.0, 24);
    const Connectivity c(m);
    try {
        annulus_map(m, c);
        FAIL("a disk was accepted");
    } catch (const Error& e) {
        CHECK(e.status() == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(std::string(e.what()).find("got genus 0, 1 boundary loop, 1 component") != std::string::npos);
    }
}

}  // TEST_SUITE
