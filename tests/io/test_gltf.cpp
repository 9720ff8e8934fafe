// glTF reading: node transforms, instancing, index types, external buffers, and the checks
// that keep malformed files from reading outside their buffers.
#include "core/error.h"
#include "io/io.h"
#include "io_test_meshes.h"
#include "test_support.h"

#include <doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>

using namespace smap;
using smap::test::status_of;
using smap::io::Format;
using Json = nlohmann::json;

namespace {

struct Glb {
    Json json;
    std::vector<uint8_t> bin;
};

uint32_t u32(const uint8_t* p) { return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24; }

Glb split_glb(const std::vector<uint8_t>& bytes) {
    const uint32_t json_length = u32(&bytes[12]);
    Glb glb;
    glb.json = Json::parse(bytes.begin() + 20, bytes.begin() + 20 + json_length);
    const size_t bin_at = 20 + json_length;
    glb.bin.assign(bytes.begin() + std::ptrdiff_t(bin_at + 8), bytes.begin() + std::ptrdiff_t(bin_at + 8 + u32(&bytes[bin_at])));
    return glb;
}

std::vector<uint8_t> join_glb(const Glb& glb) {
    std::string json = glb.json.dump();
    while (json.size() % 4) json += ' ';
    std::vector<uint8_t> out;
    auto put = [&](uint32_t v) {
        for (int k = 0; k < 4; ++k) out.push_back(uint8_t(v >> (8 * k)));
    };
    put(0x46546C67u);
    put(2);
    put(uint32_t(12 + 8 + json.size() + 8 + glb.bin.size()));
    put(uint32_t(json.size()));
    put(0x4E4F534Au);
    out.insert(out.end(), json.begin(), json.end());
    put(uint32_t(glb.bin.size()));
    put(0x004E4942u);
    out.insert(out.end(), glb.bin.begin(), glb.bin.end());
    return out;
}

Mesh load_glb(const Glb& glb) {
    const std::vector<uint8_t> bytes = join_glb(glb);
    return io::load_mesh_memory(bytes.data(), bytes.size(), Format::Glb);
}

Mesh load_gltf_text(const std::string& text) {
    return io::load_mesh_memory(reinterpret_cast<const uint8_t*>(text.data()), text.size(), Format::Gltf);
}


Glb cube_glb() { return split_glb(io::save_mesh_memory(test::make_cube(), Format::Glb)); }

// One triangle with little-endian float positions in a data URI, optionally indexed.
std::string triangle_gltf(const std::string& index_accessor_and_view) {
    // Positions (0,0,0) (1,0,0) (0,1,0) as 36 bytes, then indices 0 1 2 as bytes.
    return R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
      "buffers":[{"byteLength":39,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAEC"}],)" +
           index_accessor_and_view + "}";
}

}  // namespace

TEST_SUITE("io") {

TEST_CASE("gltf_node_transforms_compose_down_the_hierarchy") {
    Glb glb = cube_glb();
    // Parent translates by (10, 0, 0); its child, holding the mesh, scales by 2.
    glb.json["nodes"] = Json::array({Json{{"translation", {10, 0, 0}}, {"children", {1}}}, Json{{"mesh", 0}, {"scale", {2, 2, 2}}}});
    const Mesh cube = test::make_cube();
    const Mesh mesh = load_glb(glb);
    REQUIRE(mesh.vertex_count() == 8);
    double worst = 0.0;
    for (size_t v = 0; v < 8; ++v) worst = std::max(worst, (mesh.positions[v] - (2.0 * cube.positions[v] + Vec3(10, 0, 0))).norm());
    CHECK(worst == 0.0);  // scaling by 2 and adding 10 are exact on these coordinates
    CHECK(mesh.faces == cube.faces);
}

TEST_CASE("gltf_rotation_and_matrix_transforms_move_points_and_normals") {
    Glb glb = cube_glb();
    const double s = std::sqrt(0.5);
    glb.json["nodes"] = Json::array({Json{{"mesh", 0}, {"rotation", {0, 0, s, s}}}});  // 90 degrees about z
    const Mesh cube = test::make_cube();
    Mesh mesh = load_glb(glb);
    double worst = 0.0;
    for (size_t v = 0; v < 8; ++v) {
        const Vec3& p = cube.positions[v];
        worst = std::max(worst, (mesh.positions[v] - Vec3(-p.y(), p.x(), p.z())).norm());
    }
    CHECK(worst < 1e-15 * 10);  // a rotation matrix from sqrt(1/2) is exact to a few ulps
    // Column-major matrix: translation in the last column.
    glb.json["nodes"] = Json::array({Json{{"mesh", 0}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 3, 4, 5, 1}}}});
    mesh = load_glb(glb);
    for (size_t v = 0; v < 8; ++v) CHECK(mesh.positions[v] == cube.positions[v] + Vec3(3, 4, 5));
}

TEST_CASE("gltf_mirroring_transform_reverses_winding_and_normals_follow_the_inverse_transpose") {
    Glb glb = cube_glb();
    glb.json["nodes"] = Json::array({Json{{"mesh", 0}, {"scale", {-1, 1, 3}}}});
    const Mesh cube = test::make_cube();
    const Mesh mesh = load_glb(glb);
    for (size_t f = 0; f < cube.faces.size(); ++f) {
        const Face& a = cube.faces[f];
        CHECK(mesh.faces[f] == Face{a[0], a[2], a[1]});
    }
    // The writer stored area-weighted normals of the unit cube: vertex 7's is (1, 1, 1) / sqrt 3.
    // Under diag(-1, 1, 3) a normal maps by diag(-1, 1, 1/3), then is renormalized.
    const Channel* normals = mesh.corner_attributes.find(kChannelNormal);
    REQUIRE(normals != nullptr);
    const Vec3 expected = Vec3(-1, 1, 1.0 / 3.0).normalized();
    size_t corner = 0;
    while (mesh.faces[corner / 3][corner % 3] != 7) ++corner;
    const float* n = normals->at(corner);
    CHECK((Vec3(n[0], n[1], n[2]) - expected).norm() < 1e-6);  // float storage
}

TEST_CASE("gltf_mesh_instanced_by_two_nodes_appears_twice") {
    Glb glb = cube_glb();
    glb.json["nodes"] = Json::array({Json{{"mesh", 0}}, Json{{"mesh", 0}, {"translation", {5, 0, 0}}}});
    glb.json["scenes"] = Json::array({Json{{"nodes", {0, 1}}}});
    const Mesh mesh = load_glb(glb);
    CHECK(mesh.vertex_count() == 16);
    CHECK(mesh.face_count() == 24);
    CHECK(mesh.faces[12] == Face{8, 10, 11});
}

TEST_CASE("gltf_reads_unindexed_and_byte_indexed_triangles") {
    const std::string views = R"("bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":3}],)";
    const std::string positions = R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]})";
    Mesh mesh = load_gltf_text(triangle_gltf(views + R"("accessors":[)" + positions +
                                             R"(],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}])"));
    CHECK(mesh.faces == std::vector<Face>{{0, 1, 2}});
    mesh = load_gltf_text(triangle_gltf(views + R"("accessors":[)" + positions +
                                        R"(,{"bufferView":1,"componentType":5121,"count":3,"type":"SCALAR"}],
                                        "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}])"));
    CHECK(mesh.faces == std::vector<Face>{{0, 1, 2}});
    CHECK(mesh.positions[1] == Vec3(1, 0, 0));

    // An accessor that reaches past its buffer view is refused before anything is read.
    std::string message;
    CHECK(status_of(
              [&] {
                  load_gltf_text(triangle_gltf(views + R"("accessors":[{"bufferView":0,"byteOffset":4,"componentType":5126,"count":3,"type":"VEC3"}],
                                   "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}])"));
              },
              &message) == SMAP_ERROR_PARSE);
    CHECK(message.find("exceed buffer view 0") != std::string::npos);
    // An index past the vertex count.
    CHECK(status_of([&] {
              load_gltf_text(triangle_gltf(views + R"("accessors":[{"bufferView":0,"componentType":5126,"count":2,"type":"VEC3"},
                               {"bufferView":1,"componentType":5121,"count":3,"type":"SCALAR"}],
                               "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}])"));
          }) == SMAP_ERROR_INDEX_OUT_OF_RANGE);
}

