// The load report through the C ABI (smap_mesh_load_info, smap_mesh_load_warning,
// smap_mesh_load_report): what the glTF loader welded and kept apart, and an OBJ's warnings.
#include <doctest.h>

#include "io/io.h"
#include "io_test_meshes.h"
#include "test_support.h"

#include <smap.h>

#include <string>
#include <vector>

using namespace smap;

TEST_SUITE("capi") {

TEST_CASE("capi_load_info_counts_welded_and_kept_apart_glb_vertices") {
    // Two cubes sharing an edge: 16 file vertices, 2 positions kept apart with 2 vertices each.
    Mesh two = test::make_cube();
    Mesh b = test::make_cube();
    for (Vec3& p : b.positions) p += Vec3(1, 1, 0);
    append_mesh(two, b);
    const std::vector<uint8_t> bytes = io::save_mesh_memory(two, io::Format::Glb);
    smap_mesh* mesh = nullptr;
    REQUIRE(smap_mesh_load_memory(bytes.data(), bytes.size(), "glb", nullptr, &mesh) == SMAP_OK);
    smap_load_info info;
    REQUIRE(smap_mesh_load_info(mesh, &info) == SMAP_OK);
    CHECK(info.warning_count == 0);
    CHECK(info.file_vertex_count == 16);
    CHECK(info.welded_vertex_count == 0);
    CHECK(info.kept_apart_position_count == 2);
    CHECK(info.kept_apart_vertex_count == 4);
    const char* text = nullptr;
    REQUIRE(smap_mesh_load_report(mesh, &text) == SMAP_OK);
    CHECK(std::string(text).find("vertices 3 and 8 share a position (1, 1, 0)") != std::string::npos);
    CHECK(smap_mesh_load_warning(mesh, 0, &text) == SMAP_ERROR_INDEX_OUT_OF_RANGE);
    CHECK(std::string(smap_last_error()).find("warning index 0") != std::string::npos);
    CHECK(smap_mesh_load_info(mesh, nullptr) == SMAP_ERROR_INVALID_ARGUMENT);

    // A clone keeps the report; a mesh made from arrays has none.
    smap_mesh* clone = nullptr;
    REQUIRE(smap_mesh_clone(mesh, &clone) == SMAP_OK);
    smap_load_info cloned;
    REQUIRE(smap_mesh_load_info(clone, &cloned) == SMAP_OK);
    CHECK(cloned.kept_apart_vertex_count == 4);
    smap_mesh_destroy(clone);
    smap_mesh_destroy(mesh);

    const double positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const int32_t triangle[3] = {0, 1, 2};
    REQUIRE(smap_mesh_create(positions, 3, triangle, 1, nullptr, &mesh) == SMAP_OK);
    REQUIRE(smap_mesh_load_info(mesh, &info) == SMAP_OK);
    CHECK(info.file_vertex_count == 0);
    CHECK(info.kept_apart_position_count == 0);
    REQUIRE(smap_mesh_load_report(mesh, &text) == SMAP_OK);
    CHECK(std::string(text).empty());
    smap_mesh_destroy(mesh);
}

TEST_CASE("capi_obj_with_a_missing_material_library_loads_with_a_warning") {
    const std::string path = test::scratch_path("capi_missing_library.obj");
    const std::string text = "mtllib gone.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m\nf 1 2 3\n";
    io::write_file(path, reinterpret_cast<const uint8_t*>(text.data()), text.size());
    smap_mesh* mesh = nullptr;
    REQUIRE(smap_mesh_load(path.c_str(), nullptr, &mesh) == SMAP_OK);
    size_t faces = 0;
    REQUIRE(smap_mesh_triangle_count(mesh, &faces) == SMAP_OK);
    CHECK(faces == 1);
    smap_load_info info;
    REQUIRE(smap_mesh_load_info(mesh, &info) == SMAP_OK);
    CHECK(info.warning_count == 1);
    CHECK(info.file_vertex_count == 0);
    const char* warning = nullptr;
    REQUIRE(smap_mesh_load_warning(mesh, 0, &warning) == SMAP_OK);
    CHECK(std::string(warning).find("gone.mtl") != std::string::npos);
    const char* report = nullptr;
    REQUIRE(smap_mesh_load_report(mesh, &report) == SMAP_OK);
    CHECK(std::string(report) == "warning: " + std::string(warning) + "\n");
    smap_mesh_destroy(mesh);
}

}  // TEST_SUITE
