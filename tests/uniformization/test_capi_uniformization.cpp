#include <smap.h>

#include "test_support.h"
#include "core/numbers.h"

#include <doctest.h>

#include "capi/capi_handles.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

namespace {

using smap::test::MeshHandle;
using smap::test::LayoutHandle;
using smap::test::cancel_at_once;


int count_calls(void* user, double) {
    ++*static_cast<int*>(user);
    return 0;
}

using Complex = std::complex<double>;

Complex apply_moebius(const double* m, Complex z) {  // not "apply": ADL would find std::apply
    const Complex a(m[0], m[1]), b(m[2], m[3]), c(m[4], m[5]), d(m[6], m[7]);
    return (a * z + b) / (c * z + d);
}

}  // namespace

TEST_SUITE("uniformization") {

TEST_CASE("c_abi_uniformization_metric_of_a_genus_2_surface_has_area_4_pi") {
    MeshHandle m;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_GENUS_G, 20, 2.0, 0.0, 0.0, &m.mesh) == SMAP_OK);
    size_t n = 0, f = 0;
    REQUIRE(smap_mesh_vertex_count(m.mesh, &n) == SMAP_OK);
    REQUIRE(smap_mesh_triangle_count(m.mesh, &f) == SMAP_OK);
    std::vector<double> u(n), lengths(3 * f);
    smap_uniformization_info info;
    int calls = 0;
    REQUIRE(smap_uniformization_metric(m.mesh, nullptr, count_calls, &calls, u.data(), u.size(), lengths.data(),
                                       lengths.size(), &info) == SMAP_OK);
    CHECK(calls > 0);
    CHECK(info.genus == 2);
    CHECK(info.geometry == SMAP_GEOMETRY_HYPERBOLIC);
    CHECK(info.converged == 1);
    CHECK(info.residual <= 1e-10);
    CHECK(info.total_area == doctest::Approx(4 * smap::kPi).epsilon(1e-6));
    // Gauss-Bonnet from the returned lengths alone (L'Huilier), not from the solver's figure.
    double area = 0.0;
    for (size_t t = 0; t < f; ++t) {
        const double a = lengths[3 * t], b = lengths[3 * t + 1], c = lengths[3 * t + 2], s = 0.5 * (a + b + c);
        area += 4.0 * std::atan(std::sqrt(
                          std::max(0.0, std::tanh(s / 2) * std::tanh((s - a) / 2) * std::tanh((s - b) / 2) * std::tanh((s - c) / 2))));
    }
    CAPTURE(area);
    CHECK(std::abs(area / (4 * smap::kPi) - 1.0) < 1e-8);
    // Small buffers and cancellation.
    CHECK(smap_uniformization_metric(m.mesh, nullptr, nullptr, nullptr, u.data(), n - 1, nullptr, 0, nullptr) ==
          SMAP_ERROR_BUFFER_TOO_SMALL);
    CHECK(smap_uniformization_metric(m.mesh, nullptr, cancel_at_once, nullptr, u.data(), n, nullptr, 0, nullptr) ==
          SMAP_ERROR_CANCELLED);
    // Too few iterations: the best metric with NOT_CONVERGED.
    smap_uniformization_options o;
    REQUIRE(smap_uniformization_options_default(&o) == SMAP_OK);
    CHECK(o.tolerance == 1e-10);
    o.max_iterations = 1;
    CHECK(smap_uniformization_metric(m.mesh, &o, nullptr, nullptr, u.data(), n, nullptr, 0, &info) == SMAP_ERROR_NOT_CONVERGED);
    CHECK(info.converged == 0);
    CHECK(info.iterations == 1);
    CHECK(std::string(smap_last_error()).find("residual") != std::string::npos);
}

