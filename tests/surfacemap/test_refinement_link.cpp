// The refinement link: the identity between a mesh and its common subdivision, checked on the
// 3D positions (independent of the link's own coordinates), and a genus-0 map whose sphere maps
// are bijective only on refinements, expressed on the input meshes.
#include <doctest.h>

#include "test_support.h"

#include "io/io.h"
#include "mesh/geometry.h"
#include "mesh/intrinsic_triangulation.h"
#include "surfacemap/genus0_map.h"
#include "surfacemap/map_quality.h"
#include "surfacemap/refinement_link.h"

#include <cmath>
#include <memory>
#include <random>

using namespace smap;
using namespace smap::surfacemap;

TEST_SUITE("surfacemap") {

TEST_CASE("refinement_link_is_the_identity_of_the_surface_both_ways") {
    auto input = std::make_shared<const Mesh>(test::jittered_torus(2.0, 0.7, 24, 12, 0.45, 3));
    const Connectivity c(*input);
    IntrinsicTriangulation t(*input, c);
    REQUIRE(t.flip_to_delaunay() > 0);
    auto refinement = std::make_shared<const CommonSubdivision>(common_subdivision(*input, t));
    REQUIRE(refinement->added_vertices() > 0);
    const RefinementLink link(input, refinement);
    const Mesh& fine = *link.mesh_b();
    const double tolerance = 1e-12 * bounding_box(*input).diagonal();

    // Input vertices are the refined vertices of the same index, exactly.
    const std::vector<SurfacePoint> corners = vertex_points(*input);
    int vertices_moved = 0;
    for (int v = 0; v < input->vertex_count(); ++v) {
        const Location l = link.a_to_b(corners[size_t(v)]);
        if (!l.inside || !test::exactly_at_vertex(fine, l.point.face, l.point.bary, v)) ++vertices_moved;
    }
    CHECK(vertices_moved == 0);

    // Points inside input faces: the same 3D point on the refined mesh, and back to themselves.
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> uniform(0.01, 1.0);
    double worst_position = 0.0, worst_back = 0.0;
    int outside = 0, wrong_face = 0;
    for (int f = 0; f < input->face_count(); ++f) {
        Vec3 b(uniform(rng), uniform(rng), uniform(rng));
        b /= b.sum();
        const SurfacePoint p{f, b};
        const Location l = link.a_to_b(p);
        if (!l.inside) ++outside;
        worst_position = std::max(worst_position, (position_of(fine, l.point) - position_of(*input, p)).norm());
        const Location back = link.b_to_a(l.point);
        if (back.point.face != f) ++wrong_face;
        else worst_back = std::max(worst_back, (back.point.bary - b).cwiseAbs().maxCoeff());
    }
    CHECK(outside == 0);
    CHECK(wrong_face == 0);
    CHECK(worst_position < tolerance);
    CHECK(worst_back < 1e-12);

    // Every refined vertex lands where it is, on its parent face.
    double worst_vertex = 0.0;
    const std::vector<SurfacePoint> fine_corners = vertex_points(fine);
    for (int w = 0; w < fine.vertex_count(); ++w)
        worst_vertex = std::max(worst_vertex, (position_of(*input, link.b_to_a(fine_corners[size_t(w)]).point) -
                                               fine.positions[size_t(w)])
                                                  .norm());
    CHECK(worst_vertex < tolerance);

    // Through the refinement and back is the identity map of the input, at its vertex tables.
    auto shared_link = std::make_shared<const RefinementLink>(link);
    const SurfaceMap round = SurfaceMap::chain({{shared_link, false}, {shared_link, true}});
    REQUIRE(&round.source() == input.get());
    REQUIRE(&round.target() == input.get());
    int moved = 0;
    for (int v = 0; v < input->vertex_count(); ++v) {
        const SurfacePoint& p = round.forward()[size_t(v)];
        if ((position_of(*input, p) - input->positions[size_t(v)]).norm() > tolerance) ++moved;
    }
    CHECK(moved == 0);
    std::string message;
    CHECK(test::status_of([&] { SurfaceMap::chain({{shared_link, false}, {shared_link, false}}); }, &message) ==
          SMAP_ERROR_SIZE_MISMATCH);
}

TEST_CASE("a_genus0_map_through_refined_sphere_maps_is_expressed_on_the_input_meshes") {
    // The decimated knight's sphere map is bijective only on the common subdivision with its
    // intrinsic Delaunay triangulation (conformal/certificate.h); mapped onto itself, the map
    // must still index the knight's own 1000 faces and be the identity there.
    const std::string path = test::corpus_path("decimated-knight.off");
    if (path.empty()) {
        MESSAGE("skipped: ../shared/meshes/decimated-knight.off not found");
        return;
    }
    auto knight = std::make_shared<const Mesh>(io::load_mesh(path));
    const Genus0Map g = map_genus0(knight, knight);
    CHECK(g.stats.source_sphere.added_vertices > 0);
    REQUIRE(&g.map.source() == knight.get());
    REQUIRE(&g.map.target() == knight.get());
    const std::vector<SurfacePoint> corners = vertex_points(*knight);
    double worst = 0.0;
    for (int v = 0; v < knight->vertex_count(); ++v)
        for (const std::vector<SurfacePoint>* table : {&g.map.forward(), &g.map.inverse()})
            worst = std::max(worst, (position_of(*knight, (*table)[size_t(v)]) - knight->positions[size_t(v)]).norm());
    CHECK(worst <= 1e-12 * bounding_box(*knight).diagonal());
    const MapQuality q = map_quality(g.map);
    CAPTURE(q.verdict);
    CHECK(q.bijective);
    CHECK(q.flipped_triangles == 0);
    CHECK(q.forward_misses + q.inverse_misses == 0);
}

TEST_CASE("refining_the_source_where_its_image_folds_keeps_the_input_samples") {
    // The bumpy cube's straight image triangles on the bunny fold at one face (a coarse triangle
    // over the bunny's curved side): splitting it removes the fold, and the input's vertices keep
    // exactly the images they had.
    const std::string cube_path = test::corpus_path("bumpy-cube.obj"), bunny_path = test::corpus_path("bunny.off");
    if (cube_path.empty() || bunny_path.empty()) {
        MESSAGE("skipped: ../shared/meshes/bumpy-cube.obj or bunny.off not found");
        return;
    }
    auto cube = std::make_shared<const Mesh>(io::load_mesh(cube_path));
    auto bunny = std::make_shared<const Mesh>(io::load_mesh(bunny_path));
    Genus0Options unrefined;
    unrefined.fold_refinement_rounds = 0;
    const Genus0Map plain = map_genus0(cube, bunny, unrefined);
    const Genus0Map refined = map_genus0(cube, bunny);
    const FoldRefinement& r = refined.stats.fold_refinement;
    CHECK(int(folded_image_faces(plain.map).size()) == r.folded_before);
    CHECK(r.folded_before > 0);
    CHECK(r.folded_after == 0);
    CHECK(r.added_vertices > 0);
    CHECK(refined.map.source().vertex_count() == cube->vertex_count() + r.added_vertices);
    CHECK(std::abs(total_area(refined.map.source()) - total_area(*cube)) < 1e-12 * total_area(*cube));
    int changed = 0;
    for (int v = 0; v < cube->vertex_count(); ++v) {
        const SurfacePoint &a = plain.map.forward()[size_t(v)], &b = refined.map.forward()[size_t(v)];
        if (refined.map.source().positions[size_t(v)] != cube->positions[size_t(v)] || a.face != b.face ||
            a.bary != b.bary)
            ++changed;
    }
    CHECK(changed == 0);
    const MapQuality q = map_quality(refined.map);
    CAPTURE(q.verdict);
    CHECK(q.flipped_triangles == 0);
    CHECK(q.bijective);
}

}  // TEST_SUITE
