// The C ABI of surface maps (smap_map_*): ownership, counts and copies, evaluation, errors.
#include <doctest.h>

#include "capi/capi_handles.h"
#include "surfacemap/homotopy_class.h"

#include "test_support.h"

#include <smap.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <string>
#include <vector>

namespace {

using smap::test::MeshHandle;
using smap::test::MapHandle;

// Index of the vertex farthest along direction d.
int32_t extreme(smap_mesh* mesh, double dx, double dy, double dz) {
    size_t n = 0;
    smap_mesh_vertex_count(mesh, &n);
    std::vector<double> p(3 * n);
    smap_mesh_copy_positions(mesh, p.data(), p.size());
    size_t best = 0;
    for (size_t v = 1; v < n; ++v)
        if (p[3 * v] * dx + p[3 * v + 1] * dy + p[3 * v + 2] * dz > p[3 * best] * dx + p[3 * best + 1] * dy + p[3 * best + 2] * dz)
            best = v;
    return int32_t(best);
}

}  // namespace

TEST_SUITE("surfacemap") {

TEST_CASE("c_abi_torus_map_is_bijective_with_the_distortion_of_the_moduli_and_refuses_spheres") {
    MeshHandle thick, thin, sphere;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_TORUS, 40, 1.0, 0.5, 0.0, &thick.mesh) == SMAP_OK);
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_TORUS, 40, 1.0, 0.3, 0.0, &thin.mesh) == SMAP_OK);
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ICOSPHERE, 2, 1.0, 0, 0, &sphere.mesh) == SMAP_OK);
    MapHandle map;
    int calls = 0;
    auto count = [](void* user, double) {
        ++*static_cast<int*>(user);
        return 0;
    };
    REQUIRE(smap_map_create(thick.mesh, thin.mesh, nullptr, count, &calls, &map.map) == SMAP_OK);
    CHECK(calls > 0);
    // The report says which construction the library chose, with the moduli it measured.
    const char* report = nullptr;
    REQUIRE(smap_map_report_json(map.map, &report) == SMAP_OK);
    const nlohmann::json construction = nlohmann::json::parse(report);
    CHECK(construction["construction"] == "flat-torus");
    CHECK(std::abs(construction["source_modulus"].get<double>() / (0.5 / std::sqrt(0.75)) - 1.0) < 3e-2);
    CHECK(construction["quality"]["bijective"] == true);
    smap_map_quality_info q;
    REQUIRE(smap_map_quality(map.map, &q) == SMAP_OK);
    // Moduli r / sqrt(R^2 - r^2): 0.5774 and 0.3145; the affine map stretches by their ratio.
    const double expected = (0.5 / std::sqrt(0.75)) / (0.3 / std::sqrt(0.91));
    CHECK(q.bijective == 1);
    CHECK(q.flipped_triangles == 0);
    CHECK(std::abs(q.mean_dilatation / expected - 1.0) < 3e-2);
    MapHandle inverse;
    REQUIRE(smap_map_invert(map.map, &inverse.map) == SMAP_OK);
    REQUIRE(smap_map_quality(inverse.map, &q) == SMAP_OK);
    CHECK(std::abs(q.mean_dilatation / expected - 1.0) < 3e-2);
    MapHandle bad;
    CHECK(smap_map_create(sphere.mesh, thin.mesh, nullptr, nullptr, nullptr, &bad.map) == SMAP_ERROR_WRONG_TOPOLOGY);
    CHECK(std::string(smap_last_error()).find("the source has genus 0 and the target genus 1") == 0);
    CHECK(bad.map == nullptr);
    CHECK(smap_map_create(thick.mesh, nullptr, nullptr, nullptr, nullptr, &bad.map) == SMAP_ERROR_INVALID_HANDLE);
    MeshHandle two;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_GENUS_G, 12, 2.0, 0, 0, &two.mesh) == SMAP_OK);
    // The flat-torus construction forced on a genus-2 surface: its checks name the genus.
    smap_map_options forced;
    REQUIRE(smap_map_options_default(&forced) == SMAP_OK);
    forced.method = SMAP_MAP_FLAT_TORUS;
    CHECK(smap_map_create(two.mesh, two.mesh, &forced, nullptr, nullptr, &bad.map) == SMAP_ERROR_WRONG_TOPOLOGY);
    CHECK(std::string(smap_last_error()).find("genus 2") != std::string::npos);
    forced.method = 7;
    CHECK(smap_map_create(two.mesh, two.mesh, &forced, nullptr, nullptr, &bad.map) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(std::string(smap_last_error()).find("options.method 7") != std::string::npos);
    // A torus onto a surface with a boundary: the flat-torus construction names the target.
    MeshHandle disk;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_DISK, 8, 1.0, 0, 0, &disk.mesh) == SMAP_OK);
    CHECK(smap_map_create(thick.mesh, disk.mesh, nullptr, nullptr, nullptr, &bad.map) == SMAP_ERROR_WRONG_TOPOLOGY);
    CHECK(std::string(smap_last_error()).rfind("target: ", 0) == 0);
}

