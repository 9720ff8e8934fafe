// glTF welding: vertices at one position are welded (texture seams) except where the weld would
// make the surface non-manifold; the LoadReport says what was welded and what was kept apart.
// Expected topology comes from the construction's own counts, not from the loader.
#include "io/io.h"
#include "io_test_meshes.h"
#include "mesh/connectivity.h"
#include "mesh/repair.h"
#include "mesh/topology_summary.h"
#include "mesh/validation.h"
#include "test_support.h"

#include <doctest.h>

#include <array>
#include <cmath>

using namespace smap;
using smap::io::Format;

namespace {

// A closed "pillow": two n x n grids over [0, 1]^2 sharing their rim, the top bulging up and the
// bottom down, pinched in the middle so that the two centre vertices (n even) lie at one
// position. It is a sphere: V = 4n + 2(n - 1)^2, F = 4n^2, E = 3F/2, so V - E + F = 2.
// The halves carry separate UV islands, so the glTF writer splits every rim vertex in two.
struct Pillow {
    Mesh mesh;
    int top_centre = -1, bottom_centre = -1;
    int vertices = 0, edges = 0, faces = 0;
};

Pillow make_pinched_pillow(int n) {
    Pillow p;
    Mesh& m = p.mesh;
    std::vector<int> top((n + 1) * (n + 1)), bottom(top.size());
    auto on_rim = [n](int i, int j) { return i == 0 || j == 0 || i == n || j == n; };
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const double x = double(i) / n, y = double(j) / n;
            // Bulge 4 x (1 - x) 4 y (1 - y), pinched to 0 at the centre by the factor |r|^2 / (|r|^2 + 1/16).
            const double r2 = (x - 0.5) * (x - 0.5) + (y - 0.5) * (y - 0.5);
            const double height = 0.25 * 16.0 * x * (1 - x) * y * (1 - y) * r2 / (r2 + 1.0 / 16.0);
            const int k = j * (n + 1) + i;
            top[size_t(k)] = m.vertex_count();
            m.positions.emplace_back(x, y, height);
            if (on_rim(i, j)) {
                bottom[size_t(k)] = top[size_t(k)];
            } else {
                bottom[size_t(k)] = m.vertex_count();
                m.positions.emplace_back(x, y, -height);
            }
        }
    const int centre = (n / 2) * (n + 1) + n / 2;
    p.top_centre = top[size_t(centre)];
    p.bottom_centre = bottom[size_t(centre)];
    std::vector<float> uv;
    auto add = [&](const std::vector<int>& id, int a, int b, int c, bool is_top) {
        m.faces.push_back({id[size_t(a)], id[size_t(b)], id[size_t(c)]});
        for (int k : {a, b, c}) {
            const int i = k % (n + 1), j = k / (n + 1);
            uv.push_back(float(i) / float(2 * n) + (is_top ? 0.0f : 0.5f));
            uv.push_back(float(j) / float(n));
        }
    };
    // Diagonals towards the centre, so that no triangle has three rim vertices (the top and the
    // bottom would share it).
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
            const std::array<int, 6> t = (2 * i < n) == (2 * j < n) ? std::array<int, 6>{a, b, c, a, c, d}
                                                                    : std::array<int, 6>{a, b, d, b, c, d};
            for (int k = 0; k < 6; k += 3) {
                add(top, t[size_t(k)], t[size_t(k) + 1], t[size_t(k) + 2], true);        // facing up
                add(bottom, t[size_t(k)], t[size_t(k) + 2], t[size_t(k) + 1], false);    // facing down
            }
        }
    m.corner_attributes.add(kChannelUV, 2, 0).values = std::move(uv);
    p.vertices = 4 * n + 2 * (n - 1) * (n - 1);
    p.faces = 4 * n * n;
    p.edges = 3 * p.faces / 2;
    return p;
}

Mesh load_glb_bytes(const std::vector<uint8_t>& bytes, io::LoadReport& report) {
    return io::load_mesh_memory(bytes.data(), bytes.size(), Format::Glb, {}, &report);
}

}  // namespace