TEST_CASE("c_abi_uniformization_flip_policy_decides_whether_a_near_flat_mesh_converges") {
    const smap::Mesh torus = smap::test::jittered_torus(1.0, 0.4, 60, 20, 0.49, 1);
    std::vector<double> positions;
    std::vector<int32_t> faces;
    for (const auto& p : torus.positions) positions.insert(positions.end(), {p.x(), p.y(), p.z()});
    for (const auto& f : torus.faces) faces.insert(faces.end(), {f[0], f[1], f[2]});
    MeshHandle m;
    REQUIRE(smap_mesh_create(positions.data(), torus.positions.size(), faces.data(), torus.faces.size(), nullptr,
                             &m.mesh) == SMAP_OK);
    smap_uniformization_options o;
    REQUIRE(smap_uniformization_options_default(&o) == SMAP_OK);
    CHECK(o.flips == SMAP_FLIPS_AUTO);
    CHECK(o.max_refinements == 0);
    std::vector<double> u(torus.positions.size()), lengths(3 * torus.faces.size());
    smap_uniformization_info info;
    o.flips = SMAP_FLIPS_NEVER;
    CHECK(smap_uniformization_metric(m.mesh, &o, nullptr, nullptr, u.data(), u.size(), nullptr, 0, &info) ==
          SMAP_ERROR_NOT_CONVERGED);
    CHECK(info.degenerate_faces > 0);
    CHECK(std::string(smap_last_error()).find("degenerate faces") != std::string::npos);
    o.flips = SMAP_FLIPS_AUTO;
    CHECK(smap_uniformization_metric(m.mesh, &o, nullptr, nullptr, u.data(), u.size(), lengths.data(), lengths.size(),
                                     &info) == SMAP_OK);
    CHECK(info.converged == 1);
    CHECK(info.flips > 0);
    CHECK(info.inexact_edges == 0);
    CHECK(info.degenerate_faces == 0);
    LayoutHandle layout;
    REQUIRE(smap_uniformize(m.mesh, &o, nullptr, nullptr, &layout.layout) == SMAP_OK);
    REQUIRE(smap_layout_info(layout.layout, &info) == SMAP_OK);
    CHECK(info.side_count == 4);
    CHECK(info.max_gluing_error < 1e-8);
    o.flips = 7;
    CHECK(smap_uniformization_metric(m.mesh, &o, nullptr, nullptr, u.data(), u.size(), nullptr, 0, nullptr) ==
          SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(std::string(smap_last_error()).find("flip policy") != std::string::npos);
    o.flips = SMAP_FLIPS_AUTO;
    o.max_refinements = -1;
    CHECK(smap_uniformize(m.mesh, &o, nullptr, nullptr, &layout.layout) == SMAP_ERROR_INVALID_ARGUMENT);
}

TEST_CASE("c_abi_uniformize_lays_out_a_torus_with_gluing_translations") {
    MeshHandle m;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_TORUS, 32, 1.0, 0.4, 0.0, &m.mesh) == SMAP_OK);
    LayoutHandle l;
    REQUIRE(smap_uniformize(m.mesh, nullptr, nullptr, nullptr, &l.layout) == SMAP_OK);
    smap_uniformization_info info;
    REQUIRE(smap_layout_info(l.layout, &info) == SMAP_OK);
    CHECK(info.genus == 1);
    CHECK(info.geometry == SMAP_GEOMETRY_FLAT);
    CHECK(info.side_count == 4);
    CHECK(info.max_gluing_error < 1e-8);
    CHECK(info.relation_error < 1e-8);
    std::vector<double> corners(2 * info.side_count), deck(8 * info.side_count);
    std::vector<int32_t> partners(info.side_count);
    REQUIRE(smap_layout_copy_sides(l.layout, corners.data(), corners.size(), partners.data(), partners.size(), deck.data(),
                                   deck.size()) == SMAP_OK);
    // T_s takes the end of the partner side (its next corner) to the start of side s.
    for (size_t s = 0; s < info.side_count; ++s) {
        const size_t p = size_t(partners[s]), p_end = (p + 1) % info.side_count;
        const Complex image = apply_moebius(&deck[8 * s], Complex(corners[2 * p_end], corners[2 * p_end + 1]));
        CHECK(std::abs(image - Complex(corners[2 * s], corners[2 * s + 1])) < 1e-8);
        CHECK(deck[8 * s + 4] == 0.0);  // c = 0: a translation
    }
    std::vector<double> uv(6 * info.face_count), xyz(3 * info.vertex_count), lengths(3 * info.face_count);
    std::vector<int32_t> faces(3 * info.face_count);
    REQUIRE(smap_layout_copy_corner_positions(l.layout, uv.data(), uv.size()) == SMAP_OK);
    REQUIRE(smap_layout_copy_surface(l.layout, xyz.data(), xyz.size(), faces.data(), faces.size()) == SMAP_OK);
    REQUIRE(smap_layout_copy_metric(l.layout, nullptr, 0, lengths.data(), lengths.size()) == SMAP_OK);
    // The layout's triangles are congruent to the metric's.
    double worst = 0.0;
    for (size_t h = 0; h < 3 * info.face_count; ++h) {
        const size_t f = h / 3, k = h % 3, k1 = (k + 1) % 3;
        const double laid = std::hypot(uv[6 * f + 2 * k1] - uv[6 * f + 2 * k], uv[6 * f + 2 * k1 + 1] - uv[6 * f + 2 * k + 1]);
        worst = std::max(worst, std::abs(laid - lengths[h]));
    }
    CHECK(worst < 1e-10);
    // Edges on a side: their two layout copies differ by that side's translation.
    std::vector<int32_t> edge_side(3 * info.face_count);
    REQUIRE(smap_layout_copy_edge_sides(l.layout, edge_side.data(), edge_side.size()) == SMAP_OK);
    size_t on_sides = 0;
    for (int32_t s : edge_side) on_sides += s >= 0;
    CHECK(on_sides > 0);
    CHECK(on_sides % 2 == 0);  // every cut edge appears on a side and on its partner
    const double w[3] = {1.0, 0.0, 0.0};
    double at[2];
    REQUIRE(smap_layout_locate(l.layout, 5, w, at) == SMAP_OK);
    CHECK(at[0] == doctest::Approx(uv[30]));
    CHECK(at[1] == doctest::Approx(uv[31]));
    // A flat layout is affine on each face: an interior point is the same combination of the
    // face's corner positions, in every face.
    const double inside[3] = {0.2, 0.3, 0.5};
    double worst_inside = 0.0;
    for (size_t f = 0; f < info.face_count; ++f) {
        REQUIRE(smap_layout_locate(l.layout, int32_t(f), inside, at) == SMAP_OK);
        double expected[2] = {0.0, 0.0};
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 2; ++c) expected[c] += inside[k] * uv[6 * f + 2 * size_t(k) + size_t(c)];
        worst_inside = std::max(worst_inside, std::hypot(at[0] - expected[0], at[1] - expected[1]));
    }
    CHECK(worst_inside < 1e-12);
    CHECK(smap_layout_locate(l.layout, int32_t(info.face_count), w, at) == SMAP_ERROR_INDEX_OUT_OF_RANGE);
}

