// Write-read round trips through every format keep vertex order, face order, positions, corner
// UVs (seams included) and texture bytes, exactly: binary formats store the values themselves
// and text formats print the shortest decimal that reads back to the same double or float.
#include "io/io.h"
#include "io_test_meshes.h"
#include "test_support.h"

#include <doctest.h>

#include <cmath>
#include <random>

using namespace smap;
using smap::io::Format;

namespace {

Mesh through_memory(const Mesh& mesh, Format format) {
    const std::vector<uint8_t> bytes = io::save_mesh_memory(mesh, format);
    return io::load_mesh_memory(bytes.data(), bytes.size(), format);
}

Mesh textured_grid() {
    Mesh mesh = test::make_textured_grid(4);
    mesh.base_color_texture = test::make_test_texture();
    return mesh;
}

// UVs no binary fraction represents: 0.1f, 1/3 and the like, whose v flip (OBJ and PLY store
// 1 - v) must still come back bit for bit.
Mesh grid_with_awkward_uvs() {
    Mesh mesh = test::make_textured_grid(3);
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (float& value : mesh.uvs()->values) value = unit(random);
    mesh.uvs()->values[0] = 0.1f;
    mesh.uvs()->values[1] = 1.0f / 3.0f;
    for (Vec3& p : mesh.positions) p += Vec3(0.1, 1.0 / 3.0, std::sqrt(2.0));  // doubles with 17 digits
    return mesh;
}

}  // namespace