TEST_CASE("gltf_non_triangle_modes_are_unsupported_and_named") {
    std::string message;
    CHECK(status_of([&] { io::load_mesh(test::source_path("tests/data/bad/lines_mode.gltf")); }, &message) ==
          SMAP_ERROR_UNSUPPORTED_FORMAT);
    CHECK(message.find("LINES") != std::string::npos);
}

TEST_CASE("gltf_external_buffers_resolve_relative_to_the_file_only_from_a_path") {
    const std::vector<uint8_t> glb_bytes = io::save_mesh_memory(test::make_cube(), Format::Glb);
    Glb glb = split_glb(glb_bytes);
    glb.json["buffers"][0]["uri"] = "cube%20data.bin";  // URI-encoded space
    const std::string json = glb.json.dump();
    const std::string gltf_path = test::scratch_path("external_cube.gltf");
    io::write_file(gltf_path, reinterpret_cast<const uint8_t*>(json.data()), json.size());
    io::write_file(test::scratch_path("cube data.bin"), glb.bin.data(), glb.bin.size());
    const Mesh mesh = io::load_mesh(gltf_path);
    CHECK(mesh.vertex_count() == 8);
    CHECK(mesh.face_count() == 12);

    std::string message;
    CHECK(status_of([&] { load_gltf_text(json); }, &message) == SMAP_ERROR_UNSUPPORTED_FORMAT);
    CHECK(message.find("cube data.bin") != std::string::npos);

    glb.json["buffers"][0]["uri"] = "absent.bin";
    const std::string missing = glb.json.dump();
    const std::string missing_path = test::scratch_path("missing_buffer.gltf");
    io::write_file(missing_path, reinterpret_cast<const uint8_t*>(missing.data()), missing.size());
    CHECK(status_of([&] { io::load_mesh(missing_path); }, &message) == SMAP_ERROR_IO);
    CHECK(message.find("absent.bin") != std::string::npos);
}

