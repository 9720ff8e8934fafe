#include "conformal/disk_map.h"
#include "conformal/distortion.h"
#include "conformal/distortion_relaxation.h"
#include "conformal/harmonic_map.h"
#include "conformal_fixtures.h"

#include <doctest.h>

#include <cmath>

using namespace smap;
using namespace smap::conformal;
using smap::test::max_distance;
using smap::test::nearest_vertex;

namespace {

DiskMapResult map_disk(const Mesh& m, DiskMethod method, int marker, int direction) {
    const Connectivity c(m);
    DiskMapOptions o;
    o.method = method;
    o.marker = marker;
    o.direction_vertex = direction;
    return disk_map(m, c, o);
}

}  // namespace

TEST_SUITE("conformal") {

TEST_CASE("disk_map_of_planar_disk_is_the_identity_with_error_shrinking_under_refinement") {
    // The unit disk's conformal self-maps are the disk automorphisms: the map must be the one
    // that sends the marker to 0 and the direction vertex onto the positive x axis.
    for (DiskMethod method : {DiskMethod::Fast, DiskMethod::DoubleCover}) {
        double previous = 1.0;
        for (int resolution : {48, 96}) {
            const Mesh m = make_disk(1.0, resolution);
            const int marker = nearest_vertex(m, Vec3(0.1, 0.05, 0));
            const int direction = nearest_vertex(m, Vec3(1, 0, 0));
            const DiskMapResult r = map_disk(m, method, marker, direction);
            const Complex a(m.positions[size_t(marker)].x(), m.positions[size_t(marker)].y());
            const Complex d = (Complex(m.positions[size_t(direction)].x(), m.positions[size_t(direction)].y()) - a) /
                              (1.0 - std::conj(a) * Complex(m.positions[size_t(direction)].x(), m.positions[size_t(direction)].y()));
            const Complex rotation = std::conj(d) / std::abs(d);
            // The disk automorphism written out here, independently of the library's Moebius.
            auto expected = [&](Complex z) { return rotation * (z - a) / (1.0 - std::conj(a) * z); };
            std::vector<Vec2> exact;
            for (const Vec3& p : m.positions) {
                const Complex z = expected(Complex(p.x(), p.y()));
                exact.push_back(Vec2(z.real(), z.imag()));
            }
            const double error = max_distance(r.uv, exact);
            CAPTURE(r.method);
            CAPTURE(resolution);
            CAPTURE(error);
            CHECK(error < 1e-2);
            // Observed order at least 1.5 (measured 0.0056 -> 0.00085 fast, 0.0036 -> 0.0006
            // double cover: better than second order), so a first-order scheme would fail.
            if (resolution > 48) CHECK(error < previous / std::pow(2.0, 1.5));
            previous = error;
            CHECK(r.converged);
            // Inside the closed unit disk to the last bit, coordinate by coordinate, and the
            // boundary on the circle (to rounding of its angle).
            const Connectivity c(m);
            for (int v = 0; v < m.vertex_count(); ++v) {
                const Vec2& p = r.uv[size_t(v)];
                CHECK(std::max(std::abs(p.x()), std::abs(p.y())) <= 1.0);
                if (c.is_boundary_vertex(v)) CHECK(std::abs(p.norm() - 1.0) < 1e-15);
            }
        }
    }
}

TEST_CASE("disk_map_is_invariant_under_isometric_bending") {
    // A flat 2 x 1 rectangle and the same rectangle rolled onto a cylinder of radius 0.8 are
    // isometric, so their conformal maps agree up to the discretization (the bent edges are
    // chords of the arcs).
    double previous = 1.0;
    for (int resolution : {24, 48}) {
        Mesh flat = make_rectangle(2.0, 1.0, resolution);
        Vec3 lo = flat.positions[0], hi = lo;
        for (const Vec3& p : flat.positions) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        const Vec3 centre = 0.5 * (lo + hi);
        for (Vec3& p : flat.positions) p -= centre;
        Mesh bent = flat;
        const double rho = 0.8;
        for (Vec3& p : bent.positions) p = Vec3(rho * std::sin(p.x() / rho), p.y(), rho * (1.0 - std::cos(p.x() / rho)));
        const int marker = nearest_vertex(flat, Vec3::Zero());
        const int direction = nearest_vertex(flat, Vec3(1.0, 0.0, 0.0));
        for (DiskMethod method : {DiskMethod::Fast, DiskMethod::DoubleCover}) {
            const DiskMapResult a = map_disk(flat, method, marker, direction);
            const DiskMapResult b = map_disk(bent, method, marker, direction);
            const double difference = max_distance(a.uv, b.uv);
            CAPTURE(a.method);
            CAPTURE(resolution);
            CAPTURE(difference);
            CHECK(difference < 5e-3);
            if (method == DiskMethod::Fast) {
                CHECK(difference < previous);
                previous = difference;
            }
        }
    }
}

TEST_CASE("disk_map_of_non_convex_disk_has_no_flips_and_dilatation_decreasing_under_refinement") {
    for (DiskMethod method : {DiskMethod::Fast, DiskMethod::DoubleCover}) {
        double previous = 0.0;
        for (int resolution : {128, 256}) {
            const Mesh m = test::star_disk(resolution);
            const Connectivity c(m);
            DiskMapOptions o;
            o.method = method;
            const DiskMapResult r = disk_map(m, c, o);
            const DistortionSummary d = measure_distortion(m, c, r.uv).summary;
            CAPTURE(r.method);
            CAPTURE(resolution);
            CAPTURE(d.mean_dilatation);
            CHECK(d.flipped_count == 0);
            CHECK(d.bijective);
            // D' - 1 falls at first order in h (measured 0.089 -> 0.044 on both routes).
            if (resolution > 128) CHECK(d.mean_dilatation - 1.0 < 0.6 * (previous - 1.0));
            previous = d.mean_dilatation;
            // Normalization: the marker at the origin, the boundary on the unit circle.
            CHECK(r.uv[size_t(r.marker)].norm() < 1e-12);
            const std::vector<int> loop = c.boundary_vertex_loops()[0];
            for (int v : loop) CHECK(r.uv[size_t(v)].norm() == doctest::Approx(1.0).epsilon(1e-9));
        }
        CHECK(previous < 1.06);
    }
}

TEST_CASE("disk_map_fast_and_double_cover_routes_agree") {
    // Two discretizations of the same Riemann map: their difference shrinks under refinement.
    double previous = 1.0;
    for (int resolution : {128, 256}) {
        const Mesh m = test::star_disk(resolution);
        const Connectivity c(m);
        DiskMapOptions o;
        const DiskMapResult fast = disk_map(m, c, o);
        o.method = DiskMethod::DoubleCover;
        const DiskMapResult cover = disk_map(m, c, o);
        CHECK(fast.method == "fast");
        CHECK(cover.method == "double-cover");
        // The fast route is direct: converged reports its solves' relative residual.
        CHECK(fast.converged);
        CHECK(fast.residual < 1e-12);
        const double difference = max_distance(fast.uv, cover.uv);
        CAPTURE(difference);
        CHECK(difference < 0.7 * previous);
        previous = difference;
    }
    CHECK(previous < 1e-2);
}

TEST_CASE("disk_map_tangent_direction_goes_to_positive_x_axis") {
    const Mesh m = make_disk(1.0, 32);
    const Connectivity c(m);
    DiskMapOptions o;
    o.marker = nearest_vertex(m, Vec3::Zero());
    o.tangent = Vec3(0.0, 1.0, 0.0);  // the plane's y axis becomes the image's x axis
    const DiskMapResult r = disk_map(m, c, o);
    const Vec2 image_of_top = r.uv[size_t(nearest_vertex(m, Vec3(0, 1, 0)))];
    CHECK(image_of_top.x() == doctest::Approx(1.0).epsilon(1e-2).scale(0));
    CHECK(std::abs(image_of_top.y()) < 1e-2);
}

TEST_CASE("disk_map_names_the_topology_of_a_closed_mesh") {
    const Mesh m = make_icosphere(1.0, 1);
    const Connectivity c(m);
    try {
        disk_map(m, c);
        FAIL("a closed mesh was accepted");
    } catch (const Error& e) {
        CHECK(e.status() == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(std::string(e.what()) == "disk map needs a topological disk (genus 0, one boundary loop); got genus 0, 0 boundary loops, 1 component");
    }
}

TEST_CASE("disk_map_rejects_a_boundary_marker") {
    const Mesh m = make_disk(1.0, 16);
    const Connectivity c(m);
    DiskMapOptions o;
    o.marker = c.boundary_vertex_loops()[0][0];
    CHECK_THROWS_AS(disk_map(m, c, o), Error);
}

TEST_CASE("harmonic_map_onto_a_square_keeps_corners_and_sides") {
    const Mesh m = make_disk(1.0, 40);
    const Connectivity c(m);
    const std::vector<int> loop = c.boundary_vertex_loops()[0];
    HarmonicMapOptions o;
    for (size_t k = 0; k < 4; ++k) o.corners.push_back(loop[k * loop.size() / 4]);
    o.corner_positions = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
    const HarmonicMapResult r = harmonic_map(m, c, o);
    for (size_t k = 0; k < 4; ++k) CHECK(max_distance({r.uv[size_t(o.corners[k])]}, {o.corner_positions[k]}) < 1e-15);
    for (int v : loop) {
        const Vec2 p = r.uv[size_t(v)];
        // Every boundary vertex on a side of the unit square.
        const double side = std::min({std::abs(p.x()), std::abs(p.y()), std::abs(p.x() - 1), std::abs(p.y() - 1)});
        CHECK(side < 1e-12);
    }
    CHECK(r.weights == "cotangent");
    CHECK(measure_distortion(m, c, r.uv).summary.bijective);
}

TEST_CASE("harmonic_map_falls_back_to_mean_value_weights_when_cotangent_weights_fold") {
    // A fan around one interior vertex whose very obtuse triangles give negative cotangent
    // weights: the cotangent solution puts the centre outside its star.
    Mesh m;
    m.positions = {Vec3(0, 0, 0),          Vec3(-0.19, 0.036, 0),   Vec3(-0.646, 0.097, 0),
                   Vec3(-0.561, -0.671, 0), Vec3(0.283, -0.468, 0), Vec3(0.754, -0.021, 0)};
    m.faces = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}, {0, 5, 1}};
    const Connectivity c(m);
    HarmonicMapOptions o;
    o.weights = HarmonicWeights::Cotangent;
    const HarmonicMapResult cot = harmonic_map(m, c, o);
    o.weights = HarmonicWeights::Automatic;
    const HarmonicMapResult automatic = harmonic_map(m, c, o);
    CHECK(cot.cotangent_flips > 0);
    CHECK(automatic.weights == "mean-value");
    CHECK(count_flips(m, automatic.uv) == 0);
}

