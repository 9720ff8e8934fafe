// Connectivity refinement of a map's image (dissertation 5.6.5): a coarse sphere mapped onto a
// fine one leaves chords that sag inside the sphere by about L^2 / 8; with a tolerance between
// the sag of the coarse edges and that of their halves, one round splits every edge, which is
// the 1-to-4 subdivision (an icosphere of the next level: 42 -> 162 vertices), and every new
// vertex lies on the target sphere. The growth cap and the options are honoured.
#include "mesh/geometry.h"
#include "mesh/primitives.h"
#include "surfacemap/connectivity_refinement.h"
#include "surfacemap/genus0_map.h"
#include "surfacemap/hyperbolic_map.h"
#include "test_support.h"

#include <doctest.h>

#include <cmath>
#include <memory>

using namespace smap;
using namespace smap::surfacemap;

TEST_SUITE("surfacemap") {
    TEST_CASE("connectivity_refinement_of_a_coarse_sphere_on_a_fine_one_is_the_next_subdivision") {
        const auto coarse = std::make_shared<const Mesh>(make_icosphere(1.0, 1));
        const auto fine = std::make_shared<const Mesh>(make_icosphere(1.0, 5));
        const Genus0Map g = map_genus0(coarse, fine);
        const double diagonal = bounding_box(*fine).diagonal();
        ConnectivityRefinementOptions options;
        options.tolerance = 0.007;  // coarse edges sag about 0.0138 of the diagonal, their halves 0.0035
        options.max_growth = 3.0;   // the subdivision adds the 120 edges to 42 vertices
        const RefinedImage r = refine_connectivity(g.map, options);
        MESSAGE("sphere: deviation " << r.initial_deviation << " -> " << r.final_deviation << ", " << r.added_vertices
                                     << " vertices added in " << r.rounds << " rounds");
        CHECK(r.reached);
        CHECK(r.rounds == 1);
        CHECK(r.mesh.vertex_count() == 162);
        CHECK(r.mesh.face_count() == 4 * coarse->face_count());
        CHECK(r.initial_deviation > 2 * options.tolerance);
        CHECK(r.final_deviation < options.tolerance);
        // The chord sag of the coarse edges, measured independently: 1 - cos(theta / 2) on the unit sphere.
        const Connectivity c(*coarse);
        double sag = 0.0;
        for (int e = 0; e < c.edge_count(); ++e) {
            const int h = c.edge_halfedge(e);
            const Vec3 a = coarse->positions[size_t(c.from(h))], b = coarse->positions[size_t(c.to(h))];
            sag = std::max(sag, 1.0 - (0.5 * (a + b)).norm());
        }
        CHECK(std::abs(r.initial_deviation * diagonal - sag) < 0.1 * sag);
        // The new vertices lie on the target (its own chords are 1e-4 deep), the old ones stay.
        double off_sphere = 0.0;
        for (const Vec3& p : r.mesh.positions) off_sphere = std::max(off_sphere, std::abs(p.norm() - 1.0));
        CHECK(off_sphere < 1e-3);
        REQUIRE(r.source_points.size() == size_t(r.mesh.vertex_count()));
        for (int v = 0; v < coarse->vertex_count(); ++v)
            CHECK((position_of(*coarse, r.source_points[size_t(v)]) - coarse->positions[size_t(v)]).norm() < 1e-12);
        // Each new vertex is on the source at the midpoint of the edge it split: radius cos(theta / 2).
        for (int v = coarse->vertex_count(); v < r.mesh.vertex_count(); ++v)
            CHECK(position_of(*coarse, r.source_points[size_t(v)]).norm() < 1.0 - 1e-3);

        ConnectivityRefinementOptions capped = options;
        capped.max_growth = 0.5;
        const RefinedImage half = refine_connectivity(g.map, capped);
        CHECK(half.added_vertices == 21);
        CHECK_FALSE(half.reached);
        ConnectivityRefinementOptions bad;
        bad.tolerance = 0.0;
        CHECK(smap::test::status_of([&] { refine_connectivity(g.map, bad); }) == SMAP_ERROR_INVALID_ARGUMENT);
        bad = {};
        bad.max_rounds = -1;
        CHECK(smap::test::status_of([&] { refine_connectivity(g.map, bad); }) == SMAP_ERROR_INVALID_ARGUMENT);
    }

    TEST_CASE("connectivity_refinement_of_a_genus_2_map_brings_its_image_within_the_tolerance") {
        const auto coarse = std::make_shared<const Mesh>(make_genus_surface(2, 16));
        const auto fine = std::make_shared<const Mesh>(make_genus_surface(2, 48));
        const HyperbolicMap h = map_hyperbolic(coarse, fine);
        ConnectivityRefinementOptions options;
        options.tolerance = 2e-3;
        const RefinedImage r = refine_connectivity(h.map, options);
        MESSAGE("genus 2: deviation " << r.initial_deviation << " -> " << r.final_deviation << ", " << r.added_vertices
                                      << " vertices added to " << coarse->vertex_count() << " in " << r.rounds
                                      << " rounds");
        CHECK(r.initial_deviation > options.tolerance);
        CHECK(r.reached);
        CHECK(r.added_vertices > 0);
        CHECK(r.added_vertices <= coarse->vertex_count());
    }
}
