#include "signature/signature.h"

#include "io/io.h"
#include "mesh/primitives.h"
#include "test_support.h"

#include <doctest.h>

#include <algorithm>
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

}  // namespace

TEST_SUITE("signature") {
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
        std::vector<double> d(n * n, 0.0);
        for (size_t i = 0; i < n; ++i)
            for (size_t j = i + 1; j < n; ++j)
                d[i * n + j] = d[j * n + i] = shape_distance(family[i], family[j]).distance;
        for (size_t j = 1; j < stretch.size(); ++j) {
            std::printf("ellipsoid aspect %.1f: distance to the sphere %.4f\n", stretch[j], d[j]);
            CHECK(d[j] > d[j - 1]);
            if (j >= 2) CHECK(d[1 * n + j] > d[1 * n + j - 1]);
        }
        double worst_slack = INFINITY;
        for (size_t i = 0; i < n; ++i)
            for (size_t j = 0; j < n; ++j)
                for (size_t k = 0; k < n; ++k)
                    if (i != j && j != k && i != k)
                        worst_slack = std::min(worst_slack, d[i * n + k] + d[k * n + j] - d[i * n + j]);
        std::printf("triangle inequality: smallest slack d(i,k) + d(k,j) - d(i,j) = %.2e\n", worst_slack);
        CHECK(worst_slack > -1e-3);
    }

    TEST_CASE("shape_comparison_refuses_higher_genus_and_open_surfaces_naming_them") {
        std::string message;
        CHECK(status_of([] { conformal_representation(make_torus(1.0, 0.4, 24)); }, &message) ==
              SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(message.find("genus 1") != std::string::npos);
        CHECK(status_of([] { conformal_representation(make_genus_surface(2, 24)); }, &message) ==
              SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(message.find("genus 2") != std::string::npos);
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
