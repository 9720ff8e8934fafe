// Validation of input meshes: one status per kind of defect, a message naming the element, and
// the caller's mesh left untouched.
#include <doctest.h>

#include "core/error.h"
#include "hand_meshes.h"
#include "mesh/validation.h"

#include <limits>
#include <string>

using namespace smap;
using namespace smap::test;

namespace {

// Validates `mesh` and checks that the first problem has `status` and a message containing
// every string in `names`; prepare_mesh must throw the same; the mesh must not change.
void expect_defect(const Mesh& mesh, smap_status status, std::initializer_list<std::string> names) {
    const Mesh before = mesh;
    const auto problems = validate(mesh);
    REQUIRE_FALSE(problems.empty());
    CHECK(problems[0].status == status);
    for (const std::string& name : names) CHECK_MESSAGE(problems[0].message.find(name) != std::string::npos,
                                                        "message '" << problems[0].message << "' lacks '" << name << "'");
    bool threw = false;
    try {
        (void)prepare_mesh(mesh, MeshOptions{});
    } catch (const Error& e) {
        threw = true;
        CHECK(e.status() == status);
        CHECK(std::string(e.what()) == problems[0].message);
    }
    CHECK(threw);
    CHECK(identical(mesh, before));
}

}  // namespace

TEST_CASE("valid_meshes_have_no_problems") {
    for (const Mesh& m : {octahedron(), tetrahedron(), grid(4, 3, 0.2), grid_torus(5, 4), grid_cylinder(6, 2), fan(5)}) {
        CHECK(validate(m).empty());
        const Mesh prepared = prepare_mesh(m, MeshOptions{});
        CHECK(identical(prepared, m));
    }
}

TEST_CASE("index_out_of_range_is_reported_with_face_and_index") {
    Mesh m = octahedron();
    m.faces[3][1] = 6;
    expect_defect(m, SMAP_ERROR_INDEX_OUT_OF_RANGE, {"face 3", "index 6", "[0, 6)"});
}

TEST_CASE("negative_index_is_reported_with_face_and_index") {
    Mesh m = octahedron();
    m.faces[2][0] = -1;
    expect_defect(m, SMAP_ERROR_INDEX_OUT_OF_RANGE, {"face 2", "index -1"});
}

TEST_CASE("nan_coordinate_is_reported_with_vertex") {
    Mesh m = octahedron();
    m.positions[4].y() = std::numeric_limits<double>::quiet_NaN();
    expect_defect(m, SMAP_ERROR_NON_FINITE_COORDINATE, {"vertex 4"});
}

TEST_CASE("infinite_coordinate_is_reported_with_vertex") {
    Mesh m = grid(3, 3);
    m.positions[13].z() = -std::numeric_limits<double>::infinity();
    expect_defect(m, SMAP_ERROR_NON_FINITE_COORDINATE, {"vertex 13"});
}

TEST_CASE("every_non_finite_vertex_is_reported") {
    Mesh m = grid(3, 3);
    m.positions[1].x() = std::numeric_limits<double>::quiet_NaN();
    m.positions[9].y() = std::numeric_limits<double>::infinity();
    const auto problems = validate(m);
    REQUIRE(problems.size() == 2);
    CHECK(problems[0].message.find("vertex 1 ") != std::string::npos);
    CHECK(problems[1].message.find("vertex 9 ") != std::string::npos);
}

TEST_CASE("zero_area_face_is_reported_with_face") {
    // Face 2 runs along three collinear vertices and closes the strip consistently.
    Mesh m;
    m.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(1, 1, 0)};
    m.faces = {{0, 1, 3}, {1, 2, 3}, {0, 2, 1}};
    expect_defect(m, SMAP_ERROR_DEGENERATE_FACE, {"face 2", "zero area"});
    // Moving grid vertex (1, 1) onto the bottom side makes face 0 = (0, 1, 4) flat.
    Mesh g = grid(2, 2);
    g.positions[4] = Vec3(0.5, 0.0, 0.0);
    const auto problems = validate(g);
    REQUIRE_FALSE(problems.empty());
    CHECK(problems[0].status == SMAP_ERROR_DEGENERATE_FACE);
    CHECK(problems[0].message.find("face 0 ") != std::string::npos);
}

