#include <smap.h>

#include <doctest.h>

#include "capi/capi_handles.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace {

using smap::test::MeshHandle;
using smap::test::LoopsHandle;
using smap::test::cancel_at_once;

std::vector<int32_t> loop_at(const smap_loops* loops, size_t i) {
    size_t n = 0;
    REQUIRE(smap_loops_vertex_count(loops, i, &n) == SMAP_OK);
    std::vector<int32_t> loop(n);
    REQUIRE(smap_loops_copy_loop(loops, i, loop.data(), loop.size()) == SMAP_OK);
    return loop;
}

std::vector<int32_t> cut_array(const smap_loops* loops, int32_t which) {
    size_t n = 0;
    REQUIRE(smap_loops_cut_count(loops, which, &n) == SMAP_OK);
    std::vector<int32_t> values(n);
    if (n) REQUIRE(smap_loops_copy_cut(loops, which, values.data(), values.size()) == SMAP_OK);
    return values;
}

}  // namespace

TEST_SUITE("topology") {

TEST_CASE("topology_c_abi_system_of_loops_cuts_a_genus_2_surface_into_an_octagon") {
    MeshHandle m;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_GENUS_G, 30, 2.0, 0.0, 0.0, &m.mesh) == SMAP_OK);
    LoopsHandle loops;
    REQUIRE(smap_loops_compute(m.mesh, SMAP_LOOPS_SYSTEM, -1, nullptr, nullptr, &loops.loops) == SMAP_OK);
    size_t count = 0;
    int32_t genus = 0, base = -1;
    REQUIRE(smap_loops_count(loops.loops, &count) == SMAP_OK);
    REQUIRE(smap_loops_genus(loops.loops, &genus) == SMAP_OK);
    REQUIRE(smap_loops_base_vertex(loops.loops, &base) == SMAP_OK);
    CHECK(genus == 2);
    REQUIRE(count == 4);
    for (size_t i = 0; i < count; ++i) {
        const std::vector<int32_t> loop = loop_at(loops.loops, i);
        CHECK(loop.front() == base);
        CHECK(loop.back() == base);
        double length = 0;
        int32_t role = -1;
        REQUIRE(smap_loops_length(loops.loops, i, &length) == SMAP_OK);
        REQUIRE(smap_loops_role(loops.loops, i, &role) == SMAP_OK);
        CHECK(role == SMAP_LOOP_SYSTEM);
        // The reported length is the loop's own: the sum of its edges in the loop set's mesh.
        MeshHandle on;
        REQUIRE(smap_loops_mesh(loops.loops, &on.mesh) == SMAP_OK);
        size_t n = 0;
        REQUIRE(smap_mesh_vertex_count(on.mesh, &n) == SMAP_OK);
        std::vector<double> xyz(3 * n);
        REQUIRE(smap_mesh_copy_positions(on.mesh, xyz.data(), xyz.size()) == SMAP_OK);
        double walked = 0.0;
        for (size_t k = 1; k < loop.size(); ++k) {
            const double* a = &xyz[3 * size_t(loop[k - 1])];
            const double* b = &xyz[3 * size_t(loop[k])];
            walked += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
        }
        CHECK(walked > 0.0);
        CHECK(std::abs(length / walked - 1.0) < 1e-12);
    }
    // The intersection form is unimodular: antisymmetric with determinant 1 (the square of its
    // Pfaffian), computed here by cofactor expansion of the 4 x 4 matrix.
    std::vector<std::vector<long>> form(count, std::vector<long>(count, 0));
    for (size_t i = 0; i < count; ++i)
        for (size_t j = 0; j < count; ++j) {
            int32_t ij = 0, ji = 0;
            REQUIRE(smap_loops_intersection(loops.loops, i, j, &ij) == SMAP_OK);
            REQUIRE(smap_loops_intersection(loops.loops, j, i, &ji) == SMAP_OK);
            CHECK(ij == -ji);
            form[i][j] = ij;
        }
    std::function<long(const std::vector<std::vector<long>>&)> determinant = [&](const std::vector<std::vector<long>>& m) {
        if (m.size() == 1) return m[0][0];
        long sum = 0;
        for (size_t col = 0; col < m.size(); ++col) {
            std::vector<std::vector<long>> minor;
            for (size_t r = 1; r < m.size(); ++r) {
                std::vector<long> row;
                for (size_t k = 0; k < m.size(); ++k)
                    if (k != col) row.push_back(m[r][k]);
                minor.push_back(row);
            }
            sum += (col % 2 ? -1 : 1) * m[0][col] * determinant(minor);
        }
        return sum;
    };
    CHECK(determinant(form) == 1);
    // The loops index the loop set's mesh, which starts with the input's vertices.
    MeshHandle surface;
    REQUIRE(smap_loops_mesh(loops.loops, &surface.mesh) == SMAP_OK);
    size_t nv_in = 0, nv_out = 0;
    REQUIRE(smap_mesh_vertex_count(m.mesh, &nv_in) == SMAP_OK);
    REQUIRE(smap_mesh_vertex_count(surface.mesh, &nv_out) == SMAP_OK);
    CHECK(nv_out >= nv_in);
    // Intersection numbers through the mesh entry point agree.
    const std::vector<int32_t> a = loop_at(loops.loops, 0), b = loop_at(loops.loops, 1);
    int32_t direct = 0, via_loops = 0;
    REQUIRE(smap_intersection_number(surface.mesh, a.data(), a.size(), b.data(), b.size(), &direct) == SMAP_OK);
    REQUIRE(smap_loops_intersection(loops.loops, 0, 1, &via_loops) == SMAP_OK);
    CHECK(direct == via_loops);

    // Cut before asking for the cut arrays.
    size_t n = 0;
    CHECK(smap_loops_cut_count(loops.loops, SMAP_CUT_CORNERS, &n) == SMAP_ERROR_INVALID_ARGUMENT);
    MeshHandle disk;
    REQUIRE(smap_loops_cut_to_disk(loops.loops, nullptr, nullptr, &disk.mesh) == SMAP_OK);
    CHECK(cut_array(loops.loops, SMAP_CUT_CORNERS).size() == 8);
    const std::vector<int32_t> partner = cut_array(loops.loops, SMAP_CUT_SIDE_PARTNER);
    REQUIRE(partner.size() == 8);
    for (size_t s = 0; s < 8; ++s) CHECK(partner[size_t(partner[s])] == int32_t(s));
    size_t disk_vertices = 0;
    REQUIRE(smap_mesh_vertex_count(disk.mesh, &disk_vertices) == SMAP_OK);
    CHECK(cut_array(loops.loops, SMAP_CUT_DISK_TO_SURFACE).size() == disk_vertices);
    std::vector<int32_t> small(2);
    CHECK(smap_loops_copy_cut(loops.loops, SMAP_CUT_CORNERS, small.data(), small.size()) == SMAP_ERROR_BUFFER_TOO_SMALL);
}

