#include "signature/signature.h"

#include "core/fourier.h"
#include "io/io.h"
#include "mesh/geometry.h"
#include "mesh/hand_meshes.h"
#include "mesh/primitives.h"
#include "signature_fixtures.h"
#include "test_support.h"

#include <doctest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numeric>
#include <random>

using namespace smap;
using namespace smap::signature;
using smap::test::region_boundary;
using smap::test::rolled;
using smap::test::status_of;
using smap::test::uv_sphere_parallel;

namespace {

int nearest(const Mesh& m, const Vec3& q) {
    int best = 0;
    for (int v = 1; v < m.vertex_count(); ++v)
        if ((m.positions[size_t(v)] - q).squaredNorm() < (m.positions[size_t(best)] - q).squaredNorm()) best = v;
    return best;
}

// Curves on the 2 x 1 rectangle: boxes and discs of cells, all off the boundary.
std::vector<std::function<bool(const Vec3&)>> rectangle_regions() {
    return {
        [](const Vec3& p) { return std::abs(p.x() - 1.0) < 0.4 && std::abs(p.y() - 0.5) < 0.3; },
        [](const Vec3& p) { return std::abs(p.x() - 0.5) < 0.3 && std::abs(p.y() - 0.5) < 0.15; },
        [](const Vec3& p) { return (p - Vec3(1.4, 0.45, 0)).norm() < 0.3; },
        [](const Vec3& p) { return std::abs(p.x() - 1.0) < 0.8 && std::abs(p.y() - 0.5) < 0.12; },
        [](const Vec3& p) { return (p - Vec3(0.5, 0.5, 0)).norm() < 0.35 && p.x() < 0.6; },
    };
}

}  // namespace

