// Moebius transformations in their three forms: the plane and disk, the sphere through
// stereographic coordinates, and the half-plane through the Cayley transform; each checked
// against formulas written out here.
#include <doctest.h>

#include "core/error.h"
#include "moebius/moebius.h"
#include "test_support.h"

#include <cmath>
#include <random>

using namespace smap;

namespace {

Vec3 random_unit(std::mt19937& rng) {
    std::normal_distribution<double> g;
    return Vec3{g(rng), g(rng), g(rng)}.normalized();
}

}  // namespace

TEST_SUITE("moebius") {

TEST_CASE("stereographic coordinates invert each other and the pole goes to infinity") {
    std::mt19937 rng(4);
    double worst = 0.0;
    for (int i = 0; i < 1000; ++i) {
        const Vec3 p = random_unit(rng);
        const Complex z = stereographic(p);
        // From the north pole: z = (x + i y) / (1 - p_z), equal to (1 + p_z) / (x - i y), which
        // keeps its digits near the pole.
        const Complex expected = p.z() <= 0.0 ? Complex(p.x(), p.y()) / (1.0 - p.z()) : (1.0 + p.z()) / Complex(p.x(), -p.y());
        CHECK(std::abs(z - expected) <= 1e-14 * (1.0 + std::abs(z)));
        worst = std::max(worst, (inverse_stereographic(z) - p).norm());
    }
    CHECK(worst < 1e-14);
    CHECK((inverse_stereographic(0.0) - Vec3(0, 0, -1)).norm() < 1e-15);
    CHECK((from_homogeneous(Homogeneous(1.0, 0.0)) - Vec3(0, 0, 1)).norm() < 1e-15);  // [1 : 0] is infinity
    CHECK(std::abs(to_homogeneous(Vec3(0, 0, 1)).norm() - 1.0) < 1e-15);
}

TEST_CASE("the sphere form is the plane form seen through stereographic coordinates") {
    const Moebius m = Moebius::from_coefficients(Complex(1.0, 2.0), Complex(-0.5, 0.3), Complex(0.2, -0.1), Complex(1.5, 0.0));
    CHECK(std::abs(m.a * m.d - m.b * m.c - 1.0) < 1e-14);  // normalized
    std::mt19937 rng(5);
    double worst = 0.0;
    for (int i = 0; i < 1000; ++i) {
        const Vec3 p = random_unit(rng);
        const Vec3 q = m(p);
        CHECK(std::abs(q.norm() - 1.0) < 1e-14);
        worst = std::max(worst, (q - inverse_stereographic(m(stereographic(p)))).norm());
    }
    CHECK(worst < 1e-12);
}

TEST_CASE("composition, inverse and the disk isometries") {
    const Complex z0(0.3, -0.4), rotation = std::polar(1.0, 0.7);
    const Moebius r = Moebius::disk_recentre(z0, rotation);
    CHECK(std::abs(r(z0)) < 1e-15);
    CHECK(r.disk_isometry_defect() < 1e-15);
    // z -> rotation (z - z0) / (1 - conj(z0) z), written out.
    for (const Complex z : {Complex(0.1, 0.2), Complex(-0.7, 0.1), Complex(0.0, 0.95)}) {
        const Complex expected = rotation * (z - z0) / (1.0 - std::conj(z0) * z);
        CHECK(std::abs(r(z) - expected) < 1e-15);
        CHECK(std::abs(std::abs(r(z / std::abs(z))) - 1.0) < 1e-14);  // the circle to itself
    }
    const Moebius t = Moebius::translation(Complex(2.0, -1.0));
    CHECK(t.disk_isometry_defect() > 0.5);  // a translation of the plane is no disk isometry
    const Complex w(0.25, 0.5);
    CHECK(std::abs((r * t)(w) - r(t(w))) < 1e-14);
    CHECK((r * r.inverse()).distance(Moebius::identity()) < 1e-14);
    CHECK(Moebius::identity().distance(Moebius{-1.0, 0.0, 0.0, -1.0}) == 0.0);  // the same map
    CHECK(test::status_of([] { Moebius::from_coefficients(1.0, 2.0, 2.0, 4.0); }) == SMAP_ERROR_NUMERICAL);
}

TEST_CASE("the Cayley transform takes the upper half-plane onto the unit disk") {
    const Moebius c = Moebius::cayley();
    CHECK(std::abs(c(Complex(0.0, 1.0))) < 1e-15);  // i to the centre
    for (double x : {-10.0, -1.0, 0.0, 0.5, 3.0}) CHECK(std::abs(std::abs(c(Complex(x, 0.0))) - 1.0) < 1e-14);
    for (const Complex z : {Complex(0.3, 0.01), Complex(-2.0, 5.0), Complex(7.0, 0.5)}) {
        CHECK(std::abs(c(z)) < 1.0);
        CHECK(std::abs(c(std::conj(z))) > 1.0);  // the lower half-plane outside
    }
}

}  // TEST_SUITE
