// Crafted bad files, one per kind of defect, and every prefix of valid files: loading and
// validating each yields the defect's own status with a message, and nothing crashes.
#include "core/error.h"
#include "io/io.h"
#include "io_test_meshes.h"
#include "mesh/validation.h"
#include "test_support.h"

#include <doctest.h>

#include <map>
#include <string>

using namespace smap;
using smap::io::Format;

namespace {

// Loads and validates like every entry point does; returns the status and the message.
smap_status load_and_prepare(const std::string& path, std::string& message, const MeshOptions& options = {}) {
    try {
        prepare_mesh(io::load_mesh(path), options);
    } catch (const Error& e) {
        message = e.what();
        return e.status();
    }
    message.clear();
    return SMAP_OK;
}

smap_status load_and_prepare_memory(const std::vector<uint8_t>& bytes, size_t size, Format format) {
    try {
        prepare_mesh(io::load_mesh_memory(bytes.data(), size, format), {});
    } catch (const Error& e) {
        CHECK(std::string(e.what()).size() > 0);
        return e.status();
    }
    return SMAP_OK;
}

}  // namespace

TEST_SUITE("io") {

TEST_CASE("each_crafted_bad_file_yields_its_own_status_and_a_message") {
    const std::map<std::string, smap_status> expected = {
        {"empty.obj", SMAP_ERROR_EMPTY_MESH},
        {"index_out_of_range.off", SMAP_ERROR_INDEX_OUT_OF_RANGE},
        {"negative_index.ply", SMAP_ERROR_INDEX_OUT_OF_RANGE},
        {"non_finite.obj", SMAP_ERROR_NON_FINITE_COORDINATE},
        {"degenerate_face.obj", SMAP_ERROR_DEGENERATE_FACE},
        {"repeated_vertex.off", SMAP_ERROR_DEGENERATE_FACE},
        {"duplicate_face.obj", SMAP_ERROR_DUPLICATE_FACE},
        {"non_manifold_edge.obj", SMAP_ERROR_NON_MANIFOLD_EDGE},
        {"non_manifold_vertex.obj", SMAP_ERROR_NON_MANIFOLD_VERTEX},
        {"inconsistent_orientation.obj", SMAP_ERROR_INCONSISTENT_ORIENTATION},
        {"mobius.obj", SMAP_ERROR_INCONSISTENT_ORIENTATION},
        {"truncated.off", SMAP_ERROR_TRUNCATED},
        {"truncated.ply", SMAP_ERROR_TRUNCATED},
        {"truncated.glb", SMAP_ERROR_TRUNCATED},
        {"malformed.obj", SMAP_ERROR_PARSE},
        {"lines_mode.gltf", SMAP_ERROR_UNSUPPORTED_FORMAT},
    };
    for (const auto& entry : expected) {
        const std::string& file = entry.first;  // not a structured binding: CAPTURE's lambda needs a variable
        CAPTURE(file);
        std::string message;
        CHECK(load_and_prepare(test::source_path("tests/data/bad/" + file), message) == entry.second);
        CHECK(!message.empty());
    }
    std::string message;
    CHECK(load_and_prepare(test::source_path("tests/data/bad/truncated.ply"), message) == SMAP_ERROR_TRUNCATED);
    CHECK(message.find("PLY ends after 3 of 4 vertices") != std::string::npos);
    CHECK(load_and_prepare(test::source_path("tests/data/bad/truncated.off"), message) == SMAP_ERROR_TRUNCATED);
    CHECK(message.find("OFF ends after 2 of 4 faces") != std::string::npos);
}

TEST_CASE("orienting_a_moebius_band_reports_it_non_orientable") {
    MeshOptions options;
    options.repair = SMAP_REPAIR_ORIENT;
    std::string message;
    CHECK(load_and_prepare(test::source_path("tests/data/bad/mobius.obj"), message, options) == SMAP_ERROR_NON_ORIENTABLE);
}

TEST_CASE("valid_sample_files_load_and_validate") {
    std::string message;
    CHECK(load_and_prepare(test::source_path("tests/data/tetrahedron.off"), message) == SMAP_OK);
    CHECK(load_and_prepare(test::source_path("tests/data/polygons.obj"), message) == SMAP_OK);
    CHECK(load_and_prepare(test::source_path("tests/data/tetrahedron_ascii.ply"), message) == SMAP_OK);
    const Mesh ply = io::load_mesh(test::source_path("tests/data/tetrahedron_ascii.ply"));
    CHECK(ply.face_count() == 4);
    // The third face has an empty texcoord list (zeros); the last one's v values are flipped.
    REQUIRE(ply.uvs() != nullptr);
    CHECK(ply.uvs()->at(6)[0] == 0.0f);
    CHECK(ply.uvs()->at(9)[0] == 0.25f);
    CHECK(ply.uvs()->at(9)[1] == 0.75f);
}

TEST_CASE("every_prefix_of_a_valid_file_fails_cleanly_and_binary_prefixes_report_truncation") {
    // Each prefix gives a status (most often PARSE, TRUNCATED or EMPTY_MESH) and never crashes;
    // binary formats know their sizes, so their prefixes are all TRUNCATED once past the header.
    Mesh mesh = test::make_textured_grid(2);
    mesh.base_color_texture = test::make_test_texture();
    for (Format format : {Format::Obj, Format::Off, Format::Ply, Format::Glb, Format::Gltf}) {
        const std::string format_name = io::format_name(format);
        CAPTURE(format_name);
        const std::vector<uint8_t> bytes = io::save_mesh_memory(mesh, format);
        std::map<smap_status, int> histogram;
        int binary_not_truncated = 0;
        const size_t header = format == Format::Ply ? std::string(bytes.begin(), bytes.end()).find("end_header\n") + 11 : 12;
        for (size_t size = 0; size < bytes.size(); ++size) {
            const smap_status status = load_and_prepare_memory(bytes, size, format);
            ++histogram[status];
            if ((format == Format::Ply || format == Format::Glb) && size >= header && status != SMAP_ERROR_TRUNCATED)
                ++binary_not_truncated;
        }
        CHECK(binary_not_truncated == 0);
        CHECK(load_and_prepare_memory(bytes, bytes.size(), format) == SMAP_OK);
        if (format == Format::Gltf) CHECK(histogram[SMAP_ERROR_TRUNCATED] > 0);
        MESSAGE(format_name << ": " << bytes.size() << " prefixes, " << histogram[SMAP_OK] << " valid, "
                                        << histogram[SMAP_ERROR_PARSE] << " parse, " << histogram[SMAP_ERROR_TRUNCATED]
                                        << " truncated, " << histogram[SMAP_ERROR_EMPTY_MESH] << " empty");
    }
}

}  // TEST_SUITE
