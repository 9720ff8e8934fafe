// The refinement link: the identity between a mesh and its common subdivision, checked on the
// 3D positions (independent of the link's own coordinates), and a genus-0 map whose sphere maps
// are bijective only on refinements, expressed on the input meshes.
#include <doctest.h>

#include "test_support.h"

#include "io/io.h"
#include "mesh/geometry.h"
#include "mesh/intrinsic_triangulation.h"
#include "surfacemap/genus0_map.h"
#include "surfacemap/map_json.h"
#include "surfacemap/map_quality.h"
#include "surfacemap/refinement_link.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>
#include <random>
#include <set>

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
        Vec3 b{uniform(rng), uniform(rng), uniform(rng)};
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

namespace {

// The target faces whose closure holds a point: its face, and the faces across the edges and
// around the corners it lies on (coordinates within 1e-9 of zero).
std::set<int> faces_holding(const Connectivity& c, const SurfacePoint& p) {
    std::set<int> out{p.face};
    for (int k = 0; k < 3; ++k) {
        if (p.bary[k] > 1e-9) continue;
        // On the edge opposite corner k, that is half-edge k + 1 of the face.
        const int h = c.opposite(3 * p.face + (k + 1) % 3);
        if (h >= 0) out.insert(Connectivity::face_of(h));
        for (int j = 0; j < 3; ++j)
            if (j != k && p.bary[j] <= 1e-9) {
                const int corner = c.from(3 * p.face + (3 - k - j) % 3);  // the corner not j, not k
                c.for_each_outgoing(corner, [&](int e) { out.insert(Connectivity::face_of(e)); });
            }
    }
    return out;
}

Vec3 triangle_normal(const Vec3& a, const Vec3& b, const Vec3& c) { return (b - a).cross(c - a); }

}  // namespace

