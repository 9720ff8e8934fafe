#include <smap.h>

#include <doctest.h>

#include "capi/capi_handles.h"
#include "test_support.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {

using smap::test::MeshHandle;
using smap::test::cancel_at_once;

size_t vertex_count(const smap_mesh* m) {
    size_t n = 0;
    REQUIRE(smap_mesh_vertex_count(m, &n) == SMAP_OK);
    return n;
}

}  // namespace

TEST_SUITE("conformal") {

TEST_CASE("c_abi_annulus_map_reports_the_modulus") {
    MeshHandle m;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ANNULUS, 128, 1.0, 3.0, 0.0, &m.mesh) == SMAP_OK);
    std::vector<double> uv(2 * vertex_count(m.mesh));
    smap_conformal_report report;
    REQUIRE(smap_annulus_map(m.mesh, nullptr, nullptr, nullptr, uv.data(), uv.size(), &report) == SMAP_OK);
    CHECK(report.modulus == doctest::Approx(3.0).epsilon(1e-3));
    CHECK(report.method == SMAP_ANNULUS_CONJUGATE);
    CHECK(report.distortion.bijective == 1);
    CHECK(report.distortion.flipped_count == 0);
    CHECK(report.distortion.mean_dilatation < 1.01);
    CHECK(std::abs(uv[2 * size_t(report.marker) + 1]) < 1e-12);  // marker on the positive real axis
}

TEST_CASE("c_abi_refined_maps_return_the_surface_and_the_image_they_are_certified_on") {
    // A mesh the sphere map embeds on its own triangles: the surface is the mesh and the image
    // the buffer call's points.
    {
        MeshHandle m, surface, image;
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ICOSPHERE, 2, 1.0, 0.0, 0.0, &m.mesh) == SMAP_OK);
        const size_t n = vertex_count(m.mesh);
        std::vector<double> xyz(3 * n), image_xyz(3 * n);
        REQUIRE(smap_sphere_map(m.mesh, nullptr, nullptr, nullptr, xyz.data(), xyz.size(), nullptr) == SMAP_OK);
        smap_conformal_report report;
        REQUIRE(smap_sphere_map_refined(m.mesh, nullptr, nullptr, nullptr, &surface.mesh, &image.mesh, &report) == SMAP_OK);
        REQUIRE(vertex_count(surface.mesh) == n);
        REQUIRE(vertex_count(image.mesh) == n);
        REQUIRE(smap_mesh_copy_positions(image.mesh, image_xyz.data(), image_xyz.size()) == SMAP_OK);
        CHECK(image_xyz == xyz);
        CHECK(report.distortion.bijective == 1);
    }
    // Missing outputs are an argument error, with both handles left NULL.
    {
        MeshHandle m;
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_DISK, 8, 1.0, 0.0, 0.0, &m.mesh) == SMAP_OK);
        smap_mesh* surface = nullptr;
        CHECK(smap_disk_map_refined(m.mesh, nullptr, nullptr, nullptr, &surface, nullptr, nullptr) ==
              SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(surface == nullptr);
        CHECK(std::string(smap_last_error()).find("image_out") != std::string::npos);
    }
    // The decimated knight (coarse, obtuse) is embedded only on the common subdivision: the
    // buffer call refuses, the refined call returns the refined surface, checked here from the
    // two meshes alone.
    const std::string path = smap::test::corpus_path("decimated-knight.off");
    if (path.empty()) {
        MESSAGE("skipped: ../shared/meshes/decimated-knight.off not found");
        return;
    }
    MeshHandle m, surface, image;
    REQUIRE(smap_mesh_load(path.c_str(), nullptr, &m.mesh) == SMAP_OK);
    const size_t n = vertex_count(m.mesh);
    std::vector<double> xyz(3 * n);
    CHECK(smap_sphere_map(m.mesh, nullptr, nullptr, nullptr, xyz.data(), xyz.size(), nullptr) == SMAP_ERROR_NOT_BIJECTIVE);
    CHECK(std::string(smap_last_error()).find("_map_refined") != std::string::npos);
    smap_conformal_report report;
    REQUIRE(smap_sphere_map_refined(m.mesh, nullptr, nullptr, nullptr, &surface.mesh, &image.mesh, &report) == SMAP_OK);
    const size_t refined = vertex_count(surface.mesh);
    CAPTURE(refined);
    CHECK(refined > n);
    REQUIRE(vertex_count(image.mesh) == refined);
    std::vector<double> input_positions(3 * n), surface_positions(3 * refined), image_positions(3 * refined);
    REQUIRE(smap_mesh_copy_positions(m.mesh, input_positions.data(), input_positions.size()) == SMAP_OK);
    REQUIRE(smap_mesh_copy_positions(surface.mesh, surface_positions.data(), surface_positions.size()) == SMAP_OK);
    REQUIRE(smap_mesh_copy_positions(image.mesh, image_positions.data(), image_positions.size()) == SMAP_OK);
    CHECK(std::equal(input_positions.begin(), input_positions.end(), surface_positions.begin()));  // input first
    size_t surface_triangles = 0, image_triangles = 0;
    REQUIRE(smap_mesh_triangle_count(surface.mesh, &surface_triangles) == SMAP_OK);
    REQUIRE(smap_mesh_triangle_count(image.mesh, &image_triangles) == SMAP_OK);
    REQUIRE(surface_triangles == image_triangles);
    std::vector<int32_t> surface_faces(3 * surface_triangles), image_faces(3 * image_triangles);
    REQUIRE(smap_mesh_copy_triangles(surface.mesh, surface_faces.data(), surface_faces.size()) == SMAP_OK);
    REQUIRE(smap_mesh_copy_triangles(image.mesh, image_faces.data(), image_faces.size()) == SMAP_OK);
    CHECK(surface_faces == image_faces);
    for (size_t v = 0; v < refined; ++v)
        CHECK(std::abs(std::hypot(image_positions[3 * v], image_positions[3 * v + 1], image_positions[3 * v + 2]) - 1.0) < 1e-12);
    // Measured again from the two meshes: no flip, degree one.
    smap_distortion d;
    REQUIRE(smap_mesh_image_distortion(surface.mesh, image_positions.data(), 3, image_positions.size(), &d) == SMAP_OK);
    CHECK(d.bijective == 1);
    CHECK(d.flipped_count == 0);
    CHECK(report.distortion.bijective == 1);
}

