// OBJ reading: index forms, relative indices, polygons, objects, materials, and messages that
// name the line.
#include "core/error.h"
#include "io/io.h"
#include "io_test_meshes.h"
#include "test_support.h"

#include <doctest.h>

#include <fstream>
#include <sstream>
#include <string>

using namespace smap;
using smap::test::status_of;
using smap::io::Format;

namespace {

Mesh load_obj_text(const std::string& text, const io::LoadOptions& options = {}) {
    return io::load_mesh_memory(reinterpret_cast<const uint8_t*>(text.data()), text.size(), Format::Obj, options);
}


}  // namespace

TEST_SUITE("io") {

TEST_CASE("obj_relative_indices_and_polygons_become_fans_with_corner_uvs_and_normals") {
    const Mesh mesh = io::load_mesh(test::source_path("tests/data/polygons.obj"));
    REQUIRE(mesh.vertex_count() == 9);
    // The quad gives 2 triangles and the pentagon 3, fanned from their first corner.
    const std::vector<Face> expected = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}, {4, 7, 8}};
    CHECK(mesh.faces == expected);
    CHECK(mesh.positions[8] == Vec3(1, 0.5, 0));  // the vertex written across a line continuation
    const Channel* uv = mesh.uvs();
    REQUIRE(uv != nullptr);
    // Corner 1 of face 1 is vertex 2 with vt (1, 1); OBJ's v = 1 becomes smap's (top-left origin) 0.
    CHECK(uv->at(4)[0] == 1.0f);
    CHECK(uv->at(4)[1] == 0.0f);
    // The pentagon has no vt: its corners read (0, 0).
    CHECK(uv->at(3 * 2)[0] == 0.0f);
    const Channel* normals = mesh.corner_attributes.find(kChannelNormal);
    REQUIRE(normals != nullptr);
    for (size_t c = 0; c < 15; ++c) CHECK(normals->at(c)[2] == 1.0f);
    CHECK(mesh.name == "square");
}

TEST_CASE("obj_writer_keeps_an_object_name_ending_in_a_backslash_off_the_next_line") {
    // Found by fuzz_obj: "o \\" read back as a line continuation and swallowed the first vertex.
    Mesh mesh = load_obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    for (const char* name : {"\\", "part \\ \\", "a\\b\\"}) {
        CAPTURE(name);
        mesh.name = name;
        const std::vector<uint8_t> written = io::save_mesh_memory(mesh, Format::Obj);
        const Mesh again = load_obj_text(std::string(written.begin(), written.end()));
        CHECK(again.vertex_count() == 3);
        CHECK(again.positions == mesh.positions);
        CHECK(again.faces == mesh.faces);
    }
}