TEST_CASE("repeated_vertex_face_is_reported_with_face") {
    Mesh m = octahedron();
    m.faces[5] = {5, 2, 2};
    expect_defect(m, SMAP_ERROR_DEGENERATE_FACE, {"face 5", "repeats a vertex"});
}

TEST_CASE("duplicate_face_is_reported_with_both_faces") {
    // A face repeated inside a closed surface (each of its edges then has three faces).
    Mesh closed = octahedron();
    closed.faces.push_back(closed.faces[2]);
    expect_defect(closed, SMAP_ERROR_DUPLICATE_FACE, {"faces 2 and 8"});
    // The same face with the opposite orientation is the same face.
    Mesh reversed = octahedron();
    reversed.faces.push_back({reversed.faces[6][0], reversed.faces[6][2], reversed.faces[6][1]});
    expect_defect(reversed, SMAP_ERROR_DUPLICATE_FACE, {"faces 6 and 8"});
    // Two copies of a lone triangle (each edge then has exactly two faces).
    Mesh pair;
    pair.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
    pair.faces = {{0, 1, 2}, {1, 2, 0}};
    expect_defect(pair, SMAP_ERROR_DUPLICATE_FACE, {"faces 0 and 1"});
    // A face repeated at the corner of a grid (two of its edges then have three faces).
    Mesh corner = grid(2, 2);
    corner.faces.push_back(corner.faces[1]);
    expect_defect(corner, SMAP_ERROR_DUPLICATE_FACE, {"faces 1 and 8"});
}

TEST_CASE("edge_shared_by_three_faces_is_non_manifold") {
    Mesh m;
    m.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 1, 0), Vec3(0.5, -1, 0), Vec3(0.5, 0, 1)};
    m.faces = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
    expect_defect(m, SMAP_ERROR_NON_MANIFOLD_EDGE, {"(0, 1)", "3 faces"});
}

TEST_CASE("bowtie_vertex_is_non_manifold") {
    Mesh m;
    m.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(-1, 0, 0), Vec3(-1, -1, 0)};
    m.faces = {{0, 1, 2}, {0, 3, 4}};
    expect_defect(m, SMAP_ERROR_NON_MANIFOLD_VERTEX, {"vertex 0"});
    // Two closed fans at one vertex: two octahedra sharing vertex 4 (their apex).
    Mesh twin = octahedron();
    Mesh other = octahedron();
    for (Vec3& p : other.positions) p.z() += 2.0;
    const int offset = twin.vertex_count();
    append_mesh(twin, other);
    for (Face& t : twin.faces)
        for (int& v : t)
            if (v == offset + 5) v = 4;  // the other's bottom apex (0, 0, 1) is our top apex
    expect_defect(twin, SMAP_ERROR_NON_MANIFOLD_VERTEX, {"vertex 4"});
}

TEST_CASE("inconsistent_orientation_is_reported_with_edge_and_faces") {
    Mesh m = grid(3, 3);
    const int f = 8;
    std::swap(m.faces[size_t(f)][1], m.faces[size_t(f)][2]);
    const auto problems = validate(m);
    REQUIRE_FALSE(problems.empty());
    CHECK(problems[0].status == SMAP_ERROR_INCONSISTENT_ORIENTATION);
    CHECK(problems[0].message.find(std::to_string(f)) != std::string::npos);
    CHECK(problems[0].message.find("edge (") != std::string::npos);
    expect_defect(m, SMAP_ERROR_INCONSISTENT_ORIENTATION, {"same direction"});
}

TEST_CASE("empty_mesh_is_reported") {
    expect_defect(Mesh{}, SMAP_ERROR_EMPTY_MESH, {"0 vertices", "0 faces"});
    Mesh points;
    points.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
    expect_defect(points, SMAP_ERROR_EMPTY_MESH, {"3 vertices", "0 faces"});
}

TEST_CASE("a_failed_repair_leaves_the_input_untouched") {
    Mesh m = moebius_strip(8);
    m.positions.emplace_back(9, 9, 9);  // unreferenced, would be removed
    const Mesh before = m;
    MeshOptions options;
    options.repair = SMAP_REPAIR_REMOVE_UNREFERENCED | SMAP_REPAIR_ORIENT;
    std::string report;
    CHECK_THROWS_AS((void)prepare_mesh(m, options, &report), Error);
    CHECK(identical(m, before));
}