TEST_CASE("c_abi_genus_2_map_is_hyperbolic_certified_and_accepts_the_options_of_the_earlier_header") {
    MeshHandle coarse, fine;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_GENUS_G, 30, 2.0, 0, 0, &coarse.mesh) == SMAP_OK);
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_GENUS_G, 44, 2.0, 0, 0, &fine.mesh) == SMAP_OK);
    // A caller compiled against smap 0.1's header: its struct ends before `method`.
    smap_map_options old;
    REQUIRE(smap_map_options_default(&old) == SMAP_OK);
    old.struct_size = offsetof(smap_map_options, method);
    old.method = 99;  // beyond the old struct: must not be read
    MapHandle map;
    REQUIRE(smap_map_create(coarse.mesh, fine.mesh, &old, nullptr, nullptr, &map.map) == SMAP_OK);
    smap_map_quality_info q;
    REQUIRE(smap_map_quality(map.map, &q) == SMAP_OK);
    CHECK(q.bijective == 1);
    CHECK(q.flipped_triangles == 0);
    CHECK(q.round_trip_error < 1e-3);
    const char* text = nullptr;
    REQUIRE(smap_map_report_json(map.map, &text) == SMAP_OK);
    const auto report = nlohmann::json::parse(text);
    const auto& construction = report;  // the construction section is at the top level
    CHECK(construction.at("construction") == "hyperbolic");
    CHECK(construction.at("genus") == 2);
    CHECK(construction.at("certificate").at("bijective") == true);
    // Gauss-Bonnet: the target's hyperbolic area is 4 pi (g - 1), the image's the same.
    CHECK(std::abs(construction.at("certificate").at("target_area").get<double>() - 4.0 * M_PI) < 1e-8);
    CHECK(std::abs(construction.at("certificate").at("image_area").get<double>() - 4.0 * M_PI) < 1e-5);
    CHECK(construction.at("history").size() == construction.at("iterations").get<size_t>() + 1);
    // A struct size neither header had is refused.
    old.struct_size = offsetof(smap_map_options, method) + 4;
    MapHandle bad;
    CHECK(smap_map_create(coarse.mesh, fine.mesh, &old, nullptr, nullptr, &bad.map) == SMAP_ERROR_INVALID_ARGUMENT);
}

