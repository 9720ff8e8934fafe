// glTF reading: node transforms, instancing, index types, external buffers, and the checks
// that keep malformed files from reading outside their buffers.
#include "core/error.h"
#include "apps/sample_models.h"
#include "io/io.h"
#include "mesh/geometry.h"
#include "mesh/primitives.h"
#include "io_test_meshes.h"
#include "test_support.h"

#include <doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>

using namespace smap;
using smap::io::Format;
using smap::test::status_of;
using Json = nlohmann::json;

namespace {

struct Glb {
    Json json;
    std::vector<uint8_t> bin;
};

uint32_t u32(const uint8_t* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

Glb split_glb(const std::vector<uint8_t>& bytes) {
    const uint32_t json_length = u32(&bytes[12]);
    Glb glb;
    glb.json = Json::parse(bytes.begin() + 20, bytes.begin() + 20 + json_length);
    const size_t bin_at = 20 + json_length;
    glb.bin.assign(bytes.begin() + std::ptrdiff_t(bin_at + 8),
                   bytes.begin() + std::ptrdiff_t(bin_at + 8 + u32(&bytes[bin_at])));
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
        glb.json["nodes"] = Json::array(
            {Json{{"translation", {10, 0, 0}}, {"children", {1}}}, Json{{"mesh", 0}, {"scale", {2, 2, 2}}}});
        const Mesh cube = test::make_cube();
        const Mesh mesh = load_glb(glb);
        REQUIRE(mesh.vertex_count() == 8);
        double worst = 0.0;
        for (size_t v = 0; v < 8; ++v)
            worst = std::max(worst, (mesh.positions[v] - (2.0 * cube.positions[v] + Vec3(10, 0, 0))).norm());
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
        glb.json["nodes"] =
            Json::array({Json{{"mesh", 0}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 3, 4, 5, 1}}}});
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
        const std::string views =
            R"("bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":3}],)";
        const std::string positions =
            R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]})";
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
                      load_gltf_text(triangle_gltf(
                          views +
                          R"("accessors":[{"bufferView":0,"byteOffset":4,"componentType":5126,"count":3,"type":"VEC3"}],
                                   "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}])"));
                  },
                  &message) == SMAP_ERROR_PARSE);
        CHECK(message.find("exceed buffer view 0") != std::string::npos);
        // An index past the vertex count.
        CHECK(status_of([&] {
                  load_gltf_text(triangle_gltf(
                      views + R"("accessors":[{"bufferView":0,"componentType":5126,"count":2,"type":"VEC3"},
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
        const std::string deep =
            R"({"asset":{"version":"2.0"},"extras":)" + std::string(30000, '[') + std::string(30000, ']') + "}";
        CHECK(status_of([&] { load_gltf_text(deep); }) == SMAP_ERROR_UNSUPPORTED_FORMAT);
        // Brackets inside strings do not count.
        const std::string quoted =
            R"({"asset":{"version":"2.0","generator":")" + std::string(500, '[') + R"("},"scenes":[]})";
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

    // --- scenes as modelling tools write them: strips and fans, outlines, several materials -------

    namespace {

    // glb with `bytes` appended to its buffer as a new view; returns the view's index.
    int append_view(Glb& glb, const std::vector<uint8_t>& bytes) {
        while (glb.bin.size() % 4) glb.bin.push_back(0);
        const size_t offset = glb.bin.size();
        glb.bin.insert(glb.bin.end(), bytes.begin(), bytes.end());
        while (glb.bin.size() % 4) glb.bin.push_back(0);  // GLB's BIN chunk ends on a 4-byte boundary
        glb.json["buffers"][0]["byteLength"] = glb.bin.size();
        glb.json["bufferViews"].push_back(Json{{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes.size()}});
        return int(glb.json["bufferViews"].size()) - 1;
    }

    // A primitive of mode `mode` over the cube's positions with uint8 indices.
    Json primitive_over_cube_positions(Glb& glb, int mode, const std::vector<uint8_t>& indices) {
        const int view = append_view(glb, indices);
        glb.json["accessors"].push_back(
            Json{{"bufferView", view}, {"componentType", 5121}, {"count", indices.size()}, {"type", "SCALAR"}});
        const int accessor = int(glb.json["accessors"].size()) - 1;
        return Json{{"attributes", {{"POSITION", glb.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"]}}},
                    {"indices", accessor},
                    {"mode", mode}};
    }

    Mesh load_glb_reporting(const Glb& glb, io::LoadReport& report) {
        const std::vector<uint8_t> bytes = join_glb(glb);
        return io::load_mesh_memory(bytes.data(), bytes.size(), Format::Glb, {}, &report);
    }

    bool has_line_containing(const std::vector<std::string>& lines, const std::string& text) {
        for (const std::string& line : lines)
            if (line.find(text) != std::string::npos) return true;
        return false;
    }

    }  // namespace

    TEST_CASE("gltf_triangle_strips_and_fans_read_as_the_specification_orders_their_corners") {
        // Strip 0 1 2 2 3 4: (0 1 2), then (2 1 2) and (2 2 3) join runs (skipped), then the odd
        // triangle 3 read as (v4, v3, v5) = (3 2 4), so both faces keep one winding.
        Glb glb = cube_glb();
        glb.json["meshes"][0]["primitives"] = Json::array({primitive_over_cube_positions(glb, 5, {0, 1, 2, 2, 3, 4})});
        Mesh mesh = load_glb(glb);
        REQUIRE(mesh.face_count() == 2);
        CHECK(mesh.faces[0] == Face{0, 1, 2});
        CHECK(mesh.faces[1] == Face{3, 2, 4});
        // Fan 0 1 2 3: (v1, v2, v0) and (v2, v3, v0).
        glb = cube_glb();
        glb.json["meshes"][0]["primitives"] = Json::array({primitive_over_cube_positions(glb, 6, {0, 1, 2, 3})});
        mesh = load_glb(glb);
        REQUIRE(mesh.face_count() == 2);
        CHECK(mesh.faces[0] == Face{1, 2, 0});
        CHECK(mesh.faces[1] == Face{2, 3, 0});
        // The cube's side z = 0 as the strip 0 2 1 3: (0 2 1), then the odd (v2, v1, v3) = (1 2 3); both
        // face -z, outwards, as the cube's own triangles of that side do.
        glb = cube_glb();
        glb.json["meshes"][0]["primitives"] = Json::array({primitive_over_cube_positions(glb, 5, {0, 2, 1, 3})});
        mesh = load_glb(glb);
        REQUIRE(mesh.face_count() == 2);
        CHECK(mesh.faces[0] == Face{0, 2, 1});
        CHECK(mesh.faces[1] == Face{1, 2, 3});
        for (const Vec3& n : face_normals(mesh)) CHECK(n == Vec3(0, 0, -1));
    }

    TEST_CASE("gltf_scene_skips_outlines_merges_nodes_and_says_so") {
        Glb glb = cube_glb();
        // The cube and an outline of one side drawn as LINES, as exporters add edges or guides.
        const Json surface = glb.json["meshes"][0]["primitives"][0];
        glb.json["meshes"][0]["primitives"].push_back(primitive_over_cube_positions(glb, 1, {0, 1, 1, 3, 3, 2, 2, 0}));
        io::LoadReport report;
        Mesh mesh = load_glb_reporting(glb, report);
        CHECK(mesh.face_count() == 12);
        CHECK(report.primitives == 1);
        CHECK(report.nodes == 1);
        std::vector<std::string> lines = io::load_report_lines(report);
        CAPTURE(lines.size());
        CHECK(has_line_containing(lines, "mesh 0 primitive 1 (mode 1, LINES) is skipped"));
        CHECK_FALSE(has_line_containing(lines, "merged"));

        // Two nodes, each with the cube: 2 primitives of 2 nodes merged.
        glb.json["meshes"][0]["primitives"] = Json::array({surface});
        glb.json["nodes"] = Json::array({Json{{"mesh", 0}}, Json{{"mesh", 0}, {"translation", {5, 0, 0}}}});
        glb.json["scenes"] = Json::array({Json{{"nodes", {0, 1}}}});
        glb.json["extensionsUsed"] = Json::array({"KHR_materials_clearcoat"});
        mesh = load_glb_reporting(glb, report);
        CHECK(mesh.face_count() == 24);
        lines = io::load_report_lines(report);
        CHECK(has_line_containing(lines, "merged 2 primitives of 2 nodes into one surface"));
        CHECK(has_line_containing(lines, "extensions used by the file are ignored: KHR_materials_clearcoat"));

        // Nothing but lines: refused, naming the primitive.
        glb.json.erase("extensionsUsed");
        glb.json["meshes"][0]["primitives"] = Json::array({primitive_over_cube_positions(glb, 3, {0, 1, 3, 2})});
        std::string message;
        CHECK(status_of([&] { load_glb(glb); }, &message) == SMAP_ERROR_UNSUPPORTED_FORMAT);
        CHECK(message.find("mesh 0 primitive 0 (mode 3, LINE_STRIP)") != std::string::npos);
    }

    TEST_CASE("gltf_texture_is_the_first_textured_primitives_with_its_sampler_and_the_rest_is_named") {
        Mesh grid = test::make_textured_grid();
        grid.base_color_texture = test::make_test_texture();
        Glb glb = split_glb(io::save_mesh_memory(grid, Format::Glb));
        REQUIRE(glb.json["materials"].size() == 1);
        // Primitive 0 untextured, primitive 1 the grid again with the texture under a clamping and
        // mirroring sampler, primitive 2 with a second image: the mesh keeps primitive 1's texture.
        Json textured = glb.json["meshes"][0]["primitives"][0];
        Json plain = textured;
        plain.erase("material");
        glb.json["samplers"][0]["wrapS"] = 33071;
        glb.json["samplers"][0]["wrapT"] = 33648;
        glb.json["images"].push_back(glb.json["images"][0]);
        glb.json["textures"].push_back(Json{{"source", 1}});
        glb.json["materials"].push_back(Json{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 1}}}}}});
        Json second = textured;
        second["material"] = 1;
        glb.json["meshes"][0]["primitives"] = Json::array({plain, textured, second});
        io::LoadReport report;
        const Mesh mesh = load_glb_reporting(glb, report);
        REQUIRE(mesh.base_color_texture != nullptr);
        CHECK(mesh.base_color_texture->wrap_s == Image::kWrapClampToEdge);
        CHECK(mesh.base_color_texture->wrap_t == Image::kWrapMirroredRepeat);
        CHECK(mesh.base_color_texture->encoded == grid.base_color_texture->encoded);
        const std::vector<std::string> lines = io::load_report_lines(report);
        CHECK(has_line_containing(lines,
                                  "mesh 0 primitive 2's base-color texture (texture 1) is not used: the surface "
                                  "keeps one texture, mesh 0 primitive 1's"));
        CHECK(has_line_containing(lines, "merged 3 primitives of 1 node"));

        // The sampler survives a round trip through the writer.
        Mesh copy = grid;
        copy.base_color_texture = mesh.base_color_texture;
        const Glb written = split_glb(io::save_mesh_memory(copy, Format::Glb));
        CHECK(written.json["samplers"][0]["wrapS"] == 33071);
        CHECK(written.json["samplers"][0]["wrapT"] == 33648);
    }

    TEST_CASE("gltf_scene_of_two_nodes_welds_back_into_the_surface_it_was_cut_from") {
        const apps::FigureScene figure = apps::make_figure_scene(6, 64);
        const std::vector<uint8_t> bytes = io::save_gltf_scene(
            {{&figure.body, Eigen::Matrix4d::Identity(), "body"}, {&figure.head, figure.head_matrix, "head"}});
        const Glb glb = split_glb(bytes);
        REQUIRE(glb.json["nodes"].size() == 2);
        CHECK(glb.json["nodes"][1]["name"] == "head");
        CHECK(glb.json["nodes"][1]["matrix"].size() == 16);
        CHECK(glb.json["materials"].size() == 1);  // one image, one material for both meshes
        CHECK(glb.json["images"][0]["mimeType"] == "image/jpeg");
        io::LoadReport report;
        const Mesh mesh = io::load_mesh_memory(bytes.data(), bytes.size(), Format::Glb, {}, &report);
        CHECK(report.nodes == 2);
        CHECK(report.primitives == 2);
        CHECK(report.kept_apart.empty());
        // The cube sphere of 6 cells: 6 * 36 faces of 2 triangles, V = F / 2 + 2; closed, genus 0.
        CHECK(mesh.face_count() == 432);
        CHECK(mesh.vertex_count() == 218);
        const Mesh unsplit = apps::make_cube_sphere(6);
        CHECK(mesh.vertex_count() == unsplit.vertex_count());
        // Every position comes back on the figure (the head through its node's matrix), to float
        // precision, and the figure's top vertex is among them.
        double top = -1.0;
        for (const Vec3& p : mesh.positions) top = std::max(top, p.y());
        CHECK(std::abs(top - 1.25) < 1e-6);
        REQUIRE(mesh.base_color_texture != nullptr);
        CHECK(mesh.base_color_texture->mime_type == "image/jpeg");
        CHECK(mesh.base_color_texture->width == 64);
    }

    TEST_CASE("gltf_scene_part_lines_are_a_lines_primitive_over_the_vertices_they_use_and_loaders_skip_them") {
        const Mesh sphere = make_icosphere(1.0, 1);
        io::ScenePart part(&sphere, Eigen::Matrix4d::Identity(), {});
        part.lines = {{0, 1}, {1, 2}, {2, 0}};
        part.line_colour = {1.0f, 0.0f, 0.0f};
        const std::vector<uint8_t> bytes = io::save_gltf_scene({part});
        const Glb glb = split_glb(bytes);
        const auto& primitives = glb.json["meshes"][0]["primitives"];
        REQUIRE(primitives.size() == 2);
        CHECK(primitives[0]["mode"] == 4);
        CHECK(primitives[1]["mode"] == 1);
        const auto& accessors = glb.json["accessors"];
        CHECK(accessors[primitives[1]["indices"].get<int>()]["count"] == 6);                 // three segments
        CHECK(accessors[primitives[1]["attributes"]["POSITION"].get<int>()]["count"] == 3);  // three vertices
        io::LoadReport report;
        const Mesh back = io::load_mesh_memory(bytes.data(), bytes.size(), Format::Glb, {}, &report);
        CHECK(back.face_count() == sphere.face_count());
        part.lines = {{0, sphere.vertex_count()}};
        std::string message;
        CHECK(status_of([&] { io::save_gltf_scene({part}); }, &message) == SMAP_ERROR_INDEX_OUT_OF_RANGE);
        CHECK(message.find("outside the mesh's 42") != std::string::npos);
    }

}  // TEST_SUITE
