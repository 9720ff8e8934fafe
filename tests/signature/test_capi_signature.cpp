// The C ABI of the signature module (include/smap.h, "Curve signatures, curve matching and
// conformal shape comparison").
#include <smap.h>

#include <doctest.h>

#include "capi/capi_handles.h"
#include "mesh/primitives.h"
#include "signature/signature.h"
#include "mesh/hand_meshes.h"
#include "signature_fixtures.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace {

using smap::test::MeshHandle;
using smap::test::SignatureHandle;

std::vector<int32_t> parallel(int resolution, int band) {
    std::vector<int32_t> ring;
    for (int v : smap::test::uv_sphere_parallel(resolution, band)) ring.push_back(v);
    return ring;
}

}  // namespace

TEST_SUITE("signature") {
    TEST_CASE("c_abi_signature_agrees_with_the_library_and_round_trips_through_samples") {
        MeshHandle m;
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_UV_SPHERE, 32, 1.0, 0.0, 0.0, &m.mesh) == SMAP_OK);
        const std::vector<int32_t> curve = parallel(32, 5);
        smap_signature_options o;
        REQUIRE(smap_signature_options_default(&o) == SMAP_OK);
        CHECK(o.samples == 512);
        o.samples = 256;
        o.marker = 0;
        SignatureHandle s;
        REQUIRE(smap_signature_compute(m.mesh, curve.data(), curve.size(), &o, nullptr, nullptr, &s.signature) ==
                SMAP_OK);
        smap_signature_info info;
        REQUIRE(smap_signature_get_info(s.signature, &info) == SMAP_OK);
        CHECK(info.sample_count == 256);
        CHECK(info.closed_surface == 1);
        CHECK(info.plus_side_left == 1);
        CHECK(info.marker == 0);
        std::vector<double> samples(256), density(256);
        REQUIRE(smap_signature_samples(s.signature, samples.data(), samples.size()) == SMAP_OK);
        REQUIRE(smap_signature_density(s.signature, density.data(), density.size()) == SMAP_OK);
        smap::signature::SignatureOptions so;
        so.samples = 256;
        so.marker = 0;
        const smap::signature::CurveSignature direct = smap::signature::curve_signature(
            smap::make_uv_sphere(1.0, 32), std::vector<int>(curve.begin(), curve.end()), so);
        CHECK(samples == direct.samples);
        CHECK(density == direct.density);
        // Too small a buffer: the status, and the buffer untouched.
        std::vector<double> small(10, -7.0);
        CHECK(smap_signature_samples(s.signature, small.data(), small.size()) == SMAP_ERROR_BUFFER_TOO_SMALL);
        CHECK(small == std::vector<double>(10, -7.0));

        SignatureHandle copy;
        REQUIRE(smap_signature_from_samples(samples.data(), samples.size(), &copy.signature) == SMAP_OK);
        smap_signature_fit fit, fit_samples;
        REQUIRE(smap_signature_distance(s.signature, copy.signature, nullptr, &fit) == SMAP_OK);
        CHECK(fit.distance < 1e-9);
        CHECK(fit.converged == 1);
        const std::vector<int32_t> other_curve = parallel(32, 10);
        SignatureHandle other;
        REQUIRE(smap_signature_compute(m.mesh, other_curve.data(), other_curve.size(), &o, nullptr, nullptr,
                                       &other.signature) == SMAP_OK);
        std::vector<double> other_samples(256);
        REQUIRE(smap_signature_samples(other.signature, other_samples.data(), other_samples.size()) == SMAP_OK);
        REQUIRE(smap_signature_distance(s.signature, other.signature, nullptr, &fit) == SMAP_OK);
        REQUIRE(smap_signature_distance_samples(samples.data(), other_samples.data(), 256, nullptr, &fit_samples) ==
                SMAP_OK);
        CHECK(fit.distance == fit_samples.distance);
        CHECK(fit.distance < 0.05);  // both are circles on a round sphere: Moebius equivalent
    }

    TEST_CASE("c_abi_matching_and_assignment_fill_the_callers_buffers") {
        MeshHandle m;
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_RECTANGLE, 32, 2.0, 1.0, 0.0, &m.mesh) == SMAP_OK);
        const smap::Mesh flat = smap::make_rectangle(2.0, 1.0, 32);
        const std::vector<int> box = smap::test::region_boundary(
            flat, [](const smap::Vec3& p) { return std::abs(p.x() - 1.0) < 0.5 && std::abs(p.y() - 0.5) < 0.3; });
        const std::vector<int> thin = smap::test::region_boundary(
            flat, [](const smap::Vec3& p) { return std::abs(p.x() - 1.0) < 0.8 && std::abs(p.y() - 0.5) < 0.12; });
        SignatureHandle a0, a1;
        const std::vector<int32_t> c0(box.begin(), box.end()), c1(thin.begin(), thin.end());
        REQUIRE(smap_signature_compute(m.mesh, c0.data(), c0.size(), nullptr, nullptr, nullptr, &a0.signature) ==
                SMAP_OK);
        REQUIRE(smap_signature_compute(m.mesh, c1.data(), c1.size(), nullptr, nullptr, nullptr, &a1.signature) ==
                SMAP_OK);
        smap_signature_info info;
        REQUIRE(smap_signature_get_info(a0.signature, &info) == SMAP_OK);
        CHECK(info.closed_surface == 0);
        CHECK(info.modulus > 1.0);
        const smap_signature* a[] = {a0.signature, a1.signature};
        const smap_signature* b[] = {a1.signature, a0.signature};
        std::vector<double> cost(4, -1.0);
        std::vector<int32_t> assignment(2, -5);
        double total = -1.0;
        CHECK(smap_match_curves(a, 2, b, 2, nullptr, cost.data(), 3, assignment.data(), 2, &total) ==
              SMAP_ERROR_BUFFER_TOO_SMALL);
        CHECK(cost == std::vector<double>(4, -1.0));
        CHECK(assignment == std::vector<int32_t>(2, -5));
        REQUIRE(smap_match_curves(a, 2, b, 2, nullptr, cost.data(), 4, assignment.data(), 2, &total) == SMAP_OK);
        CHECK(assignment == std::vector<int32_t>{1, 0});
        CHECK(cost[1] < 1e-9);
        CHECK(cost[0] > 0.01);
        CHECK(total < 1e-8);
        const double matrix[] = {4, 1, 3, 2, 0, 5, 3, 2, 2};
        std::vector<int32_t> rows(3);
        REQUIRE(smap_assignment_solve(matrix, 3, 3, rows.data(), rows.size(), &total) == SMAP_OK);
        CHECK(rows == std::vector<int32_t>{1, 0, 2});
        CHECK(total == 5.0);
    }

    TEST_CASE("c_abi_signature_bad_input_names_the_element_and_leaves_outputs_untouched") {
        MeshHandle m;
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_UV_SPHERE, 32, 1.0, 0.0, 0.0, &m.mesh) == SMAP_OK);
        std::vector<int32_t> curve = parallel(32, 5);
        std::swap(curve[3], curve[7]);
        smap_signature* untouched = reinterpret_cast<smap_signature*>(uintptr_t(12345));
        smap_signature* out = untouched;
        CHECK(smap_signature_compute(m.mesh, curve.data(), curve.size(), nullptr, nullptr, nullptr, &out) ==
              SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(std::string(smap_last_error()).find("not joined by an edge") != std::string::npos);
        CHECK(std::string(smap_last_error()).find("curve position 2") != std::string::npos);
        CHECK(out == untouched);
        smap_signature_options o;
        REQUIRE(smap_signature_options_default(&o) == SMAP_OK);
        o.struct_size = 3;
        curve = parallel(32, 5);
        CHECK(smap_signature_compute(m.mesh, curve.data(), curve.size(), &o, nullptr, nullptr, &out) ==
              SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(smap_signature_compute(m.mesh, curve.data(), curve.size(), nullptr, smap::test::cancel_at_once, nullptr,
                                     &out) == SMAP_ERROR_CANCELLED);
        CHECK(out == untouched);
        smap_signature_info info;
        CHECK(smap_signature_get_info(nullptr, &info) == SMAP_ERROR_INVALID_HANDLE);
        CHECK(smap_signature_get_info(reinterpret_cast<smap_signature*>(m.mesh), &info) == SMAP_ERROR_INVALID_HANDLE);
        const double decreasing[8] = {0, 1, 2, 3, 2.5, 4, 5, 6};
        CHECK(smap_signature_from_samples(decreasing, 8, &out) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(std::string(smap_last_error()).find("sample 4") != std::string::npos);

        MeshHandle torus, sphere;
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_TORUS, 24, 1.0, 0.4, 0.0, &torus.mesh) == SMAP_OK);
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ICOSPHERE, 3, 1.0, 0.0, 0.0, &sphere.mesh) == SMAP_OK);
        smap_shape_distance_report report;
        report.distance = -3.0;
        CHECK(smap_shape_distance(sphere.mesh, torus.mesh, nullptr, nullptr, nullptr, &report) ==
              SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(std::string(smap_last_error()).find("genus 0 and 1") != std::string::npos);
        CHECK(report.distance == -3.0);
    }

    TEST_CASE("c_abi_polyline_signature_agrees_with_the_library_and_names_a_bad_point") {
        // The circle of latitude midway between parallels 5 and 6 of the 32-resolution uv sphere,
        // through the midpoints of the edges between them (a meridian edge, then a diagonal).
        MeshHandle m;
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_UV_SPHERE, 32, 1.0, 0.0, 0.0, &m.mesh) == SMAP_OK);
        const smap::Mesh mesh = smap::make_uv_sphere(1.0, 32);
        const double z =
            0.5 * (mesh.positions[size_t(parallel(32, 5)[0])].z() + mesh.positions[size_t(parallel(32, 6)[0])].z());
        std::vector<double> values;
        for (const smap::Vec3& p : mesh.positions) values.push_back(p.z() - z);
        const std::vector<smap::PathPoint> path = smap::test::level_set_path(mesh, values);
        REQUIRE(path.size() == 64);
        std::vector<int32_t> a, b;
        std::vector<double> t;
        for (const smap::PathPoint& p : path) {
            a.push_back(p.a);
            b.push_back(p.b);
            t.push_back(p.t);
        }
        SignatureHandle s;
        REQUIRE(smap_signature_create_polyline(m.mesh, a.data(), b.data(), t.data(), a.size(), nullptr, nullptr,
                                               nullptr, &s.signature) == SMAP_OK);
        const smap::signature::CurveSignature direct = smap::signature::polyline_signature(mesh, path);
        std::vector<double> samples(512);
        REQUIRE(smap_signature_samples(s.signature, samples.data(), samples.size()) == SMAP_OK);
        CHECK(samples == direct.samples);
        size_t count = 0;
        REQUIRE(smap_signature_curve_point_count(s.signature, &count) == SMAP_OK);
        CHECK(count == 64);
        std::vector<double> plus(64), minus(64);
        REQUIRE(smap_signature_curve_angles(s.signature, plus.data(), minus.data(), 64) == SMAP_OK);
        CHECK(plus == direct.plus_angles);
        CHECK(minus == direct.minus_angles);
        smap_signature_info info;
        REQUIRE(smap_signature_get_info(s.signature, &info) == SMAP_OK);
        CHECK(info.marker >= 0);
        CHECK(info.marker < int32_t(mesh.vertex_count()));
        // The vertex form through the same API: every point a vertex, point_b NULL.
        const std::vector<int32_t> ring = parallel(32, 5);
        SignatureHandle cycle, polyline;
        REQUIRE(smap_signature_compute(m.mesh, ring.data(), ring.size(), nullptr, nullptr, nullptr, &cycle.signature) ==
                SMAP_OK);
        REQUIRE(smap_signature_create_polyline(m.mesh, ring.data(), nullptr, nullptr, ring.size(), nullptr, nullptr,
                                               nullptr, &polyline.signature) == SMAP_OK);
        std::vector<double> x(512), y(512);
        REQUIRE(smap_signature_samples(cycle.signature, x.data(), x.size()) == SMAP_OK);
        REQUIRE(smap_signature_samples(polyline.signature, y.data(), y.size()) == SMAP_OK);
        CHECK(x == y);
        // A point on no edge: the error names it; the output is untouched.
        b[3] = a[40];
        smap_signature* untouched = reinterpret_cast<smap_signature*>(uintptr_t(12345));
        smap_signature* out = untouched;
        CHECK(smap_signature_create_polyline(m.mesh, a.data(), b.data(), t.data(), a.size(), nullptr, nullptr, nullptr,
                                             &out) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(std::string(smap_last_error())
                  .find("point 3 (edge (" + std::to_string(a[3]) + ", " + std::to_string(a[40]) + ")") !=
              std::string::npos);
        CHECK(std::string(smap_last_error()).find("is on no edge") != std::string::npos);
        CHECK(smap_signature_create_polyline(m.mesh, a.data(), b.data(), nullptr, a.size(), nullptr, nullptr, nullptr,
                                             &out) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(out == untouched);
        std::vector<double> tiny(3, -1.0);
        CHECK(smap_signature_curve_angles(s.signature, tiny.data(), nullptr, 3) == SMAP_ERROR_BUFFER_TOO_SMALL);
        CHECK(tiny == std::vector<double>(3, -1.0));
    }

    TEST_CASE("c_abi_weil_petersson_metric_gives_the_known_norm_of_a_wiggle_and_refuses_an_unknown_metric") {
        // Psi2 = Psi1 + eps sin(3 Psi1): phi - id = eps sin(3 theta), d_WP = eps sqrt((27 - 3) / 4).
        const int N = 512;
        std::vector<double> a(N), b(N);
        for (int k = 0; k < N; ++k) {
            const double t = 2.0 * M_PI * k / N;
            a[size_t(k)] = t + 0.3 * std::sin(t);
            b[size_t(k)] = a[size_t(k)] + 0.01 * std::sin(3.0 * a[size_t(k)]);
        }
        smap_signature_distance_options o;
        REQUIRE(smap_signature_distance_options_default(&o) == SMAP_OK);
        CHECK(o.metric == SMAP_SIGNATURE_METRIC_L2);
        smap_signature_fit l2, wp;
        REQUIRE(smap_signature_distance_samples(a.data(), b.data(), N, &o, &l2) == SMAP_OK);
        o.metric = SMAP_SIGNATURE_METRIC_WEIL_PETERSSON;
        REQUIRE(smap_signature_distance_samples(a.data(), b.data(), N, &o, &wp) == SMAP_OK);
        const double expected = 0.01 * std::sqrt(6.0);
        CHECK(std::abs(wp.distance - expected) < 1e-3 * expected);
        CHECK(std::abs(wp.distance - l2.distance) > 0.5 * l2.distance);
        CHECK(wp.centre[0] == l2.centre[0]);  // the fit is the L2 fit's
        o.metric = 7;
        CHECK(smap_signature_distance_samples(a.data(), b.data(), N, &o, &wp) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(std::string(smap_last_error()).find("options.metric 7") != std::string::npos);
        // A caller built before `metric` existed: its size is accepted and gets the default, L2.
        o.struct_size = offsetof(smap_signature_distance_options, metric);
        smap_signature_fit old;
        REQUIRE(smap_signature_distance_samples(a.data(), b.data(), N, &o, &old) == SMAP_OK);
        CHECK(old.distance == l2.distance);
    }

    TEST_CASE("c_abi_shape_distance_of_two_spheres_is_small_and_of_a_sphere_and_an_ellipsoid_is_not") {
        MeshHandle a, b, c;
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ICOSPHERE, 3, 1.0, 0.0, 0.0, &a.mesh) == SMAP_OK);
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ICOSPHERE, 4, 2.0, 0.0, 0.0, &b.mesh) == SMAP_OK);
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ELLIPSOID, 32, 2.0, 1.0, 1.0, &c.mesh) == SMAP_OK);
        smap_shape_distance_options o;
        REQUIRE(smap_shape_distance_options_default(&o) == SMAP_OK);
        CHECK(o.beta == 1.0);
        smap_shape_distance_report same, other;
        REQUIRE(smap_shape_distance(a.mesh, b.mesh, &o, nullptr, nullptr, &same) == SMAP_OK);
        REQUIRE(smap_shape_distance(a.mesh, c.mesh, &o, nullptr, nullptr, &other) == SMAP_OK);
        CHECK(same.distance < 0.2 * other.distance);
        CHECK(std::abs(same.distance - std::sqrt(same.energy)) < 1e-12);
        o.beta = -1.0;
        CHECK(smap_shape_distance(a.mesh, b.mesh, &o, nullptr, nullptr, &same) == SMAP_ERROR_INVALID_ARGUMENT);
    }

    TEST_CASE("c_abi_representations_are_computed_once_and_compare_as_the_meshes_do_for_each_genus") {
        MeshHandle ball, big_ball, torus, thin_torus;
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ICOSPHERE, 3, 1.0, 0.0, 0.0, &ball.mesh) == SMAP_OK);
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ICOSPHERE, 4, 2.0, 0.0, 0.0, &big_ball.mesh) == SMAP_OK);
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_TORUS, 48, 1.0, 0.4, 0.0, &torus.mesh) == SMAP_OK);
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_TORUS, 48, 1.0, 0.25, 0.0, &thin_torus.mesh) == SMAP_OK);
        const auto represent = [](const smap_mesh* mesh) {
            smap_representation* r = nullptr;
            REQUIRE(smap_representation_create(mesh, nullptr, nullptr, nullptr, &r) == SMAP_OK);
            return r;
        };
        smap_representation *a = represent(ball.mesh), *b = represent(big_ball.mesh), *t = represent(torus.mesh),
                            *u = represent(thin_torus.mesh);
        int32_t genus = -1;
        REQUIRE(smap_representation_genus(t, &genus) == SMAP_OK);
        CHECK(genus == 1);
        // The same figures as the distance of the meshes, which computes the same representations.
        smap_shape_distance_report by_handles, by_meshes;
        REQUIRE(smap_representation_distance(a, b, nullptr, &by_handles) == SMAP_OK);
        REQUIRE(smap_shape_distance(ball.mesh, big_ball.mesh, nullptr, nullptr, nullptr, &by_meshes) == SMAP_OK);
        CHECK(by_handles.distance == by_meshes.distance);
        REQUIRE(smap_representation_distance(t, u, nullptr, &by_handles) == SMAP_OK);
        REQUIRE(smap_shape_distance(torus.mesh, thin_torus.mesh, nullptr, nullptr, nullptr, &by_meshes) == SMAP_OK);
        CHECK(by_handles.distance == by_meshes.distance);
        CHECK(by_handles.distance > 0.5);
        // Different genera, a representation with lambda against one with log lambda, a stale handle.
        by_handles.distance = -3.0;
        CHECK(smap_representation_distance(a, t, nullptr, &by_handles) == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(std::string(smap_last_error()).find("genus 0 and 1") != std::string::npos);
        CHECK(by_handles.distance == -3.0);
        smap_shape_distance_options linear;
        REQUIRE(smap_shape_distance_options_default(&linear) == SMAP_OK);
        linear.log_conformal_factor = 0;
        smap_representation* l = nullptr;
        REQUIRE(smap_representation_create(big_ball.mesh, &linear, nullptr, nullptr, &l) == SMAP_OK);
        CHECK(smap_representation_distance(a, l, nullptr, &by_handles) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(std::string(smap_last_error()).find("log lambda, the other lambda") != std::string::npos);
        for (smap_representation* r : {a, b, t, u, l}) smap_representation_destroy(r);
        CHECK(smap_representation_genus(a, &genus) == SMAP_ERROR_INVALID_HANDLE);
        CHECK(smap_representation_create(nullptr, nullptr, nullptr, nullptr, &l) == SMAP_ERROR_INVALID_HANDLE);
    }

    TEST_CASE("c_abi_plane_section_of_an_ellipsoid_is_a_simple_cycle_along_its_principal_ellipse") {
        // Semi-axes 2, 1, 0.7 along x, y, z: principal axis 0 is x, axis 2 is z. The section by
        // the plane normal to axis k is the ellipse of the other two semi-axes; the cycle is
        // snapped to vertices within an edge of the plane, on its positive side, and goes once
        // around the axis. Its length is at least the ellipse's, less the chords' shortfall and
        // the narrowing within an edge of the plane (under 2% here), and at most a staircase's,
        // sqrt(2) times it.
        MeshHandle m;
        REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ELLIPSOID, 32, 2.0, 1.0, 0.7, &m.mesh) == SMAP_OK);
        size_t n = 0, t = 0;
        REQUIRE(smap_mesh_vertex_count(m.mesh, &n) == SMAP_OK);
        REQUIRE(smap_mesh_triangle_count(m.mesh, &t) == SMAP_OK);
        std::vector<double> p(3 * n);
        std::vector<int32_t> faces(3 * t);
        REQUIRE(smap_mesh_copy_positions(m.mesh, p.data(), p.size()) == SMAP_OK);
        REQUIRE(smap_mesh_copy_triangles(m.mesh, faces.data(), faces.size()) == SMAP_OK);
        const auto distance = [&](int32_t a, int32_t b) {
            return std::hypot(p[3 * size_t(a)] - p[3 * size_t(b)], p[3 * size_t(a) + 1] - p[3 * size_t(b) + 1],
                              p[3 * size_t(a) + 2] - p[3 * size_t(b) + 2]);
        };
        double longest_edge = 0.0;
        for (size_t f = 0; f < t; ++f)
            for (size_t k = 0; k < 3; ++k)
                longest_edge = std::max(longest_edge, distance(faces[3 * f + k], faces[3 * f + (k + 1) % 3]));
        // Ramanujan's perimeter of the ellipse with semi-axes a, b.
        const auto perimeter = [](double a, double b) {
            return M_PI * (3.0 * (a + b) - std::sqrt((3.0 * a + b) * (a + 3.0 * b)));
        };
        const struct {
            int32_t axis;
            int coordinate;
            double expected;
        } cases[] = {{0, 0, perimeter(1.0, 0.7)}, {2, 2, perimeter(2.0, 1.0)}};
        const auto winding = [&](const std::vector<int32_t>& cycle, int coordinate) {
            const size_t u = size_t(coordinate + 1) % 3, w = size_t(coordinate + 2) % 3;
            double turn = 0.0;
            for (size_t k = 0; k < cycle.size(); ++k) {
                const size_t a = 3 * size_t(cycle[k]), b = 3 * size_t(cycle[(k + 1) % cycle.size()]);
                double step = std::atan2(p[b + w], p[b + u]) - std::atan2(p[a + w], p[a + u]);
                if (step > M_PI) step -= 2.0 * M_PI;
                if (step < -M_PI) step += 2.0 * M_PI;
                turn += step;
            }
            return std::lround(turn / (2.0 * M_PI));
        };
        for (const auto& c : cases) {
            CAPTURE(c.axis);
            size_t count = 0;
            REQUIRE(smap_plane_section(m.mesh, c.axis, nullptr, 0, &count) == SMAP_OK);
            std::vector<int32_t> cycle(n, -1);
            size_t copied = 0;
            REQUIRE(smap_plane_section(m.mesh, c.axis, cycle.data(), cycle.size(), &copied) == SMAP_OK);
            REQUIRE(copied == count);
            cycle.resize(count);
            // The axis's sign is the eigenvector's: the vertices are all on one side, within an edge.
            double lo = INFINITY, hi = -INFINITY, length = 0.0;
            for (size_t k = 0; k < count; ++k) {
                lo = std::min(lo, p[3 * size_t(cycle[k]) + size_t(c.coordinate)]);
                hi = std::max(hi, p[3 * size_t(cycle[k]) + size_t(c.coordinate)]);
                length += distance(cycle[k], cycle[(k + 1) % count]);
            }
            MESSAGE("axis " << c.axis << ": " << count << " vertices, length " << length << ", ellipse " << c.expected
                            << ", coordinate in [" << lo << ", " << hi << "], longest edge " << longest_edge);
            CHECK((lo >= -1e-12 || hi <= 1e-12));
            CHECK(hi - lo <= longest_edge);
            CHECK(length > 0.98 * c.expected);
            CHECK(length < std::sqrt(2.0) * c.expected);
            CHECK(std::abs(winding(cycle, c.coordinate)) == 1);
            // A simple cycle of edges: the signature takes it.
            SignatureHandle s;
            REQUIRE(smap_signature_compute(m.mesh, cycle.data(), cycle.size(), nullptr, nullptr, nullptr,
                                           &s.signature) == SMAP_OK);
            CHECK(smap_plane_section(m.mesh, c.axis, cycle.data(), count - 1, &copied) == SMAP_ERROR_BUFFER_TOO_SMALL);
        }
        size_t count = 0;
        CHECK(smap_plane_section(m.mesh, 3, nullptr, 0, &count) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(std::string(smap_last_error()).find("axis 3") != std::string::npos);
        CHECK(smap_plane_section(nullptr, 0, nullptr, 0, &count) == SMAP_ERROR_INVALID_HANDLE);
        CHECK(smap_plane_section(m.mesh, 0, nullptr, 0, nullptr) == SMAP_ERROR_INVALID_ARGUMENT);
    }

}  // TEST_SUITE