TEST_CASE("obj_reads_crlf_comments_and_all_index_forms_alike") {
    const std::string unix_text = "# comment\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"
                                  "f 1/1/1 2/2/1 3/3/1\nf 1/1 3/3 2/2 # a comment after a face\nf 1//1 2//1 3//1\n";
    std::string crlf;
    for (char c : unix_text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    const Mesh a = load_obj_text(unix_text), b = load_obj_text(crlf);
    CHECK(a.faces == b.faces);
    CHECK(a.uvs()->values == b.uvs()->values);
    CHECK(a.face_count() == 3);
    CHECK(a.faces[1] == Face{0, 2, 1});
}

TEST_CASE("obj_object_selection_keeps_one_object_and_compacts_its_vertices") {
    const std::string text = "o first\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
                             "o second\nv 5 0 0\nv 6 0 0\nv 5 1 0\nv 6 1 0\nf -4 -3 -2\nf -3 -1 -2\n"
                             "g extra\nf 4 6 5\n";
    io::LoadOptions options;
    options.object = "second";
    // An object includes the groups inside it.
    const Mesh second = load_obj_text(text, options);
    CHECK(second.vertex_count() == 4);
    CHECK(second.face_count() == 3);
    CHECK(second.positions[0] == Vec3(5, 0, 0));
    CHECK(second.faces[1] == Face{1, 3, 2});
    CHECK(second.faces[2] == Face{0, 2, 1});
    options.object = "extra";
    const Mesh group = load_obj_text(text, options);
    CHECK(group.face_count() == 1);
    CHECK(group.vertex_count() == 3);
    const Mesh all = load_obj_text(text);
    CHECK(all.face_count() == 4);
    CHECK(all.vertex_count() == 7);

    options.object = "third";
    std::string message;
    CHECK(status_of([&] { load_obj_text(text, options); }, &message) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(message.find("'third'") != std::string::npos);
    CHECK(message.find("'second'") != std::string::npos);
}

TEST_CASE("obj_errors_name_the_line") {
    std::string message;
    CHECK(status_of([&] { load_obj_text("v 0 0 0\nv 1 0 0\n\nv 0 1 oops\n"); }, &message) == SMAP_ERROR_PARSE);
    CHECK(message.find("line 4") != std::string::npos);
    CHECK(status_of([&] { load_obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"); }, &message) ==
          SMAP_ERROR_INDEX_OUT_OF_RANGE);
    CHECK(message.find("line 4") != std::string::npos);
    CHECK(status_of([&] { load_obj_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/4 2/1 3/1\n"); }, &message) ==
          SMAP_ERROR_INDEX_OUT_OF_RANGE);
    CHECK(status_of([&] { load_obj_text("v 0 0 0\nv 1 0 0\nf -1 -2 -3\n"); }, &message) == SMAP_ERROR_INDEX_OUT_OF_RANGE);
    CHECK(message.find("line 3") != std::string::npos);
    CHECK(status_of([&] { load_obj_text("v 0 0 0\nv 1 0 0\nf 1 2\n"); }, &message) == SMAP_ERROR_PARSE);
    CHECK(status_of([&] { load_obj_text("v 0 0 0\nf 0 1 1\n"); }) == SMAP_ERROR_INDEX_OUT_OF_RANGE);
}

TEST_CASE("obj_material_texture_is_read_relative_to_the_library_and_missing_files_are_warnings") {
    const Mesh textured = [] {
        Mesh mesh = test::make_textured_grid(2);
        mesh.base_color_texture = test::make_test_texture();
        return mesh;
    }();
    const std::string path = test::scratch_path("material_grid.obj");
    io::save_mesh(textured, path);
    io::LoadReport report;
    const Mesh loaded = io::load_mesh(path, {}, &report);
    REQUIRE(loaded.base_color_texture != nullptr);
    CHECK(loaded.base_color_texture->encoded == textured.base_color_texture->encoded);
    CHECK(report.warnings.empty());
    // From memory the material library is not resolved.
    const std::vector<uint8_t> bytes = io::read_file(path);
    CHECK(io::load_mesh_memory(bytes.data(), bytes.size(), Format::Obj).base_color_texture == nullptr);

    // A missing library: the geometry loads as usual, with a warning naming the file and line.
    const std::string geometry = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl m\nf 1/1 2/2 3/3\n";
    const std::string missing_library = test::scratch_path("missing_library.obj");
    const std::string text = "# exported\nmtllib nowhere.mtl\n" + geometry;
    io::write_file(missing_library, reinterpret_cast<const uint8_t*>(text.data()), text.size());
    const Mesh without = io::load_mesh(missing_library, {}, &report);
    const Mesh plain = load_obj_text(geometry);
    CHECK(without.positions == plain.positions);
    CHECK(without.faces == plain.faces);
    CHECK(without.uvs()->values == plain.uvs()->values);
    CHECK(without.base_color_texture == nullptr);
    REQUIRE(report.warnings.size() == 1);
    CHECK(report.warnings[0].find("nowhere.mtl") != std::string::npos);
    CHECK(report.warnings[0].find("line 2") != std::string::npos);
    CHECK(io::load_report_lines(report) == std::vector<std::string>{"warning: " + report.warnings[0]});

    // A library whose texture is missing: the same, one warning naming the texture.
    const std::string library = "newmtl m\nmap_Kd absent.png\n";
    io::write_file(test::scratch_path("absent_texture.mtl"), reinterpret_cast<const uint8_t*>(library.data()),
                   library.size());
    const std::string missing_texture = test::scratch_path("missing_texture.obj");
    const std::string text2 = "mtllib absent_texture.mtl\n" + geometry;
    io::write_file(missing_texture, reinterpret_cast<const uint8_t*>(text2.data()), text2.size());
    const Mesh untextured = io::load_mesh(missing_texture, {}, &report);
    CHECK(untextured.faces == plain.faces);
    CHECK(untextured.base_color_texture == nullptr);
    REQUIRE(report.warnings.size() == 1);
    CHECK(report.warnings[0].find("absent.png") != std::string::npos);
}

TEST_CASE("obj_corpus_file_with_a_missing_material_library_loads_with_a_warning") {
    const std::string path = test::source_path("../shared/meshes/beetle-missing-mtl.obj");
    if (!std::ifstream(path)) {
        MESSAGE("skipped: ../shared/meshes/beetle-missing-mtl.obj is absent");
        return;
    }
    io::LoadReport report;
    const Mesh mesh = io::load_mesh(path, {}, &report);
    // Its statements, counted independently of the loader: one vertex per "v ", and a polygon of
    // k corners ("f " and k words) gives k - 2 triangles.
    std::ifstream in(path);
    std::string line;
    int vertices = 0, triangles = 0;
    while (std::getline(in, line)) {
        if (line.rfind("v ", 0) == 0) ++vertices;
        if (line.rfind("f ", 0) != 0) continue;
        std::istringstream words(line.substr(2));
        std::string corner;
        int corners = 0;
        while (words >> corner) ++corners;
        triangles += corners - 2;
    }
    MESSAGE("beetle-missing-mtl.obj: " << vertices << " vertices, " << triangles
                                       << " triangles; warning: " << (report.warnings.empty() ? "" : report.warnings[0]));
    CHECK(mesh.vertex_count() == vertices);
    CHECK(mesh.face_count() == triangles);
    REQUIRE(report.warnings.size() == 1);
    CHECK(report.warnings[0].find("VWBugMesh002.mtl") != std::string::npos);
    // (The geometry itself has edges with three faces, which validation reports as for any file.)
}

TEST_CASE("format_detection_by_extension_and_content") {
    auto sniff = [](const std::string& text) {
        return io::format_from_hint("", reinterpret_cast<const uint8_t*>(text.data()), text.size());
    };
    CHECK(io::format_from_path("a/b/Model.GLB") == Format::Glb);
    CHECK(io::format_from_hint(".ply", nullptr, 0) == Format::Ply);
    CHECK(io::format_from_hint("gltf", nullptr, 0) == Format::Gltf);
    CHECK(io::format_from_hint("scan.off", nullptr, 0) == Format::Off);
    CHECK(sniff("glTF\x02\0\0\0") == Format::Glb);
    CHECK(sniff("ply\nformat ascii 1.0\n") == Format::Ply);
    CHECK(sniff("# header comment\nCOFF\n3 1 0\n") == Format::Off);
    CHECK(sniff("OFF 3 1 0\n") == Format::Off);
    CHECK(sniff("  \n{\"asset\":{}}") == Format::Gltf);
    CHECK(sniff("# exported\nv 0 0 0\n") == Format::Obj);
    CHECK(status_of([] { io::format_from_path("mesh.stl"); }) == SMAP_ERROR_UNSUPPORTED_FORMAT);
    CHECK(status_of([] { io::format_from_hint("xyz", nullptr, 0); }) == SMAP_ERROR_UNSUPPORTED_FORMAT);
}

TEST_CASE("read_and_write_failures_are_io_errors_naming_the_path") {
    std::string message;
    CHECK(status_of([] { io::read_file("/nonexistent/smap/mesh.obj"); }, &message) == SMAP_ERROR_IO);
    CHECK(message.find("/nonexistent/smap/mesh.obj") != std::string::npos);
    CHECK(message.find("No such file") != std::string::npos);
    const uint8_t byte = 0;
    CHECK(status_of([&] { io::write_file("/nonexistent/smap/out.obj", &byte, 1); }, &message) == SMAP_ERROR_IO);
    CHECK(message.find("/nonexistent/smap/out.obj") != std::string::npos);
    CHECK(status_of([] { io::load_mesh("/nonexistent/smap/mesh.glb"); }) == SMAP_ERROR_IO);
}

TEST_CASE("png_encode_decode_round_trips_pixels") {
    const auto image = test::make_test_texture();
    const Image decoded = io::decode_image(image->encoded);
    CHECK(decoded.width == 4);
    CHECK(decoded.height == 4);
    CHECK(decoded.channels == 4);
    CHECK(decoded.pixels == image->pixels);
    CHECK(decoded.mime_type == "image/png");
    std::vector<uint8_t> garbage = image->encoded;
    garbage.resize(garbage.size() / 2);
    CHECK(status_of([&] { io::decode_image(garbage); }) == SMAP_ERROR_PARSE);
    CHECK(status_of([] { io::decode_image({1, 2, 3, 4}); }) == SMAP_ERROR_UNSUPPORTED_FORMAT);
}

}  // TEST_SUITE