TEST_CASE("c_abi_disk_map_writes_points_in_the_unit_disk") {
    MeshHandle m;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_DISK, 32, 2.0, 0.0, 0.0, &m.mesh) == SMAP_OK);
    std::vector<double> uv(2 * vertex_count(m.mesh));
    smap_disk_map_options o;
    REQUIRE(smap_disk_map_options_default(&o) == SMAP_OK);
    for (int method : {SMAP_DISK_FAST, SMAP_DISK_DOUBLE_COVER}) {
        o.method = method;
        smap_conformal_report report;
        REQUIRE(smap_disk_map(m.mesh, &o, nullptr, nullptr, uv.data(), uv.size(), &report) == SMAP_OK);
        CHECK(report.method == method);
        CHECK(report.converged == 1);
        CHECK(report.distortion.bijective == 1);
        for (size_t i = 0; i < uv.size() / 2; ++i) CHECK(std::hypot(uv[2 * i], uv[2 * i + 1]) <= 1.0 + 1e-12);
        CHECK(std::hypot(uv[2 * size_t(report.marker)], uv[2 * size_t(report.marker) + 1]) < 1e-12);
        // The exact answer: z / 2 (the marker is the centre), turned by the normalization; the
        // turn is read off the farthest vertex from the centre, then every vertex is compared.
        std::vector<double> xyz(3 * vertex_count(m.mesh));
        REQUIRE(smap_mesh_copy_positions(m.mesh, xyz.data(), xyz.size()) == SMAP_OK);
        REQUIRE(std::hypot(xyz[3 * size_t(report.marker)], xyz[3 * size_t(report.marker) + 1]) < 1e-12);
        size_t far = 0;
        for (size_t i = 0; i < uv.size() / 2; ++i)
            if (std::hypot(xyz[3 * i], xyz[3 * i + 1]) > std::hypot(xyz[3 * far], xyz[3 * far + 1])) far = i;
        const double turn = std::atan2(uv[2 * far + 1], uv[2 * far]) - std::atan2(xyz[3 * far + 1], xyz[3 * far]);
        double worst = 0.0;
        for (size_t i = 0; i < uv.size() / 2; ++i) {
            const double x = 0.5 * xyz[3 * i], y = 0.5 * xyz[3 * i + 1];
            const double ex = std::cos(turn) * x - std::sin(turn) * y, ey = std::sin(turn) * x + std::cos(turn) * y;
            worst = std::max(worst, std::hypot(uv[2 * i] - ex, uv[2 * i + 1] - ey));
        }
        CAPTURE(method);
        CAPTURE(worst);
        // Measured at resolution 32: 8.2e-4 (fast) and 4.0e-3 (double cover); twice that is
        // allowed.
        CHECK(worst < (method == SMAP_DISK_FAST ? 1.6e-3 : 8e-3));
    }
}

TEST_CASE("c_abi_sphere_map_of_a_torus_is_wrong_topology_and_leaves_the_buffer") {
    MeshHandle m;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_TORUS, 24, 2.0, 0.5, 0.0, &m.mesh) == SMAP_OK);
    std::vector<double> xyz(3 * vertex_count(m.mesh), 7.0);
    CHECK(smap_sphere_map(m.mesh, nullptr, nullptr, nullptr, xyz.data(), xyz.size(), nullptr) == SMAP_ERROR_WRONG_TOPOLOGY);
    CHECK(std::string(smap_last_error()).find("got genus 1, 0 boundary loops, 1 component") != std::string::npos);
    for (double x : xyz) CHECK(x == 7.0);
}