TEST_CASE("relax_distortion_finds_the_conformal_map_into_an_affine_target") {
    // The target is the plane stretched by A (3 x 2), and the boundary sits on u = M x with A M a
    // similarity: u = M x maps every face conformally (D' = 1, the energy's least value, 2 per unit
    // area), and the relaxation reaches it from a jittered start.
    const Mesh m = make_disk(1.0, 16);
    const Connectivity c(m);
    Eigen::Matrix<double, 3, 2> A;
    A << 2.0, 0.0, 0.0, 1.0, 0.0, 0.0;
    const Eigen::Matrix2d M = Eigen::Vector2d(0.5, 1.0).asDiagonal() * Eigen::Rotation2Dd(0.3).toRotationMatrix() * 0.8;
    std::vector<Vec2> exact(size_t(m.vertex_count())), start(exact.size());
    std::vector<char> fixed(exact.size());
    for (int v = 0; v < m.vertex_count(); ++v) {
        exact[size_t(v)] = M * m.positions[size_t(v)].head<2>();
        fixed[size_t(v)] = c.is_boundary_vertex(v);
        const double jitter = fixed[size_t(v)] ? 0.0 : 0.01;
        start[size_t(v)] = exact[size_t(v)] + jitter * Vec2(std::sin(7.0 * v), std::cos(5.0 * v));
    }
    REQUIRE(count_flips(m, start) == 0);
    const auto embed = [&](const Vec2& u, int) { return LayoutPoint{A * u, A, Vec3(0, 0, 1)}; };
    const DistortionRelaxation r = relax_distortion(m, start, fixed, embed, 200, 1e-14);
    MESSAGE("energy " << r.energies.front() << " -> " << r.energies.back() << " in " << r.iterations << " steps ("
                      << r.stopped_by << "), off u = M x by " << max_distance(r.uv, exact));
    CHECK(r.energies.front() > 2.0 + 1e-3);
    CHECK(r.energies.back() - 2.0 < 1e-9);
    CHECK(max_distance(r.uv, exact) < 1e-6);
    CHECK(count_flips(m, r.uv) == 0);
}