TEST_SUITE("signature") {
    TEST_CASE("a_circle_on_a_round_sphere_has_a_moebius_signature_and_off_centre_markers_give_the_known_moebius_map") {
        // On the unit sphere the caps of a parallel at polar angle phi project (stereographically
        // from the south pole) onto |w| < r and |w| > r, r = tan(phi / 2). With the + marker at the
        // north pole the signature is a rotation; with a + marker at polar angle beta the + map is
        // recentred by the disk automorphism that sends the marker's image, of modulus
        // tan(beta / 2) / r, to 0, so that signature is a Moebius map too (its distance modulo
        // Moebius to the centred one is 0) and the fitted tau has exactly that |a|.
        double previous_fit = 1.0, previous_centre = 1.0;
        for (int resolution : {32, 64, 128}) {
            const Mesh m = make_uv_sphere(1.0, resolution);
            const int bands = resolution / 2;
            const int band = bands / 3;  // polar angle about 60 degrees
            const std::vector<int> curve = uv_sphere_parallel(resolution, band);
            const double phi = std::acos(m.positions[size_t(curve[0])].z());
            SignatureOptions centred;
            centred.marker = 0;       // the north pole
            centred.balance = false;  // the - side's own normalization (its marker, the south pole)
            const CurveSignature c = curve_signature(m, curve, centred);
            CHECK(c.closed_surface);
            CHECK(c.plus_side == "left");
            REQUIRE(c.samples.size() == 512);
            // The uv sphere is symmetric under the rotations by 2 pi / resolution about the axis, and
            // so are both discrete maps: the centred signature is a rotation to rounding.
            std::vector<double> identity(512);
            for (size_t k = 0; k < identity.size(); ++k) identity[k] = 2.0 * M_PI * double(k) / 512.0;
            const SignatureDistance to_rotation = signature_distance(identity, c.samples);
            CHECK(to_rotation.distance < 1e-9);
            CHECK(std::abs(to_rotation.a) < 1e-9);

            const double beta = 25.0 * M_PI / 180.0;
            SignatureOptions off = centred;
            off.marker = nearest(m, Vec3(std::sin(beta), 0.0, std::cos(beta)));
            const double marker_beta = std::acos(m.positions[size_t(off.marker)].z());
            const CurveSignature o = curve_signature(m, curve, off);
            const SignatureDistance fit = signature_distance(o.samples, c.samples);
            const double expected = std::tan(marker_beta / 2.0) / std::tan(phi / 2.0);
            const double centre_error = std::abs(std::abs(fit.a) - expected);
            std::printf(
                "circle on a uv sphere, %d vertices: off-centre signature's distance modulo Moebius to the "
                "centred one %.2e; fitted |a| %.5f (analytic %.5f, error %.2e)\n",
                m.vertex_count(), fit.distance, std::abs(fit.a), expected, centre_error);
            CHECK(fit.converged);
            CHECK(fit.distance < 0.005);
            CHECK(centre_error < 0.005);
            CHECK(fit.distance < 0.5 * previous_fit);
            CHECK(centre_error < 0.5 * previous_centre);
            previous_fit = fit.distance;
            previous_centre = centre_error;
            // The signature is monotone and its density positive, averaging 1.
            const double mean_density = std::accumulate(o.density.begin(), o.density.end(), 0.0) / 512.0;
            CHECK(std::abs(mean_density - 1.0) < 1e-9);
            CHECK(*std::min_element(o.density.begin(), o.density.end()) > 0.0);
            // Balanced, a Moebius map of the circle becomes a rotation.
            SignatureOptions balanced = off;
            balanced.balance = true;
            CHECK(std::abs(signature_distance(identity, curve_signature(m, curve, balanced).samples).a) < 1e-6);
        }
    }

    TEST_CASE("signature_distance_recovers_a_known_moebius_map_and_is_zero_only_on_the_moebius_family") {
        // Psi2 = tau o Psi1 for a chosen tau: the fit finds tau, the distance is 0 to rounding.
        const int N = 512;
        std::vector<double> psi1(N), psi2(N), bent(N);
        for (int k = 0; k < N; ++k) {
            const double t = 2.0 * M_PI * k / N;
            psi1[size_t(k)] = t + 0.3 * std::sin(t) + 0.1 * std::sin(2.0 * t);
        }
        const Complex a(0.35, -0.2);
        const double rotation = 1.1;
        const Moebius tau = Moebius::disk_recentre(a, std::polar(1.0, rotation));
        double lift = 0.0;
        for (int k = 0; k < N; ++k) {
            const double value = std::arg(tau(std::polar(1.0, psi1[size_t(k)])));
            lift = k == 0 ? value : lift + std::remainder(value - lift, 2.0 * M_PI);
            psi2[size_t(k)] = lift;
        }
        while (psi2[0] < 0.0)
            for (double& v : psi2) v += 2.0 * M_PI;
        const SignatureDistance d = signature_distance(psi1, psi2);
        CHECK(d.distance < 1e-9);
        CHECK(std::abs(d.a - a) < 1e-7);
        CHECK(std::abs(std::remainder(d.rotation - rotation, 2.0 * M_PI)) < 1e-7);
        // A change that no Moebius map undoes (a third harmonic) keeps a distance of its size.
        for (int k = 0; k < N; ++k) bent[size_t(k)] = psi1[size_t(k)] + 0.05 * std::sin(3.0 * 2.0 * M_PI * k / N);
        const SignatureDistance e = signature_distance(psi1, bent);
        CHECK(e.distance > 0.02);
        CHECK(e.distance < 0.05);
    }

    TEST_CASE("with_fit_rotation_the_distance_finds_a_turn_of_the_domain_between_sample_nodes") {
        // Psi2(theta) = tau(Psi1(theta + s)), Psi1 known in closed form and s not a multiple of
        // the sample step: the fit interpolates Psi1 linearly between samples, so it recovers s
        // and tau to O(h^2) and the distance is O(h^2) where the fixed-domain fit stays far off.
        const double s = 0.37, rotation = -0.6;
        const Complex a(-0.2, 0.25);
        const Moebius tau = Moebius::disk_recentre(a, std::polar(1.0, rotation));
        const auto exact = [](double t) { return t + 0.3 * std::sin(t) + 0.1 * std::sin(2.0 * t); };
        SignatureDistanceOptions turned;
        turned.fit_rotation = true;
        double previous_distance = INFINITY;
        for (const int N : {256, 512, 1024}) {
            std::vector<double> psi1(static_cast<size_t>(N)), psi2(static_cast<size_t>(N));
            double lift = 0.0;
            for (int k = 0; k < N; ++k) {
                const double t = 2.0 * M_PI * k / N;
                psi1[size_t(k)] = exact(t);
                const double value = std::arg(tau(std::polar(1.0, exact(t + s))));
                lift = k == 0 ? value : lift + std::remainder(value - lift, 2.0 * M_PI);
                psi2[size_t(k)] = lift;
            }
            while (psi2[0] < 0.0)
                for (double& v : psi2) v += 2.0 * M_PI;
            const double h = 2.0 * M_PI / N;
            const SignatureDistance d = signature_distance(psi1, psi2, turned);
            INFO("N = " << N << ": distance " << d.distance << ", shift " << d.domain_shift << ", centre " << d.a);
            CHECK(d.converged);
            // Linear interpolation is off by at most h^2 / 8 max |Psi1''| (about 0.09 h^2 here).
            CHECK(d.distance < 0.05 * h * h);
            CHECK(std::abs(d.domain_shift - s) < 0.05 * h * h);
            CHECK(std::abs(d.a - a) < 0.05 * h * h);
            CHECK(d.distance < previous_distance);
            previous_distance = d.distance;
            CHECK(signature_distance(psi1, psi2).distance > 0.02);
        }
    }

    TEST_CASE("isometric_bending_of_a_rectangle_onto_a_cylinder_keeps_the_signatures") {
        double previous = 1.0;
        for (int resolution : {48, 96, 192}) {
            const Mesh flat = make_rectangle(2.0, 1.0, resolution);
            const Mesh bent = rolled(flat, 2.0);
            double worst = 0.0;
            for (const auto& region : rectangle_regions()) {
                const std::vector<int> curve = region_boundary(flat, region);
                const CurveSignature a = curve_signature(flat, curve);
                const CurveSignature b = curve_signature(bent, curve);
                CHECK_FALSE(a.closed_surface);
                CHECK(a.modulus > 1.0);
                CHECK(std::abs(a.modulus - b.modulus) < 0.02 * a.modulus);
                worst = std::max(worst, signature_distance(a.samples, b.samples).distance);
            }
            std::printf("rectangle rolled onto a cylinder, %d vertices: largest signature distance %.2e (5 curves)\n",
                        flat.vertex_count(), worst);
            CHECK(worst < 0.02);
            CHECK(worst < 0.75 * previous);
            previous = worst;
        }
    }

    TEST_CASE("a_one_percent_perturbation_moves_the_signature_by_about_one_percent_and_curves_stay_apart") {
        const Mesh flat = make_rectangle(2.0, 1.0, 64);
        Mesh perturbed = flat;
        // Smooth, of 1% of the rectangle's height: an in-plane stretch (metric change 1% to first
        // order) and an out-of-plane bump.
        constexpr double kAmplitude = 0.01;
        for (Vec3& p : perturbed.positions) {
            const Vec3 q = p;
            p.x() += kAmplitude * std::sin(M_PI * q.y()) * std::sin(M_PI * q.x() / 2.0);
            p.y() += 0.5 * kAmplitude * std::sin(M_PI * q.x());
            p.z() += kAmplitude * std::sin(M_PI * q.x()) * std::sin(M_PI * q.y());
        }
        std::vector<CurveSignature> base, moved;
        for (const auto& region : rectangle_regions()) {
            const std::vector<int> curve = region_boundary(flat, region);
            base.push_back(curve_signature(flat, curve));
            moved.push_back(curve_signature(perturbed, curve));
        }
        double largest_change = 0.0, smallest_separation = INFINITY;
        for (size_t i = 0; i < base.size(); ++i) {
            largest_change = std::max(largest_change, signature_distance(base[i].samples, moved[i].samples).distance);
            for (size_t j = 0; j < base.size(); ++j)
                if (i != j)
                    smallest_separation =
                        std::min(smallest_separation, signature_distance(base[i].samples, base[j].samples).distance);
        }
        const double ratio = smallest_separation / largest_change;
        std::printf(
            "1%% perturbation: largest signature change %.2e rad (%.2f x the amplitude); smallest distance "
            "between different curves %.2e; separation ratio %.1f\n",
            largest_change, largest_change / kAmplitude, smallest_separation, ratio);
        CHECK(largest_change > 0.1 * kAmplitude);  // the perturbation is seen
        CHECK(largest_change < 5.0 * kAmplitude);  // O(1%)
        CHECK(ratio > 3.0);
    }

    TEST_CASE("curves_of_a_rectangle_match_their_counterparts_on_the_rolled_rectangle") {
        const Mesh flat = make_rectangle(2.0, 1.0, 48);
        const Mesh bent = rolled(flat, 2.0);
        std::vector<std::vector<double>> a, b;
        const auto regions = rectangle_regions();
        const std::vector<int> order = {3, 0, 4, 1, 2};  // B's curve k is A's curve order[k]
        for (const auto& region : regions) a.push_back(curve_signature(flat, region_boundary(flat, region)).samples);
        for (int k : order) b.push_back(curve_signature(bent, region_boundary(flat, regions[size_t(k)])).samples);
        const CurveMatching m = match_curves(a, b);
        REQUIRE(m.assignment.column_of_row.size() == a.size());
        for (size_t k = 0; k < order.size(); ++k) CHECK(m.assignment.column_of_row[size_t(order[k])] == int(k));
    }

    TEST_CASE("curves_of_a_closed_shape_match_their_counterparts_on_a_moved_and_slightly_stretched_copy") {
        // A closed genus-0 shape and a copy turned, scaled and stretched by 1% along one axis; six
        // curves cut by planes, given to B in another order.
        Mesh a = make_ellipsoid(1.6, 1.0, 0.8, 40);
        for (Vec3& p : a.positions) p *= 1.0 + 0.1 * std::sin(3.0 * p.x()) * std::cos(2.0 * p.y());
        Mesh b = a;
        for (Vec3& p : b.positions) p.x() *= 1.01;
        b = test::moved(b, test::random_rotation(11), 1.7);
        const std::vector<Vec3> normals = {Vec3(1, 0, 0),
                                           Vec3(0, 1, 0),
                                           Vec3(0, 0, 1),
                                           Vec3(1, 1, 0).normalized(),
                                           Vec3(1, 0, 1).normalized(),
                                           Vec3(0, 1, -1).normalized()};
        const std::vector<double> offsets = {0.8, 0.2, -0.3, 0.5, -0.6, 0.1};
        std::vector<std::vector<int>> curves;
        for (size_t k = 0; k < normals.size(); ++k)
            curves.push_back(region_boundary(a, [&](const Vec3& p) { return p.dot(normals[k]) > offsets[k]; }));
        const std::vector<int> order = {4, 2, 0, 5, 1, 3};
        std::vector<std::vector<double>> sa, sb;
        for (const auto& c : curves) sa.push_back(curve_signature(a, c).samples);
        for (int k : order) sb.push_back(curve_signature(b, curves[size_t(k)]).samples);
        const CurveMatching m = match_curves(sa, sb);
        double largest_match = 0.0, smallest_other = INFINITY;
        for (size_t k = 0; k < order.size(); ++k) {
            CHECK(m.assignment.column_of_row[size_t(order[k])] == int(k));
            for (size_t j = 0; j < order.size(); ++j) {
                const double c = m.cost[size_t(order[k]) * order.size() + j];
                if (j == k)
                    largest_match = std::max(largest_match, c);
                else
                    smallest_other = std::min(smallest_other, c);
            }
        }
        std::printf("closed shape, moved and stretched 1%%: largest matched cost %.2e, smallest other cost %.2e\n",
                    largest_match, smallest_other);
        CHECK(largest_match < 0.2 * smallest_other);
    }

    TEST_CASE("the_hungarian_algorithm_agrees_with_brute_force_on_random_matrices") {
        std::mt19937 random(7);
        std::uniform_real_distribution<double> cost(0.0, 10.0);
        for (int trial = 0; trial < 60; ++trial) {
            const int rows = 1 + trial % 6, columns = 1 + (trial / 6) % 6;
            std::vector<double> c(size_t(rows * columns));
            for (double& x : c) x = trial % 5 == 0 ? std::floor(cost(random) / 3.0) : cost(random);  // ties too
            const Assignment h = solve_assignment(c, rows, columns);
            // Brute force over injections of the smaller side into the larger.
            const int small = std::min(rows, columns), large = std::max(rows, columns);
            std::vector<int> p(static_cast<size_t>(large));
            std::iota(p.begin(), p.end(), 0);
            double best = INFINITY;
            do {
                double total = 0.0;
                for (int i = 0; i < small; ++i)
                    total +=
                        rows <= columns ? c[size_t(i * columns + p[size_t(i)])] : c[size_t(p[size_t(i)] * columns + i)];
                best = std::min(best, total);
            } while (std::next_permutation(p.begin(), p.end()));
            CHECK(std::abs(h.total_cost - best) < 1e-9);
            std::vector<int> used(size_t(columns), 0);
            int assigned = 0;
            for (int j : h.column_of_row)
                if (j >= 0) {
                    ++used[size_t(j)];
                    ++assigned;
                }
            CHECK(assigned == small);
            CHECK(*std::max_element(used.begin(), used.end()) <= 1);
        }
        CHECK(status_of([] { solve_assignment({1.0, NAN}, 1, 2); }) == SMAP_ERROR_INVALID_ARGUMENT);
    }

    TEST_CASE("bad_curves_and_surfaces_are_refused_with_the_element_named") {
        const Mesh sphere = make_icosphere(1.0, 2);
        const std::vector<int> good = region_boundary(sphere, [](const Vec3& p) { return p.z() > 0.3; });
        REQUIRE(good.size() >= 5);
        const std::vector<int> kept = good;
        std::string message;
        // A repeated vertex (not simple).
        std::vector<int> repeated = good;
        repeated.push_back(good[2]);
        CHECK(status_of([&] { curve_signature(sphere, repeated); }, &message) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("repeats curve position 2") != std::string::npos);
        // Consecutive vertices not joined by an edge.
        std::vector<int> skipping = good;
        std::swap(skipping[1], skipping[skipping.size() / 2]);  // far apart on the cycle: no edge
        CHECK(status_of([&] { curve_signature(sphere, skipping); }, &message) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("curve position 0 (vertex " + std::to_string(good[0]) + ") and curve position 1") !=
              std::string::npos);
        CHECK(message.find("not joined by an edge") != std::string::npos);
        // Out of range, too short.
        std::vector<int> outside = good;
        outside[3] = sphere.vertex_count();
        CHECK(status_of([&] { curve_signature(sphere, outside); }, &message) == SMAP_ERROR_INDEX_OUT_OF_RANGE);
        CHECK(message.find("curve position 3") != std::string::npos);
        CHECK(status_of([&] { curve_signature(sphere, {good[0], good[1]}); }) == SMAP_ERROR_INVALID_ARGUMENT);
        // A marker on the curve, too few samples.
        SignatureOptions o;
        o.marker = good[0];
        CHECK(status_of([&] { curve_signature(sphere, good, o); }, &message) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("on the curve") != std::string::npos);
        o = {};
        o.samples = 4;
        CHECK(status_of([&] { curve_signature(sphere, good, o); }) == SMAP_ERROR_INVALID_ARGUMENT);
        // A curve on the boundary of an open surface.
        const Mesh disk = make_disk(1.0, 16);
        const std::vector<int> rim = Connectivity(disk).boundary_vertex_loops().at(0);
        CHECK(status_of([&] { curve_signature(disk, rim); }, &message) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("boundary") != std::string::npos);
        // A torus: genus 1 is named.
        const Mesh torus = make_torus(1.0, 0.4, 24);
        CHECK(status_of([&] { curve_signature(torus, {0, 1, 2}); }, &message) == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(message.find("genus 1") != std::string::npos);
        CHECK(good == kept);
        // Signatures of different sample counts.
        const CurveSignature s = curve_signature(sphere, good);
        std::vector<double> shorter(s.samples.begin(), s.samples.begin() + 256);
        CHECK(status_of([&] { signature_distance(s.samples, shorter); }) == SMAP_ERROR_SIZE_MISMATCH);
        std::vector<double> decreasing = s.samples;
        std::swap(decreasing[5], decreasing[6]);
        CHECK(status_of([&] { signature_distance(s.samples, decreasing); }, &message) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("sample 6") != std::string::npos);
    }

    TEST_CASE("signatures_on_real_meshes_ignore_rigid_motion_and_scale_and_tell_curves_apart") {
        // ../shared/meshes: spot (closed, 2,930 vertices) and the face scan (one boundary, 25,905).
        for (const char* name : {"spot.obj", "face.obj"}) {
            const std::string path = test::corpus_path(name);
            if (path.empty()) {
                MESSAGE("skipped: ../shared/meshes/" << name << " not found");
                continue;
            }
            CAPTURE(name);
            const Mesh m = io::load_mesh(path);
            const BoundingBox box = bounding_box(m);
            const Vec3 centre = box.center(), size = box.max - box.min;
            // Two curves: the boundaries of the faces within 20% and 30% of the box around two points.
            const std::vector<int> near = region_boundary(m, [&](const Vec3& p) {
                return (p - centre - Vec3(0.1 * size.x(), 0, 0)).cwiseQuotient(size).norm() < 0.2;
            });
            const std::vector<int> far = region_boundary(m, [&](const Vec3& p) {
                return (p - centre + Vec3(0, 0.1 * size.y(), 0)).cwiseQuotient(size).norm() < 0.3;
            });
            const Mesh turned = test::moved(m, test::random_rotation(5), 3.0);
            const CurveSignature a = curve_signature(m, near), b = curve_signature(turned, near);
            const CurveSignature c = curve_signature(m, far);
            CHECK(a.closed_surface == (std::string(name) == "spot.obj"));
            CHECK(*std::min_element(a.density.begin(), a.density.end()) > 0.0);
            const double same = signature_distance(a.samples, b.samples).distance;
            const double other = signature_distance(a.samples, c.samples).distance;
            std::printf("%s: signature distance to the turned, scaled copy %.2e; to another curve %.2e\n", name, same,
                        other);
            CHECK(same < 1e-6);
            CHECK(other > 0.01);
        }
    }

}  // TEST_SUITE

namespace {

std::vector<double> identity_samples(int n) {
    std::vector<double> out(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) out[size_t(k)] = 2.0 * M_PI * k / n;
    return out;
}

}  // namespace

TEST_SUITE("signature") {
    TEST_CASE("polylines_across_the_edges_of_a_round_sphere_have_moebius_signatures_under_refinement") {
        // Every plane section of the unit sphere is a circle, whose two caps are conformally two
        // round disks of the Riemann sphere: the signature is a Moebius map of the circle, at
        // distance 0 modulo Moebius from the identity. A polyline across the mesh's edges (the
        // plane section of the polyhedron: every point inside an edge, none at a vertex)
        // approaches it as the mesh is refined. Two sections: a tilted plane across an
        // icosphere, and on a uv sphere the plane midway between two parallels, which crosses
        // every edge between them at its midpoint.
        const Vec3 normal = Vec3(0.3, 0.2, 1.0).normalized();
        double previous = 1.0;
        for (int subdivisions : {3, 4, 5}) {
            const Mesh m = make_icosphere(1.0, subdivisions);
            const Mesh kept = m;
            std::vector<double> values;
            for (const Vec3& p : m.positions) values.push_back(normal.dot(p) - 0.3);
            const std::vector<PathPoint> path = smap::test::level_set_path(m, values);
            REQUIRE(!path.empty());
            for (const PathPoint& p : path) CHECK(p.b >= 0);
            const CurveSignature s = polyline_signature(m, path);
            CHECK(smap::test::identical(m, kept));
            CHECK(s.closed_surface);
            CHECK(s.plus_angles.size() == path.size());
            CHECK(s.minus_angles.size() == path.size());
            CHECK(s.marker >= 0);
            CHECK(s.marker < m.vertex_count());
            const SignatureDistance d = signature_distance(identity_samples(512), s.samples);
            std::printf(
                "plane section of an icosphere, %d vertices, %zu points on edges: distance modulo Moebius "
                "to the identity %.2e\n",
                m.vertex_count(), path.size(), d.distance);
            CHECK(d.distance < 0.01);
            CHECK(d.distance < 0.6 * previous);
            previous = d.distance;
        }
        previous = 1.0;
        for (int resolution : {32, 64, 128}) {
            const Mesh m = make_uv_sphere(1.0, resolution);
            const int band = resolution / 6;
            const double z = 0.5 * (m.positions[size_t(uv_sphere_parallel(resolution, band)[0])].z() +
                                    m.positions[size_t(uv_sphere_parallel(resolution, band + 1)[0])].z());
            std::vector<double> values;
            for (const Vec3& p : m.positions) values.push_back(p.z() - z);
            const std::vector<PathPoint> path = smap::test::level_set_path(m, values);
            REQUIRE(path.size() == size_t(2 * resolution));  // the meridian edges and the diagonals between
            for (const PathPoint& p : path) CHECK(std::abs(p.t - 0.5) < 1e-12);
            SignatureOptions o;
            o.marker = 0;  // the north pole
            const CurveSignature s = polyline_signature(m, path, o);
            const SignatureDistance d = signature_distance(identity_samples(512), s.samples);
            std::printf(
                "circle of latitude through edge midpoints of a uv sphere, %d vertices: distance modulo "
                "Moebius to the identity %.2e\n",
                m.vertex_count(), d.distance);
            CHECK(d.distance < 0.01);
            CHECK(d.distance < 0.6 * previous);
            previous = d.distance;
        }
    }

    TEST_CASE("a_polyline_of_vertices_is_the_vertex_cycle_and_points_on_its_edges_converge_to_it") {
        // Through vertices only, nothing is split: the signature is the vertex cycle's, bit for
        // bit. With a point inside every edge of the cycle the curve is the same and the mesh
        // finer along it: both discretize the signature of one curve, so they differ by the
        // discretization error, which falls under refinement. The cycle is a staircase of the
        // icosphere's edges, whose corners the two sides see under very different angles; there
        // the split point's image (at its fraction of the arc the edge's harmonic measure gives)
        // and the chord interpolation of the vertex form differ to first order in the arcs, so
        // the difference halves with the edge length.
        double previous = 1.0;
        for (int subdivisions : {3, 4, 5}) {
            const Mesh m = make_icosphere(1.0, subdivisions);
            const std::vector<int> cycle = region_boundary(m, [](const Vec3& p) { return p.z() + 0.3 * p.x() > 0.2; });
            SignatureOptions o;
            const CurveSignature vertex_form = curve_signature(m, cycle, o);
            std::vector<PathPoint> through, between;
            for (size_t i = 0; i < cycle.size(); ++i) {
                through.push_back(PathPoint{cycle[i], -1, 0.0});
                between.push_back(PathPoint{cycle[i], -1, 0.0});
                between.push_back(PathPoint{cycle[i], cycle[(i + 1) % cycle.size()], 0.3});
            }
            const CurveSignature same = polyline_signature(m, through, o);
            CHECK(same.samples == vertex_form.samples);
            CHECK(same.plus_angles == vertex_form.plus_angles);
            CHECK(same.marker == vertex_form.marker);
            const CurveSignature finer = polyline_signature(m, between, o);
            REQUIRE(finer.plus_angles.size() == between.size());
            // The vertices' angles are in their polyline places; the + side is the same.
            CHECK(finer.plus_side == vertex_form.plus_side);
            for (size_t i = 0; i + 1 < finer.plus_angles.size(); ++i)
                CHECK(finer.plus_angles[i] < finer.plus_angles[i + 1]);
            const double d = signature_distance(vertex_form.samples, finer.samples).distance;
            std::printf(
                "icosphere, %d vertices: a vertex cycle with a point inside each edge against the vertex "
                "cycle, distance modulo Moebius %.2e\n",
                m.vertex_count(), d);
            CHECK(d < 0.05);
            CHECK(d < 0.6 * previous);
            previous = d;
        }
    }

    TEST_CASE("bad_polylines_are_refused_naming_the_point") {
        const Mesh sphere = make_icosphere(1.0, 2);
        const Connectivity c(sphere);
        const std::vector<int> good = region_boundary(sphere, [](const Vec3& p) { return p.z() > 0.3; });
        std::vector<PathPoint> path;
        for (int v : good) path.push_back(PathPoint{v, -1, 0.0});
        std::string message;
        // A point on no edge: the curve's first vertex and its third are not neighbours.
        std::vector<PathPoint> bad = path;
        bad[1] = PathPoint{good[0], good[good.size() / 2], 0.5};
        CHECK(status_of([&] { polyline_signature(sphere, bad); }, &message) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("point 1 (edge (" + std::to_string(good[0]) + ", " + std::to_string(good[good.size() / 2]) +
                           ") at t = 0.5) is on no edge") != std::string::npos);
        // Consecutive points in no common face.
        bad = path;
        std::swap(bad[1], bad[bad.size() / 2]);
        CHECK(status_of([&] { polyline_signature(sphere, bad); }, &message) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("point 0 (vertex " + std::to_string(good[0]) + ") and point 1") != std::string::npos);
        CHECK(message.find("share no face") != std::string::npos);
        // A point repeated.
        bad = path;
        bad.push_back(bad[2]);
        CHECK(status_of([&] { polyline_signature(sphere, bad); }, &message) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("repeats point 2") != std::string::npos);
        // A marker outside the input (the split mesh has more vertices).
        std::vector<PathPoint> split = path;
        split.insert(split.begin() + 1, PathPoint{good[0], good[1], 0.5});
        SignatureOptions o;
        o.marker = sphere.vertex_count();
        CHECK(status_of([&] { polyline_signature(sphere, split, o); }, &message) == SMAP_ERROR_INDEX_OUT_OF_RANGE);
        CHECK(message.find("marker " + std::to_string(sphere.vertex_count())) != std::string::npos);
        // A point on the boundary of an open surface.
        const Mesh disk = make_disk(1.0, 16);
        const std::vector<int> rim = Connectivity(disk).boundary_vertex_loops().at(0);
        std::vector<PathPoint> on_rim;
        for (size_t i = 0; i < rim.size(); ++i) {
            on_rim.push_back(PathPoint{rim[i], -1, 0.0});
            on_rim.push_back(PathPoint{rim[i], rim[(i + 1) % rim.size()], 0.5});
        }
        CHECK(status_of([&] { polyline_signature(disk, on_rim); }, &message) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("point 0 (vertex " + std::to_string(rim[0]) + ") is on the surface's boundary") !=
              std::string::npos);
    }
}

namespace {

// Psi(theta) = theta + 0.3 sin(theta) + 0.1 sin(2 theta): a smooth signature far from a rotation.
double analytic_signature(double t) { return t + 0.3 * std::sin(t) + 0.1 * std::sin(2.0 * t); }

std::vector<double> sampled(const std::function<double(double)>& f, int n) {
    std::vector<double> out;
    for (int k = 0; k < n; ++k) out.push_back(f(2.0 * M_PI * k / n));
    return out;
}

SignatureDistanceOptions weil_petersson() {
    SignatureDistanceOptions o;
    o.metric = SignatureMetric::WeilPetersson;
    return o;
}

}  // namespace

TEST_SUITE("signature") {
    TEST_CASE("the_fourier_coefficients_of_sampled_harmonics_are_exact_for_every_length") {
        // x_k = 2 cos(3 theta_k) + sin(5 theta_k) - 0.5: c_0 = -0.5, c_3 = c_{-3} = 1, c_5 = -i/2,
        // c_{-5} = i/2, the rest 0; radix 2 (64) and Bluestein (63, 100).
        for (int n : {64, 63, 100}) {
            std::vector<double> x;
            for (int k = 0; k < n; ++k) {
                const double t = 2.0 * M_PI * k / n;
                x.push_back(2.0 * std::cos(3.0 * t) + std::sin(5.0 * t) - 0.5);
            }
            const std::vector<std::complex<double>> c = fourier_coefficients(x);
            REQUIRE(c.size() == size_t(n));
            double worst = 0.0;
            for (int m = 0; m < n; ++m) {
                std::complex<double> expected = 0.0;
                if (m == 0) expected = -0.5;
                if (m == 3 || m == n - 3) expected = 1.0;
                if (m == 5) expected = std::complex<double>(0.0, -0.5);
                if (m == n - 5) expected = std::complex<double>(0.0, 0.5);
                worst = std::max(worst, std::abs(c[size_t(m)] - expected));
            }
            CHECK(worst < 1e-13);
        }
    }

    TEST_CASE("the_2d_fourier_coefficients_equal_the_brute_force_sum_for_every_size") {
        // Against the defining double sum, on grids of a power of two (8) and not (6, 10).
        for (int n : {8, 6, 10}) {
            std::vector<std::complex<double>> x(size_t(n) * size_t(n));
            for (size_t k = 0; k < x.size(); ++k) x[k] = {std::sin(1.7 * double(k) + 0.3), std::cos(0.9 * double(k))};
            const std::vector<std::complex<double>> c = fourier_coefficients_2d(x, n);
            double worst = 0.0;
            for (int k = 0; k < n; ++k)
                for (int l = 0; l < n; ++l) {
                    std::complex<double> sum = 0.0;
                    for (int i = 0; i < n; ++i)
                        for (int j = 0; j < n; ++j)
                            sum += x[size_t(i) * size_t(n) + size_t(j)] *
                                   std::polar(1.0, -2.0 * M_PI * double((k * i + l * j) % n) / n);
                    worst = std::max(worst, std::abs(c[size_t(k) * size_t(n) + size_t(l)] - sum / double(n * n)));
                }
            CHECK(worst < 1e-13);
        }
    }

    TEST_CASE("weil_petersson_distance_is_zero_on_moebius_images_and_known_on_a_harmonic_wiggle") {
        const int N = 512;
        const std::vector<double> psi1 = sampled(analytic_signature, N);
        // A Moebius image of Psi1 (values moved by tau): 0 to the fit's tolerance, large in L2.
        const Moebius tau = Moebius::disk_recentre(Complex(0.3, -0.2), std::polar(1.0, 0.7));
        std::vector<double> image(N);
        double lift = 0.0;
        for (int k = 0; k < N; ++k) {
            const double value = std::arg(tau(std::polar(1.0, psi1[size_t(k)])));
            lift = k == 0 ? value : lift + std::remainder(value - lift, 2.0 * M_PI);
            image[size_t(k)] = lift;
        }
        while (image[0] < 0.0)
            for (double& v : image) v += 2.0 * M_PI;
        CHECK(signature_distance(psi1, image, weil_petersson()).distance < 1e-7);
        // phi = id + eps sin(k theta) after Psi1: d_WP = eps sqrt((k^3 - k) / 4), first order.
        // Psi2 = Psi1 + eps sin(k Psi1), so phi = Psi2 o Psi1^{-1} is exactly that wiggle; the
        // linear interpolation of Psi1's inverse errs by O((k h)^2) relative.
        for (int k : {2, 3, 5, 8}) {
            for (double eps : {1e-3, 1e-2}) {
                const std::vector<double> psi2 = sampled(
                    [&](double t) { return analytic_signature(t) + eps * std::sin(k * analytic_signature(t)); }, N);
                const double expected = eps * std::sqrt((k * k * k - k) / 4.0);
                const SignatureDistance d = signature_distance(psi1, psi2, weil_petersson());
                const SignatureDistance back = signature_distance(psi2, psi1, weil_petersson());
                const double error = std::abs(d.distance - expected) / expected;
                const double asymmetry = std::abs(d.distance - back.distance) / expected;
                std::printf(
                    "WP distance of a wiggle eps %.0e sin(%d theta): %.6e (exact %.6e, relative error "
                    "%.1e; the reverse order differs by %.1e relative)\n",
                    eps, k, d.distance, expected, error, asymmetry);
                // v is the wiggle exactly, so only the interpolation between nodes errs (measured
                // at most 3e-4); the reverse order's v, phi^{-1} - id, agrees to first order: they
                // differ by O(eps k) relative (measured 0.54 eps k at most).
                CHECK(error < 1e-3);
                CHECK(asymmetry < eps * k);
                CHECK(d.l2_distance > 0.0);
            }
        }
        // Straight from samples of the tangent vector: exact to rounding.
        std::vector<double> v = sampled([](double t) { return 0.01 * std::sin(3.0 * t) + 0.2 * std::cos(t) + 1.0; }, N);
        CHECK(std::abs(weil_petersson_norm(v) - 0.01 * std::sqrt(6.0)) < 1e-15);
        // The Moebius modes alone: 0.
        v = sampled([](double t) { return 0.3 + 0.2 * std::cos(t) - 0.1 * std::sin(t); }, N);
        CHECK(weil_petersson_norm(v) < 1e-12);
    }

    TEST_CASE("weil_petersson_distance_of_circles_on_a_sphere_falls_under_refinement_and_weighs_fine_wiggles") {
        // Plane sections of icospheres are Moebius-trivial (above): their WP distance to the
        // identity falls under refinement too, but slowly (4.5e-2, 3.7e-2, 2.3e-2 where L2 falls
        // by 3.4 per step): the signature's density jumps at the polyline's points, kinks whose
        // coefficients the weight n^3 does not let fade.
        const Vec3 normal = Vec3(0.3, 0.2, 1.0).normalized();
        double previous = 1.0;
        for (int subdivisions : {3, 4, 5}) {
            const Mesh m = make_icosphere(1.0, subdivisions);
            std::vector<double> values;
            for (const Vec3& p : m.positions) values.push_back(normal.dot(p) - 0.3);
            const CurveSignature s = polyline_signature(m, smap::test::level_set_path(m, values));
            const SignatureDistance d = signature_distance(identity_samples(512), s.samples, weil_petersson());
            std::printf("plane section of an icosphere, %d vertices: WP distance to the identity %.2e (L2 %.2e)\n",
                        m.vertex_count(), d.distance, d.l2_distance);
            CHECK(d.distance < 0.06);
            CHECK(d.distance < 0.9 * previous);
            previous = d.distance;
        }
        // Two wiggles of equal L2 size, frequencies 3 and 12: WP tells them apart by about
        // sqrt((12^3 - 12) / (3^3 - 3)) = 8.5.
        const int N = 512;
        const std::vector<double> psi1 = sampled(analytic_signature, N);
        const auto wiggled = [&](int k) {
            return sampled(
                [&](double t) { return analytic_signature(t) + 0.002 * std::sin(k * analytic_signature(t)); }, N);
        };
        const double low = signature_distance(psi1, wiggled(3), weil_petersson()).distance;
        const double high = signature_distance(psi1, wiggled(12), weil_petersson()).distance;
        CHECK(std::abs(high / low / std::sqrt((1728.0 - 12.0) / 24.0) - 1.0) < 0.02);
    }
}