TEST_SUITE("surfacemap") {

TEST_CASE("folded_source_faces_are_cut_into_overlay_cells_whose_images_lie_in_one_target_face") {
    // Decimated Max onto the elephant: 22 small source triangles straddle creases of the
    // piecewise-linear map and fold at any size. Cut into the cells of the two sphere maps'
    // overlay, every piece of those faces has its three corner images in one target face, and
    // no image triangle folds, judged here against the target faces' own normals.
    const std::string max_path = test::corpus_path("decimated-max.obj"), elephant_path = test::corpus_path("elephant.obj");
    if (max_path.empty() || elephant_path.empty()) {
        MESSAGE("skipped: ../shared/meshes/decimated-max.obj or elephant.obj not found");
        return;
    }
    auto source = std::make_shared<const Mesh>(io::load_mesh(max_path));
    auto target = std::make_shared<const Mesh>(io::load_mesh(elephant_path));
    Genus0Options unrefined;
    unrefined.fold_refinement_rounds = 0;
    const Genus0Map plain = map_genus0(source, target, unrefined);
    const std::vector<int> folded = folded_image_faces(plain.map);
    REQUIRE(folded.size() >= 10);
    const Genus0Map refined = map_genus0(source, target);
    const FoldRefinement& r = refined.stats.fold_refinement;
    CHECK(r.folded_before == int(folded.size()));
    CHECK(r.folded_after == 0);
    CHECK(r.cut_faces >= int(folded.size()));

    const Mesh& fine = refined.map.source();
    REQUIRE(fine.vertex_count() == source->vertex_count() + r.added_vertices);
    const Connectivity fine_connectivity(fine);  // throws unless manifold
    CHECK(test::topology_of(fine).euler_characteristic == 2);
    CHECK(test::topology_of(fine).boundary_loop_count == 0);
    CHECK(std::abs(total_area(fine) - total_area(*source)) < 1e-12 * total_area(*source));
    int moved = 0;
    for (int v = 0; v < source->vertex_count(); ++v) moved += fine.positions[size_t(v)] != source->positions[size_t(v)];
    CHECK(moved == 0);

    const auto* link = dynamic_cast<const RefinementLink*>(refined.map.steps().front().link.get());
    REQUIRE(link);
    const std::vector<int>& parent = link->refinement().parent_face;
    const std::set<int> was_folded(folded.begin(), folded.end());
    const Connectivity target_connectivity(*target);
    const std::vector<Vec3> image = refined.map.image_positions();
    int cells = 0, cells_across_faces = 0, flipped = 0, parent_flips = 0;
    for (int g = 0; g < fine.face_count(); ++g) {
        const Face& t = fine.faces[size_t(g)];
        const Face& p = source->faces[size_t(parent[size_t(g)])];
        // Each piece keeps its parent's orientation on the source.
        parent_flips += triangle_normal(fine.positions[size_t(t[0])], fine.positions[size_t(t[1])], fine.positions[size_t(t[2])])
                            .dot(triangle_normal(source->positions[size_t(p[0])], source->positions[size_t(p[1])],
                                                 source->positions[size_t(p[2])])) <= 0.0;
        std::set<int> common = faces_holding(target_connectivity, refined.map.forward()[size_t(t[0])]);
        for (int k = 1; k < 3; ++k) {
            const std::set<int> here = faces_holding(target_connectivity, refined.map.forward()[size_t(t[size_t(k)])]);
            std::set<int> both;
            std::set_intersection(common.begin(), common.end(), here.begin(), here.end(), std::inserter(both, both.end()));
            common = both;
        }
        if (was_folded.count(parent[size_t(g)])) {
            ++cells;
            cells_across_faces += common.empty();
        }
        if (common.empty()) continue;  // the library's vertex-normal rule; the check below covers one face
        const Face& q = target->faces[size_t(*common.begin())];
        const Vec3 normal = triangle_normal(target->positions[size_t(q[0])], target->positions[size_t(q[1])], target->positions[size_t(q[2])]);
        flipped += triangle_normal(image[size_t(t[0])], image[size_t(t[1])], image[size_t(t[2])]).dot(normal) <= 0.0;
    }
    CAPTURE(cells);
    CHECK(cells > 2 * int(folded.size()));
    CHECK(cells_across_faces == 0);
    CHECK(flipped == 0);
    CHECK(parent_flips == 0);
    const MapQuality q = map_quality(refined.map);
    CAPTURE(q.verdict);
    CHECK(q.bijective);
    CHECK(q.round_trip_error < 1e-9);
}

TEST_CASE("the_inverse_of_a_map_is_refined_on_its_own_source_and_its_tables_say_so") {
    // The elephant onto decimated Max, inverted: Max is then the source, and its straight image
    // triangles on the elephant fold where they straddle creases. The overlay works on the
    // inverse's chain (the spherical link taken backwards) as on a map's own, and the tables of
    // the refined map, inverted once more, say how many of the target's vertices are Max's.
    const std::string max_path = test::corpus_path("decimated-max.obj"), elephant_path = test::corpus_path("elephant.obj");
    if (max_path.empty() || elephant_path.empty()) {
        MESSAGE("skipped: ../shared/meshes/decimated-max.obj or elephant.obj not found");
        return;
    }
    auto max = std::make_shared<const Mesh>(io::load_mesh(max_path));
    auto elephant = std::make_shared<const Mesh>(io::load_mesh(elephant_path));
    const Genus0Map g = map_genus0(elephant, max);
    CHECK(g.map.target().vertex_count() == max->vertex_count());  // the target is kept as given
    FoldRefinement r;
    const SurfaceMap inverse = refine_where_folded(g.map.inverted(), 6, &r);
    CAPTURE(r.folded_before);
    CHECK(r.folded_before > 0);
    CHECK(r.folded_after == 0);
    CHECK(folded_image_faces(inverse).empty());
    const Mesh& refined = inverse.source();
    REQUIRE(refined.vertex_count() == max->vertex_count() + r.added_vertices);
    int moved = 0;
    for (int v = 0; v < max->vertex_count(); ++v) moved += refined.positions[size_t(v)] != max->positions[size_t(v)];
    CHECK(moved == 0);
    const MapTables tables = map_tables(inverse.inverted());
    CHECK(tables.target_input_vertex_count == max->vertex_count());
    CHECK(tables.target_vertex_count == refined.vertex_count());
    const MapTables parsed = parse_map_tables(nlohmann::json::parse(map_tables_json(tables).dump()));
    CHECK(parsed.target_input_vertex_count == max->vertex_count());
    CHECK(map_quality(inverse).bijective);
}

}  // TEST_SUITE