TEST_CASE("c_abi_heat_flow_not_converged_still_returns_the_best_result") {
    MeshHandle m;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ELLIPSOID, 24, 1.0, 1.5, 2.0, &m.mesh) == SMAP_OK);
    std::vector<double> xyz(3 * vertex_count(m.mesh), 0.0);
    smap_sphere_map_options o;
    REQUIRE(smap_sphere_map_options_default(&o) == SMAP_OK);
    o.method = SMAP_SPHERE_HEAT_FLOW;
    o.max_iterations = 1;
    smap_conformal_report report;
    CHECK(smap_sphere_map(m.mesh, &o, nullptr, nullptr, xyz.data(), xyz.size(), &report) == SMAP_ERROR_NOT_CONVERGED);
    CHECK(report.converged == 0);
    CHECK(report.residual > o.tolerance);
    for (size_t i = 0; i < xyz.size() / 3; ++i)
        CHECK(std::sqrt(xyz[3 * i] * xyz[3 * i] + xyz[3 * i + 1] * xyz[3 * i + 1] + xyz[3 * i + 2] * xyz[3 * i + 2]) ==
              doctest::Approx(1.0).epsilon(1e-12));
    // With the default cap the same map converges.
    o.max_iterations = 1000;
    CHECK(smap_sphere_map(m.mesh, &o, nullptr, nullptr, xyz.data(), xyz.size(), &report) == SMAP_OK);
    CHECK(report.converged == 1);
    CHECK(report.residual <= o.tolerance);
}

TEST_CASE("c_abi_conformal_maps_check_buffers_and_cancel") {
    MeshHandle m;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_DISK, 16, 1.0, 0.0, 0.0, &m.mesh) == SMAP_OK);
    std::vector<double> uv(2 * vertex_count(m.mesh));
    CHECK(smap_disk_map(m.mesh, nullptr, nullptr, nullptr, uv.data(), uv.size() - 1, nullptr) == SMAP_ERROR_BUFFER_TOO_SMALL);
    CHECK(smap_disk_map(nullptr, nullptr, nullptr, nullptr, uv.data(), uv.size(), nullptr) == SMAP_ERROR_INVALID_HANDLE);
    CHECK(smap_disk_map(m.mesh, nullptr, cancel_at_once, nullptr, uv.data(), uv.size(), nullptr) == SMAP_ERROR_CANCELLED);
    CHECK(smap_annulus_map(m.mesh, nullptr, nullptr, nullptr, uv.data(), uv.size(), nullptr) == SMAP_ERROR_WRONG_TOPOLOGY);
}

TEST_CASE("c_abi_harmonic_map_onto_a_triangle_and_distortion_of_the_identity") {
    MeshHandle m;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_DISK, 24, 1.0, 0.0, 0.0, &m.mesh) == SMAP_OK);
    const size_t n = vertex_count(m.mesh);
    // The identity of the planar disk is conformal.
    std::vector<double> xyz(3 * n), xy(2 * n);
    REQUIRE(smap_mesh_copy_positions(m.mesh, xyz.data(), xyz.size()) == SMAP_OK);
    for (size_t i = 0; i < n; ++i) {
        xy[2 * i] = xyz[3 * i];
        xy[2 * i + 1] = xyz[3 * i + 1];
    }
    smap_distortion d;
    REQUIRE(smap_mesh_image_distortion(m.mesh, xy.data(), 2, xy.size(), &d) == SMAP_OK);
    CHECK(d.max_dilatation == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(d.bijective == 1);
    CHECK(smap_mesh_image_distortion(m.mesh, xy.data(), 4, xy.size(), &d) == SMAP_ERROR_INVALID_ARGUMENT);
    // Three boundary corners onto a triangle.
    smap_harmonic_map_options o;
    REQUIRE(smap_harmonic_map_options_default(&o) == SMAP_OK);
    std::vector<int32_t> boundary;
    for (size_t i = 0; i < n; ++i)
        if (std::abs(std::hypot(xyz[3 * i], xyz[3 * i + 1]) - 1.0) < 1e-9) boundary.push_back(int32_t(i));
    // Boundary vertices sorted by angle run counter-clockwise like the boundary loop.
    std::sort(boundary.begin(), boundary.end(), [&](int32_t a, int32_t b) {
        return std::atan2(xyz[3 * size_t(a) + 1], xyz[3 * size_t(a)]) < std::atan2(xyz[3 * size_t(b) + 1], xyz[3 * size_t(b)]);
    });
    const int32_t corners[3] = {boundary[0], boundary[boundary.size() / 3], boundary[2 * boundary.size() / 3]};
    const double positions[6] = {0, 0, 1, 0, 0, 1};
    o.corners = corners;
    o.corner_positions = positions;
    o.corner_count = 3;
    smap_conformal_report report;
    REQUIRE(smap_harmonic_map(m.mesh, &o, nullptr, nullptr, xy.data(), xy.size(), &report) == SMAP_OK);
    CHECK(report.distortion.bijective == 1);
    CHECK(xy[2 * size_t(corners[1])] == 1.0);
    CHECK(xy[2 * size_t(corners[1]) + 1] == 0.0);
}

}  // TEST_SUITE