TEST_CASE("topology_c_abi_shortest_path_runs_along_a_straight_row_of_a_flat_grid") {
    MeshHandle m;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_RECTANGLE, 12, 3.0, 2.0, 0.0, &m.mesh) == SMAP_OK);
    size_t n = 0;
    REQUIRE(smap_mesh_vertex_count(m.mesh, &n) == SMAP_OK);
    std::vector<double> p(3 * n);
    REQUIRE(smap_mesh_copy_positions(m.mesh, p.data(), p.size()) == SMAP_OK);
    // The two ends of the bottom row: no edge path between them is shorter than the row itself.
    double bottom = INFINITY;
    for (size_t v = 0; v < n; ++v) bottom = std::min(bottom, p[3 * v + 1]);
    int32_t left = -1, right = -1;
    for (size_t v = 0; v < n; ++v) {
        if (p[3 * v + 1] > bottom + 1e-12) continue;
        if (left < 0 || p[3 * v] < p[3 * size_t(left)]) left = int32_t(v);
        if (right < 0 || p[3 * v] > p[3 * size_t(right)]) right = int32_t(v);
    }
    size_t count = 0;
    REQUIRE(smap_shortest_path(m.mesh, left, right, nullptr, 0, &count) == SMAP_OK);
    std::vector<int32_t> path(n, -1);
    size_t copied = 0;
    REQUIRE(smap_shortest_path(m.mesh, left, right, path.data(), path.size(), &copied) == SMAP_OK);
    REQUIRE(copied == count);
    CHECK(path.front() == left);
    CHECK(path[count - 1] == right);
    double length = 0.0;
    for (size_t k = 0; k < count; ++k) {
        CHECK(p[3 * size_t(path[k]) + 1] == doctest::Approx(bottom).epsilon(1e-12));
        if (k > 0) length += std::abs(p[3 * size_t(path[k])] - p[3 * size_t(path[k - 1])]);
    }
    CHECK(length == doctest::Approx(3.0).epsilon(1e-12));
    CHECK(count >= 13);  // at least the 12 edges along the width

    REQUIRE(smap_shortest_path(m.mesh, left, left, path.data(), path.size(), &count) == SMAP_OK);
    CHECK(count == 1);
    CHECK(path[0] == left);
    REQUIRE(smap_shortest_path(m.mesh, left, right, nullptr, 0, &count) == SMAP_OK);
    CHECK(smap_shortest_path(m.mesh, left, right, path.data(), count - 1, &copied) == SMAP_ERROR_BUFFER_TOO_SMALL);
    CHECK(smap_shortest_path(m.mesh, left, int32_t(n), path.data(), path.size(), &copied) ==
          SMAP_ERROR_INDEX_OUT_OF_RANGE);
    CHECK(std::string(smap_last_error()).find("to vertex") != std::string::npos);
    CHECK(smap_shortest_path(m.mesh, -1, right, path.data(), path.size(), &copied) == SMAP_ERROR_INDEX_OUT_OF_RANGE);
    CHECK(smap_shortest_path(nullptr, left, right, path.data(), path.size(), &copied) == SMAP_ERROR_INVALID_HANDLE);

    // Two separate triangles: no path from one to the other.
    const double two[18] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 0, 0, 6, 0, 0, 5, 1, 0};
    const int32_t faces[6] = {0, 1, 2, 3, 4, 5};
    MeshHandle apart;
    REQUIRE(smap_mesh_create(two, 6, faces, 2, nullptr, &apart.mesh) == SMAP_OK);
    CHECK(smap_shortest_path(apart.mesh, 0, 4, path.data(), path.size(), &copied) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(std::string(smap_last_error()).find("cannot be reached") != std::string::npos);
}