TEST_CASE("c_abi_genus_2_map_reports_its_pairing_loops_and_history_and_takes_a_pairing") {
    MeshHandle coarse, fine;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_GENUS_G, 30, 2.0, 0, 0, &coarse.mesh) == SMAP_OK);
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_GENUS_G, 44, 2.0, 0, 0, &fine.mesh) == SMAP_OK);
    MapHandle map;
    REQUIRE(smap_map_create(coarse.mesh, fine.mesh, nullptr, nullptr, nullptr, &map.map) == SMAP_OK);
    const char* text = nullptr;
    REQUIRE(smap_map_report_json(map.map, &text) == SMAP_OK);
    const auto report = nlohmann::json::parse(text);
    const auto& homotopy = report.at("homotopy_class");
    CHECK(homotopy.at("origin") == "closest point");
    CHECK(homotopy.at("twists") == 0);
    REQUIRE(homotopy.at("pairing").is_string());
    const std::string pairing = homotopy.at("pairing");
    MESSAGE("pairing of the identity: " << pairing);

    // The relaxation's history: one record per iteration and the initial map, energy non-increasing.
    size_t records = 0;
    REQUIRE(smap_map_history_count(map.map, &records) == SMAP_OK);
    CHECK(records == report.at("iterations").get<size_t>() + 1);
    std::vector<double> history(4 * records);
    CHECK(smap_map_copy_history(map.map, history.data(), history.size() - 1) == SMAP_ERROR_BUFFER_TOO_SMALL);
    REQUIRE(smap_map_copy_history(map.map, history.data(), history.size()) == SMAP_OK);
    for (size_t k = 1; k < records; ++k) CHECK(history[4 * k] <= history[4 * (k - 1)]);
    CHECK(std::abs(history[4 * (records - 1)] - report.at("energy").at("final").get<double>()) <=
          1e-9 * history[4 * (records - 1)]);

    // The loops the pairing refers to: 2g closed vertex paths per surface, along edges.
    for (int of_target = 0; of_target < 2; ++of_target) {
        size_t count = 0;
        REQUIRE(smap_map_loop_count(map.map, of_target, &count) == SMAP_OK);
        CHECK(count == 4);
        for (size_t i = 0; i < count; ++i) {
            size_t length = 0;
            REQUIRE(smap_map_loop_length(map.map, of_target, i, &length) == SMAP_OK);
            std::vector<int32_t> loop(length);
            REQUIRE(smap_map_copy_loop(map.map, of_target, i, loop.data(), loop.size()) == SMAP_OK);
            CHECK(length >= 4);
            CHECK(loop.front() == loop.back());
        }
        size_t length = 0;
        CHECK(smap_map_loop_length(map.map, of_target, count, &length) == SMAP_ERROR_INDEX_OUT_OF_RANGE);
    }
    size_t none = 0;
    CHECK(smap_map_loop_count(map.map, 2, &none) == SMAP_ERROR_INVALID_ARGUMENT);

    // Asking for the class it has: the same map, no twists.
    std::vector<int32_t> handles = smap::surfacemap::signed_handles_of(pairing);
    smap_map_options options;
    REQUIRE(smap_map_options_default(&options) == SMAP_OK);
    CHECK(options.handle_shift == -1);
    CHECK(options.pairing == nullptr);
    options.pairing = handles.data();
    options.pairing_count = handles.size();
    MapHandle again;
    REQUIRE(smap_map_create(coarse.mesh, fine.mesh, &options, nullptr, nullptr, &again.map) == SMAP_OK);
    REQUIRE(smap_map_report_json(again.map, &text) == SMAP_OK);
    const auto second = nlohmann::json::parse(text);
    CHECK(second.at("homotopy_class").at("origin") == "caller");
    CHECK(second.at("homotopy_class").at("pairing") == pairing);
    CHECK(second.at("homotopy_class").at("twists") == 0);

    // A pairing that names a handle twice is refused, naming it.
    const int32_t twice[2] = {1, 1};
    options.pairing = twice;
    MapHandle bad;
    CHECK(smap_map_create(coarse.mesh, fine.mesh, &options, nullptr, nullptr, &bad.map) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(std::string(smap_last_error()).find("target handle 1 is named twice") != std::string::npos);
    // smap 0.3's struct (before the pairing) is accepted; the pairing beyond it is not read.
    options.struct_size = offsetof(smap_map_options, pairing);
    MapHandle old;
    CHECK(smap_map_create(coarse.mesh, fine.mesh, &options, nullptr, nullptr, &old.map) == SMAP_OK);
}

TEST_CASE("c_abi_refined_image_of_a_coarse_sphere_is_the_next_subdivision_on_the_target") {
    MeshHandle coarse, fine;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ICOSPHERE, 1, 1.0, 0, 0, &coarse.mesh) == SMAP_OK);
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ICOSPHERE, 5, 1.0, 0, 0, &fine.mesh) == SMAP_OK);
    MapHandle map;
    REQUIRE(smap_map_create(coarse.mesh, fine.mesh, nullptr, nullptr, nullptr, &map.map) == SMAP_OK);
    MeshHandle refined;
    smap_refined_image_info info;
    REQUIRE(smap_map_refined_image(map.map, 0.007, 10, 3.0, &refined.mesh, &info) == SMAP_OK);
    CHECK(info.rounds == 1);
    CHECK(info.added_vertices == 120);
    CHECK(info.reached == 1);
    CHECK(info.final_deviation < 0.007);
    size_t vertices = 0;
    REQUIRE(smap_mesh_vertex_count(refined.mesh, &vertices) == SMAP_OK);
    CHECK(vertices == 162);
    MeshHandle none;
    CHECK(smap_map_refined_image(map.map, -1.0, 10, 1.0, &none.mesh, nullptr) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(none.mesh == nullptr);
    CHECK(smap_map_refined_image(map.map, 1e-3, 10, 1.0, nullptr, nullptr) == SMAP_ERROR_INVALID_ARGUMENT);
}