TEST_SUITE("io") {

TEST_CASE("obj_round_trip_keeps_positions_faces_seam_uvs_and_texture_bytes") {
    const Mesh original = textured_grid();
    const std::string path = test::scratch_path("round_trip_grid.obj");
    io::save_mesh(original, path);
    const Mesh loaded = io::load_mesh(path);
    test::check_same_positions(original, loaded);
    test::check_same_faces(original, loaded);
    test::check_same_uvs(original, loaded);
    REQUIRE(loaded.base_color_texture != nullptr);
    CHECK(loaded.base_color_texture->encoded == original.base_color_texture->encoded);
    CHECK(loaded.base_color_texture->width == 4);
    CHECK(loaded.base_color_texture->pixels == original.base_color_texture->pixels);
    CHECK(loaded.name == "grid");
}

TEST_CASE("text_formats_round_trip_doubles_and_float_uvs_bit_for_bit") {
    const Mesh original = grid_with_awkward_uvs();
    for (Format format : {Format::Obj, Format::Ply}) {
        const std::string format_name = io::format_name(format);
        CAPTURE(format_name);
        const Mesh loaded = through_memory(original, format);
        test::check_same_positions(original, loaded);
        test::check_same_faces(original, loaded);
        test::check_same_uvs(original, loaded);
    }
    const Mesh off = through_memory(original, Format::Off);
    test::check_same_positions(original, off);
    test::check_same_faces(original, off);
}

TEST_CASE("off_round_trip_keeps_positions_and_faces") {
    const Mesh original = test::make_cube();
    const std::string path = test::scratch_path("round_trip_cube.off");
    io::save_mesh(original, path);
    const Mesh loaded = io::load_mesh(path);
    test::check_same_positions(original, loaded);
    test::check_same_faces(original, loaded);
}

TEST_CASE("ply_round_trip_stores_seam_free_uvs_per_vertex_and_seam_uvs_per_corner") {
    // With a seam the UVs travel as the face "texcoord" list; without one, as vertex u, v.
    const Mesh seamed = textured_grid();
    const std::vector<uint8_t> seamed_bytes = io::save_mesh_memory(seamed, Format::Ply);
    const std::string seamed_header(seamed_bytes.begin(), seamed_bytes.begin() + 400);
    CHECK(seamed_header.find("property list uchar double texcoord") != std::string::npos);
    Mesh loaded = io::load_mesh_memory(seamed_bytes.data(), seamed_bytes.size(), Format::Ply);
    test::check_same_positions(seamed, loaded);
    test::check_same_faces(seamed, loaded);
    test::check_same_uvs(seamed, loaded);

    Mesh seam_free = test::make_textured_grid(4);
    Channel& uv = *seam_free.uvs();
    for (size_t c = 0; c < uv.values.size() / 2; ++c) {
        const Vec3& p = seam_free.positions[size_t(seam_free.faces[c / 3][c % 3])];
        uv.at(c)[0] = float(p.x());
        uv.at(c)[1] = float(p.y());
    }
    const std::vector<uint8_t> bytes = io::save_mesh_memory(seam_free, Format::Ply);
    const std::string header(bytes.begin(), bytes.begin() + 300);
    CHECK(header.find("property double u\nproperty double v\n") != std::string::npos);
    CHECK(header.find("texcoord") == std::string::npos);
    loaded = io::load_mesh_memory(bytes.data(), bytes.size(), Format::Ply);
    test::check_same_positions(seam_free, loaded);
    test::check_same_faces(seam_free, loaded);
    test::check_same_uvs(seam_free, loaded);
}

TEST_CASE("glb_and_gltf_round_trips_keep_vertex_order_seams_and_texture_bytes") {
    const Mesh original = textured_grid();
    for (Format format : {Format::Glb, Format::Gltf}) {
        const std::string format_name = io::format_name(format);
        CAPTURE(format_name);
        const std::string path = test::scratch_path(format == Format::Glb ? "round_trip_grid.glb" : "round_trip_grid.gltf");
        io::save_mesh(original, path);
        const Mesh loaded = io::load_mesh(path);
        // Welding restores the 25 grid vertices although the file holds 5 more (the seam copies).
        CHECK(loaded.vertex_count() == 25);
        test::check_same_positions(original, loaded);
        test::check_same_faces(original, loaded);
        test::check_same_uvs(original, loaded);
        REQUIRE(loaded.base_color_texture != nullptr);
        CHECK(loaded.base_color_texture->encoded == original.base_color_texture->encoded);
        CHECK(loaded.base_color_texture->mime_type == "image/png");
        CHECK(loaded.base_color_texture->pixels == original.base_color_texture->pixels);
        // The writer computed unit normals because the mesh had none.
        const Channel* normals = loaded.corner_attributes.find(kChannelNormal);
        REQUIRE(normals != nullptr);
        double worst = 0.0;
        for (size_t c = 0; c < normals->values.size() / 3; ++c) {
            const float* n = normals->at(c);
            worst = std::max(worst, std::abs(std::sqrt(double(n[0]) * n[0] + double(n[1]) * n[1] + double(n[2]) * n[2]) - 1.0));
        }
        CHECK(worst < 1e-6);  // float rounding of a unit vector
    }
}

TEST_CASE("glb_round_trip_splits_and_rewelds_only_where_corner_data_differ") {
    const Mesh original = textured_grid();
    const std::vector<uint8_t> bytes = io::save_mesh_memory(original, Format::Glb);
    const std::string json(bytes.begin() + 20, bytes.begin() + 20 + (bytes[12] | bytes[13] << 8 | bytes[14] << 16));
    // 25 grid vertices plus one copy of each of the 5 vertices on the seam column.
    CHECK(json.find("\"count\":30,\"type\":\"VEC3\"") != std::string::npos);
    const Mesh loaded = io::load_mesh_memory(bytes.data(), bytes.size(), Format::Glb);
    test::check_same_faces(original, loaded);
}

TEST_CASE("vertex_colors_survive_ply_off_and_obj") {
    Mesh mesh = test::make_cube();
    Channel& color = mesh.vertex_attributes.add(kChannelColor, 3, 8);
    for (size_t v = 0; v < 8; ++v)
        for (int k = 0; k < 3; ++k) color.at(v)[k] = float((v * 3 + size_t(k)) % 5) / 4.0f;
    for (Format format : {Format::Ply, Format::Off, Format::Obj}) {
        const std::string format_name = io::format_name(format);
        CAPTURE(format_name);
        const Mesh loaded = through_memory(mesh, format);
        const Channel* back = loaded.vertex_attributes.find(kChannelColor);
        REQUIRE(back != nullptr);
        REQUIRE(back->dimension == 3);
        double worst = 0.0;
        for (size_t i = 0; i < color.values.size(); ++i) worst = std::max(worst, double(std::abs(back->values[i] - color.values[i])));
        // PLY stores 8-bit colours: k/4 rounds to the nearest of 255 steps, within half a step.
        CHECK(worst <= (format == Format::Ply ? 0.5 / 255.0 + 1e-7 : 0.0));  // plus float rounding of k / 255
    }
}

}  // TEST_SUITE