TEST_CASE("relax_distortion_of_a_surface_into_its_own_layout_reaches_the_identity") {
    // A curved disk relaxed into its own mean-value layout: the identity maps every face onto
    // itself (D' = 1), the energy's least value, so from a swirled start the relaxation returns
    // to the layout.
    for (const int resolution : {16, 32}) {
        Mesh m = make_disk(1.0, resolution);
        for (Vec3& p : m.positions) p.z() = 0.4 * std::sin(2.0 * p.x()) * std::cos(1.5 * p.y() + 0.3);
        const Connectivity c(m);
        HarmonicMapOptions o;
        o.weights = HarmonicWeights::MeanValue;
        const std::vector<Vec2> layout = harmonic_map(m, c, o).uv;
        REQUIRE(count_flips(m, layout) == 0);
        std::vector<Vec2> start = layout;
        for (Vec2& u : start) u = Eigen::Rotation2Dd(0.4 * (1.0 - u.squaredNorm())) * u;
        REQUIRE(count_flips(m, start) == 0);
        std::vector<char> fixed(size_t(m.vertex_count()));
        for (int v = 0; v < m.vertex_count(); ++v) fixed[size_t(v)] = c.is_boundary_vertex(v);
        // The layout's embedding: brute-force point location.
        const auto embed = [&](const Vec2& x, int) {
            double best = -1e300;
            LayoutPoint p;
            for (const Face& f : m.faces) {
                const Vec2 &a = layout[size_t(f[0])], &b = layout[size_t(f[1])], &q = layout[size_t(f[2])];
                Eigen::Matrix2d P;
                P.col(0) = b - a;
                P.col(1) = q - a;
                const Vec2 w = P.inverse() * (x - a);
                const double inside = std::min({w.x(), w.y(), 1.0 - w.x() - w.y()});
                if (inside <= best) continue;
                best = inside;
                Eigen::Matrix<double, 3, 2> S;
                S.col(0) = m.positions[size_t(f[1])] - m.positions[size_t(f[0])];
                S.col(1) = m.positions[size_t(f[2])] - m.positions[size_t(f[0])];
                p = LayoutPoint{m.positions[size_t(f[0])] + S * w, S * P.inverse(),
                                S.col(0).cross(S.col(1)).normalized()};
            }
            return p;
        };
        const DistortionRelaxation r = relax_distortion(m, start, fixed, embed, 300, 1e-14);
        MESSAGE("resolution " << resolution << ": energy " << r.energies.front() << " -> " << r.energies.back()
                              << " in " << r.iterations << " steps (" << r.stopped_by << "); start off the identity by "
                              << max_distance(start, layout) << ", relaxed by " << max_distance(r.uv, layout));
        CHECK(count_flips(m, r.uv) == 0);
        CHECK(r.energies.back() - 2.0 < 1e-6);
        CHECK(max_distance(r.uv, layout) < 1e-2 * max_distance(start, layout));
    }
}

TEST_CASE("harmonic_map_rejects_a_non_convex_polygon") {
    const Mesh m = make_disk(1.0, 16);
    const Connectivity c(m);
    const std::vector<int> loop = c.boundary_vertex_loops()[0];
    HarmonicMapOptions o;
    o.corners = {loop[0], loop[4], loop[8], loop[12]};
    o.corner_positions = {Vec2(0, 0), Vec2(1, 0), Vec2(0.2, 0.2), Vec2(0, 1)};
    CHECK_THROWS_AS(harmonic_map(m, c, o), Error);
}

}  // TEST_SUITE