TEST_CASE("c_abi_map_round_trips_points_and_reports_quality") {
    MeshHandle sphere, ellipsoid;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ICOSPHERE, 3, 1.0, 0, 0, &sphere.mesh) == SMAP_OK);
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ELLIPSOID, 24, 1.4, 1.0, 0.8, &ellipsoid.mesh) == SMAP_OK);
    smap_map_options options;
    REQUIRE(smap_map_options_default(&options) == SMAP_OK);
    const int32_t landmarks[] = {extreme(sphere.mesh, 1, 0, 0),  extreme(ellipsoid.mesh, 1, 0, 0),
                                 extreme(sphere.mesh, -1, 0, 0), extreme(ellipsoid.mesh, -1, 0, 0),
                                 extreme(sphere.mesh, 0, 1, 0),  extreme(ellipsoid.mesh, 0, 1, 0)};
    options.landmarks = landmarks;
    options.landmark_count = 3;
    MapHandle map;
    REQUIRE(smap_map_create(sphere.mesh, ellipsoid.mesh, &options, nullptr, nullptr, &map.map) == SMAP_OK);

    size_t nv = 0, nt = 0, ntf = 0;
    REQUIRE(smap_map_source_vertex_count(map.map, &nv) == SMAP_OK);
    REQUIRE(smap_map_target_vertex_count(map.map, &nt) == SMAP_OK);
    REQUIRE(smap_map_target_triangle_count(map.map, &ntf) == SMAP_OK);
    std::vector<int32_t> faces(nv);
    std::vector<double> bary(3 * nv);
    CHECK(smap_map_copy_forward(map.map, faces.data(), nv - 1, bary.data(), bary.size()) == SMAP_ERROR_BUFFER_TOO_SMALL);
    REQUIRE(smap_map_copy_forward(map.map, faces.data(), nv, bary.data(), bary.size()) == SMAP_OK);
    for (size_t v = 0; v < nv; ++v) {
        CHECK(faces[v] >= 0);
        CHECK(size_t(faces[v]) < ntf);
    }

    // Each landmark lands on its target vertex exactly.
    std::vector<double> image(3 * nv), target_positions(3 * nt);
    REQUIRE(smap_map_copy_image_positions(map.map, image.data(), image.size()) == SMAP_OK);
    REQUIRE(smap_mesh_copy_positions(ellipsoid.mesh, target_positions.data(), target_positions.size()) == SMAP_OK);
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k)
            CHECK(std::abs(image[3 * size_t(landmarks[2 * i]) + size_t(k)] -
                           target_positions[3 * size_t(landmarks[2 * i + 1]) + size_t(k)]) < 1e-12);

    // f^-1(f(p)) = p for a point inside a source triangle.
    const int32_t t0[] = {7};
    const double b0[] = {0.2, 0.3, 0.5};
    int32_t t1[1], t2[1];
    double b1[3], b2[3];
    REQUIRE(smap_map_evaluate(map.map, t0, b0, 1, t1, b1) == SMAP_OK);
    REQUIRE(smap_map_evaluate_inverse(map.map, t1, b1, 1, t2, b2) == SMAP_OK);
    CHECK(t2[0] == 7);
    for (int k = 0; k < 3; ++k) CHECK(b2[k] == doctest::Approx(b0[k]).epsilon(1e-9));
    const double bad[] = {0.5, 0.6, -0.1};
    CHECK(smap_map_evaluate(map.map, t0, bad, 1, t1, b1) == SMAP_ERROR_INVALID_ARGUMENT);

    smap_map_quality_info q;
    REQUIRE(smap_map_quality(map.map, &q) == SMAP_OK);
    CHECK(q.flipped_triangles == 0);
    CHECK(q.bijective == 1);
    CHECK(q.mean_dilatation >= 1.0);
    std::vector<double> dilatation(ntf);
    REQUIRE(smap_map_triangle_dilatation(map.map, 1, dilatation.data(), dilatation.size()) == SMAP_OK);
    for (double d : dilatation) CHECK(d >= 1.0);

    const char* text = nullptr;
    REQUIRE(smap_map_report_json(map.map, &text) == SMAP_OK);
    const std::string report = text;
    CHECK(report.find("\"moebius-landmarks\"") != std::string::npos);
    CHECK(report.find("\"construction\": \"sphere\"") != std::string::npos);
    REQUIRE(smap_map_tables_json(map.map, &text) == SMAP_OK);
    const nlohmann::json tables = nlohmann::json::parse(text);
    CHECK(tables["forward"]["face"].size() == nv);
    size_t size = 0;

    // Inverse and composition: f^-1 o f sends each source vertex back onto itself.
    MapHandle inverse, round;
    REQUIRE(smap_map_invert(map.map, &inverse.map) == SMAP_OK);
    REQUIRE(smap_map_compose(map.map, inverse.map, &round.map) == SMAP_OK);
    std::vector<double> back(3 * nv), positions(3 * nv);
    REQUIRE(smap_map_copy_image_positions(round.map, back.data(), back.size()) == SMAP_OK);
    REQUIRE(smap_mesh_copy_positions(sphere.mesh, positions.data(), positions.size()) == SMAP_OK);
    double worst = 0.0;
    for (size_t i = 0; i < back.size(); ++i) worst = std::max(worst, std::abs(back[i] - positions[i]));
    CHECK(worst < 1e-9);
    MapHandle wrong;
    CHECK(smap_map_compose(map.map, map.map, &wrong.map) == SMAP_ERROR_SIZE_MISMATCH);
    CHECK(wrong.map == nullptr);

    // Labels and values through the map.
    std::vector<int32_t> labels(nv, 4), moved(nt);
    REQUIRE(smap_map_transfer_vertex_labels(map.map, labels.data(), nv, moved.data(), nt) == SMAP_OK);
    for (int32_t l : moved) CHECK(l == 4);
    std::vector<double> ones(nv, 1.0), moved_values(nt);
    REQUIRE(smap_map_transfer_vertex_values(map.map, ones.data(), nv, 1, moved_values.data(), nt) == SMAP_OK);
    for (double x : moved_values) CHECK(x == doctest::Approx(1.0));

    // Morph: t = 1 gives the image.
    std::vector<double> morph(3 * nv);
    REQUIRE(smap_map_morph_positions(map.map, 1.0, morph.data(), morph.size()) == SMAP_OK);
    CHECK(morph == image);
    REQUIRE(smap_map_morph_glb(map.map, nullptr, 0, &size) == SMAP_OK);
    std::vector<uint8_t> glb(size);
    REQUIRE(smap_map_morph_glb(map.map, glb.data(), glb.size(), &size) == SMAP_OK);
    CHECK(std::memcmp(glb.data(), "glTF", 4) == 0);

    // The icosphere has no texture coordinates: nothing to transfer.
    MeshHandle textured;
    CHECK(smap_map_transfer_texture(map.map, &textured.mesh) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(textured.mesh == nullptr);
    CHECK(std::string(smap_last_error()).find("texture coordinates") != std::string::npos);
}