TEST_CASE("c_abi_uniformize_refuses_genus_zero_and_stale_handles") {
    MeshHandle sphere;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_ICOSPHERE, 2, 1.0, 0.0, 0.0, &sphere.mesh) == SMAP_OK);
    smap_layout* layout = nullptr;
    CHECK(smap_uniformize(sphere.mesh, nullptr, nullptr, nullptr, &layout) == SMAP_ERROR_WRONG_TOPOLOGY);
    CHECK(layout == nullptr);
    CHECK(std::string(smap_last_error()).find("sphere map") != std::string::npos);
    smap_uniformization_info info;
    CHECK(smap_layout_info(nullptr, &info) == SMAP_ERROR_INVALID_HANDLE);
    MeshHandle torus;
    REQUIRE(smap_mesh_primitive(SMAP_PRIMITIVE_TORUS, 16, 1.0, 0.4, 0.0, &torus.mesh) == SMAP_OK);
    REQUIRE(smap_uniformize(torus.mesh, nullptr, nullptr, nullptr, &layout) == SMAP_OK);
    smap_layout_destroy(layout);
    CHECK(smap_layout_info(layout, &info) == SMAP_ERROR_INVALID_HANDLE);
    smap_layout_destroy(nullptr);
    smap_uniformization_options o;
    smap_uniformization_options_default(&o);
    o.solver = 7;
    CHECK(smap_uniformize(torus.mesh, &o, nullptr, nullptr, &layout) == SMAP_ERROR_INVALID_ARGUMENT);
}

}  // TEST_SUITE
