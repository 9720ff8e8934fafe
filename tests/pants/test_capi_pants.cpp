// The C ABI of pants decompositions (include/smap.h, "Pants decompositions").
#include <smap.h>

#include <doctest.h>

#include "capi/capi_handles.h"
#include "io/io.h"
#include "test_support.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

TEST_SUITE("pants") {
    TEST_CASE("c_abi_decomposition_of_a_sphere_at_five_markers_and_its_refusals") {
        smap::test::MeshHandle m;
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ICOSPHERE, 3, 1.0, 0.0, 0.0, &m.mesh) == SMAP_OK);
        const int32_t markers[5] = {0, 1, 2, 3, 4};
        smap_decomposition_options o;
        REQUIRE(smap_decomposition_options_default(&o) == SMAP_OK);
        CHECK(o.markers == nullptr);
        o.markers = markers;
        o.marker_count = 5;
        smap_decomposition* d = nullptr;
        REQUIRE(smap_decomposition_create(m.mesh, &o, nullptr, nullptr, &d) == SMAP_OK);
        size_t pants = 0, cycles = 0;
        CHECK(smap_decomposition_pants_count(d, &pants) == SMAP_OK);
        CHECK(smap_decomposition_cycle_count(d, &cycles) == SMAP_OK);
        CHECK(pants == 3);
        CHECK(cycles == 7);
        smap_cycle_info info;
        REQUIRE(smap_decomposition_cycle_info(d, 6, &info) == SMAP_OK);
        CHECK(info.kind == SMAP_CYCLE_CUT);
        CHECK(info.left == 1);  // cut 1 cut off pants 1
        std::vector<int32_t> cycle(info.vertex_count);
        CHECK(smap_decomposition_copy_cycle(d, 6, cycle.data(), cycle.size() - 1) == SMAP_ERROR_BUFFER_TOO_SMALL);
        REQUIRE(smap_decomposition_copy_cycle(d, 6, cycle.data(), cycle.size()) == SMAP_OK);
        CHECK(std::set<int32_t>(cycle.begin(), cycle.end()).size() == cycle.size());
        int32_t three[3];
        REQUIRE(smap_decomposition_pants_cycles(d, 1, three) == SMAP_OK);
        CHECK(three[2] == 6);
        CHECK(smap_decomposition_pants_cycles(d, 3, three) == SMAP_ERROR_INDEX_OUT_OF_RANGE);
        CHECK(std::string(smap_last_error()).find("pants 3 is out of range (3)") != std::string::npos);
        smap_mesh* surface = nullptr;
        REQUIRE(smap_decomposition_mesh(d, &surface) == SMAP_OK);
        size_t faces = 0;
        REQUIRE(smap_mesh_triangle_count(surface, &faces) == SMAP_OK);
        std::vector<int32_t> labels(faces);
        REQUIRE(smap_decomposition_copy_face_pants(d, labels.data(), labels.size()) == SMAP_OK);
        int caps = 0;
        for (const int32_t l : labels) caps += l < 0;
        CHECK(caps > 0);
        smap_mesh_destroy(surface);
        const char* json = nullptr;
        REQUIRE(smap_decomposition_report_json(d, &json) == SMAP_OK);
        CHECK(std::string(json).find("\"pants_count\": 3") != std::string::npos);
        smap_decomposition_destroy(d);
        // A destroyed handle, a handle of another kind, and NULL are refused.
        CHECK(smap_decomposition_pants_count(d, &pants) == SMAP_ERROR_INVALID_HANDLE);
        CHECK(smap_decomposition_pants_count(reinterpret_cast<smap_decomposition*>(m.mesh), &pants) ==
              SMAP_ERROR_INVALID_HANDLE);
        CHECK(std::string(smap_last_error()).find("is a smap_mesh, not a smap_decomposition") != std::string::npos);
        CHECK(smap_decomposition_pants_count(nullptr, &pants) == SMAP_ERROR_INVALID_HANDLE);
        smap_decomposition_destroy(nullptr);

        o.marker_count = 2;
        d = nullptr;
        CHECK(smap_decomposition_create(m.mesh, &o, nullptr, nullptr, &d) == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(d == nullptr);
        CHECK(std::string(smap_last_error()).find("give 1 more marker") != std::string::npos);
        o.markers = nullptr;
        CHECK(smap_decomposition_create(m.mesh, &o, nullptr, nullptr, &d) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(std::string(smap_last_error()).find("options.markers is NULL") != std::string::npos);
        const int32_t order[5] = {0, 1, 2, 3, 3};
        o.markers = markers;
        o.marker_count = 5;
        o.order = order;
        o.order_count = 5;
        CHECK(smap_decomposition_create(m.mesh, &o, nullptr, nullptr, &d) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(std::string(smap_last_error()).find("lists marker 3 (vertex 3) twice") != std::string::npos);
        CHECK(smap_decomposition_create(m.mesh, &o, nullptr, nullptr, nullptr) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(smap_decomposition_cycle_info(d, 0, nullptr) == SMAP_ERROR_INVALID_HANDLE);
    }

    TEST_CASE("c_abi_decomposition_of_a_closed_genus_2_surface_has_one_waist_and_two_handle_pants") {
        smap::test::MeshHandle m;
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_GENUS_G, 24, 2.0, 0.0, 0.0, &m.mesh) == SMAP_OK);
        smap_decomposition_options o;
        REQUIRE(smap_decomposition_options_default(&o) == SMAP_OK);
        smap_decomposition* d = nullptr;
        REQUIRE(smap_decomposition_create(m.mesh, &o, nullptr, nullptr, &d) == SMAP_OK);
        size_t pants = 0, cycles = 0;
        CHECK(smap_decomposition_pants_count(d, &pants) == SMAP_OK);
        CHECK(smap_decomposition_cycle_count(d, &cycles) == SMAP_OK);
        CHECK(pants == 2);   // 2G - 2
        CHECK(cycles == 3);  // 3G - 3: the waist and the two handle cycles
        smap_cycle_info info;
        REQUIRE(smap_decomposition_cycle_info(d, 0, &info) == SMAP_OK);
        CHECK(info.kind == SMAP_CYCLE_WAIST);
        CHECK(info.left == 0);
        CHECK(info.right == 1);
        for (size_t k = 1; k < 3; ++k) {
            REQUIRE(smap_decomposition_cycle_info(d, k, &info) == SMAP_OK);
            CHECK(info.kind == SMAP_CYCLE_HANDLE);
            CHECK(info.left == int32_t(k - 1));
            CHECK(info.right == info.left);
            int32_t three[3];
            REQUIRE(smap_decomposition_pants_cycles(d, k - 1, three) == SMAP_OK);
            CHECK(three[0] == 0);
            CHECK(three[1] == int32_t(k));
            CHECK(three[2] == int32_t(k));
        }
        smap_decomposition_destroy(d);
        // The handle order, a field the first pants header lacked: filled by the sized default.
        smap_decomposition_options sized;
        REQUIRE(smap_decomposition_options_default_sized(&sized, sizeof sized) == SMAP_OK);
        const int32_t swapped[2] = {1, 0}, twice[2] = {0, 0};
        sized.handle_order = swapped;
        sized.handle_order_count = 2;
        d = nullptr;
        REQUIRE(smap_decomposition_create(m.mesh, &sized, nullptr, nullptr, &d) == SMAP_OK);
        CHECK(smap_decomposition_pants_count(d, &pants) == SMAP_OK);
        CHECK(pants == 2);
        smap_decomposition_destroy(d);
        sized.handle_order = twice;
        d = nullptr;
        CHECK(smap_decomposition_create(m.mesh, &sized, nullptr, nullptr, &d) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(std::string(smap_last_error()).find("handle order must list each of the 2 handles once") !=
              std::string::npos);

        // The pants map of the surface onto itself is the identity, certified.
        smap_map_options mo;
        REQUIRE(smap_map_options_default(&mo) == SMAP_OK);
        mo.method = SMAP_MAP_PANTS;
        smap::test::MapHandle self;
        REQUIRE(smap_map_create(m.mesh, m.mesh, &mo, nullptr, nullptr, &self.map) == SMAP_OK);
        smap_map_quality_info q;
        REQUIRE(smap_map_quality(self.map, &q) == SMAP_OK);
        CHECK(q.bijective == 1);
        CHECK(q.flipped_triangles == 0);
        size_t n = 0;
        REQUIRE(smap_map_source_vertex_count(self.map, &n) == SMAP_OK);
        std::vector<double> images(3 * n);
        REQUIRE(smap_map_copy_image_positions(self.map, images.data(), images.size()) == SMAP_OK);
        smap_mesh* source = nullptr;
        REQUIRE(smap_map_source(self.map, &source) == SMAP_OK);
        std::vector<double> positions(3 * n);
        REQUIRE(smap_mesh_copy_positions(source, positions.data(), positions.size()) == SMAP_OK);
        smap_mesh_destroy(source);
        double worst = 0.0;
        for (size_t i = 0; i < images.size(); ++i) worst = std::max(worst, std::abs(images[i] - positions[i]));
        CHECK(worst < 1e-9);
    }

    TEST_CASE("c_abi_pants_map_through_smap_map_create_sends_the_landmarks_onto_their_partners") {
        smap::test::MeshHandle a, b;
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ICOSPHERE, 3, 1.0, 0.0, 0.0, &a.mesh) == SMAP_OK);
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ICOSPHERE, 4, 1.0, 0.0, 0.0, &b.mesh) == SMAP_OK);
        // Three markers at directions special to neither mesh (the icosahedron's own vertices tie
        // many shortest paths, which native and wasm rounding break differently), the vertex
        // furthest along each on both spheres: one pants, two hexagons a side.
        const double directions[3][3] = {{0.3, 0.2, 1.0}, {-0.9, 0.3, -0.2}, {0.6, -0.8, 0.1}};
        int32_t landmarks[6];
        for (int side = 0; side < 2; ++side) {
            smap_mesh* mesh = side == 0 ? a.mesh : b.mesh;
            size_t count = 0;
            REQUIRE(smap_mesh_vertex_count(mesh, &count) == SMAP_OK);
            std::vector<double> p(3 * count);
            REQUIRE(smap_mesh_copy_positions(mesh, p.data(), p.size()) == SMAP_OK);
            for (int i = 0; i < 3; ++i) {
                const double* d = directions[i];
                const auto along = [&](size_t v) {
                    return p[3 * v] * d[0] + p[3 * v + 1] * d[1] + p[3 * v + 2] * d[2];
                };
                size_t best = 0;
                for (size_t v = 1; v < count; ++v)
                    if (along(v) > along(best)) best = v;
                landmarks[2 * i + side] = int32_t(best);
            }
        }
        smap_map_options o;
        REQUIRE(smap_map_options_default(&o) == SMAP_OK);
        o.method = SMAP_MAP_PANTS;
        o.landmarks = landmarks;
        o.landmark_count = 3;
        smap::test::MapHandle map;
        REQUIRE(smap_map_create(a.mesh, b.mesh, &o, nullptr, nullptr, &map.map) == SMAP_OK);
        smap_map_quality_info q;
        REQUIRE(smap_map_quality(map.map, &q) == SMAP_OK);
        CHECK(q.bijective == 1);
        CHECK(q.flipped_triangles == 0);
        size_t n = 0;
        REQUIRE(smap_map_source_vertex_count(map.map, &n) == SMAP_OK);
        std::vector<double> images(3 * n);
        REQUIRE(smap_map_copy_image_positions(map.map, images.data(), images.size()) == SMAP_OK);
        smap_mesh* target = nullptr;
        REQUIRE(smap_map_target(map.map, &target) == SMAP_OK);
        size_t tn = 0;
        REQUIRE(smap_mesh_vertex_count(target, &tn) == SMAP_OK);
        std::vector<double> positions(3 * tn);
        REQUIRE(smap_mesh_copy_positions(target, positions.data(), positions.size()) == SMAP_OK);
        smap_mesh_destroy(target);
        for (int i = 0; i < 3; ++i)
            for (int k = 0; k < 3; ++k)
                CHECK(std::abs(images[size_t(3 * landmarks[2 * i] + k)] -
                               positions[size_t(3 * landmarks[2 * i + 1] + k)]) < 1e-12);
        o.landmark_count = 2;
        smap_map* refused = nullptr;
        CHECK(smap_map_create(a.mesh, b.mesh, &o, nullptr, nullptr, &refused) == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(std::string(smap_last_error()).find("the source: pants decomposition") != std::string::npos);
    }

    TEST_CASE("c_abi_surgery_pair_maps_the_bundled_c_onto_the_torus_without_the_pairs_one_rings") {
        // data/: the checker "C" (genus 0) and the squashed torus, one marker pair and one surgery pair.
        smap::test::MeshHandle c_shape, torus;
        REQUIRE(smap_mesh_load(smap::test::source_path("data/checker_c.glb").c_str(), nullptr, &c_shape.mesh) ==
                SMAP_OK);
        REQUIRE(smap_mesh_load(smap::test::source_path("data/squashed_torus.glb").c_str(), nullptr, &torus.mesh) ==
                SMAP_OK);
        const auto pairs_in = [](const char* name) {
            const std::vector<uint8_t> bytes = smap::io::read_file(smap::test::source_path(name));
            std::vector<int32_t> flat;
            for (const auto& pair : nlohmann::json::parse(bytes.begin(), bytes.end()))
                for (const auto& v : pair) flat.push_back(v.get<int32_t>());
            return flat;
        };
        const std::vector<int32_t> landmarks = pairs_in("data/checker_c_to_squashed_torus.landmarks.json");
        const std::vector<int32_t> surgery = pairs_in("data/checker_c.surgery.json");
        REQUIRE(surgery.size() == 2);
        smap_map_options o;
        REQUIRE(smap_map_options_default(&o) == SMAP_OK);
        CHECK(o.surgery == nullptr);
        CHECK(o.surgery_count == 0);
        o.landmarks = landmarks.data();
        o.landmark_count = landmarks.size() / 2;
        o.surgery = surgery.data();
        o.surgery_count = 1;
        smap::test::MapHandle map;
        REQUIRE(smap_map_create(c_shape.mesh, torus.mesh, &o, nullptr, nullptr, &map.map) == SMAP_OK);
        smap_map_quality_info q;
        REQUIRE(smap_map_quality(map.map, &q) == SMAP_OK);
        CHECK(q.bijective == 1);
        CHECK(q.flipped_triangles == 0);
        size_t given = 0, opened = 0;
        REQUIRE(smap_mesh_vertex_count(c_shape.mesh, &given) == SMAP_OK);
        REQUIRE(smap_map_source_vertex_count(map.map, &opened) == SMAP_OK);
        REQUIRE(opened > 0);
        const char* report = nullptr;
        REQUIRE(smap_map_report_json(map.map, &report) == SMAP_OK);
        const nlohmann::json r = nlohmann::json::parse(report);
        CHECK(r["construction"] == "pants");
        CHECK(r["surgery"]["pairs"][0]["source_vertices"] == nlohmann::json::array({surgery[0], surgery[1]}));
        // The two apexes are gone; the rest of the source (with any vertices the cycles needed) stays.
        CHECK(r["surgery"]["source_vertices_removed"] == 2);
        CHECK(opened + 2 >= given);
        // The relaxation is on by default and reports D' before and after; -1 turns it off, and
        // below that is refused by name.
        CHECK(o.pants_relaxation_iterations == 0);
        CHECK(r["relaxation"]["mean_dilatation_after"].get<double>() <
              r["relaxation"]["mean_dilatation_before"].get<double>());
        o.pants_relaxation_iterations = -1;
        smap::test::MapHandle composed;
        REQUIRE(smap_map_create(c_shape.mesh, torus.mesh, &o, nullptr, nullptr, &composed.map) == SMAP_OK);
        REQUIRE(smap_map_report_json(composed.map, &report) == SMAP_OK);
        CHECK(nlohmann::json::parse(report)["relaxation"].count("hexagons") == 0);
        smap_map_quality_info composed_quality;
        REQUIRE(smap_map_quality(composed.map, &composed_quality) == SMAP_OK);
        CHECK(composed_quality.bijective == 1);
        CHECK(q.mean_dilatation < composed_quality.mean_dilatation);
        o.pants_relaxation_iterations = -2;
        smap_map* bad = nullptr;
        CHECK(smap_map_create(c_shape.mesh, torus.mesh, &o, nullptr, nullptr, &bad) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(std::string(smap_last_error()).find("options.pants_relaxation_iterations") != std::string::npos);
        CHECK(bad == nullptr);
        o.pants_relaxation_iterations = 0;
        // Per face its pants: the C and the torus are one pants each (the C's pair is its two
        // holes, the torus's marker its one cap), the C's holes' faces gone from its source.
        for (int32_t side = 0; side < 2; ++side) {
            size_t triangles = 0;
            REQUIRE((side ? smap_map_target_triangle_count : smap_map_source_triangle_count)(map.map, &triangles) ==
                    SMAP_OK);
            std::vector<int32_t> labels(triangles, 7);
            REQUIRE(smap_map_copy_face_pants(map.map, side, labels.data(), labels.size()) == SMAP_OK);
            CHECK(std::count(labels.begin(), labels.end(), 0) > int(triangles) / 2);
            CHECK(std::count(labels.begin(), labels.end(), 0) + std::count(labels.begin(), labels.end(), -1) ==
                  int(triangles));
            CHECK(smap_map_copy_face_pants(map.map, side, labels.data(), labels.size() - 1) ==
                  SMAP_ERROR_BUFFER_TOO_SMALL);
        }
        smap::test::MapHandle inverse;
        REQUIRE(smap_map_invert(map.map, &inverse.map) == SMAP_OK);
        int32_t label = 0;
        CHECK(smap_map_copy_face_pants(inverse.map, 0, &label, 1) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(std::string(smap_last_error()).find("not made by pants") != std::string::npos);
        // Without the pair the genera differ; with it, a genus-1 source is refused by name.
        o.surgery_count = 0;
        smap_map* refused = nullptr;
        CHECK(smap_map_create(c_shape.mesh, torus.mesh, &o, nullptr, nullptr, &refused) != SMAP_OK);
        o.surgery_count = 1;
        CHECK(smap_map_create(torus.mesh, torus.mesh, &o, nullptr, nullptr, &refused) == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(std::string(smap_last_error()).find("the source must have genus 0") != std::string::npos);
        CHECK(refused == nullptr);
    }

    TEST_CASE("c_abi_guides_steer_a_cut_onto_their_sketch_and_a_bad_guide_is_refused") {
        smap::test::MeshHandle sphere;
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_UV_SPHERE, 32, 1.0, 0.0, 0.0, &sphere.mesh) == SMAP_OK);
        size_t n = 0;
        REQUIRE(smap_mesh_vertex_count(sphere.mesh, &n) == SMAP_OK);
        std::vector<double> p(3 * n);
        REQUIRE(smap_mesh_copy_positions(sphere.mesh, p.data(), p.size()) == SMAP_OK);
        const int32_t markers[4] = {65, 81, 385, 401};
        std::vector<double> sketch(p.begin() + 3 * 225, p.begin() + 3 * 241);  // half the equator's ring
        const int32_t cycles[1] = {4};
        const size_t counts[1] = {16};
        smap_decomposition_options o;
        REQUIRE(smap_decomposition_options_default(&o) == SMAP_OK);
        CHECK(o.guide_count == 0);
        o.markers = markers;
        o.marker_count = 4;
        o.guide_cycles = cycles;
        o.guide_point_counts = counts;
        o.guide_points = sketch.data();
        o.guide_count = 1;
        smap_decomposition* d = nullptr;
        REQUIRE(smap_decomposition_create(sphere.mesh, &o, nullptr, nullptr, &d) == SMAP_OK);
        smap_cycle_info info;
        REQUIRE(smap_decomposition_cycle_info(d, 4, &info) == SMAP_OK);
        CHECK(info.kind == SMAP_CYCLE_CUT);
        std::vector<int32_t> cut(info.vertex_count);
        REQUIRE(smap_decomposition_copy_cycle(d, 4, cut.data(), cut.size()) == SMAP_OK);
        for (const int32_t v : cut) CHECK(((v >= 225 && v <= 256) || v >= int32_t(n)));
        smap_decomposition_destroy(d);
        const int32_t punch[1] = {1};
        o.guide_cycles = punch;
        smap_decomposition* refused = nullptr;
        CHECK(smap_decomposition_create(sphere.mesh, &o, nullptr, nullptr, &refused) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(std::string(smap_last_error()).find("guide 0 steers cycle 1") != std::string::npos);
        CHECK(refused == nullptr);
        o.guide_points = nullptr;
        CHECK(smap_decomposition_create(sphere.mesh, &o, nullptr, nullptr, &refused) == SMAP_ERROR_INVALID_ARGUMENT);
    }

    TEST_CASE("c_abi_the_pants_map_takes_guides_for_both_decompositions_and_refuses_their_markers") {
        // Two UV spheres of different resolutions, two markers near each pole: the equator,
        // sketched on both, draws the cut onto it on both (the map's loops are its cycles).
        smap::test::MeshHandle a, b;
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_UV_SPHERE, 32, 1.0, 0.0, 0.0, &a.mesh) == SMAP_OK);
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_UV_SPHERE, 48, 1.0, 0.0, 0.0, &b.mesh) == SMAP_OK);
        const auto positions = [](const smap_mesh* mesh) {
            size_t n = 0;
            REQUIRE(smap_mesh_vertex_count(mesh, &n) == SMAP_OK);
            std::vector<double> p(3 * n);
            REQUIRE(smap_mesh_copy_positions(mesh, p.data(), p.size()) == SMAP_OK);
            return p;
        };
        const std::vector<double> pa = positions(a.mesh), pb = positions(b.mesh);
        const auto nearest = [](const std::vector<double>& p, double x, double y, double z) {
            int32_t best = 0;
            double d = 1e300;
            for (size_t v = 0; 3 * v < p.size(); ++v) {
                const double e =
                    std::pow(p[3 * v] - x, 2) + std::pow(p[3 * v + 1] - y, 2) + std::pow(p[3 * v + 2] - z, 2);
                if (e < d) {
                    d = e;
                    best = int32_t(v);
                }
            }
            return best;
        };
        std::vector<int32_t> landmarks;
        for (const double sx : {0.4, -0.4})
            for (const double sz : {0.9, -0.9}) {
                const double r = std::sqrt(sx * sx + sz * sz);
                landmarks.push_back(nearest(pa, sx / r, 0.0, sz / r));
                landmarks.push_back(nearest(pb, sx / r, 0.0, sz / r));
            }
        // The queue joins markers 0 and 1 first: the two north ones.
        std::swap(landmarks[2], landmarks[4]);
        std::swap(landmarks[3], landmarks[5]);
        std::vector<double> equator;
        for (int k = 0; k < 32; ++k) {
            equator.push_back(std::cos(3.141592653589793 * k / 16.0));
            equator.push_back(std::sin(3.141592653589793 * k / 16.0));
            equator.push_back(0.0);
        }
        const int32_t cycles[1] = {4};
        const size_t counts[1] = {32};
        smap_decomposition_options guide;
        REQUIRE(smap_decomposition_options_default(&guide) == SMAP_OK);
        guide.guide_cycles = cycles;
        guide.guide_point_counts = counts;
        guide.guide_points = equator.data();
        guide.guide_count = 1;
        smap_map_options o;
        REQUIRE(smap_map_options_default(&o) == SMAP_OK);
        CHECK(o.source_decomposition == nullptr);
        o.method = SMAP_MAP_PANTS;
        o.landmarks = landmarks.data();
        o.landmark_count = 4;
        o.source_decomposition = &guide;
        o.target_decomposition = &guide;
        smap::test::MapHandle map;
        REQUIRE(smap_map_create(a.mesh, b.mesh, &o, nullptr, nullptr, &map.map) == SMAP_OK);
        smap_map_quality_info q;
        REQUIRE(smap_map_quality(map.map, &q) == SMAP_OK);
        CHECK(q.bijective == 1);
        for (int32_t side = 0; side < 2; ++side) {
            size_t length = 0;
            REQUIRE(smap_map_loop_length(map.map, side, 4, &length) == SMAP_OK);
            std::vector<int32_t> cut(length);
            REQUIRE(smap_map_copy_loop(map.map, side, 4, cut.data(), cut.size()) == SMAP_OK);
            const std::vector<double> p = positions(side ? b.mesh : a.mesh);
            double worst = 0.0;
            for (const int32_t v : cut)
                if (3 * size_t(v) < p.size()) worst = std::max(worst, std::abs(p[3 * size_t(v) + 2]));
            CHECK(worst < 0.05);
        }
        const int32_t marker[1] = {0};
        guide.markers = marker;
        guide.marker_count = 1;
        smap_map* refused = nullptr;
        CHECK(smap_map_create(a.mesh, b.mesh, &o, nullptr, nullptr, &refused) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(std::string(smap_last_error()).find("options.source_decomposition sets markers") != std::string::npos);
        CHECK(refused == nullptr);
    }
}