TEST_CASE("c_abi_map_rejects_bad_handles_and_names_the_surface_of_the_wrong_topology") {
    MeshHandle sphere, torus;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ICOSPHERE, 2, 1.0, 0, 0, &sphere.mesh) == SMAP_OK);
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_TORUS, 16, 1.0, 0.4, 0, &torus.mesh) == SMAP_OK);
    MapHandle map;
    CHECK(smap_map_create(sphere.mesh, torus.mesh, nullptr, nullptr, nullptr, &map.map) == SMAP_ERROR_WRONG_TOPOLOGY);
    CHECK(std::string(smap_last_error()).find("target genus 1") != std::string::npos);
    MeshHandle disk;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_DISK, 8, 1.0, 0, 0, &disk.mesh) == SMAP_OK);
    CHECK(smap_map_create(sphere.mesh, disk.mesh, nullptr, nullptr, nullptr, &map.map) == SMAP_ERROR_WRONG_TOPOLOGY);
    CHECK(std::string(smap_last_error()).rfind("target: ", 0) == 0);
    CHECK(map.map == nullptr);
    CHECK(smap_map_create(nullptr, sphere.mesh, nullptr, nullptr, nullptr, &map.map) == SMAP_ERROR_INVALID_HANDLE);
    size_t count = 0;
    CHECK(smap_map_source_vertex_count(reinterpret_cast<smap_map*>(sphere.mesh), &count) == SMAP_ERROR_INVALID_HANDLE);
    smap_map_options options;
    smap_map_options_default(&options);
    options.sphere_method = 12345;
    CHECK(smap_map_create(sphere.mesh, sphere.mesh, &options, nullptr, nullptr, &map.map) ==
          SMAP_ERROR_INVALID_ARGUMENT);
    // A struct from another header (or not filled by the default call) is refused by its size: one
    // byte short of this header's is no release's (the release before the surgery points, 8 bytes
    // short on wasm32, is one).
    smap_map_options_default(&options);
    options.struct_size = sizeof(options) - 1;
    CHECK(smap_map_create(sphere.mesh, sphere.mesh, &options, nullptr, nullptr, &map.map) ==
          SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(std::string(smap_last_error()).find("smap_map_options.struct_size is") == 0);
    CHECK(map.map == nullptr);
    // Cancelling from the progress callback.
    auto cancel = [](void*, double) { return 1; };
    CHECK(smap_map_create(sphere.mesh, sphere.mesh, nullptr, cancel, nullptr, &map.map) == SMAP_ERROR_CANCELLED);
    smap_map_destroy(nullptr);
}