TEST_SUITE("io") {

TEST_CASE("gltf_pinched_sphere_keeps_its_two_centre_vertices_apart_and_stays_a_sphere") {
    const int n = 6;
    const Pillow pillow = make_pinched_pillow(n);
    REQUIRE(pillow.mesh.vertex_count() == pillow.vertices);
    REQUIRE(validate(pillow.mesh, {}).empty());
    REQUIRE(pillow.mesh.positions[size_t(pillow.top_centre)] == pillow.mesh.positions[size_t(pillow.bottom_centre)]);
    const std::vector<uint8_t> bytes = io::save_mesh_memory(pillow.mesh, Format::Glb);

    io::LoadReport report;
    const Mesh loaded = load_glb_bytes(bytes, report);
    // The file holds each rim vertex twice (two UV islands) and both centre vertices.
    CHECK(report.file_vertices == pillow.vertices + 4 * n);
    CHECK(report.welded_vertices == 4 * n);
    REQUIRE(report.kept_apart.size() == 1);
    CHECK(report.kept_apart[0] == std::vector<int>{pillow.top_centre, pillow.bottom_centre});
    CHECK(report.kept_apart_positions == std::vector<Vec3>{Vec3(0.5, 0.5, 0.0)});
    CHECK(report.warnings.empty());

    // The writer emits the original vertices first, so vertex order is kept.
    CHECK(loaded.vertex_count() == pillow.vertices);
    CHECK(loaded.faces == pillow.mesh.faces);
    CHECK(validate(loaded, {}).empty());
    const Mesh valid = prepare_mesh(loaded, {});
    const Connectivity connectivity(valid);
    const TopologySummary topology = summarize_topology(valid, connectivity);
    CHECK(connectivity.edge_count() == pillow.edges);
    CHECK(valid.face_count() == pillow.faces);
    CHECK(topology.euler_characteristic == pillow.vertices - pillow.edges + pillow.faces);
    CHECK(topology.euler_characteristic == 2);
    CHECK(topology.genus == 0);
    CHECK(topology.component_count == 1);
    CHECK(topology.boundary_loop_count == 0);

    const std::vector<std::string> lines = io::load_report_lines(report);
    REQUIRE(lines.size() == 3);
    CHECK(lines[0].find("welded " + std::to_string(4 * n)) != std::string::npos);
    CHECK(lines[1].find("kept 2 vertices at 1 position apart") != std::string::npos);
    CHECK(lines[2].find(std::to_string(pillow.top_centre) + " and " + std::to_string(pillow.bottom_centre)) !=
          std::string::npos);
}

TEST_CASE("gltf_two_cubes_sharing_an_edge_stay_two_closed_surfaces") {
    // Cube B is cube A moved by (1, 1, 0): A's edge (1,1,0)-(1,1,1) is B's edge (0,0,0)-(0,0,1) moved.
    Mesh two = test::make_cube();
    Mesh b = test::make_cube();
    for (Vec3& p : b.positions) p += Vec3(1, 1, 0);
    append_mesh(two, b);
    // Welded, the shared edge would have four faces: both of its positions stay apart.
    const std::vector<uint8_t> bytes = io::save_mesh_memory(two, Format::Glb);
    io::LoadReport report;
    const Mesh loaded = load_glb_bytes(bytes, report);
    CHECK(report.file_vertices == 16);
    CHECK(report.welded_vertices == 0);
    CHECK(report.kept_apart == std::vector<std::vector<int>>{{3, 8}, {7, 12}});
    CHECK(report.kept_apart_positions == std::vector<Vec3>{Vec3(1, 1, 0), Vec3(1, 1, 1)});
    REQUIRE(validate(loaded, {}).empty());
    const Mesh valid = prepare_mesh(loaded, {});
    const TopologySummary topology = summarize_topology(valid, Connectivity(valid));
    // Two spheres of 8 vertices, 18 edges and 12 faces each.
    CHECK(topology.component_count == 2);
    CHECK(topology.euler_characteristic == 2 * (8 - 18 + 12));
}

TEST_CASE("gltf_seams_alone_are_welded_completely") {
    const Mesh grid = test::make_textured_grid(4);  // a seam at x = 1/2: 5 vertices with two UVs
    io::LoadReport report;
    const Mesh loaded = load_glb_bytes(io::save_mesh_memory(grid, Format::Glb), report);
    CHECK(loaded.vertex_count() == grid.vertex_count());
    CHECK(report.file_vertices == grid.vertex_count() + 5);
    CHECK(report.welded_vertices == 5);
    CHECK(report.kept_apart.empty());
}

}  // TEST_SUITE

TEST_SUITE("mesh") {

TEST_CASE("weld_coincident_vertices_splits_two_fans_and_leaves_a_non_manifold_input_vertex_alone") {
    // Two triangles touching at the position of vertices 0 and 3: welded they would share one
    // vertex with two fans, so 0 and 3 stay apart.
    Mesh touching;
    touching.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {-1, 0, 0}, {0, -1, 0}};
    touching.faces = {{0, 1, 2}, {3, 4, 5}};
    const CoincidentWeld kept = weld_coincident_vertices(touching);
    CHECK(kept.welded_count == 0);
    CHECK(kept.kept_apart == std::vector<std::vector<int>>{{0, 3}});
    CHECK(kept.mesh.faces == touching.faces);

    // The same bow tie with one shared input vertex: the input is non-manifold; nothing to split.
    Mesh bow_tie = touching;
    bow_tie.faces[1] = {0, 4, 5};
    const CoincidentWeld as_is = weld_coincident_vertices(bow_tie);
    CHECK(as_is.welded_count == 1);  // the unreferenced vertex 3 joins vertex 0
    CHECK(as_is.kept_apart.empty());
    CHECK(as_is.mesh.vertex_count() == 5);
    CHECK(as_is.mesh.faces == std::vector<Face>{{0, 1, 2}, {0, 3, 4}});

    // A strip split along a seam (vertices 2, 3 duplicate 4, 5) welds back into one sheet.
    Mesh seam;
    seam.positions = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {1, 0, 0}, {1, 1, 0}, {2, 0, 0}, {2, 1, 0}};
    seam.faces = {{0, 2, 3}, {0, 3, 1}, {4, 6, 7}, {4, 7, 5}};
    const CoincidentWeld welded = weld_coincident_vertices(seam);
    CHECK(welded.welded_count == 2);
    CHECK(welded.kept_apart.empty());
    CHECK(welded.mesh.faces == std::vector<Face>{{0, 2, 3}, {0, 3, 1}, {2, 4, 5}, {2, 5, 3}});

    // Two faces that would run the same way along the welded edge: kept apart.
    Mesh opposed = seam;
    opposed.faces[2] = {4, 5, 6};  // 4 -> 5 like 2 -> 3 in face 0
    opposed.faces[3] = {5, 7, 6};
    const CoincidentWeld split = weld_coincident_vertices(opposed);
    CHECK(split.welded_count == 0);
    CHECK(split.kept_apart.size() == 2);
}

}  // TEST_SUITE
