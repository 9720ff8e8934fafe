#include "signature/signature.h"

#include "io/io.h"
#include "mesh/primitives.h"
#include "test_support.h"

#include <doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

using namespace smap;
using namespace smap::signature;
using smap::test::status_of;

namespace {

ConformalRepresentation representation_of(Mesh m, const char* name) {
    m.name = name;
    return conformal_representation(m);
}

// A genus-0 shape unlike an ellipsoid: a sphere with three bumps.
Mesh bumpy(int subdivisions) {
    Mesh m = make_icosphere(1.0, subdivisions);
    for (Vec3& p : m.positions)
        p *= 1.0 + 0.25 * std::exp(-8.0 * (p - Vec3(1, 0, 0)).squaredNorm()) +
             0.2 * std::exp(-8.0 * (p - Vec3(0, 1, 0)).squaredNorm()) +
             0.15 * std::exp(-8.0 * (p - Vec3(0, 0, 1)).squaredNorm());
    return m;
}

// The exact genus-1 energy between tori of revolution about z of major radius R and minor radii
// r1, r2 (the representation's conventions: area scaled to 4 pi, the unit torus of lattice
// coordinates of area 4 pi, log lambda), from the conformal coordinate of a torus of revolution,
// independently of the library: with psi = integral r dphi / (R + r cos phi) along the meridian,
// the metric is (R + r cos phi)^2 (dtheta^2 + dpsi^2), so lambda(u) ~ (R + r cos phi)^2 at the
// meridian fraction u = psi / L, L = 2 pi r / sqrt(R^2 - r^2), and
// H = (R + 2 r cos phi) / (2 r (R + r cos phi)). Both tori have the meridian as their shorter
// period, and both functions decrease from the outer equator on either side, so the energy is
// least with the outer equators on each other: E = 4 pi integral over u of the squared
// differences.
struct TorusTerms {
    double lambda = 0.0, curvature = 0.0;
};
TorusTerms exact_torus_energy(double R, double r1, double r2) {
    const auto values = [R](double r, double u, double& log_lambda, double& h) {
        const double root = std::sqrt(R * R - r * r), period = 2.0 * M_PI * r / root;
        const double phi = 2.0 * std::atan(std::sqrt((R + r) / (R - r)) * std::tan(u * period * root / (2.0 * r)));
        const double scale = 1.0 / std::sqrt(M_PI * R * r);  // area 4 pi^2 R r -> 4 pi
        const double mean_density = 2.0 * M_PI * R * r / period;
        const double ring = R + r * std::cos(phi);
        log_lambda = std::log(ring * ring / mean_density);
        h = (R + 2.0 * r * std::cos(phi)) / (2.0 * r * ring) / scale;
    };
    TorusTerms t;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
        const double u = (k + 0.5) / n;
        double l1, h1, l2, h2;
        values(r1, u, l1, h1);
        values(r2, u, l2, h2);
        t.lambda += 4.0 * M_PI / n * (l1 - l2) * (l1 - l2);
        t.curvature += 4.0 * M_PI / n * (h1 - h2) * (h1 - h2);
    }
    return t;
}

// A torus of revolution with a bump, so that no symmetry hides a wrong alignment.
Mesh bumped_torus(int resolution) {
    Mesh m = make_torus(1.0, 0.4, resolution);
    const Vec3 bump(0.8, 0.9, 0.3);
    for (Vec3& p : m.positions) {
        const Vec3 core = 1.0 * Vec3(p.x(), p.y(), 0.0).normalized();
        p += 0.12 * std::exp(-12.0 * (p - bump).squaredNorm()) * (p - core).normalized();
    }
    return m;
}

// The symmetric distance matrix of a family, row-major.
std::vector<double> distance_matrix(const std::vector<ConformalRepresentation>& family) {
    const size_t n = family.size();
    std::vector<double> d(n * n, 0.0);
    for (size_t i = 0; i < n; ++i)
        for (size_t j = i + 1; j < n; ++j) d[i * n + j] = d[j * n + i] = shape_distance(family[i], family[j]).distance;
    return d;
}

