// OFF and PLY variants: header prefixes, colours, texture coordinates, big-endian data,
// skipped properties and elements, and writer input checks.
#include "core/error.h"
#include "io/io.h"
#include "io_test_meshes.h"

#include <doctest.h>

#include <cstring>
#include <string>

using namespace smap;
using smap::test::status_of;
using smap::io::Format;

namespace {

Mesh load_text(const std::string& text, Format format) {
    return io::load_mesh_memory(reinterpret_cast<const uint8_t*>(text.data()), text.size(), format);
}


template <class T>
void put_big_endian(std::string& out, T value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    for (size_t k = sizeof(T); k-- > 0;) out += bytes[k];
}

}  // namespace

TEST_SUITE("io") {

TEST_CASE("off_header_prefixes_announce_normals_colors_and_texture_coordinates") {
    // NOFF: a normal after each position; the face's trailing colour is ignored.
    Mesh mesh = load_text("NOFF\n3 1 3\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2 1 0 0\n", Format::Off);
    const Channel* normals = mesh.vertex_attributes.find(kChannelNormal);
    REQUIRE(normals != nullptr);
    CHECK(normals->at(2)[2] == 1.0f);
    // STCOFF on one line with the counts; 0-255 colours are scaled to [0, 1]; a quad is fanned.
    mesh = load_text("STCOFF 4 1 0\n0 0 0 255 0 0 255 0 0\n1 0 0 0 255 0 255 1 0\n1 1 0 0 0 51 255 1 1\n"
                     "0 1 0 0 0 255 255 0 1\n4 0 1 2 3\n",
                     Format::Off);
    CHECK(mesh.faces == std::vector<Face>{{0, 1, 2}, {0, 2, 3}});
    const Channel* colors = mesh.vertex_attributes.find(kChannelColor);
    REQUIRE(colors != nullptr);
    CHECK(colors->dimension == 4);
    CHECK(colors->at(2)[2] == doctest::Approx(0.2).epsilon(1e-7).scale(0));
    // Texture coordinate (1, 1) of vertex 2, at corner 2 of face 0, has v flipped to 0.
    REQUIRE(mesh.uvs() != nullptr);
    CHECK(mesh.uvs()->at(2)[0] == 1.0f);
    CHECK(mesh.uvs()->at(2)[1] == 0.0f);
    CHECK(status_of([] { load_text("4OFF\n1 0 0\n0 0 0 0\n", Format::Off); }) == SMAP_ERROR_UNSUPPORTED_FORMAT);
    CHECK(status_of([] { load_text("OFF BINARY\n", Format::Off); }) == SMAP_ERROR_UNSUPPORTED_FORMAT);
    std::string message;
    CHECK(status_of([] { load_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", Format::Off); }, &message) == SMAP_ERROR_PARSE);
    CHECK(message.find("line 6") != std::string::npos);
}

TEST_CASE("ply_big_endian_with_skipped_properties_and_uchar_colours") {
    std::string file = "ply\nformat binary_big_endian 1.0\ncomment quad\nelement vertex 4\nproperty double x\n"
                       "property double y\nproperty double z\nproperty ushort red\nproperty ushort green\n"
                       "property ushort blue\nproperty float s\nproperty float t\nelement face 1\n"
                       "property list uchar ushort vertex_index\nproperty int flags\nend_header\n";
    const double xy[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int i = 0; i < 4; ++i) {
        put_big_endian(file, xy[i][0]);
        put_big_endian(file, xy[i][1]);
        put_big_endian(file, 0.5);
        put_big_endian(file, uint16_t(i % 2 ? 65535 : 0));
        put_big_endian(file, uint16_t(0));
        put_big_endian(file, uint16_t(100 * i));
        put_big_endian(file, float(xy[i][0]));
        put_big_endian(file, float(xy[i][1]));
    }
    file += char(4);
    for (uint16_t v : {0, 1, 2, 3}) put_big_endian(file, v);
    put_big_endian(file, int32_t(7));
    const Mesh mesh = load_text(file, Format::Ply);
    REQUIRE(mesh.vertex_count() == 4);
    CHECK(mesh.positions[2] == Vec3(1, 1, 0.5));
    CHECK(mesh.faces == std::vector<Face>{{0, 1, 2}, {0, 2, 3}});
    const Channel* colors = mesh.vertex_attributes.find(kChannelColor);
    REQUIRE(colors != nullptr);
    CHECK(colors->at(1)[0] == 1.0f);
    CHECK(colors->at(3)[2] == float(300.0 / 65535.0));
    REQUIRE(mesh.uvs() != nullptr);
    CHECK(mesh.uvs()->at(5)[1] == 0.0f);  // corner 2 of face 1 is vertex 3, t = 1 flipped

    // One byte short: the file ends inside the face element.
    std::string message;
    CHECK(status_of([&] { load_text(file.substr(0, file.size() - 1), Format::Ply); }, &message) == SMAP_ERROR_TRUNCATED);
    CHECK(message.find("PLY ends after 0 of 1 faces") != std::string::npos);
}

TEST_CASE("ply_header_errors_and_lying_counts_fail_without_reserving_the_lie") {
    std::string message;
    CHECK(status_of([] { load_text("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n", Format::Ply); },
                    &message) == SMAP_ERROR_PARSE);
    CHECK(message.find("lacks x, y or z") != std::string::npos);
    CHECK(status_of([] { load_text("ply\nformat ascii 2.0\nend_header\n", Format::Ply); }) == SMAP_ERROR_UNSUPPORTED_FORMAT);
    CHECK(status_of([] { load_text("ply\nformat ascii 1.0\nelement vertex 1\n", Format::Ply); }) == SMAP_ERROR_TRUNCATED);
    // Two billion declared vertices in a few bytes: TRUNCATED at once, not an allocation.
    CHECK(status_of(
              [] {
                  load_text("ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\n"
                            "property float y\nproperty float z\nend_header\n0123",
                            Format::Ply);
              },
              &message) == SMAP_ERROR_TRUNCATED);
    CHECK(message.find("PLY ends after 0 of 2000000000 vertices") != std::string::npos);
    // An ASCII list length far beyond its uchar type and the file (fuzz_ply found its conversion
    // to size_t undefined): TRUNCATED.
    CHECK(status_of([] {
              load_text("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                        "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n1e300 0 1 2\n",
                        Format::Ply);
          }) == SMAP_ERROR_TRUNCATED);
    // An element without properties takes no bytes, whatever its count.
    const Mesh mesh = load_text("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                "property float z\nelement nothing 2000000000\nelement face 1\n"
                                "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                                Format::Ply);
    CHECK(mesh.face_count() == 1);
}

TEST_CASE("writers_refuse_meshes_whose_faces_or_channels_do_not_fit") {
    Mesh mesh = test::make_cube();
    mesh.faces[3][1] = 8;
    for (Format format : {Format::Obj, Format::Off, Format::Ply, Format::Glb})
        CHECK(status_of([&] { io::save_mesh_memory(mesh, format); }) == SMAP_ERROR_INDEX_OUT_OF_RANGE);
    mesh = test::make_cube();
    mesh.corner_attributes.add(kChannelUV, 2, 5);  // sized for 5 corners, not 36
    CHECK(status_of([&] { io::save_mesh_memory(mesh, Format::Ply); }) == SMAP_ERROR_SIZE_MISMATCH);
    // Names need not be UTF-8 in OBJ, but JSON must be: the glTF writer replaces bad bytes.
    mesh = test::make_cube();
    mesh.name = "caf\xe9";
    const std::vector<uint8_t> glb = io::save_mesh_memory(mesh, Format::Glb);
    CHECK(io::load_mesh_memory(glb.data(), glb.size(), Format::Glb).name == "caf\xef\xbf\xbd");
    // Coordinates beyond the float range cannot be stored in glTF.
    mesh.positions[0].x() = 1e300;
    CHECK(status_of([&] { io::save_mesh_memory(mesh, Format::Glb); }) == SMAP_ERROR_INVALID_ARGUMENT);
}

}  // TEST_SUITE
