// Tetrahedral meshes: regular grids of boxes and voxelized solids, MEDIT and TetGen files, and
// tetrahedral remeshing through a volumetric map (section 8.3).
#include <doctest.h>

#include "test_support.h"
#include "core/numbers.h"
#include "volume_fixtures.h"

#include "volume/mfs_domain.h"
#include "volume/tet_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <string>

using namespace smap;
using namespace smap::volume;
using namespace smap::test::volume;
using smap::test::status_of;

namespace {


void check_same(const TetMesh& a, const TetMesh& b) {
    REQUIRE(a.vertices.size() == b.vertices.size());
    REQUIRE(a.tets.size() == b.tets.size());
    for (size_t v = 0; v < a.vertices.size(); ++v) CHECK(a.vertices[v] == b.vertices[v]);  // bit for bit
    CHECK(a.tets == b.tets);
    CHECK(a.vertex_labels == b.vertex_labels);
    CHECK(a.tet_labels == b.tet_labels);
}

}  // namespace

TEST_SUITE("volume") {

TEST_CASE("a box grid is conforming, positively oriented and fills the box") {
    const TetMesh grid = box_tet_grid(Vec3(-1, 0, 0), Vec3(1, 1, 0.5), 4);  // 4 x 2 x 1 cubes
    CHECK(grid.vertices.size() == 5u * 3u * 2u);
    CHECK(grid.tets.size() == 6u * 4u * 2u * 1u);
    const TetQuality q = tet_quality(grid);
    CHECK(q.inverted_count == 0);
    CHECK(q.total_volume == doctest::Approx(2.0 * 1.0 * 0.5).epsilon(1e-14));
    CHECK(q.min_volume == doctest::Approx(0.5 * 0.5 * 0.5 / 6.0).epsilon(1e-12).scale(0));
    // Conforming: every triangle is shared by exactly two tetrahedra or lies on the box.
    std::map<std::array<int, 3>, int> faces;
    for (const Tet& t : grid.tets)
        for (int skip = 0; skip < 4; ++skip) {
            std::array<int, 3> f{};
            int k = 0;
            for (int c = 0; c < 4; ++c)
                if (c != skip) f[size_t(k++)] = t[size_t(c)];
            std::sort(f.begin(), f.end());
            ++faces[f];
        }
    int boundary = 0;
    for (const auto& [f, count] : faces) {
        CHECK(count <= 2);
        boundary += count == 1;
    }
    // Each cube face of the box surface is split into two triangles.
    CHECK(boundary == 2 * (2 * (4 * 2) + 2 * (4 * 1) + 2 * (2 * 1)));
}

TEST_CASE("a voxelized solid keeps the cubes whose centres are inside") {
    const Solid ball(make_icosphere(1.0, 3));
    const TetMesh tets = voxel_tet_mesh(ball, 12);
    const TetQuality q = tet_quality(tets);
    CHECK(q.inverted_count == 0);
    // The cube count estimates the volume to about one layer of cubes over the surface.
    const double h = 2.0 / 12;
    CHECK(std::abs(q.total_volume - ball.volume()) < 4.0 * kPi * h);
    for (const Tet& t : tets.tets) {
        const Vec3 c = 0.25 * (tets.vertices[size_t(t[0])] + tets.vertices[size_t(t[1])] + tets.vertices[size_t(t[2])] +
                               tets.vertices[size_t(t[3])]);
        CHECK(c.norm() < 1.0 + std::sqrt(3.0) * h);
    }
}

TEST_CASE("MEDIT and TetGen files round-trip vertices, tetrahedra and labels exactly") {
    TetMesh mesh = box_tet_grid(Vec3(0.1, -0.3, 1.0 / 3.0), Vec3(1.7, 0.9, 2.0), 3);
    for (size_t v = 0; v < mesh.vertex_labels.size(); ++v) mesh.vertex_labels[v] = int(v % 5);
    for (size_t t = 0; t < mesh.tet_labels.size(); ++t) mesh.tet_labels[t] = int(t % 3) + 1;
    check_same(parse_medit(format_medit(mesh)), mesh);
    const auto [node, ele] = format_tetgen(mesh);
    check_same(parse_tetgen(node, ele), mesh);
    const std::string medit_path = test::scratch_path("volume_roundtrip.mesh");
    write_tet_mesh(mesh, medit_path);
    check_same(read_tet_mesh(medit_path), mesh);
    const std::string tetgen_path = test::scratch_path("volume_roundtrip.ele");
    write_tet_mesh(mesh, tetgen_path);
    check_same(read_tet_mesh(test::scratch_path("volume_roundtrip.node")), mesh);
}

TEST_CASE("hand-written MEDIT and zero-based TetGen files read as stated") {
    const std::string medit =
        "MeshVersionFormatted 1\n# a comment\nDimension\n3\nVertices\n4\n0 0 0 1\n1 0 0 1\n0 1 0 2\n0 0 1 3\n"
        "Triangles\n1\n1 2 3 7\nTetrahedra\n1\n1 2 3 4 9\nCorners\n1\n1\nEnd\n";
    const TetMesh m = parse_medit(medit);
    REQUIRE(m.vertices.size() == 4);
    CHECK(m.tets == std::vector<Tet>{{0, 1, 2, 3}});
    CHECK(m.tet_labels == std::vector<int>{9});
    CHECK(m.vertex_labels == std::vector<int>{1, 1, 2, 3});
    CHECK(tet_quality(m).total_volume == doctest::Approx(1.0 / 6.0));
    const std::string node = "# nodes\n4 3 1 0\n0 0 0 0 5.0\n1 1 0 0 6\n2 0 1 0 7\n3 0 0 1 8 # last\n";
    const std::string ele = "1 4 1\n0 0 1 2 3 -2\n";
    const TetMesh t = parse_tetgen(node, ele);
    CHECK(t.tets == std::vector<Tet>{{0, 1, 2, 3}});
    CHECK(t.vertex_labels == std::vector<int>{5, 6, 7, 8});  // first attribute, no markers
    CHECK(t.tet_labels == std::vector<int>{-2});
}

TEST_CASE("malformed tetrahedral files get parse, truncation, range and format statuses") {
    std::string message;
    CHECK(status_of([] { parse_medit("MeshVersionFormatted 1\nDimension 3\nVertices\n2\n0 0 0 1\n"); }) ==
          SMAP_ERROR_TRUNCATED);
    CHECK(status_of([] { parse_medit("Dimension 3\nVertices\n1\n0 zero 0 1\n"); }, &message) == SMAP_ERROR_PARSE);
    CHECK(message.find("line 4") != std::string::npos);
    CHECK(status_of([] { parse_medit("Dimension 2\nVertices\n1\n0 0 1\n"); }) == SMAP_ERROR_UNSUPPORTED_FORMAT);
    CHECK(status_of([] {
              parse_medit("Dimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\nTetrahedra\n1\n1 2 3 5 0\nEnd\n");
          }) == SMAP_ERROR_INDEX_OUT_OF_RANGE);
    CHECK(status_of([] { parse_tetgen("1 3 0 0\n1 0 0 0\n", "1 10 0\n1 1 1 1 1 1 1 1 1 1 1\n"); }) ==
          SMAP_ERROR_UNSUPPORTED_FORMAT);
    CHECK(status_of([] { parse_tetgen("2 3 0 0\n1 0 0 0\n3 1 1 1\n", "0 4 0\n"); }) == SMAP_ERROR_PARSE);
    CHECK(status_of([] { read_tet_mesh("tets.vtk"); }) == SMAP_ERROR_UNSUPPORTED_FORMAT);
    CHECK(status_of([] { read_tet_mesh(test::scratch_path("no_such_file.mesh")); }) == SMAP_ERROR_IO);
}

TEST_CASE("tetrahedral remeshing carries a grid through an affine map and keeps it valid") {
    const Mesh ball = make_icosphere(1.0, 3);
    MfsOptions o;
    o.offset_ratio = 0.3;
    const MfsDomain domain(ball, o);
    const Affine f = test_affine();
    const HarmonicField map = domain.solve(mapped_vertices(ball, f));
    const TetMesh grid = box_tet_grid(Vec3::Constant(-0.5), Vec3::Constant(0.5), 5);
    TetQuality q;
    const TetMesh mapped = map_tet_mesh(grid, map, &q);
    CHECK(q.inverted_count == 0);
    CHECK(mapped.tets == grid.tets);
    double error = 0.0;
    for (size_t v = 0; v < grid.vertices.size(); ++v)
        error = std::max(error, (mapped.vertices[v] - f(grid.vertices[v])).norm());
    CHECK(error < 1e-6);
    CHECK(q.total_volume == doctest::Approx(f.a.determinant()).epsilon(1e-5));  // the unit cube's image
}

}  // TEST_SUITE