// min over distinct i, j, k of d(i, k) + d(k, j) - d(i, j): negative where the triangle inequality fails.
double smallest_triangle_slack(const std::vector<double>& d, size_t n) {
    double worst = INFINITY;
    for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < n; ++j)
            for (size_t k = 0; k < n; ++k)
                if (i != j && j != k && i != k) worst = std::min(worst, d[i * n + k] + d[k * n + j] - d[i * n + j]);
    return worst;
}

}  // namespace

TEST_SUITE("signature") {
    TEST_CASE("torus_shape_distance_matches_the_exact_energy_of_tori_of_revolution_and_falls_under_refinement") {
        const TorusTerms exact = exact_torus_energy(1.0, 0.4, 0.3);
        std::vector<double> errors;
        for (const int resolution : {48, 96, 192}) {
            const ConformalRepresentation a = representation_of(make_torus(1.0, 0.4, resolution), "torus 0.4");
            const ConformalRepresentation b = representation_of(make_torus(1.0, 0.3, resolution), "torus 0.3");
            CHECK(a.domain == "flat torus");
            const ShapeDistance d = shape_distance(a, b);
            const double lambda_error = std::abs(d.lambda_energy - exact.lambda) / exact.lambda;
            const double h_error = std::abs(d.curvature_energy - exact.curvature) / exact.curvature;
            std::printf(
                "tori of revolution r = 0.4 and 0.3, resolution %d (%d and %d vertices): lambda energy %.5f "
                "(exact %.5f, error %.2e), H energy %.5f (exact %.5f, error %.2e)\n",
                resolution, a.vertices, b.vertices, d.lambda_energy, exact.lambda, lambda_error, d.curvature_energy,
                exact.curvature, h_error);
            errors.push_back(std::max(lambda_error, h_error));
        }
        CHECK(errors.back() < 0.005);
        CHECK(errors[2] < 0.1 * errors[0]);
    }

    TEST_CASE("torus_shape_distance_is_near_zero_for_a_moved_retriangulated_copy_monotone_and_metric") {
        const ConformalRepresentation a = representation_of(bumped_torus(96), "bumped torus");
        const ConformalRepresentation b =
            representation_of(test::moved(bumped_torus(128), test::random_rotation(5), 1.7), "moved copy");
        const ConformalRepresentation plain = representation_of(make_torus(1.0, 0.4, 96), "plain torus");
        const ShapeDistance same = shape_distance(a, b), other = shape_distance(a, plain);
        std::printf(
            "bumped torus: distance to its turned, scaled, re-triangulated copy %.4f (%d and %d vertices), to the "
            "torus without the bump %.4f; ratio %.1f\n",
            same.distance, a.vertices, b.vertices, other.distance, other.distance / same.distance);
        CHECK(same.distance < 0.2 * other.distance);
        CHECK(shape_distance(b, a).distance == same.distance);
        CHECK(shape_distance(a, a).distance < 1e-6);
        // The difference field's quadrature over the flat torus (each face's lattice triangle,
        // unwrapped to its first corner's copy) is the energy.
        const Mesh bumped = bumped_torus(96);
        REQUIRE(int(a.vertex_torus.size()) == bumped.vertex_count());
        const std::vector<double> field = difference_field(a, plain, other, 1.0);
        double quadrature = 0.0;
        for (const Face& f : bumped.faces) {
            std::array<Eigen::Vector2d, 3> q;
            for (int k = 0; k < 3; ++k) {
                q[size_t(k)] = a.vertex_torus[size_t(f[size_t(k)])];
                if (k > 0) q[size_t(k)] -= (q[size_t(k)] - q[0]).array().round().matrix();
            }
            const Eigen::Vector2d e1 = q[1] - q[0], e2 = q[2] - q[0];
            const double area = 4.0 * M_PI * 0.5 * std::abs(e1.x() * e2.y() - e1.y() * e2.x());
            for (const int v : f) quadrature += area / 3.0 * field[size_t(v)];
        }
        std::printf("difference field over the torus: quadrature %.5f, energy %.5f\n", quadrature, other.energy);
        CHECK(std::abs(quadrature - other.energy) < 0.03 * other.energy);

        // A family of tori of revolution thinning out: distances from the thickest grow along it,
        // and the matrix obeys the triangle inequality.
        std::vector<ConformalRepresentation> family;
        for (const double r : {0.45, 0.4, 0.35, 0.3, 0.25})
            family.push_back(representation_of(make_torus(1.0, r, 96), "torus"));
        family.push_back(a);
        const size_t n = family.size();
        const std::vector<double> d = distance_matrix(family);
        for (size_t j = 2; j + 1 < n; ++j) CHECK(d[j] > d[j - 1]);
        const double worst_slack = smallest_triangle_slack(d, n);
        std::printf("tori: distance from r = 0.45 to 0.4 .. 0.25: %.4f %.4f %.4f %.4f; smallest triangle slack %.2e\n",
                    d[1], d[2], d[3], d[4], worst_slack);
        CHECK(worst_slack > -1e-3);
    }

    TEST_CASE("difference_field_is_zero_on_a_copy_sits_on_a_bump_and_integrates_to_the_energy") {
        const Mesh plain = make_icosphere(1.0, 4);
        Mesh bumped = make_icosphere(1.0, 4);
        const Vec3 bump(1, 0, 0);
        for (Vec3& p : bumped.positions) p *= 1.0 + 0.3 * std::exp(-10.0 * (p - bump).squaredNorm());
        const ConformalRepresentation a = representation_of(bumped, "bumped"), b = representation_of(plain, "plain");
        for (double beta : {0.0, 1.0}) {
            ShapeDistanceOptions options;
            options.beta = beta;
            const ShapeDistance d = shape_distance(a, b, options);
            const std::vector<double> field = difference_field(a, b, d, beta);
            REQUIRE(field.size() == size_t(bumped.vertex_count()));
            // The quadrature of the field over the sphere map's triangles is E (both interpolate
            // the same grids; they differ by the sampling of the field).
            double integral = 0.0;
            size_t worst = 0;
            for (const Face& f : bumped.faces) {
                const Vec3 &x = a.vertex_sphere[size_t(f[0])], &y = a.vertex_sphere[size_t(f[1])],
                           &z = a.vertex_sphere[size_t(f[2])];
                integral += 0.5 * (y - x).cross(z - x).norm() *
                            (field[size_t(f[0])] + field[size_t(f[1])] + field[size_t(f[2])]) / 3.0;
            }
            for (size_t v = 0; v < field.size(); ++v)
                if (field[v] > field[worst]) worst = v;
            MESSAGE("beta " << beta << ": E " << d.energy << ", field integral " << integral << ", largest at "
                            << bumped.positions[worst].normalized().transpose());
            CHECK(std::abs(integral / d.energy - 1.0) < 0.1);
            // Where the shapes differ: on the bump (within 35 degrees of its centre).
            CHECK(bumped.positions[worst].normalized().dot(bump) > std::cos(35.0 * M_PI / 180.0));
            // Against itself the field vanishes.
            const ShapeDistance self = shape_distance(a, a, options);
            const std::vector<double> none = difference_field(a, a, self, beta);
            CHECK(*std::max_element(none.begin(), none.end()) < 1e-12);
        }
        CHECK(status_of([&] { difference_field(a, b, ShapeDistance{}, -1.0); }) == SMAP_ERROR_INVALID_ARGUMENT);
    }

    TEST_CASE("shape_distance_is_near_zero_for_a_moved_scaled_retriangulated_copy_and_symmetric") {
        // Another tessellation of the same ellipsoid (its own vertices on the surface), turned and scaled.
        const Mesh shape = make_ellipsoid(1.6, 1.0, 0.7, 40);
        const Mesh copy = test::moved(make_ellipsoid(1.6, 1.0, 0.7, 56), test::random_rotation(3), 2.5);
        const ConformalRepresentation a = representation_of(shape, "ellipsoid");
        const ConformalRepresentation b = representation_of(copy, "copy");
        const ConformalRepresentation c = representation_of(bumpy(4), "bumpy");
        const ShapeDistance same = shape_distance(a, b);
        const ShapeDistance other = shape_distance(a, c);
        std::printf(
            "shape distance: re-triangulated, rotated, scaled copy %.4f (lambda %.2e, H %.2e, %d and %d "
            "vertices); a different shape %.4f (lambda %.2e, H %.2e); ratio %.1f\n",
            same.distance, same.lambda_energy, same.curvature_energy, a.vertices, b.vertices, other.distance,
            other.lambda_energy, other.curvature_energy, other.distance / same.distance);
        CHECK(same.distance < 0.15 * other.distance);
        CHECK(shape_distance(b, a).distance == same.distance);
        CHECK(shape_distance(c, a).distance == other.distance);
        CHECK(shape_distance(a, a).distance < 1e-6);
    }

    TEST_CASE("shape_distance_grows_with_the_aspect_ratio_and_obeys_the_triangle_inequality") {
        std::vector<ConformalRepresentation> family;
        const std::vector<double> stretch = {1.0, 1.3, 1.7, 2.2};
        for (double s : stretch) family.push_back(representation_of(make_ellipsoid(s, 1.0, 1.0, 36), "ellipsoid"));
        family.push_back(representation_of(bumpy(4), "bumpy"));
        const size_t n = family.size();
        const std::vector<double> d = distance_matrix(family);
        for (size_t j = 1; j < stretch.size(); ++j) {
            std::printf("ellipsoid aspect %.1f: distance to the sphere %.4f\n", stretch[j], d[j]);
            CHECK(d[j] > d[j - 1]);
            if (j >= 2) CHECK(d[1 * n + j] > d[1 * n + j - 1]);
        }
        const double worst_slack = smallest_triangle_slack(d, n);
        std::printf("triangle inequality: smallest slack d(i,k) + d(k,j) - d(i,j) = %.2e\n", worst_slack);
        CHECK(worst_slack > -1e-3);
    }

    TEST_CASE("genus2_shape_distance_on_the_canonical_surface_is_near_zero_for_a_copy_monotone_and_metric") {
        // The same slab at two resolutions, the finer one turned and scaled: near zero against a
        // clearly different genus-2 shape; the gap between the resolutions falls as they grow.
        const ConformalRepresentation coarse = representation_of(make_genus_surface(2, 50), "slab 50");
        const ConformalRepresentation a = representation_of(make_genus_surface(2, 64), "slab 64");
        const ConformalRepresentation b =
            representation_of(test::moved(make_genus_surface(2, 96), test::random_rotation(7), 2.2), "moved slab 96");
        CHECK(a.domain == "canonical genus-2 surface");
        const ShapeDistance coarse_gap = shape_distance(coarse, a), same = shape_distance(a, b);
        // A family: the second hole widening.
        std::vector<ConformalRepresentation> family;
        for (const double radius : {0.8, 0.9, 1.0, 1.1})
            family.push_back(
                representation_of(make_ring_chain_surface({{-0.9, 0.0, 0.9}, {0.95, 0.0, radius}}, 0.45, 64), "rings"));
        const ShapeDistance other = shape_distance(a, family.back());
        std::printf(
            "genus 2 on the canonical surface: slab at 50 / 64 vertices per hole %.4f, at 64 / 96 (turned, "
            "scaled) %.4f (%d and %d vertices, pairing %s), to a chain of rings %.4f; ratio %.1f\n",
            coarse_gap.distance, same.distance, a.vertices, b.vertices, a.canonical.pairing.c_str(), other.distance,
            other.distance / same.distance);
        CHECK(same.distance < coarse_gap.distance);
        CHECK(same.distance < 0.2 * other.distance);
        CHECK(shape_distance(b, a).distance == same.distance);
        CHECK(shape_distance(a, a).distance < 1e-9);
        CHECK(a.sphere_converged);
        CHECK(b.sphere_converged);

        family.push_back(a);
        const size_t n = family.size();
        const std::vector<double> d = distance_matrix(family);
        std::printf("rings, second core radius 0.8 -> 0.9, 1.0, 1.1: %.4f %.4f %.4f\n", d[1], d[2], d[3]);
        for (size_t j = 2; j + 1 < n; ++j) CHECK(d[j] > d[j - 1]);
        const double worst_slack = smallest_triangle_slack(d, n);
        std::printf("genus 2: smallest triangle slack %.2e\n", worst_slack);
        CHECK(worst_slack > -1e-3);

        // The difference field: one value per shape vertex, not zero everywhere.
        const std::vector<double> field = difference_field(a, family.back(), other, 1.0);
        CHECK(int(field.size()) == a.vertices);
        CHECK(*std::max_element(field.begin(), field.end()) > 0.0);
    }

    TEST_CASE("shape_comparison_refuses_different_genera_and_open_surfaces_naming_them") {
        std::string message;
        const ConformalRepresentation sphere = conformal_representation(make_icosphere(1.0, 2));
        const ConformalRepresentation torus = conformal_representation(make_torus(1.0, 0.4, 24));
        CHECK(status_of([&] { shape_distance(sphere, torus); }, &message) == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(message.find("genus 0 and 1") != std::string::npos);
        RepresentationOptions coarse_canonical;
        coarse_canonical.canonical_resolution = 12;
        CHECK(status_of([&] { conformal_representation(make_genus_surface(2, 24), coarse_canonical); }, &message) ==
              SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("canonical_resolution") != std::string::npos);
        CHECK(status_of([] { conformal_representation(make_disk(1.0, 16)); }, &message) == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(message.find("1 boundary loop") != std::string::npos);
        RepresentationOptions o;
        o.latitudes = 10;
        CHECK(status_of([&] { conformal_representation(make_icosphere(1.0, 2), o); }) == SMAP_ERROR_INVALID_ARGUMENT);
    }

    TEST_CASE("shape_distance_of_real_meshes_is_near_zero_for_a_moved_copy_and_not_between_different_models") {
        const std::string spot_path = test::corpus_path("spot.obj"), other_path = test::corpus_path("cheburashka.off");
        if (spot_path.empty() || other_path.empty()) {
            MESSAGE("skipped: ../shared/meshes/spot.obj or cheburashka.off not found");
            return;
        }
        const Mesh spot = io::load_mesh(spot_path);
        const ConformalRepresentation a = representation_of(spot, "spot");
        const ConformalRepresentation b =
            representation_of(test::moved(spot, test::random_rotation(9), 0.3), "moved spot");
        const ConformalRepresentation c = representation_of(io::load_mesh(other_path), "cheburashka");
        // beta = 0, the bending-invariant comparison: the conformal factor alone.
        ShapeDistanceOptions bending_invariant;
        bending_invariant.beta = 0.0;
        const double same = shape_distance(a, b, bending_invariant).distance;
        const double other = shape_distance(a, c, bending_invariant).distance;
        // beta = 1: spot's sharp creases put |H| up to 61 on sphere areas finer than the grid, whose
        // point samples then differ between the two poses (see the README's limits).
        const double same_h = shape_distance(a, b).distance, other_h = shape_distance(a, c).distance;
        std::printf(
            "spot: shape distance (beta 0) to its turned, scaled copy %.4f, to cheburashka %.4f; with beta 1 "
            "%.4f and %.4f\n",
            same, other, same_h, other_h);
        CHECK(same < 0.1 * other);
        CHECK(same_h < other_h);
    }

}  // TEST_SUITE
