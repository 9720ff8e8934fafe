// Topological edits: each changes V, E, F exactly as Euler's formula predicts, keeps the result
// manifold and oriented, and maps every element back to the one it came from.
#include <doctest.h>

#include "core/error.h"
#include "hand_meshes.h"
#include "mesh/editing.h"
#include "mesh/geometry.h"
#include "mesh/primitives.h"
#include "mesh/topology_summary.h"
#include "mesh/surface_point.h"

#include <algorithm>
#include <string>

using namespace smap;
using namespace smap::test;

namespace {

struct Counts {
    int V, E, F, loops, components;
    long chi;
};

Counts counts(const Mesh& m) {
    const Connectivity c(m);  // throws if the edit broke manifoldness or orientation
    const auto s = summarize_topology(m, c);
    return {s.vertex_count, s.edge_count, s.face_count, s.boundary_loop_count, s.component_count,
            s.euler_characteristic};
}

bool is_rotation(const std::vector<int>& a, const std::vector<int>& b) {
    if (a.size() != b.size()) return false;
    for (size_t shift = 0; shift < a.size(); ++shift) {
        bool same = true;
        for (size_t i = 0; i < a.size() && same; ++i) same = a[(i + shift) % a.size()] == b[i];
        if (same) return true;
    }
    return a.empty();
}

bool has_loop(const Mesh& m, const std::vector<int>& loop) {
    for (const auto& l : Connectivity(m).boundary_vertex_loops())
        if (is_rotation(l, loop)) return true;
    return false;
}

// Every result vertex sits where its original was; every face's corners map to the original's.
void check_maps_back(const Mesh& result, const Mesh& original, const std::vector<int>& vertex_to_original,
                     const std::vector<int>& face_to_original) {
    REQUIRE(vertex_to_original.size() == result.positions.size());
    REQUIRE(face_to_original.size() == result.faces.size());
    for (size_t v = 0; v < vertex_to_original.size(); ++v) {
        const int o = vertex_to_original[v];
        REQUIRE(o >= 0);
        CHECK((result.positions[v] - original.positions[size_t(o)]).norm() == 0.0);
    }
    for (size_t f = 0; f < face_to_original.size(); ++f) {
        const Face& t = result.faces[f];
        const Face mapped = {vertex_to_original[size_t(t[0])], vertex_to_original[size_t(t[1])],
                             vertex_to_original[size_t(t[2])]};
        CHECK(mapped == original.faces[size_t(face_to_original[f])]);
    }
}

int vertex_id(int nx, int i, int j) { return j * (nx + 1) + i; }


template <class F>
std::string message_of(F&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

// Corner uv = the corner's position (x, y) and a vertex channel h = x + 2 y: both linear, so
// interpolation by an edit must reproduce them exactly (up to float rounding) at new elements.
void add_linear_channels(Mesh& m) {
    Channel& uv = m.corner_attributes.add(kChannelUV, 2, 3 * m.faces.size());
    for (size_t f = 0; f < m.faces.size(); ++f)
        for (size_t k = 0; k < 3; ++k) {
            const Vec3& p = m.positions[size_t(m.faces[f][k])];
            uv.at(3 * f + k)[0] = float(p.x());
            uv.at(3 * f + k)[1] = float(p.y());
        }
    Channel& h = m.vertex_attributes.add("h", 1, m.positions.size());
    for (size_t v = 0; v < m.positions.size(); ++v) h.values[v] = float(m.positions[v].x() + 2 * m.positions[v].y());
}

void check_linear_channels(const Mesh& m) {
    const Channel* uv = m.uvs();
    const Channel* h = m.vertex_attributes.find("h");
    REQUIRE(uv != nullptr);
    REQUIRE(h != nullptr);
    REQUIRE(uv->values.size() == 6 * m.faces.size());
    REQUIRE(h->values.size() == m.positions.size());
    for (size_t f = 0; f < m.faces.size(); ++f)
        for (size_t k = 0; k < 3; ++k) {
            const Vec3& p = m.positions[size_t(m.faces[f][k])];
            CHECK(std::abs(uv->at(3 * f + k)[0] - p.x()) < 1e-5);
            CHECK(std::abs(uv->at(3 * f + k)[1] - p.y()) < 1e-5);
        }
    for (size_t v = 0; v < m.positions.size(); ++v)
        CHECK(std::abs(h->values[v] - (m.positions[v].x() + 2 * m.positions[v].y())) < 1e-5);
}

}  // namespace

TEST_CASE("midpoint_subdivision_keeps_the_surface_adds_one_vertex_per_edge_and_blends_seamed_uvs") {
    const Mesh torus = make_torus(1.0, 0.4, 12);
    const Connectivity c(torus);
    Mesh textured = torus;
    Channel& uv = textured.corner_attributes.add(kChannelUV, 2, 3 * textured.faces.size());
    for (size_t corner = 0; corner < 3 * textured.faces.size(); ++corner) {
        // Per-corner values that differ between the faces of a vertex: a seam everywhere.
        uv.values[2 * corner] = float(corner);
        uv.values[2 * corner + 1] = float(corner % 7);
    }
    const Mesh fine = subdivide_midpoints(textured, c);
    CHECK(fine.vertex_count() == torus.vertex_count() + c.edge_count());
    CHECK(fine.face_count() == 4 * torus.face_count());
    const TopologySummary before = summarize_topology(torus, c), after = summarize_topology(fine, Connectivity(fine));
    CHECK(after.euler_characteristic == before.euler_characteristic);
    CHECK(after.genus == 1);
    CHECK(std::equal(torus.positions.begin(), torus.positions.end(), fine.positions.begin()));
    // The same surface: every new vertex is the midpoint of an input edge, and the areas agree.
    CHECK(total_area(fine) == doctest::Approx(total_area(torus)).epsilon(1e-12));
    const Channel* fine_uv = fine.uvs();
    REQUIRE(fine_uv != nullptr);
    for (int f = 0; f < torus.face_count(); ++f) {
        // The middle face 4f + 3 has the three midpoints of face f, corner k on edge k -> k + 1.
        for (int k = 0; k < 3; ++k) {
            const double expected = 0.5 * (double(3 * f + k) + double(3 * f + (k + 1) % 3));
            CHECK(fine_uv->values[2 * size_t(3 * (4 * f + 3) + k)] == doctest::Approx(expected).epsilon(1e-6));
            const Vec3 mid = 0.5 * (torus.positions[size_t(torus.faces[size_t(f)][size_t(k)])] +
                                    torus.positions[size_t(torus.faces[size_t(f)][size_t((k + 1) % 3)])]);
            CHECK((fine.positions[size_t(fine.faces[size_t(4 * f + 3)][size_t(k)])] - mid).norm() < 1e-15);
        }
    }
}

TEST_CASE("cutting_a_non_separating_cycle_on_a_torus_adds_k_vertices_k_edges_and_two_loops") {
    const int n = 6, m = 5;
    const Mesh torus = grid_torus(n, m);
    const Connectivity c(torus);
    std::vector<int> cycle;  // the meridian i = 0: m edges
    for (int j = 0; j < m; ++j) cycle.push_back(j * n);
    const Counts before = counts(torus);
    const MeshEdit cut = cut_along_path(torus, c, cycle, true);
    const Counts after = counts(cut.mesh);
    CHECK(after.V == before.V + m);
    CHECK(after.E == before.E + m);
    CHECK(after.F == before.F);
    CHECK(after.chi == before.chi);
    CHECK(after.loops == 2);
    CHECK(after.components == 1);
    check_maps_back(cut.mesh, torus, cut.vertex_to_original, cut.face_to_original);
    for (int v = 0; v < torus.vertex_count(); ++v) CHECK(cut.vertex_to_original[size_t(v)] == v);

    // The left side keeps the path's indices (a boundary loop in path order); the copies form
    // the other loop, running the other way.
    std::vector<int> copies;
    for (int v : cycle)
        for (size_t r = size_t(torus.vertex_count()); r < cut.vertex_to_original.size(); ++r)
            if (cut.vertex_to_original[r] == v) copies.push_back(int(r));
    REQUIRE(copies.size() == size_t(m));
    CHECK(has_loop(cut.mesh, cycle));
    std::vector<int> reversed(copies.rbegin(), copies.rend());
    CHECK(has_loop(cut.mesh, reversed));

    // Gluing the loops back restores the torus exactly: same vertex order, same faces.
    const GlueResult glued = glue_boundary_loops(cut.mesh, cycle, copies);
    CHECK(identical(glued.mesh, torus));
    const Counts restored = counts(glued.mesh);
    CHECK(restored.V == before.V);
    CHECK(restored.E == before.E);
    CHECK(restored.loops == 0);
    CHECK(summarize_topology(glued.mesh, Connectivity(glued.mesh)).genus == 1);
}

TEST_CASE("cutting_a_separating_cycle_splits_a_sphere_into_two_disks") {
    const Mesh o = octahedron();
    const Connectivity c(o);
    const MeshEdit cut = cut_along_path(o, c, {0, 1, 2, 3}, true);
    const Counts after = counts(cut.mesh);
    CHECK(after.V == 6 + 4);
    CHECK(after.E == 12 + 4);
    CHECK(after.F == 8);
    CHECK(after.chi == 2);
    CHECK(after.components == 2);
    CHECK(after.loops == 2);
    check_maps_back(cut.mesh, o, cut.vertex_to_original, cut.face_to_original);
    // Left of 0 -> 1 -> 2 -> 3 (counter-clockwise seen from +z) is the upper half.
    for (int f = 0; f < 4; ++f)
        for (int v : cut.mesh.faces[size_t(f)]) CHECK(v < 6);
    for (int f = 4; f < 8; ++f)
        for (int v : cut.mesh.faces[size_t(f)]) CHECK((v == 5 || v >= 6));
}

TEST_CASE("a_slit_of_k_edges_inside_a_disk_adds_k_minus_one_vertices_and_k_edges") {
    const int nx = 6;
    const Mesh g = grid(nx, 6, 0.2, 2);
    const Connectivity c(g);
    std::vector<int> path;
    for (int i = 1; i <= 4; ++i) path.push_back(vertex_id(nx, i, 3));  // k = 3 interior edges
    const int k = 3;
    const MeshEdit cut = cut_along_path(g, c, path, false);
    const Counts before = counts(g), after = counts(cut.mesh);
    CHECK(after.V == before.V + k - 1);
    CHECK(after.E == before.E + k);
    CHECK(after.F == before.F);
    CHECK(after.chi == before.chi - 1);  // a disk with a slit is an annulus
    CHECK(after.loops == 2);
    check_maps_back(cut.mesh, g, cut.vertex_to_original, cut.face_to_original);
    const auto loops = Connectivity(cut.mesh).boundary_loops();
    CHECK(std::min(loops[0].size(), loops[1].size()) == size_t(2 * k));
}

TEST_CASE("a_path_from_boundary_to_boundary_splits_a_disk_in_two") {
    const int nx = 5, ny = 4, k = 5;
    const Mesh g = grid(nx, ny, 0.2, 6);
    const Connectivity c(g);
    std::vector<int> path;
    for (int i = 0; i <= nx; ++i) path.push_back(vertex_id(nx, i, 2));
    const MeshEdit cut = cut_along_path(g, c, path, false);
    const Counts before = counts(g), after = counts(cut.mesh);
    CHECK(after.V == before.V + k + 1);  // both boundary endpoints split too
    CHECK(after.E == before.E + k);
    CHECK(after.chi == before.chi + 1);
    CHECK(after.components == 2);
    CHECK(after.loops == 2);
    check_maps_back(cut.mesh, g, cut.vertex_to_original, cut.face_to_original);
}

TEST_CASE("a_path_from_the_boundary_into_the_interior_lengthens_the_boundary") {
    const int nx = 5, ny = 4, k = 3;
    const Mesh g = grid(nx, ny, 0.2, 8);
    const Connectivity c(g);
    std::vector<int> path;
    for (int i = 0; i <= k; ++i) path.push_back(vertex_id(nx, i, 2));
    const MeshEdit cut = cut_along_path(g, c, path, false);
    const Counts before = counts(g), after = counts(cut.mesh);
    CHECK(after.V == before.V + k);  // the interior end is not split
    CHECK(after.E == before.E + k);
    CHECK(after.chi == before.chi);
    CHECK(after.loops == 1);
    CHECK(Connectivity(cut.mesh).boundary_loops()[0].size() == size_t(2 * (nx + ny) + 2 * k));
    check_maps_back(cut.mesh, g, cut.vertex_to_original, cut.face_to_original);
}

TEST_CASE("cutting_a_tree_of_three_edges_splits_its_centre_three_ways") {
    const int nx = 6;
    Mesh g = grid(nx, 6, 0.2, 12);
    add_linear_channels(g);
    const Connectivity c(g);
    const int centre = vertex_id(nx, 3, 3);
    const std::vector<int> edges = {find_edge(c, centre, vertex_id(nx, 4, 3)), find_edge(c, centre, vertex_id(nx, 3, 4)),
                                    find_edge(c, centre, vertex_id(nx, 2, 2))};
    for (int e : edges) REQUIRE(e >= 0);
    const MeshEdit cut = cut_along_edges(g, c, edges);
    const Counts before = counts(g), after = counts(cut.mesh);
    CHECK(after.V == before.V + 2);
    CHECK(after.E == before.E + 3);
    CHECK(after.chi == before.chi - 1);
    CHECK(after.loops == 2);
    check_maps_back(cut.mesh, g, cut.vertex_to_original, cut.face_to_original);
    check_linear_channels(cut.mesh);
    CHECK(same_channels(cut.mesh.corner_attributes, g.corner_attributes));
}

TEST_CASE("cut_rejects_bad_paths_naming_the_element") {
    const int nx = 4;
    const Mesh g = grid(nx, 4);
    const Connectivity c(g);
    const int a = vertex_id(nx, 1, 1), b = vertex_id(nx, 2, 1), d = vertex_id(nx, 2, 2);
    auto cut = [&](std::vector<int> path, bool closed) { (void)cut_along_path(g, c, path, closed); };

    CHECK(status_of([&] { cut({a, b, d, b}, false); }) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(message_of([&] { cut({a, b, d, b}, false); }).find("vertex " + std::to_string(b) + " appears twice") !=
          std::string::npos);
    CHECK(message_of([&] { cut({a, b, d, a}, true); }).find("must not repeat its first vertex") != std::string::npos);

    const int far = vertex_id(nx, 3, 3);
    CHECK(status_of([&] { cut({a, far}, false); }) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(message_of([&] { cut({a, b, far}, false); })
              .find("path vertices " + std::to_string(b) + " and " + std::to_string(far)) != std::string::npos);
    // The closing edge counts: b -> d -> far is not closed by an edge from far to b.
    CHECK(message_of([&] { cut({b, d, vertex_id(nx, 3, 3)}, true); }).find("positions 2 and 0") != std::string::npos);
    // A closed triangle around one face cuts that face off (with copies of its three vertices).
    const MeshEdit island = cut_along_path(g, c, {b, d, vertex_id(nx, 3, 2)}, true);
    const Counts after = counts(island.mesh);
    CHECK(after.V == g.vertex_count() + 3);
    CHECK(after.components == 2);
    CHECK(after.loops == 3);  // the grid's outline, the hole, the island's outline

    // One interior edge alone cannot be opened.
    CHECK(status_of([&] { cut({a, b}, false); }) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(message_of([&] { cut({a, b}, false); }).find("cannot be opened") != std::string::npos);
    CHECK(status_of([&] { cut({a}, false); }) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(status_of([&] { cut({a, b}, true); }) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(status_of([&] { cut({a, 1000}, false); }) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(status_of([&] { (void)cut_along_edges(g, c, {c.edge_count()}); }) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(status_of([&] { (void)cut_along_edges(octahedron(), c, {0}); }) == SMAP_ERROR_SIZE_MISMATCH);
}

TEST_CASE("splitting_an_interior_edge_adds_one_vertex_three_edges_two_faces") {
    const int nx = 3;
    Mesh g = grid(nx, 3, 0.2, 4);
    add_linear_channels(g);
    const int a = vertex_id(nx, 1, 1), b = vertex_id(nx, 2, 2);  // a diagonal: faces on both sides
    const double t = 0.3;
    const SplitResult split = split_edge(g, a, b, t);
    const Counts before = counts(g), after = counts(split.mesh);
    CHECK(after.V == before.V + 1);
    CHECK(after.E == before.E + 3);
    CHECK(after.F == before.F + 2);
    CHECK(after.chi == before.chi);
    CHECK(split.new_vertex == g.vertex_count());
    CHECK((split.mesh.positions[size_t(split.new_vertex)] - (0.7 * g.positions[size_t(a)] + 0.3 * g.positions[size_t(b)]))
              .norm() < 1e-15);
    CHECK(total_area(split.mesh) == doctest::Approx(total_area(g)).epsilon(1e-14));
    // Faces keep their index; the two new ones come from the two split faces.
    REQUIRE(split.face_to_original.size() == size_t(g.face_count() + 2));
    for (int f = 0; f < g.face_count(); ++f) CHECK(split.face_to_original[size_t(f)] == f);
    int changed = 0;
    for (int f = 0; f < g.face_count(); ++f) changed += split.mesh.faces[size_t(f)] != g.faces[size_t(f)];
    CHECK(changed == 2);
    CHECK(split.vertex_to_original.back() == -1);
    // Still counter-clockwise: every face has positive signed area in the plane.
    for (const Face& f : split.mesh.faces) {
        const Vec3 u = split.mesh.positions[size_t(f[1])] - split.mesh.positions[size_t(f[0])];
        const Vec3 w = split.mesh.positions[size_t(f[2])] - split.mesh.positions[size_t(f[0])];
        CHECK(u.x() * w.y() - u.y() * w.x() > 0.0);
    }
    check_linear_channels(split.mesh);
    // The edge given the other way round puts the vertex at the same place for t -> 1 - t.
    const SplitResult reverse = split_edge(g, b, a, 1 - t);
    CHECK((reverse.mesh.positions.back() - split.mesh.positions.back()).norm() < 1e-15);
}

TEST_CASE("splitting_a_boundary_edge_adds_one_vertex_two_edges_one_face") {
    Mesh g = grid(3, 2);
    add_linear_channels(g);
    const SplitResult split = split_edge(g, 1, 2, 0.5);
    const Counts before = counts(g), after = counts(split.mesh);
    CHECK(after.V == before.V + 1);
    CHECK(after.E == before.E + 2);
    CHECK(after.F == before.F + 1);
    CHECK(after.loops == 1);
    CHECK(Connectivity(split.mesh).is_boundary_vertex(split.new_vertex));
    check_linear_channels(split.mesh);
}

TEST_CASE("split_edge_rejects_missing_edges_and_bad_parameters") {
    const Mesh g = grid(3, 3);
    CHECK(status_of([&] { (void)split_edge(g, 0, 2, 0.5); }) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(message_of([&] { (void)split_edge(g, 0, 2, 0.5); }).find("no edge (0, 2)") != std::string::npos);
    CHECK(status_of([&] { (void)split_edge(g, 0, 1, 0.0); }) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(status_of([&] { (void)split_edge(g, 0, 1, 1.0); }) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(status_of([&] { (void)split_edge(g, 0, 1, std::nan("")); }) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(status_of([&] { (void)split_edge(g, 0, 99, 0.5); }) == SMAP_ERROR_INVALID_ARGUMENT);
}

TEST_CASE("splitting_a_face_adds_one_vertex_three_edges_two_faces") {
    Mesh s = subdivided_sphere(1);
    add_linear_channels(s);
    const Vec3 bary(0.2, 0.3, 0.5);
    const int f = 5;
    const SplitResult split = split_face(s, f, bary);
    const Counts before = counts(s), after = counts(split.mesh);
    CHECK(after.V == before.V + 1);
    CHECK(after.E == before.E + 3);
    CHECK(after.F == before.F + 2);
    CHECK(after.chi == 2);
    const Face& t = s.faces[size_t(f)];
    const Vec3 expected = 0.2 * s.positions[size_t(t[0])] + 0.3 * s.positions[size_t(t[1])] + 0.5 * s.positions[size_t(t[2])];
    CHECK((split.mesh.positions.back() - expected).norm() < 1e-15);
    CHECK(total_area(split.mesh) == doctest::Approx(total_area(s)).epsilon(1e-13));
    CHECK(split.face_to_original[size_t(after.F - 1)] == f);
    CHECK(split.face_to_original[size_t(after.F - 2)] == f);
    check_linear_channels(split.mesh);

    CHECK(status_of([&] { (void)split_face(s, f, Vec3(0.5, 0.5, 0.0)); }) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(status_of([&] { (void)split_face(s, f, Vec3(0.5, 0.6, 0.1)); }) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(status_of([&] { (void)split_face(s, s.face_count(), bary); }) == SMAP_ERROR_INVALID_ARGUMENT);
}

TEST_CASE("punching_faces_changes_euler_characteristic_by_the_faces_removed") {
    const Mesh o = octahedron();
    // One face: F - 1, a triangular hole.
    const MeshEdit one = remove_faces(o, {6});
    Counts k = counts(one.mesh);
    CHECK(k.V == 6);
    CHECK(k.E == 12);
    CHECK(k.F == 7);
    CHECK(k.chi == 1);
    CHECK(k.loops == 1);
    check_maps_back(one.mesh, o, one.vertex_to_original, one.face_to_original);

    // Two adjacent faces: their shared edge goes too.
    const MeshEdit two = remove_faces(o, {0, 1});
    k = counts(two.mesh);
    CHECK(k.E == 11);
    CHECK(k.F == 6);
    CHECK(k.chi == 1);
    CHECK(Connectivity(two.mesh).boundary_loops()[0].size() == 4);

    // The whole star of vertex 4: the vertex goes, the rest keeps its order.
    const MeshEdit star = remove_faces(o, {3, 1, 2, 0});
    k = counts(star.mesh);
    CHECK(k.V == 5);
    CHECK(k.E == 8);
    CHECK(k.F == 4);
    CHECK(k.chi == 1);
    CHECK(star.vertex_to_original == std::vector<int>{0, 1, 2, 3, 5});
    check_maps_back(star.mesh, o, star.vertex_to_original, star.face_to_original);

    // Two faces touching only at vertex 4: it splits in two so the result stays manifold.
    const MeshEdit pinch = remove_faces(o, {0, 2});
    k = counts(pinch.mesh);
    CHECK(k.V == 7);
    CHECK(k.E == 12);
    CHECK(k.F == 6);
    CHECK(k.chi == 1);
    CHECK(k.loops == 1);
    CHECK(std::count(pinch.vertex_to_original.begin(), pinch.vertex_to_original.end(), 4) == 2);
    check_maps_back(pinch.mesh, o, pinch.vertex_to_original, pinch.face_to_original);

    // A punched torus: chi -1, genus still 1.
    const Mesh torus = grid_torus(5, 4);
    const MeshEdit punched = remove_faces(torus, {7});
    const auto s = summarize_topology(punched.mesh, Connectivity(punched.mesh));
    CHECK(s.euler_characteristic == -1);
    CHECK(s.genus == 1);
    CHECK(s.boundary_loop_count == 1);

    CHECK(status_of([&] { (void)remove_faces(o, {8}); }) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(message_of([&] { (void)remove_faces(o, {-1}); }).find("face -1") != std::string::npos);
}

TEST_CASE("extracting_faces_gives_a_sub_mesh_that_maps_back_to_its_parent") {
    const Mesh o = octahedron();
    const SubMesh top = extract_faces(o, {3, 1, 2, 0, 1});
    const Counts k = counts(top.mesh);
    CHECK(k.V == 5);
    CHECK(k.E == 8);
    CHECK(k.F == 4);
    CHECK(k.chi == 1);
    CHECK(k.loops == 1);
    CHECK(top.face_to_parent == std::vector<int>{0, 1, 2, 3});
    CHECK(top.vertex_to_parent == std::vector<int>{0, 1, 2, 3, 4});
    check_maps_back(top.mesh, o, top.vertex_to_parent, top.face_to_parent);

    // All faces: the same mesh.
    const Mesh t = grid_torus(5, 4);
    std::vector<int> all(size_t(t.face_count()));
    for (int f = 0; f < t.face_count(); ++f) all[size_t(f)] = f;
    CHECK(identical(extract_faces(t, all).mesh, t));

    // A checkerboard of cells touches itself only at vertices: every cell becomes its own
    // square (4 vertices, 5 edges, 2 faces), so V = 32, E = 40, F = 16 for 8 cells.
    const int n = 4;
    Mesh g = grid(n, n, 0.2, 3);
    add_linear_channels(g);
    std::vector<int> black;
    for (int f = 0; f < g.face_count(); ++f) {
        const int cell = f / 2, i = cell % n, j = cell / n;
        if ((i + j) % 2 == 0) black.push_back(f);
    }
    const SubMesh board = extract_faces(g, black);
    const Counts b = counts(board.mesh);
    CHECK(b.V == 32);
    CHECK(b.E == 40);
    CHECK(b.F == 16);
    CHECK(b.components == 8);
    CHECK(b.loops == 8);
    CHECK(b.chi == 8);
    check_maps_back(board.mesh, g, board.vertex_to_parent, board.face_to_parent);
    check_linear_channels(board.mesh);

    CHECK(extract_faces(o, {}).mesh.faces.empty());
    CHECK(status_of([&] { (void)extract_faces(o, {0, 8}); }) == SMAP_ERROR_INVALID_ARGUMENT);
}

TEST_CASE("gluing_two_hemispheres_along_their_boundaries_restores_the_sphere") {
    const Mesh o = octahedron();
    const SubMesh top = extract_faces(o, {0, 1, 2, 3});
    const SubMesh bottom = extract_faces(o, {4, 5, 6, 7});
    const auto top_loops = Connectivity(top.mesh).boundary_vertex_loops();
    REQUIRE(top_loops.size() == 1);
    const std::vector<int>& loop_a = top_loops[0];
    std::vector<int> loop_b;  // the same parent vertices, in bottom's numbering
    for (int v : loop_a) {
        const int parent = top.vertex_to_parent[size_t(v)];
        const auto it = std::find(bottom.vertex_to_parent.begin(), bottom.vertex_to_parent.end(), parent);
        REQUIRE(it != bottom.vertex_to_parent.end());
        loop_b.push_back(int(it - bottom.vertex_to_parent.begin()));
    }
    const GlueTwoResult glued = glue_along_boundaries(top.mesh, loop_a, bottom.mesh, loop_b);
    const Counts k = counts(glued.mesh);
    CHECK(k.V == 6);
    CHECK(k.E == 12);
    CHECK(k.F == 8);
    CHECK(k.chi == 2);
    CHECK(k.loops == 0);
    // Maps back to both inputs, and through them to the octahedron.
    REQUIRE(glued.vertex_to_a.size() == 6);
    int glued_count = 0;
    for (size_t r = 0; r < 6; ++r) {
        const int a = glued.vertex_to_a[r], b = glued.vertex_to_b[r];
        if (a >= 0) CHECK((glued.mesh.positions[r] - top.mesh.positions[size_t(a)]).norm() == 0.0);
        if (b >= 0) CHECK((glued.mesh.positions[r] - bottom.mesh.positions[size_t(b)]).norm() == 0.0);
        glued_count += a >= 0 && b >= 0;
    }
    CHECK(glued_count == 4);
    for (int f = 0; f < 8; ++f) {
        const int fa = glued.face_to_a[size_t(f)], fb = glued.face_to_b[size_t(f)];
        CHECK(((fa >= 0) != (fb >= 0)));
        const int parent_face = fa >= 0 ? top.face_to_parent[size_t(fa)] : bottom.face_to_parent[size_t(fb)];
        CHECK(parent_face == f);
    }

    // Loops running the same way would glue with a fold.
    std::vector<int> backwards(loop_b.rbegin(), loop_b.rend());
    std::rotate(backwards.begin(), backwards.end() - 1, backwards.end());  // keep loop_b[0] first
    CHECK(status_of([&] { (void)glue_along_boundaries(top.mesh, loop_a, bottom.mesh, backwards); }) ==
          SMAP_ERROR_INCONSISTENT_ORIENTATION);
    std::vector<int> shorter(loop_b.begin(), loop_b.end() - 1);
    CHECK(status_of([&] { (void)glue_along_boundaries(top.mesh, loop_a, bottom.mesh, shorter); }) ==
          SMAP_ERROR_SIZE_MISMATCH);
    std::vector<int> not_boundary = loop_b;
    not_boundary[1] = int(std::find(bottom.vertex_to_parent.begin(), bottom.vertex_to_parent.end(), 5) -
                          bottom.vertex_to_parent.begin());  // the bottom apex is interior
    CHECK(status_of([&] { (void)glue_along_boundaries(top.mesh, loop_a, bottom.mesh, not_boundary); }) ==
          SMAP_ERROR_INVALID_ARGUMENT);
}

TEST_CASE("gluing_the_ends_of_a_cylinder_gives_a_torus") {
    const int n = 6;
    const Mesh cyl = grid_cylinder(n, 3);
    std::vector<int> bottom, top;
    for (int i = 0; i < n; ++i) {
        bottom.push_back(i);
        top.push_back(3 * n + i);
    }
    const GlueResult torus = glue_boundary_loops(cyl, bottom, top);
    const auto s = summarize_topology(torus.mesh, Connectivity(torus.mesh));
    CHECK(s.vertex_count == cyl.vertex_count() - n);
    CHECK(s.euler_characteristic == 0);
    CHECK(s.genus == 1);
    CHECK(s.boundary_loop_count == 0);
    for (int i = 0; i < n; ++i) CHECK(torus.original_to_vertex[size_t(top[size_t(i)])] == torus.original_to_vertex[size_t(i)]);

    // A cylinder one row tall cannot be glued to itself: its faces would collapse.
    const Mesh ring = grid_cylinder(n, 1);
    std::vector<int> ring_top;
    for (int i = 0; i < n; ++i) ring_top.push_back(n + i);
    CHECK(status_of([&] { (void)glue_boundary_loops(ring, bottom, ring_top); }) == SMAP_ERROR_DEGENERATE_FACE);
    CHECK(message_of([&] { (void)glue_boundary_loops(ring, bottom, ring_top); }).find("glue") != std::string::npos);
}

TEST_CASE("weld_vertices_matches_the_quadratic_definition_on_clustered_points") {
    // Clusters of points within a fraction of the tolerance, plus near misses just outside it.
    const double tolerance = 1e-3;
    Mesh m;
    Jitter random(99);
    for (int c = 0; c < 150; ++c) {
        const Vec3 centre(random(), random(), random());
        const int copies = 1 + c % 4;
        for (int i = 0; i < copies; ++i)
            m.positions.push_back(centre + 0.2 * tolerance * Vec3(random(), random(), random()));
        if (c % 5 == 0) m.positions.push_back(centre + Vec3(2.5 * tolerance, 0, 0));
    }
    // Shuffle deterministically so clusters are not contiguous.
    for (size_t i = m.positions.size() - 1; i > 0; --i)
        std::swap(m.positions[i], m.positions[size_t((random() + 1) * 0.5 * double(i)) % (i + 1)]);
    const WeldResult welded = weld_vertices(m, tolerance);

    std::vector<int> expected(m.positions.size(), -1), representatives;
    for (size_t v = 0; v < m.positions.size(); ++v) {
        for (int r : representatives)
            if ((m.positions[size_t(r)] - m.positions[v]).norm() <= tolerance) {
                expected[v] = expected[size_t(r)];
                break;
            }
        if (expected[v] < 0) {
            expected[v] = int(representatives.size());
            representatives.push_back(int(v));
        }
    }
    CHECK(welded.old_to_new == expected);
    CHECK(welded.mesh.vertex_count() == int(representatives.size()));
    CHECK(welded.welded_count == int(m.positions.size() - representatives.size()));
    CHECK(welded.welded_count > 100);

    CHECK(status_of([&] { (void)weld_vertices(m, -1.0); }) == SMAP_ERROR_INVALID_ARGUMENT);
}

TEST_CASE("welding_the_two_halves_of_a_sphere_restores_it") {
    const Mesh o = octahedron();
    Mesh halves = extract_faces(o, {0, 1, 2, 3}).mesh;
    append_mesh(halves, extract_faces(o, {4, 5, 6, 7}).mesh);
    REQUIRE(counts(halves).components == 2);
    const WeldResult welded = weld_vertices(halves, 1e-12);
    CHECK(welded.welded_count == 4);
    const Counts k = counts(welded.mesh);
    CHECK(k.V == 6);
    CHECK(k.E == 12);
    CHECK(k.F == 8);
    CHECK(k.chi == 2);
}

namespace {

// 2 |x - 5| + |y - 5| - 4 on the grid's plane: a diamond through the vertices (5 +- 1, 5 +- 2),
// (5 +- 2, 5), (5, 5 +- 4) and across edges elsewhere.
double diamond(const Vec3& p) { return 2.0 * std::abs(p.x() - 5.0) + std::abs(p.y() - 5.0) - 4.0; }

PathPoint on_vertex(int v) { return PathPoint{v, -1, 0.0}; }
PathPoint on_edge(int a, int b, double t) { return PathPoint{a, b, t}; }

}  // namespace

TEST_CASE("laying_a_path_into_a_grid_makes_each_segment_an_edge_and_no_face_crosses_it") {
    Mesh g = grid(10, 10);
    add_linear_channels(g);
    const Mesh before = g;
    std::vector<double> values;
    for (const Vec3& p : g.positions) values.push_back(diamond(p));
    const std::vector<PathPoint> path = level_set_path(g, values);
    REQUIRE(!path.empty());
    int on_vertices = 0;
    for (const PathPoint& p : path) on_vertices += p.b == -1;
    const int on_edges = int(path.size()) - on_vertices;
    CHECK(on_vertices == 8);  // (3, 5), (7, 5), (4, 3), (6, 3), (4, 7), (6, 7), (5, 1), (5, 9)
    CHECK(on_edges > 10);
    const PathSplit split = split_along_path(g, Connectivity(g), path, true);
    CHECK(identical(g, before));
    const Counts c0 = counts(g), c1 = counts(split.mesh);
    CHECK(c1.V == c0.V + on_edges);
    CHECK(split.added_vertices == on_edges);
    CHECK(c1.chi == c0.chi);
    CHECK(c1.loops == 1);
    const Connectivity c(split.mesh);
    REQUIRE(split.path_vertices.size() == path.size());
    for (size_t i = 0; i < path.size(); ++i) {
        const int v = split.path_vertices[i], w = split.path_vertices[(i + 1) % path.size()];
        CHECK(find_edge(c, v, w) >= 0);
        // Every path vertex is on the diamond, where the path's points are.
        CHECK(std::abs(diamond(split.mesh.positions[size_t(v)])) < 1e-12);
        if (path[i].b >= 0)
            CHECK((split.mesh.positions[size_t(v)] -
                   ((1.0 - path[i].t) * g.positions[size_t(path[i].a)] + path[i].t * g.positions[size_t(path[i].b)]))
                      .norm() < 1e-15);
        else
            CHECK(v == path[i].a);
    }
    // No face crosses the diamond: each lies inside or outside it. Every face is counter-clockwise
    // with an area well above rounding, the area is kept, and each face lies in its parent.
    double smallest = 1.0;
    for (size_t f = 0; f < split.mesh.faces.size(); ++f) {
        const Face& t = split.mesh.faces[f];
        double low = 0.0, high = 0.0;
        for (int v : t) {
            low = std::min(low, diamond(split.mesh.positions[size_t(v)]));
            high = std::max(high, diamond(split.mesh.positions[size_t(v)]));
        }
        CHECK((low > -1e-12 || high < 1e-12));
        const Vec3 u = split.mesh.positions[size_t(t[1])] - split.mesh.positions[size_t(t[0])];
        const Vec3 w = split.mesh.positions[size_t(t[2])] - split.mesh.positions[size_t(t[0])];
        smallest = std::min(smallest, 0.5 * (u.x() * w.y() - u.y() * w.x()));
        const Face& parent = g.faces[size_t(split.face_to_original[f])];
        const Vec3 centroid = (split.mesh.positions[size_t(t[0])] + split.mesh.positions[size_t(t[1])] +
                               split.mesh.positions[size_t(t[2])]) /
                              3.0;
        const Vec3 b = barycentric_in_plane(centroid, g.positions[size_t(parent[0])], g.positions[size_t(parent[1])],
                                            g.positions[size_t(parent[2])]);
        CHECK(b.minCoeff() > -1e-12);
    }
    CHECK(smallest > 1e-3);
    CHECK(std::abs(total_area(split.mesh) - total_area(g)) < 1e-13 * total_area(g));
    check_linear_channels(split.mesh);
}

TEST_CASE("points_on_the_edges_of_a_vertex_cycle_split_only_those_edges") {
    Mesh g = grid(6, 6);
    add_linear_channels(g);
    std::vector<int> cycle;  // the square's boundary walked along grid edges
    for (int i = 2; i < 4; ++i) cycle.push_back(vertex_id(6, i, 2));
    for (int j = 2; j < 4; ++j) cycle.push_back(vertex_id(6, 4, j));
    for (int i = 4; i > 2; --i) cycle.push_back(vertex_id(6, i, 4));
    for (int j = 4; j > 2; --j) cycle.push_back(vertex_id(6, 2, j));
    std::vector<PathPoint> path;
    for (size_t i = 0; i < cycle.size(); ++i) {
        path.push_back(on_vertex(cycle[i]));
        path.push_back(on_edge(cycle[i], cycle[(i + 1) % cycle.size()], 0.25));
    }
    const PathSplit split = split_along_path(g, Connectivity(g), path, true);
    const Counts c0 = counts(g), c1 = counts(split.mesh);
    // Each of the 8 edges split once: one vertex, three edges and two faces more per edge.
    CHECK(c1.V == c0.V + 8);
    CHECK(c1.E == c0.E + 24);
    CHECK(c1.F == c0.F + 16);
    int changed = 0;
    for (int f = 0; f < g.face_count(); ++f) changed += split.mesh.faces[size_t(f)] != g.faces[size_t(f)];
    CHECK(changed == 14);  // two faces, at the corners (4, 2) and (2, 4), hold two of the edges
    const Connectivity c(split.mesh);
    for (size_t i = 0; i < path.size(); ++i)
        CHECK(find_edge(c, split.path_vertices[i], split.path_vertices[(i + 1) % path.size()]) >= 0);
    CHECK(std::abs(total_area(split.mesh) - total_area(g)) < 1e-13 * total_area(g));
    check_linear_channels(split.mesh);
}

TEST_CASE("split_along_path_refuses_bad_paths_naming_the_point_and_its_elements") {
    const Mesh g = grid(3, 3);
    const Connectivity c(g);
    const auto v = [](int i, int j) { return vertex_id(3, i, j); };
    const auto error = [&](const std::vector<PathPoint>& path, smap_status status) {
        std::string message;
        CHECK(status_of([&] { (void)split_along_path(g, c, path, true); }, &message) == status);
        return message;
    };
    // A point on no edge: (0, 0) and (2, 2) are not joined.
    std::string m =
        error({on_vertex(v(1, 1)), on_edge(v(0, 0), v(2, 2), 0.5), on_vertex(v(1, 0))}, SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(m.find("point 1 (edge (0, 10) at t = 0.5) is on no edge") != std::string::npos);
    // Consecutive points sharing no face.
    m = error({on_vertex(v(0, 0)), on_vertex(v(2, 0)), on_vertex(v(2, 2))}, SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(m.find("point 0 (vertex 0) and point 1 (vertex 2) share no face") != std::string::npos);
    // Two segments crossing inside face ((1, 1), (2, 1), (2, 2)).
    const std::vector<PathPoint> crossing = {on_vertex(v(1, 1)), on_edge(v(2, 1), v(2, 2), 0.5),
                                             on_edge(v(1, 1), v(2, 1), 0.5), on_edge(v(2, 2), v(1, 1), 0.5)};
    m = error(crossing, SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(m.find("the segment from point 2 (edge (5, 6) at t = 0.5) to point 3 (edge (10, 5) at t = 0.5) crosses "
                 "the segment from point 0 (vertex 5) to point 1 (edge (6, 10) at t = 0.5) inside face") !=
          std::string::npos);
    // A segment along an edge passing over another point of the path.
    m = error({on_vertex(v(1, 1)), on_vertex(v(2, 1)), on_vertex(v(2, 2)), on_edge(v(1, 1), v(2, 1), 0.5)},
              SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(m.find("the segment from point 0 (vertex 5) to point 1 (vertex 6) runs along their edge over point 3") !=
          std::string::npos);
    // A repeated point, also given the other way round along its edge.
    m = error(
        {on_vertex(v(1, 1)), on_edge(v(1, 1), v(2, 1), 0.25), on_vertex(v(2, 2)), on_edge(v(2, 1), v(1, 1), 0.75)},
        SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(m.find("point 3 (edge (6, 5) at t = 0.75) repeats point 1") != std::string::npos);
    m = error({on_vertex(v(1, 1)), on_vertex(v(2, 1)), on_vertex(v(1, 1))}, SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(m.find("point 2 (vertex 5) repeats point 0 (vertex 5)") != std::string::npos);
    // Parameters and indices.
    for (double t : {0.0, 1.0, -0.5, std::nan("")}) {
        m = error({on_vertex(v(1, 1)), on_edge(v(2, 1), v(2, 2), t), on_vertex(v(2, 2))}, SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(m.find("point 1 (edge (6, 10)") != std::string::npos);
    }
    m = error({on_vertex(v(1, 1)), on_vertex(99), on_vertex(v(2, 2))}, SMAP_ERROR_INDEX_OUT_OF_RANGE);
    CHECK(m.find("point 1 (vertex 99) is outside the mesh's 16 vertices") != std::string::npos);
    CHECK(error({on_vertex(v(1, 1)), on_edge(v(1, 1), 77, 0.5), on_vertex(v(2, 2))}, SMAP_ERROR_INDEX_OUT_OF_RANGE)
              .find("vertex 77") != std::string::npos);
    CHECK(error({on_vertex(v(1, 1)), on_vertex(v(2, 1))}, SMAP_ERROR_INVALID_ARGUMENT).find("at least 3") !=
          std::string::npos);
}