TEST_CASE("gltf_json_nested_too_deeply_is_refused_before_it_can_exhaust_the_stack") {
    // tinygltf converts "extras" recursively: 30000 levels overflowed the stack (fuzz_gltf).
    const std::string deep = R"({"asset":{"version":"2.0"},"extras":)" + std::string(30000, '[') + std::string(30000, ']') + "}";
    CHECK(status_of([&] { load_gltf_text(deep); }) == SMAP_ERROR_UNSUPPORTED_FORMAT);
    // Brackets inside strings do not count.
    const std::string quoted = R"({"asset":{"version":"2.0","generator":")" + std::string(500, '[') + R"("},"scenes":[]})";
    CHECK(load_gltf_text(quoted).face_count() == 0);
}

TEST_CASE("glb_written_by_smap_has_exact_position_bounds_and_aligned_views") {
    const Glb glb = split_glb(io::save_mesh_memory(test::make_textured_grid(3), Format::Glb));
    const Json& position = glb.json["accessors"][0];
    CHECK(position["min"] == Json({0.0, 0.0, 0.0}));
    CHECK(position["max"] == Json({1.0, 1.0, 0.125}));
    for (const Json& view : glb.json["bufferViews"]) CHECK(view["byteOffset"].get<size_t>() % 4 == 0);
    CHECK(glb.json["buffers"][0]["byteLength"].get<size_t>() <= glb.bin.size());
}

}  // TEST_SUITE
