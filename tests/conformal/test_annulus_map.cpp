#include "conformal/annulus_map.h"
#include "conformal/distortion.h"
#include "conformal_fixtures.h"

#include <doctest.h>

#include <cmath>
#include <complex>

using namespace smap;
using namespace smap::conformal;

TEST_SUITE("conformal") {

TEST_CASE("annulus_map_recovers_modulus_of_planar_annulus_with_shrinking_error") {
    // The annulus {1 <= |z| <= 2} is its own canonical annulus: R = r2 / r1 = 2.
    double previous = 1.0, previous_map_error = 0.0, previous_residual = 1.0;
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
        // The conjugate's energy equals u's smoothly; the gap shrinks under refinement.
        CAPTURE(r.conjugate_residual);
        CHECK(r.conjugate_residual < 0.01);
        CHECK(r.conjugate_residual < previous_residual);
        previous_residual = r.conjugate_residual;
        // The exact map is z -> z / r1 turned so that the marker lands on the positive real
        // axis: compared as complex numbers, so a twist (a spiral map) or a reflection fails.
        REQUIRE(r.marker >= 0);
        const Vec3& marker = m.positions[size_t(r.marker)];
        const std::complex<double> turn = std::polar(1.0, -std::atan2(marker.y(), marker.x()));
        double map_error = 0.0;
        for (int v = 0; v < m.vertex_count(); ++v) {
            const std::complex<double> exact = std::complex<double>(m.positions[size_t(v)].x(), m.positions[size_t(v)].y()) * turn;
            map_error = std::max(map_error, std::abs(std::complex<double>(r.uv[size_t(v)].x(), r.uv[size_t(v)].y()) - exact));
        }
        CAPTURE(map_error);
        CHECK(map_error < 2e-3);
        // Second order in the mesh size (1.0e-3 at 96, 2.5e-4 at 192): at least a factor 3.
        if (resolution > 96) CHECK(map_error < previous_map_error / 3.0);
        previous_map_error = map_error;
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