TEST_CASE("topology_c_abi_handle_tunnel_and_homology_loops_and_errors") {
    MeshHandle torus;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_TORUS, 64, 2.0, 0.7, 0.0, &torus.mesh) == SMAP_OK);
    LoopsHandle ht;
    REQUIRE(smap_loops_compute(torus.mesh, SMAP_LOOPS_HANDLE_TUNNEL, -1, nullptr, nullptr, &ht.loops) == SMAP_OK);
    size_t count = 0;
    REQUIRE(smap_loops_count(ht.loops, &count) == SMAP_OK);
    REQUIRE(count == 2);
    int32_t role0 = -1, role1 = -1;
    REQUIRE(smap_loops_role(ht.loops, 0, &role0) == SMAP_OK);
    REQUIRE(smap_loops_role(ht.loops, 1, &role1) == SMAP_OK);
    CHECK(role0 == SMAP_LOOP_HANDLE);
    CHECK(role1 == SMAP_LOOP_TUNNEL);
    double handle = 0, tunnel = 0;
    REQUIRE(smap_loops_length(ht.loops, 0, &handle) == SMAP_OK);
    REQUIRE(smap_loops_length(ht.loops, 1, &tunnel) == SMAP_OK);
    CHECK(handle < tunnel);
    MeshHandle disk;
    CHECK(smap_loops_cut_to_disk(ht.loops, nullptr, nullptr, &disk.mesh) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(std::string(smap_last_error()).find("SMAP_LOOPS_SYSTEM") != std::string::npos);

    LoopsHandle homology;
    REQUIRE(smap_loops_compute(torus.mesh, SMAP_LOOPS_HOMOLOGY, 0, nullptr, nullptr, &homology.loops) == SMAP_OK);
    REQUIRE(smap_loops_count(homology.loops, &count) == SMAP_OK);
    CHECK(count == 2);

    // A sphere has no loops: an empty set, not an error.
    MeshHandle sphere;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ICOSPHERE, 2, 1.0, 0.0, 0.0, &sphere.mesh) == SMAP_OK);
    LoopsHandle none;
    REQUIRE(smap_loops_compute(sphere.mesh, SMAP_LOOPS_SYSTEM, -1, nullptr, nullptr, &none.loops) == SMAP_OK);
    REQUIRE(smap_loops_count(none.loops, &count) == SMAP_OK);
    CHECK(count == 0);
    int32_t base = 0;
    REQUIRE(smap_loops_base_vertex(none.loops, &base) == SMAP_OK);
    CHECK(base == -1);

    // Bad input.
    smap_loops* out = nullptr;
    CHECK(smap_loops_compute(nullptr, SMAP_LOOPS_SYSTEM, -1, nullptr, nullptr, &out) == SMAP_ERROR_INVALID_HANDLE);
    CHECK(smap_loops_compute(torus.mesh, 7, -1, nullptr, nullptr, &out) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(smap_loops_compute(torus.mesh, SMAP_LOOPS_SYSTEM, -1, cancel_at_once, nullptr, &out) == SMAP_ERROR_CANCELLED);
    CHECK(out == nullptr);
    CHECK(smap_loops_count(reinterpret_cast<smap_loops*>(torus.mesh), &count) == SMAP_ERROR_INVALID_HANDLE);
    CHECK(smap_loops_copy_loop(ht.loops, 5, nullptr, 0) == SMAP_ERROR_INDEX_OUT_OF_RANGE);
    MeshHandle tube;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_CYLINDER, 16, 1.0, 2.0, 0.0, &tube.mesh) == SMAP_OK);
    CHECK(smap_loops_compute(tube.mesh, SMAP_LOOPS_HANDLE_TUNNEL, -1, nullptr, nullptr, &out) == SMAP_ERROR_WRONG_TOPOLOGY);
    smap_loops_destroy(nullptr);
    // A destroyed handle stays invalid.
    smap_loops* doomed = nullptr;
    REQUIRE(smap_loops_compute(torus.mesh, SMAP_LOOPS_HOMOLOGY, -1, nullptr, nullptr, &doomed) == SMAP_OK);
    smap_loops_destroy(doomed);
    CHECK(smap_loops_count(doomed, &count) == SMAP_ERROR_INVALID_HANDLE);
}

}  // TEST_SUITE
