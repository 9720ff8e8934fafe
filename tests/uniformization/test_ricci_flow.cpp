#include "mesh/connectivity.h"
#include "core/numbers.h"
#include "mesh/editing.h"
#include "mesh/geometry.h"
#include "mesh/primitives.h"
#include "uniformization/ricci_flow.h"
#include "test_support.h"

#include <doctest.h>

#include <cmath>
#include <random>

using namespace smap;
using namespace smap::uniformization;
using smap::test::jittered_torus;

namespace {


double max_angle_sum_error(const Mesh& mesh, const UniformizationMetric& metric) {
    double worst = 0.0;
    for (double s : vertex_angle_sums(mesh, metric.geometry, metric.halfedge_length))
        worst = std::max(worst, std::abs(s - 2.0 * kPi));
    return worst;
}

// Total area of the metric from its edge lengths alone, by formulas that share nothing with the
// solver's angle code: Heron's (flat) or L'Huilier's hyperbolic one,
// tan(area / 4)^2 = tanh(s / 2) tanh((s - a) / 2) tanh((s - b) / 2) tanh((s - c) / 2).
double area_from_lengths(const Mesh& mesh, const UniformizationMetric& metric) {
    double total = 0.0;
    for (int f = 0; f < mesh.face_count(); ++f) {
        const double a = metric.halfedge_length[size_t(3 * f)], b = metric.halfedge_length[size_t(3 * f + 1)],
                     c = metric.halfedge_length[size_t(3 * f + 2)];
        const double s = 0.5 * (a + b + c);
        if (metric.geometry == Geometry::Hyperbolic)
            total += 4.0 * std::atan(std::sqrt(std::max(
                               0.0, std::tanh(s / 2) * std::tanh((s - a) / 2) * std::tanh((s - b) / 2) * std::tanh((s - c) / 2))));
        else
            total += std::sqrt(std::max(0.0, s * (s - a) * (s - b) * (s - c)));
    }
    return total;
}

}  // namespace

