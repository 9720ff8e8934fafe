// The mesh section of the C ABI, called exactly as a C program would: every entry point
// refuses NULL, destroyed, wrong-kind and forged handles, NULL out-pointers and short buffers
// with the documented status, leaves everything the caller owns untouched on failure, and
// names the offending element in smap_last_error.
#include <doctest.h>

#include "test_support.h"

#include "capi/capi_internal.h"
#include "io/image.h"

#include <smap.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#ifndef __EMSCRIPTEN__
#include <thread>
#endif

namespace {

struct Arrays {
    std::vector<double> positions;
    std::vector<int32_t> triangles;
    size_t vertex_count() const { return positions.size() / 3; }
    size_t triangle_count() const { return triangles.size() / 3; }
};

// Closed, consistently oriented (outward) tetrahedron: V 4, E 6, F 4.
Arrays tetrahedron() {
    return {{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3}};
}

// Unit square of two triangles in z = 0: V 4, E 5, F 2, one boundary loop.
Arrays square() { return {{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, {0, 1, 2, 0, 2, 3}}; }

// Moebius strip of n quads: top and bottom rows swap at the seam, so no orientation of the
// faces is consistent.
Arrays moebius_strip(int n) {
    Arrays a;
    const double pi = 3.14159265358979323846;
    for (int i = 0; i < n; ++i) {
        const double t = 2.0 * pi * i / n;
        const double cx = 2.0 * std::cos(t), cy = 2.0 * std::sin(t);
        const double rx = std::cos(t / 2) * std::cos(t), ry = std::cos(t / 2) * std::sin(t), rz = std::sin(t / 2);
        const double w = 0.5;
        a.positions.insert(a.positions.end(), {cx + w * rx, cy + w * ry, w * rz});  // top i = 2i
        a.positions.insert(a.positions.end(), {cx - w * rx, cy - w * ry, -w * rz}); // bottom i = 2i+1
    }
    for (int i = 0; i < n; ++i) {
        const int t0 = 2 * i, b0 = 2 * i + 1;
        const bool seam = i == n - 1;
        const int t1 = seam ? 1 : 2 * (i + 1), b1 = seam ? 0 : 2 * (i + 1) + 1;
        a.triangles.insert(a.triangles.end(), {t0, b0, b1, t0, b1, t1});
    }
    return a;
}

smap_mesh* create_ok(const Arrays& a, const smap_mesh_options* options = nullptr) {
    smap_mesh* mesh = nullptr;
    const smap_status s =
        smap_mesh_create(a.positions.data(), a.vertex_count(), a.triangles.data(), a.triangle_count(), options, &mesh);
    INFO("smap_last_error: " << smap_last_error());
    REQUIRE(s == SMAP_OK);
    REQUIRE(mesh != nullptr);
    return mesh;
}

// A handle value no registry will hand out in this test run; the out-pointer sentinel.
smap_mesh* const kSentinel = reinterpret_cast<smap_mesh*>(uintptr_t(0x5eed));

bool contains(const std::string& text, const std::string& fragment) { return text.find(fragment) != std::string::npos; }

// smap_mesh_create must reject `a` with `expected`, name every fragment in its message, and
// leave the arrays and the out-pointer as they were.
void check_rejected(const Arrays& a, smap_status expected, const std::vector<std::string>& fragments,
                    const smap_mesh_options* options = nullptr) {
    const Arrays copy = a;
    smap_mesh* out = kSentinel;
    const smap_status s = smap_mesh_create(a.positions.empty() ? nullptr : a.positions.data(), a.vertex_count(),
                                           a.triangles.empty() ? nullptr : a.triangles.data(), a.triangle_count(),
                                           options, &out);
    const std::string message = smap_last_error();
    INFO("message: " << message);
    CHECK(s == expected);
    for (const auto& f : fragments) CHECK_MESSAGE(contains(message, f), "missing '" << f << "'");
    CHECK(out == kSentinel);
    // Bitwise, so that NaN coordinates compare equal to themselves.
    REQUIRE(copy.positions.size() == a.positions.size());
    if (!a.positions.empty())
        CHECK(std::memcmp(copy.positions.data(), a.positions.data(), a.positions.size() * sizeof(double)) == 0);
    CHECK(copy.triangles == a.triangles);
}

std::vector<double> positions_of(const smap_mesh* mesh) {
    size_t n = 0;
    REQUIRE(smap_mesh_vertex_count(mesh, &n) == SMAP_OK);
    std::vector<double> p(3 * n);
    REQUIRE(smap_mesh_copy_positions(mesh, p.data(), p.size()) == SMAP_OK);
    return p;
}

std::vector<int32_t> triangles_of(const smap_mesh* mesh) {
    size_t n = 0;
    REQUIRE(smap_mesh_triangle_count(mesh, &n) == SMAP_OK);
    std::vector<int32_t> t(3 * n);
    REQUIRE(smap_mesh_copy_triangles(mesh, t.data(), t.size()) == SMAP_OK);
    return t;
}

std::string repair_report_of(const smap_mesh* mesh) {
    const char* text = nullptr;
    REQUIRE(smap_mesh_repair_report(mesh, &text) == SMAP_OK);
    REQUIRE(text != nullptr);
    return text;
}

std::vector<uint8_t> small_png() {
    std::vector<uint8_t> pixels(4 * 3 * 4);
    for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = uint8_t(17 * i);
    return smap::io::encode_png(4, 3, 4, pixels.data());
}

// Every mesh-taking entry point, called with valid other arguments.
struct HandleCall {
    const char* name;
    std::function<smap_status(smap_mesh*)> call;
};

std::vector<HandleCall> handle_calls() {
    static double positions[12];
    static int32_t triangles[12];
    static float uvs[24];
    static uint8_t bytes[4096];
    static size_t count;
    static int flag;
    static int32_t wrap;
    static const char* text;
    static smap_topology_info info;
    static smap_mesh* out;
    const std::string path = smap::test::scratch_path("capi_handle_call.obj");
    return {
        {"clone", [](smap_mesh* m) { return smap_mesh_clone(m, &out); }},
        {"save", [path](smap_mesh* m) { return smap_mesh_save(m, path.c_str()); }},
        {"save_memory", [](smap_mesh* m) { return smap_mesh_save_memory(m, "obj", nullptr, 0, &count); }},
        {"repair_report", [](smap_mesh* m) { return smap_mesh_repair_report(m, &text); }},
        {"vertex_count", [](smap_mesh* m) { return smap_mesh_vertex_count(m, &count); }},
        {"triangle_count", [](smap_mesh* m) { return smap_mesh_triangle_count(m, &count); }},
        {"edge_count", [](smap_mesh* m) { return smap_mesh_edge_count(m, &count); }},
        {"copy_positions", [](smap_mesh* m) { return smap_mesh_copy_positions(m, positions, 12); }},
        {"copy_triangles", [](smap_mesh* m) { return smap_mesh_copy_triangles(m, triangles, 12); }},
        {"set_positions", [](smap_mesh* m) { return smap_mesh_set_positions(m, positions, 12); }},
        {"topology", [](smap_mesh* m) { return smap_mesh_topology(m, &info); }},
        {"has_uvs", [](smap_mesh* m) { return smap_mesh_has_uvs(m, &flag); }},
        {"copy_uvs", [](smap_mesh* m) { return smap_mesh_copy_uvs(m, uvs, 24); }},
        {"set_uvs", [](smap_mesh* m) { return smap_mesh_set_uvs(m, uvs, 24); }},
        {"texture_size", [](smap_mesh* m) { return smap_mesh_texture_size(m, &count); }},
        {"copy_texture", [](smap_mesh* m) { return smap_mesh_copy_texture(m, bytes, sizeof bytes); }},
        {"set_texture", [](smap_mesh* m) { return smap_mesh_set_texture(m, bytes, sizeof bytes); }},
        {"texture_wrap", [](smap_mesh* m) { return smap_mesh_texture_wrap(m, &wrap, &wrap); }},
    };
}

void check_every_call_rejects(smap_mesh* handle, const std::string& fragment) {
    for (const HandleCall& c : handle_calls()) {
        INFO("entry point: smap_mesh_" << c.name);
        const smap_status s = c.call(handle);
        const std::string message = smap_last_error();
        INFO("message: " << message);
        CHECK(s == SMAP_ERROR_INVALID_HANDLE);
        CHECK(contains(message, fragment));
    }
}

}  // namespace

TEST_SUITE("capi_mesh") {

TEST_CASE("version_function_matches_the_header_constant") {
    CHECK(smap_version() == SMAP_VERSION_NUMBER);
    CHECK(SMAP_VERSION_NUMBER == SMAP_VERSION_MAJOR * 10000 + SMAP_VERSION_MINOR * 100 + SMAP_VERSION_PATCH);
}

TEST_CASE("every_status_code_has_its_own_non_empty_text") {
    const smap_status all[] = {SMAP_OK,
                               SMAP_ERROR_INVALID_ARGUMENT,
                               SMAP_ERROR_INVALID_HANDLE,
                               SMAP_ERROR_BUFFER_TOO_SMALL,
                               SMAP_ERROR_CANCELLED,
                               SMAP_ERROR_OUT_OF_MEMORY,
                               SMAP_ERROR_IO,
                               SMAP_ERROR_UNSUPPORTED_FORMAT,
                               SMAP_ERROR_PARSE,
                               SMAP_ERROR_TRUNCATED,
                               SMAP_ERROR_EMPTY_MESH,
                               SMAP_ERROR_INDEX_OUT_OF_RANGE,
                               SMAP_ERROR_NON_FINITE_COORDINATE,
                               SMAP_ERROR_DEGENERATE_FACE,
                               SMAP_ERROR_DUPLICATE_FACE,
                               SMAP_ERROR_NON_MANIFOLD_EDGE,
                               SMAP_ERROR_NON_MANIFOLD_VERTEX,
                               SMAP_ERROR_INCONSISTENT_ORIENTATION,
                               SMAP_ERROR_NON_ORIENTABLE,
                               SMAP_ERROR_WRONG_TOPOLOGY,
                               SMAP_ERROR_NOT_CONVERGED,
                               SMAP_ERROR_NUMERICAL,
                               SMAP_ERROR_RANK_DEFICIENT,
                               SMAP_ERROR_SIZE_MISMATCH,
                               SMAP_ERROR_BAD_GEOMETRY,
                               SMAP_ERROR_INTERNAL};
    const std::string unknown = smap_status_string(smap_status(1234));
    CHECK(!unknown.empty());
    std::vector<std::string> seen;
    for (smap_status s : all) {
        const char* text = smap_status_string(s);
        REQUIRE(text != nullptr);
        INFO("status " << int(s) << ": " << text);
        CHECK(std::strlen(text) > 0);
        CHECK(text != unknown);
        for (const auto& other : seen) CHECK(other != text);
        seen.push_back(text);
    }
}

TEST_CASE("null_handles_are_rejected_by_every_entry_point") {
    check_every_call_rejects(nullptr, "NULL");
}

TEST_CASE("destroyed_handles_stay_invalid_after_new_meshes_are_created") {
    smap_mesh* stale = create_ok(tetrahedron());
    smap_mesh_destroy(stale);
    // A fresh mesh must not bring the stale handle back to life (handles are never reused).
    smap_mesh* fresh = create_ok(square());
    CHECK(fresh != stale);
    check_every_call_rejects(stale, "not a live smap_mesh");
    size_t n = 0;
    CHECK(smap_mesh_vertex_count(fresh, &n) == SMAP_OK);
    CHECK(n == 4);
    smap_mesh_destroy(stale);  // destroying twice is harmless
    smap_mesh_destroy(fresh);
}

TEST_CASE("handles_of_another_kind_are_rejected") {
    using namespace smap::capi;
    const uintptr_t id = registry_add(Kind::Map, std::make_shared<int>(7));
    check_every_call_rejects(reinterpret_cast<smap_mesh*>(id), "smap_map");
    smap_mesh_destroy(reinterpret_cast<smap_mesh*>(id));  // wrong kind: not destroyed
    CHECK_NOTHROW(registry_find(id, Kind::Map, "map"));
    registry_remove(id, Kind::Map);
}

TEST_CASE("forged_handles_are_rejected_without_being_dereferenced") {
    check_every_call_rejects(reinterpret_cast<smap_mesh*>(uintptr_t(0x7eadbeef)), "not a live smap_mesh");
    int local = 0;
    check_every_call_rejects(reinterpret_cast<smap_mesh*>(&local), "not a live smap_mesh");
}

TEST_CASE("destroy_of_null_is_a_no_op") {
    smap_mesh_destroy(nullptr);
    smap_mesh* mesh = create_ok(tetrahedron());
    smap_mesh_destroy(mesh);
    CHECK(smap_mesh_triangle_count(mesh, nullptr) == SMAP_ERROR_INVALID_HANDLE);
}

TEST_CASE("null_out_pointers_give_invalid_argument") {
    smap_mesh* mesh = create_ok(tetrahedron());
    const Arrays a = tetrahedron();
    CHECK((smap_mesh_options_default)(nullptr) ==
          SMAP_ERROR_INVALID_ARGUMENT);  // the function: the macro needs a struct pointer
    CHECK(smap_mesh_options_default_sized(nullptr, sizeof(smap_mesh_options)) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(smap_mesh_create(a.positions.data(), 4, a.triangles.data(), 4, nullptr, nullptr) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(contains(smap_last_error(), "out_mesh"));
    smap_mesh* out = kSentinel;
    CHECK(smap_mesh_create(nullptr, 4, a.triangles.data(), 4, nullptr, &out) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(contains(smap_last_error(), "positions"));
    CHECK(smap_mesh_create(a.positions.data(), 4, nullptr, 4, nullptr, &out) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(contains(smap_last_error(), "triangles"));
    CHECK(out == kSentinel);
    CHECK(smap_mesh_clone(mesh, nullptr) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(smap_mesh_load(nullptr, nullptr, &out) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(smap_mesh_load("x.obj", nullptr, nullptr) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(smap_mesh_load_memory(nullptr, 10, "obj", nullptr, &out) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(smap_mesh_load_memory("v 0 0 0", 7, "obj", nullptr, nullptr) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(out == kSentinel);
    CHECK(smap_mesh_save(mesh, nullptr) == SMAP_ERROR_INVALID_ARGUMENT);
    size_t size = 77;
    CHECK(smap_mesh_save_memory(mesh, nullptr, nullptr, 0, &size) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(smap_mesh_save_memory(mesh, "obj", nullptr, 0, nullptr) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(size == 77);
    CHECK(smap_mesh_repair_report(mesh, nullptr) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(smap_mesh_vertex_count(mesh, nullptr) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(smap_mesh_triangle_count(mesh, nullptr) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(smap_mesh_edge_count(mesh, nullptr) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(smap_mesh_copy_positions(mesh, nullptr, 12) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(smap_mesh_copy_triangles(mesh, nullptr, 12) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(smap_mesh_set_positions(mesh, nullptr, 12) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(smap_mesh_topology(mesh, nullptr) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(smap_mesh_has_uvs(mesh, nullptr) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(smap_mesh_copy_uvs(mesh, nullptr, 24) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(smap_mesh_set_uvs(mesh, nullptr, 24) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(smap_mesh_texture_size(mesh, nullptr) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(smap_mesh_copy_texture(mesh, nullptr, 10) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(smap_mesh_set_texture(mesh, nullptr, 10) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(smap_mesh_primitive(SMAP_PRIMITIVE_UV_SPHERE, 8, 1.0, 0.0, 0.0, nullptr) == SMAP_ERROR_INVALID_ARGUMENT);
    // The mesh itself is unaffected by all of the above.
    CHECK(positions_of(mesh) == a.positions);
    CHECK(triangles_of(mesh) == a.triangles);
    smap_mesh_destroy(mesh);
}

TEST_CASE("short_buffers_give_buffer_too_small_and_stay_untouched") {
    smap_mesh* mesh = create_ok(tetrahedron());
    std::vector<float> uvs(24);
    for (size_t i = 0; i < uvs.size(); ++i) uvs[i] = float(i) / 32.0f;
    REQUIRE(smap_mesh_set_uvs(mesh, uvs.data(), uvs.size()) == SMAP_OK);
    const std::vector<uint8_t> png = small_png();
    REQUIRE(smap_mesh_set_texture(mesh, png.data(), png.size()) == SMAP_OK);

    std::vector<double> p(12, -7.0);
    CHECK(smap_mesh_copy_positions(mesh, p.data(), 11) == SMAP_ERROR_BUFFER_TOO_SMALL);
    CHECK(contains(smap_last_error(), "12"));
    CHECK(p == std::vector<double>(12, -7.0));
    std::vector<int32_t> t(12, -7);
    CHECK(smap_mesh_copy_triangles(mesh, t.data(), 11) == SMAP_ERROR_BUFFER_TOO_SMALL);
    CHECK(t == std::vector<int32_t>(12, -7));
    std::vector<float> u(24, -7.0f);
    CHECK(smap_mesh_copy_uvs(mesh, u.data(), 23) == SMAP_ERROR_BUFFER_TOO_SMALL);
    CHECK(u == std::vector<float>(24, -7.0f));
    std::vector<uint8_t> image(png.size(), 0xAB);
    CHECK(smap_mesh_copy_texture(mesh, image.data(), png.size() - 1) == SMAP_ERROR_BUFFER_TOO_SMALL);
    CHECK(image == std::vector<uint8_t>(png.size(), 0xAB));

    size_t size = 0;
    REQUIRE(smap_mesh_save_memory(mesh, "obj", nullptr, 0, &size) == SMAP_OK);
    REQUIRE(size > 0);
    std::vector<uint8_t> bytes(size, 0xCD);
    size_t reported = 123;
    CHECK(smap_mesh_save_memory(mesh, "obj", bytes.data(), size - 1, &reported) == SMAP_ERROR_BUFFER_TOO_SMALL);
    CHECK(reported == 123);
    CHECK(bytes == std::vector<uint8_t>(size, 0xCD));

    // Exact capacities succeed.
    CHECK(smap_mesh_copy_positions(mesh, p.data(), 12) == SMAP_OK);
    CHECK(p == tetrahedron().positions);
    CHECK(smap_mesh_copy_uvs(mesh, u.data(), 24) == SMAP_OK);
    CHECK(u == uvs);
    CHECK(smap_mesh_copy_texture(mesh, image.data(), image.size()) == SMAP_OK);
    CHECK(image == png);
    smap_mesh_destroy(mesh);
}

TEST_CASE("each_validation_defect_is_rejected_with_its_status_and_element") {
    SUBCASE("empty") {
        check_rejected(Arrays{}, SMAP_ERROR_EMPTY_MESH, {"empty"});
        check_rejected(Arrays{{0, 0, 0, 1, 0, 0, 0, 1, 0}, {}}, SMAP_ERROR_EMPTY_MESH, {"3 vertices", "0 faces"});
    }
    SUBCASE("index beyond the vertex count") {
        Arrays a = square();
        a.triangles[5] = 4;
        check_rejected(a, SMAP_ERROR_INDEX_OUT_OF_RANGE, {"face 1", "4"});
    }
    SUBCASE("negative index") {
        Arrays a = square();
        a.triangles[1] = -1;
        check_rejected(a, SMAP_ERROR_INDEX_OUT_OF_RANGE, {"face 0", "-1"});
    }
    SUBCASE("NaN coordinate") {
        Arrays a = square();
        a.positions[3 * 2 + 1] = std::numeric_limits<double>::quiet_NaN();
        check_rejected(a, SMAP_ERROR_NON_FINITE_COORDINATE, {"vertex 2"});
    }
    SUBCASE("infinite coordinate") {
        Arrays a = square();
        a.positions[3 * 3 + 2] = -std::numeric_limits<double>::infinity();
        check_rejected(a, SMAP_ERROR_NON_FINITE_COORDINATE, {"vertex 3"});
    }
    SUBCASE("face repeating a vertex") {
        Arrays a = square();
        a.triangles[4] = 3;  // face 1 = (0, 3, 3)
        check_rejected(a, SMAP_ERROR_DEGENERATE_FACE, {"face 1"});
    }
    SUBCASE("zero-area face") {
        // Vertex 3 on the line through 0 and 1: face (0, 3, 1) is flat but has distinct vertices.
        Arrays a{{0, 0, 0, 1, 0, 0, 1, 1, 0, 2, 0, 0}, {0, 1, 2, 0, 3, 1}};
        check_rejected(a, SMAP_ERROR_DEGENERATE_FACE, {"face 1", "zero area"});
    }
    SUBCASE("duplicate face") {
        Arrays a{{0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2, 0, 1, 2}};
        check_rejected(a, SMAP_ERROR_DUPLICATE_FACE, {"faces 0 and 1"});
    }
    SUBCASE("edge of three faces") {
        Arrays a{{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1}, {0, 1, 2, 1, 0, 3, 0, 1, 4}};
        check_rejected(a, SMAP_ERROR_NON_MANIFOLD_EDGE, {"(0, 1)", "3 faces"});
    }
    SUBCASE("two fans at one vertex") {
        Arrays a{{0, 0, 0, 1, 0, 0, 1, 1, 0, -1, 0, 0, -1, -1, 0}, {0, 1, 2, 0, 3, 4}};
        check_rejected(a, SMAP_ERROR_NON_MANIFOLD_VERTEX, {"vertex 0"});
    }
    SUBCASE("neighbours running their shared edge the same way") {
        Arrays a = square();
        a.triangles = {0, 1, 2, 0, 3, 2};
        check_rejected(a, SMAP_ERROR_INCONSISTENT_ORIENTATION, {"(0, 2)", "faces 0 and 1"});
    }
    SUBCASE("moebius strip, strict") {
        check_rejected(moebius_strip(9), SMAP_ERROR_INCONSISTENT_ORIENTATION, {"faces"});
    }
    SUBCASE("moebius strip, asked to orient") {
        smap_mesh_options o;
        REQUIRE(smap_mesh_options_default(&o) == SMAP_OK);
        o.repair = SMAP_REPAIR_ORIENT;
        check_rejected(moebius_strip(9), SMAP_ERROR_NON_ORIENTABLE, {}, &o);
    }
}

TEST_CASE("bad_options_are_rejected_before_any_work") {
    smap_mesh_options o;
    REQUIRE(smap_mesh_options_default(&o) == SMAP_OK);
    CHECK(o.repair == SMAP_REPAIR_NONE);
    CHECK(o.weld_tolerance == 0.0);
    CHECK(o.area_epsilon == 0.0);
    o.weld_tolerance = std::numeric_limits<double>::quiet_NaN();
    check_rejected(tetrahedron(), SMAP_ERROR_INVALID_ARGUMENT, {"weld_tolerance"}, &o);
    o.weld_tolerance = 0.0;
    o.area_epsilon = -1.0;
    check_rejected(tetrahedron(), SMAP_ERROR_INVALID_ARGUMENT, {"area_epsilon"}, &o);
}

TEST_CASE("valid_arrays_build_a_mesh_with_the_right_topology") {
    smap_mesh* mesh = create_ok(tetrahedron());
    size_t v = 0, e = 0, f = 0;
    CHECK(smap_mesh_vertex_count(mesh, &v) == SMAP_OK);
    CHECK(smap_mesh_edge_count(mesh, &e) == SMAP_OK);
    CHECK(smap_mesh_triangle_count(mesh, &f) == SMAP_OK);
    CHECK(v == 4);
    CHECK(e == 6);
    CHECK(f == 4);
    smap_topology_info info;
    REQUIRE(smap_mesh_topology(mesh, &info) == SMAP_OK);
    CHECK(info.euler_characteristic == 2);
    CHECK(info.genus == 0);
    CHECK(info.component_count == 1);
    CHECK(info.boundary_loop_count == 0);
    CHECK(info.orientable == 1);
    CHECK(std::string(smap_last_error()).empty());  // success clears the message
    CHECK(repair_report_of(mesh).empty());
    CHECK(positions_of(mesh) == tetrahedron().positions);
    CHECK(triangles_of(mesh) == tetrahedron().triangles);

    smap_mesh* open = create_ok(square());
    REQUIRE(smap_mesh_topology(open, &info) == SMAP_OK);
    CHECK(info.edge_count == 5);
    CHECK(info.boundary_loop_count == 1);
    CHECK(info.euler_characteristic == 1);
    CHECK(info.genus == 0);
    smap_mesh_destroy(open);
    smap_mesh_destroy(mesh);
}

TEST_CASE("clone_is_independent_of_its_source") {
    smap_mesh* mesh = create_ok(tetrahedron());
    smap_mesh* copy = nullptr;
    REQUIRE(smap_mesh_clone(mesh, &copy) == SMAP_OK);
    CHECK(copy != mesh);
    std::vector<double> moved = tetrahedron().positions;
    for (double& x : moved) x += 10.0;
    REQUIRE(smap_mesh_set_positions(mesh, moved.data(), moved.size()) == SMAP_OK);
    smap_mesh_destroy(mesh);
    CHECK(positions_of(copy) == tetrahedron().positions);
    CHECK(triangles_of(copy) == tetrahedron().triangles);
    smap_mesh_destroy(copy);
}

TEST_CASE("set_positions_checks_size_and_finiteness_and_keeps_the_mesh_on_failure") {
    smap_mesh* mesh = create_ok(tetrahedron());
    std::vector<double> p = tetrahedron().positions;
    CHECK(smap_mesh_set_positions(mesh, p.data(), 11) == SMAP_ERROR_SIZE_MISMATCH);
    CHECK(contains(smap_last_error(), "12"));
    p[7] = std::numeric_limits<double>::infinity();
    const std::vector<double> caller = p;
    CHECK(smap_mesh_set_positions(mesh, p.data(), p.size()) == SMAP_ERROR_NON_FINITE_COORDINATE);
    CHECK(contains(smap_last_error(), "vertex 2"));
    CHECK(std::memcmp(caller.data(), p.data(), p.size() * sizeof(double)) == 0);
    CHECK(positions_of(mesh) == tetrahedron().positions);
    // Scaling by 2 keeps connectivity; the mesh reports the new coordinates.
    for (size_t i = 0; i < p.size(); ++i) p[i] = 2.0 * tetrahedron().positions[i];
    REQUIRE(smap_mesh_set_positions(mesh, p.data(), p.size()) == SMAP_OK);
    CHECK(positions_of(mesh) == p);
    size_t e = 0;
    CHECK(smap_mesh_edge_count(mesh, &e) == SMAP_OK);
    CHECK(e == 6);
    smap_mesh_destroy(mesh);
}

TEST_CASE("repair_options_do_their_repair_and_report_it") {
    smap_mesh_options o;
    REQUIRE(smap_mesh_options_default(&o) == SMAP_OK);
    size_t n = 0;

    SUBCASE("unreferenced vertex removed") {
        Arrays a = tetrahedron();
        a.positions.insert(a.positions.end(), {5, 5, 5});
        smap_mesh* strict = create_ok(a);  // unreferenced vertices are legal, only not kept on request
        CHECK(smap_mesh_vertex_count(strict, &n) == SMAP_OK);
        CHECK(n == 5);
        smap_mesh_destroy(strict);
        o.repair = SMAP_REPAIR_REMOVE_UNREFERENCED;
        smap_mesh* mesh = create_ok(a, &o);
        CHECK(smap_mesh_vertex_count(mesh, &n) == SMAP_OK);
        CHECK(n == 4);
        CHECK(contains(repair_report_of(mesh), "1 unreferenced vertex"));
        smap_mesh_destroy(mesh);
    }
    SUBCASE("duplicate vertices welded within the tolerance") {
        // The square with its diagonal's vertices doubled: two triangles that share no vertex.
        Arrays a{{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 1e-9, 1, 1, -1e-9, 0, 1, 0}, {0, 1, 2, 3, 4, 5}};
        o.repair = SMAP_REPAIR_WELD_DUPLICATES;
        o.weld_tolerance = 1e-10;  // the copies are 1e-9 apart: nothing to weld, two components
        smap_mesh* apart = create_ok(a, &o);
        CHECK(smap_mesh_vertex_count(apart, &n) == SMAP_OK);
        CHECK(n == 6);
        CHECK(repair_report_of(apart).empty());
        smap_mesh_destroy(apart);
        o.weld_tolerance = 1e-6;
        smap_mesh* mesh = create_ok(a, &o);
        CHECK(smap_mesh_vertex_count(mesh, &n) == SMAP_OK);
        CHECK(n == 4);
        smap_topology_info info;
        REQUIRE(smap_mesh_topology(mesh, &info) == SMAP_OK);
        CHECK(info.edge_count == 5);
        CHECK(info.component_count == 1);
        CHECK(contains(repair_report_of(mesh), "welded 2"));
        smap_mesh_destroy(mesh);
    }
    SUBCASE("flipped face oriented") {
        Arrays a = tetrahedron();
        std::swap(a.triangles[10], a.triangles[11]);  // face 3 = (1, 3, 2)
        check_rejected(a, SMAP_ERROR_INCONSISTENT_ORIENTATION, {"faces"});
        o.repair = SMAP_REPAIR_ORIENT;
        smap_mesh* mesh = create_ok(a, &o);
        smap_topology_info info;
        REQUIRE(smap_mesh_topology(mesh, &info) == SMAP_OK);
        CHECK(info.genus == 0);
        CHECK(info.euler_characteristic == 2);
        CHECK(contains(repair_report_of(mesh), "flipped 1 face"));
        smap_mesh_destroy(mesh);
    }
    SUBCASE("degenerate and duplicate faces dropped") {
        Arrays a = tetrahedron();
        a.triangles.insert(a.triangles.end(), {1, 2, 3, 0, 0, 1});  // a copy of face 3, a degenerate face
        o.repair = SMAP_REPAIR_DROP_DEGENERATE | SMAP_REPAIR_DROP_DUPLICATE_FACES;
        smap_mesh* mesh = create_ok(a, &o);
        CHECK(smap_mesh_triangle_count(mesh, &n) == SMAP_OK);
        CHECK(n == 4);
        CHECK(triangles_of(mesh) == tetrahedron().triangles);  // survivors keep their order
        const std::string report = repair_report_of(mesh);
        CHECK(contains(report, "1 degenerate face"));
        CHECK(contains(report, "1 duplicate face"));
        smap_mesh_destroy(mesh);
    }
}

TEST_CASE("memory_round_trip_keeps_positions_and_triangles_in_every_format") {
    // Coordinates exactly representable in float, since glTF stores float32.
    const Arrays a{{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.5, 0.25, 0.125},
                   {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 4, 2, 3, 4, 3, 1, 4}};
    smap_mesh* mesh = create_ok(a);
    for (const char* format : {"obj", "off", "ply", "glb", ".gltf"}) {
        INFO("format " << format);
        size_t size = 0;
        REQUIRE(smap_mesh_save_memory(mesh, format, nullptr, 0, &size) == SMAP_OK);
        std::vector<uint8_t> bytes(size);
        size_t written = 0;
        REQUIRE(smap_mesh_save_memory(mesh, format, bytes.data(), bytes.size(), &written) == SMAP_OK);
        CHECK(written == size);
        smap_mesh* back = nullptr;
        REQUIRE(smap_mesh_load_memory(bytes.data(), bytes.size(), format, nullptr, &back) == SMAP_OK);
        CHECK(positions_of(back) == a.positions);
        CHECK(triangles_of(back) == a.triangles);
        smap_mesh_destroy(back);
    }
    // Binary formats announce themselves: no hint needed.
    for (const char* format : {"glb", "ply", "off"}) {
        INFO("format " << format << " detected from content");
        size_t size = 0;
        REQUIRE(smap_mesh_save_memory(mesh, format, nullptr, 0, &size) == SMAP_OK);
        std::vector<uint8_t> bytes(size);
        REQUIRE(smap_mesh_save_memory(mesh, format, bytes.data(), size, &size) == SMAP_OK);
        smap_mesh* back = nullptr;
        REQUIRE(smap_mesh_load_memory(bytes.data(), bytes.size(), "", nullptr, &back) == SMAP_OK);
        CHECK(triangles_of(back) == a.triangles);
        smap_mesh_destroy(back);
    }
    size_t size = 0;
    CHECK(smap_mesh_save_memory(mesh, "stl", nullptr, 0, &size) == SMAP_ERROR_UNSUPPORTED_FORMAT);
    smap_mesh_destroy(mesh);
}

TEST_CASE("bad_memory_input_gives_a_status_and_no_mesh") {
    smap_mesh* out = kSentinel;
    const char garbage[] = "\x01\x02 this is not a mesh \xff";
    CHECK(smap_mesh_load_memory(garbage, sizeof garbage, "glb", nullptr, &out) != SMAP_OK);
    CHECK(std::strlen(smap_last_error()) > 0);
    const std::string truncated_obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 ";
    const smap_status s = smap_mesh_load_memory(truncated_obj.data(), truncated_obj.size(), "obj", nullptr, &out);
    CHECK(s != SMAP_OK);
    CHECK(std::strlen(smap_last_error()) > 0);
    CHECK(smap_mesh_load_memory(nullptr, 0, "obj", nullptr, &out) != SMAP_OK);
    CHECK(out == kSentinel);
}

TEST_CASE("file_round_trip_and_file_errors") {
    smap_mesh* mesh = create_ok(tetrahedron());
    const std::string path = smap::test::scratch_path("capi_round_trip.ply");
    REQUIRE(smap_mesh_save(mesh, path.c_str()) == SMAP_OK);
    smap_mesh* back = nullptr;
    REQUIRE(smap_mesh_load(path.c_str(), nullptr, &back) == SMAP_OK);
    CHECK(positions_of(back) == tetrahedron().positions);
    CHECK(triangles_of(back) == tetrahedron().triangles);
    smap_mesh_destroy(back);

    smap_mesh* out = kSentinel;
    const std::string missing = smap::test::scratch_path("no_such_file.obj");
    CHECK(smap_mesh_load(missing.c_str(), nullptr, &out) == SMAP_ERROR_IO);
    CHECK(contains(smap_last_error(), "no_such_file.obj"));
    CHECK(smap_mesh_load(smap::test::scratch_path("mesh.xyz").c_str(), nullptr, &out) ==
          SMAP_ERROR_UNSUPPORTED_FORMAT);
    CHECK(out == kSentinel);
    CHECK(smap_mesh_save(mesh, smap::test::scratch_path("mesh.xyz").c_str()) == SMAP_ERROR_UNSUPPORTED_FORMAT);
    CHECK(smap_mesh_save(mesh, "/nonexistent-directory/mesh.obj") == SMAP_ERROR_IO);
    smap_mesh_destroy(mesh);
}

TEST_CASE("uvs_are_set_and_copied_per_corner_and_checked") {
    smap_mesh* mesh = create_ok(tetrahedron());
    int has = -1;
    REQUIRE(smap_mesh_has_uvs(mesh, &has) == SMAP_OK);
    CHECK(has == 0);
    std::vector<float> dst(24, -1.0f);
    CHECK(smap_mesh_copy_uvs(mesh, dst.data(), dst.size()) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(dst == std::vector<float>(24, -1.0f));

    std::vector<float> uvs(24);
    for (size_t i = 0; i < uvs.size(); ++i) uvs[i] = 0.03125f * float(i);
    CHECK(smap_mesh_set_uvs(mesh, uvs.data(), 23) == SMAP_ERROR_SIZE_MISMATCH);
    CHECK(contains(smap_last_error(), "24"));
    std::vector<float> bad = uvs;
    bad[9] = std::numeric_limits<float>::quiet_NaN();
    CHECK(smap_mesh_set_uvs(mesh, bad.data(), bad.size()) == SMAP_ERROR_NON_FINITE_COORDINATE);
    CHECK(contains(smap_last_error(), "corner 4"));
    REQUIRE(smap_mesh_has_uvs(mesh, &has) == SMAP_OK);
    CHECK(has == 0);  // failed calls left the mesh without uvs

    REQUIRE(smap_mesh_set_uvs(mesh, uvs.data(), uvs.size()) == SMAP_OK);
    REQUIRE(smap_mesh_has_uvs(mesh, &has) == SMAP_OK);
    CHECK(has == 1);
    REQUIRE(smap_mesh_copy_uvs(mesh, dst.data(), dst.size()) == SMAP_OK);
    CHECK(dst == uvs);

    // UVs survive a trip through OBJ (vt) and GLB (TEXCOORD_0); values are multiples of 1/32.
    for (const char* format : {"obj", "glb"}) {
        INFO("format " << format);
        size_t size = 0;
        REQUIRE(smap_mesh_save_memory(mesh, format, nullptr, 0, &size) == SMAP_OK);
        std::vector<uint8_t> bytes(size);
        REQUIRE(smap_mesh_save_memory(mesh, format, bytes.data(), size, &size) == SMAP_OK);
        smap_mesh* back = nullptr;
        REQUIRE(smap_mesh_load_memory(bytes.data(), size, format, nullptr, &back) == SMAP_OK);
        std::vector<float> got(24, -1.0f);
        REQUIRE(smap_mesh_copy_uvs(back, got.data(), got.size()) == SMAP_OK);
        CHECK(got == uvs);
        smap_mesh_destroy(back);
    }
    smap_mesh_destroy(mesh);
}

TEST_CASE("set_texture_accepts_png_and_rejects_garbage_with_parse") {
    smap_mesh* mesh = create_ok(tetrahedron());
    size_t size = 99;
    REQUIRE(smap_mesh_texture_size(mesh, &size) == SMAP_OK);
    CHECK(size == 0);
    uint8_t dst[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    CHECK(smap_mesh_copy_texture(mesh, dst, sizeof dst) == SMAP_ERROR_INVALID_ARGUMENT);

    const uint8_t garbage[] = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a, 0xde, 0xad, 0xbe, 0xef, 0, 1, 2, 3};
    CHECK(smap_mesh_set_texture(mesh, garbage, sizeof garbage) == SMAP_ERROR_PARSE);
    CHECK(std::strlen(smap_last_error()) > 0);
    REQUIRE(smap_mesh_texture_size(mesh, &size) == SMAP_OK);
    CHECK(size == 0);

    const std::vector<uint8_t> png = small_png();
    REQUIRE(smap_mesh_set_texture(mesh, png.data(), png.size()) == SMAP_OK);
    REQUIRE(smap_mesh_texture_size(mesh, &size) == SMAP_OK);
    CHECK(size == png.size());
    std::vector<uint8_t> back(size);
    REQUIRE(smap_mesh_copy_texture(mesh, back.data(), back.size()) == SMAP_OK);
    CHECK(back == png);
    // A texture set from bytes repeats, as glTF's default sampler does.
    int32_t wrap_s = 0, wrap_t = 0;
    REQUIRE(smap_mesh_texture_wrap(mesh, &wrap_s, &wrap_t) == SMAP_OK);
    CHECK(wrap_s == 10497);
    CHECK(wrap_t == 10497);
    CHECK(smap_mesh_texture_wrap(mesh, nullptr, &wrap_t) == SMAP_ERROR_INVALID_ARGUMENT);
    // A later garbage call keeps the texture already attached.
    CHECK(smap_mesh_set_texture(mesh, garbage, sizeof garbage) == SMAP_ERROR_PARSE);
    REQUIRE(smap_mesh_texture_size(mesh, &size) == SMAP_OK);
    CHECK(size == png.size());
    smap_mesh_destroy(mesh);
}

TEST_CASE("primitive_entry_point_builds_a_torus_of_genus_one") {
    smap_mesh* torus = nullptr;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_TORUS, 16, 2.0, 0.5, 0.0, &torus) == SMAP_OK);
    smap_topology_info info;
    REQUIRE(smap_mesh_topology(torus, &info) == SMAP_OK);
    CHECK(info.genus == 1);
    CHECK(info.euler_characteristic == 0);
    smap_mesh_destroy(torus);
    smap_mesh* out = kSentinel;
    CHECK(smap_mesh_primitive(smap_primitive_kind(77), 16, 1.0, 0.0, 0.0, &out) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(contains(smap_last_error(), "77"));
    CHECK(smap_mesh_primitive(SMAP_PRIMITIVE_GENUS_G, 16, 2.5, 0.0, 0.0, &out) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(out == kSentinel);
}

#ifndef __EMSCRIPTEN__
TEST_CASE("last_error_is_per_thread") {
    smap_mesh* out = kSentinel;
    REQUIRE(smap_mesh_create(nullptr, 4, nullptr, 4, nullptr, &out) == SMAP_ERROR_INVALID_ARGUMENT);
    const std::string mine = smap_last_error();
    REQUIRE(contains(mine, "positions"));
    std::string before, after;
    std::thread other([&] {
        before = smap_last_error();
        size_t n = 0;
        smap_mesh_vertex_count(nullptr, &n);
        after = smap_last_error();
    });
    other.join();
    CHECK(before.empty());
    CHECK(contains(after, "NULL"));
    CHECK(after != mine);
    CHECK(std::string(smap_last_error()) == mine);
}

TEST_CASE("distinct_handles_work_from_two_threads_at_once") {
    // Each thread owns its meshes; the registry is the only thing they share.
    auto work = [](smap_primitive_kind kind, long expected_chi, int* failures) {
        for (int round = 0; round < 20; ++round) {
            smap_mesh* mesh = nullptr;
            if (smap_mesh_primitive(kind, 24, 2.0, 0.5, 0.0, &mesh) != SMAP_OK) {
                ++*failures;
                continue;
            }
            smap_topology_info info;
            size_t n = 0;
            if (smap_mesh_topology(mesh, &info) != SMAP_OK || info.euler_characteristic != expected_chi) ++*failures;
            if (smap_mesh_vertex_count(mesh, &n) != SMAP_OK) ++*failures;
            std::vector<double> p(3 * n);
            if (smap_mesh_copy_positions(mesh, p.data(), p.size()) != SMAP_OK) ++*failures;
            for (double& x : p) x *= 1.5;
            if (smap_mesh_set_positions(mesh, p.data(), p.size()) != SMAP_OK) ++*failures;
            smap_mesh* copy = nullptr;
            if (smap_mesh_clone(mesh, &copy) != SMAP_OK) ++*failures;
            smap_mesh_destroy(mesh);
            if (smap_mesh_topology(copy, &info) != SMAP_OK || info.euler_characteristic != expected_chi) ++*failures;
            smap_mesh_destroy(copy);
        }
    };
    int failures_a = 0, failures_b = 0;
    std::thread a(work, SMAP_PRIMITIVE_TORUS, 0L, &failures_a);
    std::thread b(work, SMAP_PRIMITIVE_UV_SPHERE, 2L, &failures_b);
    a.join();
    b.join();
    CHECK(failures_a == 0);
    CHECK(failures_b == 0);
}
#endif

}  // TEST_SUITE

namespace {

// Fills options with its default call, checks the size it set, then gives the entry point a
// struct one size too small and checks it is refused by name before anything else is read.
template <class Options, class Call>
void check_struct_size(smap_status (*make_default)(Options*), const char* name, Call&& call) {
    Options options;
    std::memset(&options, 0xab, sizeof options);
    REQUIRE(make_default(&options) == SMAP_OK);
    CHECK(options.struct_size == sizeof(Options));
    options.struct_size = sizeof(Options) - sizeof(double);
    CHECK(call(&options) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(std::string(smap_last_error())
              .rfind(std::string(name) + ".struct_size is " + std::to_string(sizeof(Options) - 8), 0) == 0);
}

}  // namespace

TEST_CASE("options_structs_carry_their_size_and_a_size_the_library_does_not_know_is_refused") {
    smap_mesh* sphere = nullptr;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ICOSPHERE, 1, 1.0, 0, 0, &sphere) == SMAP_OK);
    smap_mesh* disk = nullptr;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_DISK, 4, 1.0, 0, 0, &disk) == SMAP_OK);
    smap_mesh* annulus = nullptr;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ANNULUS, 8, 0.5, 1.0, 0, &annulus) == SMAP_OK);
    smap_mesh* torus = nullptr;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_TORUS, 8, 1.0, 0.4, 0, &torus) == SMAP_OK);
    std::vector<double> out(1 << 14);
    const double positions[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const int32_t triangle[] = {0, 1, 2};
    smap_mesh* made = nullptr;
    check_struct_size(smap_mesh_options_default, "smap_mesh_options", [&](const smap_mesh_options* o) {
        return smap_mesh_create(positions, 3, triangle, 1, o, &made);
    });
    CHECK(made == nullptr);
    check_struct_size(smap_disk_map_options_default, "smap_disk_map_options", [&](const smap_disk_map_options* o) {
        return smap_disk_map(disk, o, nullptr, nullptr, out.data(), out.size(), nullptr);
    });
    check_struct_size(smap_sphere_map_options_default, "smap_sphere_map_options",
                      [&](const smap_sphere_map_options* o) {
                          return smap_sphere_map(sphere, o, nullptr, nullptr, out.data(), out.size(), nullptr);
                      });
    check_struct_size(smap_annulus_map_options_default, "smap_annulus_map_options",
                      [&](const smap_annulus_map_options* o) {
                          return smap_annulus_map(annulus, o, nullptr, nullptr, out.data(), out.size(), nullptr);
                      });
    check_struct_size(smap_harmonic_map_options_default, "smap_harmonic_map_options",
                      [&](const smap_harmonic_map_options* o) {
                          return smap_harmonic_map(disk, o, nullptr, nullptr, out.data(), out.size(), nullptr);
                      });
    smap_layout* layout = nullptr;
    check_struct_size(
        smap_uniformization_options_default, "smap_uniformization_options",
        [&](const smap_uniformization_options* o) { return smap_uniformize(torus, o, nullptr, nullptr, &layout); });
    CHECK(layout == nullptr);
    smap_volmap* volmap = nullptr;
    check_struct_size(smap_volmap_options_default, "smap_volmap_options", [&](const smap_volmap_options* o) {
        return smap_volmap_create(sphere, o, nullptr, nullptr, &volmap);
    });
    CHECK(volmap == nullptr);
    smap_map_options map_options;
    REQUIRE(smap_map_options_default(&map_options) == SMAP_OK);
    CHECK(map_options.struct_size == sizeof map_options);
    smap_volmap_measure_options measure_options;
    REQUIRE(smap_volmap_measure_options_default(&measure_options) == SMAP_OK);
    CHECK(measure_options.struct_size == sizeof measure_options);
    for (smap_mesh* m : {sphere, disk, annulus, torus}) smap_mesh_destroy(m);
}