TEST_CASE("c_abi_map_by_feature_curves_of_a_sphere_onto_itself_is_the_identity_and_a_0_4_caller_is_unchanged") {
    // Parallels 4 and 8 of a 24-vertex UV sphere (polar angles pi / 3 and 2 pi / 3).
    MeshHandle sphere;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_UV_SPHERE, 24, 1.0, 0, 0, &sphere.mesh) == SMAP_OK);
    std::vector<int32_t> curves;
    for (int band : {4, 8})
        for (int k = 0; k < 24; ++k) curves.push_back(1 + (band - 1) * 24 + k);
    const size_t lengths[] = {24, 24};
    const int32_t pairing[] = {0, 1};
    smap_map_options options;
    REQUIRE(smap_map_options_default(&options) == SMAP_OK);
    options.source_curves = options.target_curves = curves.data();
    options.source_curve_lengths = options.target_curve_lengths = lengths;
    options.source_curve_count = options.target_curve_count = 2;
    options.curve_pairing = pairing;
    MapHandle map;
    REQUIRE(smap_map_create(sphere.mesh, sphere.mesh, &options, nullptr, nullptr, &map.map) == SMAP_OK);
    const char* report = nullptr;
    REQUIRE(smap_map_report_json(map.map, &report) == SMAP_OK);
    const nlohmann::json r = nlohmann::json::parse(report);
    CHECK(r["construction"] == "curves");
    CHECK(r["patches"].size() == 3);
    size_t n = 0;
    REQUIRE(smap_map_source_vertex_count(map.map, &n) == SMAP_OK);
    std::vector<double> positions(3 * n), images(3 * n);
    REQUIRE(smap_mesh_copy_positions(sphere.mesh, positions.data(), positions.size()) == SMAP_OK);
    REQUIRE(smap_map_copy_image_positions(map.map, images.data(), images.size()) == SMAP_OK);
    double worst = 0.0;
    for (size_t i = 0; i < positions.size(); ++i) worst = std::max(worst, std::abs(images[i] - positions[i]));
    CHECK(worst < 1e-9);
    smap_map_quality_info quality;
    REQUIRE(smap_map_quality(map.map, &quality) == SMAP_OK);
    CHECK(quality.bijective == 1);
    // The curves come back as the map's loops, closed.
    size_t loops = 0, length = 0;
    REQUIRE(smap_map_loop_count(map.map, 1, &loops) == SMAP_OK);
    CHECK(loops == 2);
    REQUIRE(smap_map_loop_length(map.map, 1, 1, &length) == SMAP_OK);
    CHECK(length == 25);

    // A curve of the target named twice in the pairing; curves on one surface only.
    const int32_t twice[] = {1, 1};
    options.curve_pairing = twice;
    MapHandle refused;
    CHECK(smap_map_create(sphere.mesh, sphere.mesh, &options, nullptr, nullptr, &refused.map) ==
          SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(std::string(smap_last_error()).find("not a permutation") != std::string::npos);
    CHECK(refused.map == nullptr);
    options.curve_pairing = nullptr;
    options.target_curve_count = 0;
    CHECK(smap_map_create(sphere.mesh, sphere.mesh, &options, nullptr, nullptr, &refused.map) ==
          SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(std::string(smap_last_error()).find("2 feature curves and the target 0") != std::string::npos);

    // A caller built against smap 0.4 passes the shorter struct: the curves are not read.
    smap_map_options old;
    std::memset(&old, 0x5a, sizeof old);  // what lies beyond the 0.4 fields must not matter
    REQUIRE(smap_map_options_default_sized(&old, offsetof(smap_map_options, source_curves)) == SMAP_OK);
    MapHandle plain;
    REQUIRE(smap_map_create(sphere.mesh, sphere.mesh, &old, nullptr, nullptr, &plain.map) == SMAP_OK);
    REQUIRE(smap_map_report_json(plain.map, &report) == SMAP_OK);
    CHECK(nlohmann::json::parse(report)["construction"] == "sphere");
    // And the structs of the headers before the pants relaxation and before the decompositions'
    // guides: each size is taken, and the fields it lacks keep their defaults.
    for (const size_t size :
         {offsetof(smap_map_options, pants_relaxation_iterations), offsetof(smap_map_options, source_decomposition)}) {
        std::memset(&old, 0x5a, sizeof old);
        REQUIRE(smap_map_options_default_sized(&old, size) == SMAP_OK);
        MapHandle sized;
        CHECK(smap_map_create(sphere.mesh, sphere.mesh, &old, nullptr, nullptr, &sized.map) == SMAP_OK);
    }
}

TEST_CASE("c_abi_map_by_polyline_curves_lays_them_into_the_surfaces_and_names_a_missing_parameter") {
    // The circle halfway between parallels 4 and 5 of the 24-vertex UV sphere: the midpoints of
    // the edges between them (vertical ones and the quads' diagonals), and parallel 8 as vertices.
    MeshHandle sphere;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_UV_SPHERE, 24, 1.0, 0, 0, &sphere.mesh) == SMAP_OK);
    const auto ring = [](int band, int k) { return int32_t(1 + (band - 1) * 24 + k % 24); };
    std::vector<int32_t> from, to;
    std::vector<double> t;
    for (int k = 0; k < 24; ++k) {
        from.insert(from.end(), {ring(4, k), ring(4, k + 1)});
        to.insert(to.end(), {ring(5, k), ring(5, k)});
        t.insert(t.end(), {0.5, 0.5});
    }
    for (int k = 0; k < 24; ++k) {
        from.push_back(ring(8, k));
        to.push_back(-1);
        t.push_back(0.0);
    }
    const size_t lengths[] = {48, 24};
    const int32_t pairing[] = {0, 1};
    smap_map_options options;
    REQUIRE(smap_map_options_default(&options) == SMAP_OK);
    options.source_curves = options.target_curves = from.data();
    options.source_curve_edge_ends = options.target_curve_edge_ends = to.data();
    options.source_curve_edge_t = options.target_curve_edge_t = t.data();
    options.source_curve_lengths = options.target_curve_lengths = lengths;
    options.source_curve_count = options.target_curve_count = 2;
    options.curve_pairing = pairing;
    MapHandle map;
    REQUIRE(smap_map_create(sphere.mesh, sphere.mesh, &options, nullptr, nullptr, &map.map) == SMAP_OK);
    const char* report = nullptr;
    REQUIRE(smap_map_report_json(map.map, &report) == SMAP_OK);
    const nlohmann::json r = nlohmann::json::parse(report);
    CHECK(r["polyline_vertices"]["source"] == 48);
    size_t n = 0, given = 0;
    REQUIRE(smap_map_source_vertex_count(map.map, &n) == SMAP_OK);
    REQUIRE(smap_mesh_vertex_count(sphere.mesh, &given) == SMAP_OK);
    CHECK(n == given + 48);
    smap_map_quality_info quality;
    REQUIRE(smap_map_quality(map.map, &quality) == SMAP_OK);
    CHECK(quality.bijective == 1);
    CHECK(quality.max_dilatation < 1.0 + 1e-6);

    options.source_curve_edge_t = nullptr;
    MapHandle refused;
    CHECK(smap_map_create(sphere.mesh, sphere.mesh, &options, nullptr, nullptr, &refused.map) ==
          SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(std::string(smap_last_error()).find("options.source_curve_edge_t is NULL but point 0") != std::string::npos);
    CHECK(refused.map == nullptr);
}

}  // TEST_SUITE