TEST_SUITE("uniformization") {

TEST_CASE("uniformization_angle_jacobian_matches_finite_differences_in_both_geometries") {
    const std::array<double, 3> lengths = {0.9, 0.7, 1.1};
    const std::array<double, 3> u = {0.2, -0.3, 0.1};
    for (Geometry g : {Geometry::Euclidean, Geometry::Hyperbolic}) {
        const auto J = angle_jacobian(g, lengths, u);
        for (int m = 0; m < 3; ++m) {
            auto up = u, down = u;
            const double h = 1e-6;
            up[size_t(m)] += h;
            down[size_t(m)] -= h;
            std::array<double, 3> a_up, a_down;
            REQUIRE(triangle_angles(g, scaled_lengths(g, lengths, up), a_up));
            REQUIRE(triangle_angles(g, scaled_lengths(g, lengths, down), a_down));
            for (int i = 0; i < 3; ++i)
                CHECK(J[size_t(i)][size_t(m)] == doctest::Approx((a_up[size_t(i)] - a_down[size_t(i)]) / (2 * h)).epsilon(1e-7));
        }
        // The energy exists: its Hessian (minus this Jacobian, summed per vertex) is symmetric.
        for (int i = 0; i < 3; ++i)
            for (int m = 0; m < 3; ++m) CHECK(J[size_t(i)][size_t(m)] == doctest::Approx(J[size_t(m)][size_t(i)]).epsilon(1e-12));
    }
}

TEST_CASE("uniformization_triangle_angles_sum_to_pi_minus_the_hyperbolic_area") {
    std::array<double, 3> angle;
    // Equilateral hyperbolic triangle of side l: cos A = cosh l / (1 + cosh l).
    const double l = 1.3;
    REQUIRE(triangle_angles(Geometry::Hyperbolic, {l, l, l}, angle));
    CHECK(angle[0] == doctest::Approx(std::acos(std::cosh(l) / (1 + std::cosh(l)))).epsilon(1e-14));
    REQUIRE(triangle_angles(Geometry::Euclidean, {3, 4, 5}, angle));
    CHECK(angle[1] == doctest::Approx(kPi / 2).epsilon(1e-14));  // corner 1 is opposite edge 2 (length 5)
    CHECK_FALSE(triangle_angles(Geometry::Euclidean, {1, 1, 2.5}, angle));
    CHECK(angle[1] == doctest::Approx(kPi));  // opposite the too-long edge 2 (corners 2, 0)
}

TEST_CASE("uniformization_flat_metric_of_tori_of_revolution_has_zero_curvature_and_the_same_area") {
    for (auto Rr : {std::array<double, 2>{1.0, 0.5}, {1.0, 0.3}, {2.0, 1.5}}) {
        const Mesh torus = make_torus(Rr[0], Rr[1], 48);
        const UniformizationMetric metric = uniformization_metric(torus);
        INFO("R = " << Rr[0] << ", r = " << Rr[1] << ", iterations " << metric.iterations);
        CHECK(metric.genus == 1);
        CHECK(metric.geometry == Geometry::Euclidean);
        CHECK(metric.converged);
        CHECK(metric.residual <= 1e-10);
        CHECK(metric.iterations <= 12);  // quadratic convergence
        CHECK(metric.degenerate_faces == 0);
        CHECK(max_angle_sum_error(torus, metric) <= 1e-9);
        CHECK(metric.total_area == doctest::Approx(total_area(torus)).epsilon(1e-12));
        // The lengths themselves have the surface's area (Heron), not only the solver's sum.
        CHECK(std::abs(area_from_lengths(torus, metric) / total_area(torus) - 1.0) < 1e-10);
    }
}

TEST_CASE("uniformization_hyperbolic_metric_has_gauss_bonnet_area_4_pi_g_minus_1") {
    for (int g : {2, 3}) {
        const Mesh surface = make_genus_surface(g, 24);
        const UniformizationMetric metric = uniformization_metric(surface);
        INFO("genus " << g << ", iterations " << metric.iterations << ", residual " << metric.residual);
        CHECK(metric.genus == g);
        CHECK(metric.geometry == Geometry::Hyperbolic);
        CHECK(metric.converged);
        CHECK(metric.iterations <= 20);
        CHECK(max_angle_sum_error(surface, metric) <= 1e-9);
        // Gauss-Bonnet from the lengths (L'Huilier), independently of the solver's angle sums,
        // and the solver's own figure.
        const double area = area_from_lengths(surface, metric);
        CAPTURE(area);
        CHECK(std::abs(area / (4 * kPi * (g - 1)) - 1.0) < 1e-8);
        CHECK(std::abs(metric.total_area / (4 * kPi * (g - 1)) - 1.0) < 1e-8);
    }
}

TEST_CASE("uniformization_newton_converges_on_a_torus_with_obtuse_and_sliver_triangles") {
    const Mesh torus = jittered_torus(1.0, 0.4, 60, 12, 0.35, 7);
    double widest = 0.0;
    for (const auto& a : corner_angles(torus)) widest = std::max({widest, a[0], a[1], a[2]});
    REQUIRE(widest > 2.2);  // beyond 126 degrees: the input really is obtuse
    const UniformizationMetric metric = uniformization_metric(torus);
    INFO("iterations " << metric.iterations << ", residual " << metric.residual);
    CHECK(metric.converged);
    CHECK(metric.degenerate_faces == 0);
    CHECK(max_angle_sum_error(torus, metric) <= 1e-9);
}

TEST_CASE("uniformization_newton_converges_on_thirty_jittered_tori_with_angles_beyond_170_degrees") {
    double widest = 0.0;
    int worst_iterations = 0;
    for (int aspect : {1, 3, 6})
        for (unsigned seed = 0; seed < 10; ++seed) {
            const Mesh torus = jittered_torus(1.0, 0.4, 20 * aspect, 20, 0.3, seed);
            for (const auto& a : corner_angles(torus)) widest = std::max({widest, a[0], a[1], a[2]});
            const UniformizationMetric metric = uniformization_metric(torus);
            INFO("aspect " << aspect << " seed " << seed << ": residual " << metric.residual);
            CHECK(metric.converged);
            CHECK(metric.degenerate_faces == 0);
            worst_iterations = std::max(worst_iterations, metric.iterations);
        }
    MESSAGE("widest input angle " << widest * 180 / kPi << " degrees, at most " << worst_iterations << " Newton iterations");
    CHECK(widest > 170 * kPi / 180);
}

TEST_CASE("uniformization_metric_without_a_solution_on_the_mesh_triangulation_is_found_with_delaunay_flips") {
    // With near-flat triangles (jitter 0.49: angles up to 179 degrees) the classical metric of
    // this triangulation needs triangles beyond the triangle inequality: without flips the best
    // metric comes back, not converged, with the degenerate faces counted, and no throw. Auto
    // then solves on the intrinsic Delaunay triangulation and carries the metric back to the
    // mesh, whose own angle sums become 2 pi.
    const Mesh torus = jittered_torus(1.0, 0.4, 60, 20, 0.49, 1);
    MetricOptions never;
    never.flips = FlipPolicy::Never;
    const UniformizationMetric classical = uniformization_metric(torus, never);
    CHECK_FALSE(classical.converged);
    CHECK(classical.degenerate_faces > 0);
    CHECK(classical.flips == 0);
    CHECK(classical.u.size() == size_t(torus.vertex_count()));

    const UniformizationMetric metric = uniformization_metric(torus);
    INFO("flips " << metric.flips << ", residual " << metric.residual << ", first solve " << metric.classical_iterations
                  << " iterations");
    CHECK(metric.converged);
    CHECK(metric.flips > 0);
    CHECK(metric.classical_iterations > 0);
    CHECK(metric.degenerate_faces == 0);
    CHECK(metric.inexact_edges.empty());
    CHECK(max_angle_sum_error(torus, metric) <= 1e-9);
    CHECK(metric.total_area == doctest::Approx(total_area(torus)).epsilon(1e-9));
}

TEST_CASE("uniformization_delaunay_flips_solve_every_jittered_torus_the_classical_scaling_cannot") {
    int classical_failures = 0, cases = 0, most_flips = 0, most_iterations = 0;
    for (double jitter : {0.45, 0.49})
        for (int aspect : {1, 4})
            for (unsigned seed = 0; seed < 4; ++seed) {
                const Mesh torus = jittered_torus(1.0, 0.4, 20 * aspect, 20, jitter, seed);
                MetricOptions never;
                never.flips = FlipPolicy::Never;
                never.max_iterations = 25;  // the classical solve stops within 20 either way here
                if (!uniformization_metric(torus, never).converged) ++classical_failures;
                const UniformizationMetric metric = uniformization_metric(torus);
                INFO("jitter " << jitter << " aspect " << aspect << " seed " << seed << ": residual " << metric.residual);
                CHECK(metric.converged);
                CHECK(max_angle_sum_error(torus, metric) <= 1e-9);
                most_flips = std::max(most_flips, metric.flips);
                most_iterations = std::max(most_iterations, metric.iterations);
                ++cases;
            }
    MESSAGE(cases << " jittered tori: the mesh triangulation alone fails on " << classical_failures
                  << ", with flips all converge (at most " << most_flips << " flips and " << most_iterations
                  << " Newton iterations)");
    CHECK(classical_failures >= cases / 2);
}

TEST_CASE("uniformization_gradient_flow_reduces_the_residual_but_far_slower_than_newton") {
    const Mesh torus = make_torus(1.0, 0.5, 24);
    MetricOptions flow;
    flow.solver = MetricSolver::GradientFlow;
    flow.max_iterations = 200;
    const UniformizationMetric slow = uniformization_metric(torus, flow);
    const UniformizationMetric fast = uniformization_metric(torus);
    CHECK(slow.residual < 0.5 * slow.residual_history.front());
    CHECK_FALSE(slow.converged);
    CHECK(fast.converged);
    CHECK(fast.iterations < 20);
}

TEST_CASE("uniformization_metric_refuses_genus_zero_and_disks_with_wrong_topology") {
    try {
        uniformization_metric(make_icosphere(1.0, 2));
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.status() == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(std::string(e.what()).find("sphere map") != std::string::npos);
    }
    try {
        uniformization_metric(make_disk(1.0, 8));
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.status() == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(std::string(e.what()).find("disk map") != std::string::npos);
    }
    Mesh two = make_torus(1.0, 0.4, 12);
    Mesh other = make_torus(1.0, 0.4, 12);
    for (Vec3& p : other.positions) p.x() += 5.0;
    append_mesh(two, other);
    try {
        uniformization_metric(two);
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.status() == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(std::string(e.what()).find("not connected") != std::string::npos);
    }
}

TEST_CASE("uniformization_flat_metric_of_an_annulus_is_a_cylinder_of_the_conformal_modulus") {
    // {1 <= |z| <= 2} is conformal to a straight cylinder of height / circumference
    // ln 2 / (2 pi): with geodesic boundary both boundary circles get the same length C, and
    // the area is C times the height.
    const Mesh annulus = make_annulus(1.0, 2.0, 96);
    const UniformizationMetric metric = uniformization_metric(annulus);
    CHECK(metric.geometry == Geometry::Euclidean);
    CHECK(metric.boundary_loops == 2);
    CHECK(metric.converged);
    const Connectivity connectivity(annulus);
    std::vector<double> loop_length;
    for (const auto& loop : connectivity.boundary_loops()) {
        double length = 0.0;
        for (int h : loop) length += metric.halfedge_length[size_t(h)];
        loop_length.push_back(length);
    }
    REQUIRE(loop_length.size() == 2);
    CHECK(loop_length[0] == doctest::Approx(loop_length[1]).epsilon(1e-9));
    const double height = metric.total_area / loop_length[0];
    MESSAGE("annulus: height / circumference " << height / loop_length[0] << ", expected " << std::log(2.0) / (2 * kPi));
    CHECK(height / loop_length[0] == doctest::Approx(std::log(2.0) / (2 * kPi)).epsilon(2e-3).scale(0));
    const auto sums = vertex_angle_sums(annulus, metric.geometry, metric.halfedge_length);
    for (int v = 0; v < annulus.vertex_count(); ++v)
        CHECK(sums[size_t(v)] == doctest::Approx(connectivity.is_boundary_vertex(v) ? kPi : 2 * kPi).epsilon(1e-10));
}

TEST_CASE("uniformization_hyperbolic_metric_with_geodesic_boundary_has_area_minus_2_pi_chi") {
    const Mesh closed = make_genus_surface(2, 20);
    for (int holes : {1, 3}) {
        std::vector<int> faces;
        for (int k = 0; k < holes; ++k) faces.push_back(k * closed.face_count() / holes);
        const Mesh open = remove_faces(closed, faces).mesh;
        const UniformizationMetric metric = uniformization_metric(open);
        INFO(holes << " holes");
        CHECK(metric.boundary_loops == holes);
        CHECK(metric.euler_characteristic == -2 - holes);
        CHECK(metric.converged);
        CHECK(metric.total_area == doctest::Approx(2 * kPi * (2 + holes)).epsilon(1e-6));
    }
}

}  // TEST_SUITE
