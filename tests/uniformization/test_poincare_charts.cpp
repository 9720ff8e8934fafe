#include "mesh/primitives.h"
#include "core/numbers.h"
#include "uniformization/charts.h"
#include "uniformization/poincare_disk.h"
#include "uniformization/ricci_flow.h"

#include <doctest.h>

#include <cmath>

using namespace smap;
using namespace smap::uniformization;

namespace {
}

TEST_SUITE("uniformization") {

TEST_CASE("uniformization_disk_isometries_preserve_hyperbolic_distance_and_compose_as_matrices") {
    const Moebius A = Moebius::disk_recentre({0.3, -0.4}, std::polar(1.0, 0.7));
    const Moebius B = Moebius::disk_recentre({-0.55, 0.2}, std::polar(1.0, -1.9));
    const Complex z(0.1, 0.62), w(-0.7, -0.3);
    CHECK(A.disk_isometry_defect() < 1e-15);
    CHECK((A * B).disk_isometry_defect() < 1e-14);
    CHECK(disk_distance(A(z), A(w)) == doctest::Approx(disk_distance(z, w)).epsilon(1e-13));
    CHECK(std::abs((A * B)(z) - A(B(z))) < 1e-14);
    CHECK((A * A.inverse()).distance(Moebius::identity()) < 1e-14);
    CHECK(std::abs(A(Complex(0.3, -0.4))) < 1e-15);  // recentres z0 to the origin
    // Distance from the origin: d(0, r) = 2 atanh r.
    CHECK(disk_distance(0.0, 0.5) == doctest::Approx(2 * std::atanh(0.5)).epsilon(1e-15));
}

TEST_CASE("uniformization_rigid_motion_maps_a_pair_of_points_to_an_equidistant_pair") {
    const Complex p0(0.2, 0.1), p1(-0.3, 0.5);
    const Moebius shift = Moebius::disk_recentre({0.4, 0.35}, std::polar(1.0, 2.2));
    const Complex q0 = shift(p0), q1 = shift(p1);
    const Moebius found = rigid_motion(Geometry::Hyperbolic, p0, p1, q0, q1);
    CHECK(std::abs(found(p0) - q0) < 1e-14);
    CHECK(std::abs(found(p1) - q1) < 1e-14);
    CHECK(found.distance(shift) < 1e-13);  // the isometry is unique
    const Moebius planar = rigid_motion(Geometry::Euclidean, p0, p1, p0 + 2.0, p1 + 2.0);
    CHECK(planar.distance(Moebius::translation(2.0)) < 1e-14);
}

TEST_CASE("uniformization_placed_hyperbolic_triangle_has_the_prescribed_side_lengths") {
    // Sides a = |BC|, b = |CA|, c = |AB| in the disk, A and B anywhere.
    const double a = 0.8, b = 1.1, c = 0.9;
    std::array<double, 3> angle;  // corner 0 = A, edges: 0 = AB, 1 = BC, 2 = CA
    REQUIRE(triangle_angles(Geometry::Hyperbolic, {c, a, b}, angle));
    const Complex A(0.3, 0.2);
    const Complex B = Moebius::disk_recentre(A).inverse()(disk_radius_of_distance(c) * std::polar(1.0, 0.4));
    const Complex C = place_third_vertex(Geometry::Hyperbolic, A, B, b, angle[0]);
    CHECK(disk_distance(A, B) == doctest::Approx(c).epsilon(1e-13));
    CHECK(disk_distance(C, A) == doctest::Approx(b).epsilon(1e-13));
    CHECK(disk_distance(B, C) == doctest::Approx(a).epsilon(1e-12));
    // Counter-clockwise: C to the left of A -> B after moving A to the origin.
    const Moebius m = Moebius::disk_recentre(A);
    CHECK(std::imag(m(C) / m(B)) > 0.0);
    // Klein barycentres of the corners are the corners; midpoints lie on the geodesic.
    CHECK(std::abs(barycentric_point(Geometry::Hyperbolic, {A, B, C}, {0, 1, 0}) - B) < 1e-14);
    const Complex mid = barycentric_point(Geometry::Hyperbolic, {A, B, C}, {0.5, 0.5, 0});
    CHECK(disk_distance(A, mid) + disk_distance(mid, B) == doctest::Approx(c).epsilon(1e-12));
    // Barycentric points commute with isometries: the same point in every copy and chart.
    const Moebius T = Moebius::disk_recentre({-0.4, 0.5}, std::polar(1.0, 1.1));
    const std::array<double, 3> w = {0.2, 0.5, 0.3};
    CHECK(std::abs(T(barycentric_point(Geometry::Hyperbolic, {A, B, C}, w)) -
                   barycentric_point(Geometry::Hyperbolic, {T(A), T(B), T(C)}, w)) < 1e-14);
}

TEST_CASE("uniformization_local_chart_is_isometric_and_recentred_at_the_chosen_point") {
    for (int g : {1, 2}) {
        const Mesh surface = g == 1 ? make_torus(1.0, 0.4, 32) : make_genus_surface(2, 20);
        const UniformizationMetric metric = uniformization_metric(surface);
        REQUIRE(metric.converged);
        const int centre = surface.face_count() / 3;
        const std::vector<int> faces = grow_disk_face_set(surface, centre, 150);
        CHECK(faces.size() == 150);
        const std::array<double, 3> w = {0.2, 0.3, 0.5};
        const Chart chart = build_chart(surface, metric, faces, centre, w);
        INFO("genus " << g);
        CHECK(chart.edge_length_error < 1e-10);
        const Face& c = chart.local_faces[0];  // faces[0] is the centre face
        const Complex origin = barycentric_point(chart.geometry,
                                                 {chart.position[size_t(c[0])], chart.position[size_t(c[1])], chart.position[size_t(c[2])]}, w);
        CHECK(std::abs(origin) < 1e-13);
        if (g == 2) CHECK(chart.recentring.disk_isometry_defect() < 1e-13);
        // Every interior vertex of the chart is surrounded by angle 2 pi: the chart closes up.
        std::vector<double> sum(chart.vertices.size(), 0.0);
        std::vector<int> count(chart.vertices.size(), 0), total(surface.positions.size(), 0);
        for (const Face& f : surface.faces)
            for (int v : f) ++total[size_t(v)];
        for (size_t i = 0; i < faces.size(); ++i) {
            const Face& f = chart.local_faces[i];
            for (int k = 0; k < 3; ++k) {
                const Complex p = chart.position[size_t(f[size_t(k)])], q = chart.position[size_t(f[size_t((k + 1) % 3)])],
                              r = chart.position[size_t(f[size_t((k + 2) % 3)])];
                // Euclidean angle of the laid-out corner, which equals the hyperbolic one (the
                // Poincare model is conformal) only for straight edges: so compare in the plane.
                if (g == 1) sum[size_t(f[size_t(k)])] += std::abs(std::arg((q - p) / (r - p)));
                ++count[size_t(f[size_t(k)])];
            }
        }
        if (g == 1)
            for (size_t v = 0; v < chart.vertices.size(); ++v)
                if (count[v] == total[size_t(chart.vertices[v])]) CHECK(sum[v] == doctest::Approx(2 * kPi).epsilon(1e-9));
    }
}

TEST_CASE("uniformization_chart_refuses_a_face_set_that_is_not_a_disk") {
    const Mesh torus = make_torus(1.0, 0.4, 24);
    const UniformizationMetric metric = uniformization_metric(torus);
    std::vector<int> all(size_t(torus.face_count()));
    for (int f = 0; f < torus.face_count(); ++f) all[size_t(f)] = f;
    try {
        build_chart(torus, metric, all, 0);
        FAIL("no error");
    } catch (const Error& e) {
        CHECK(e.status() == SMAP_ERROR_WRONG_TOPOLOGY);
    }
}

}  // TEST_SUITE
