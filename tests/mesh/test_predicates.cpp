// Orientation predicates: exact signs against an independent exact reference (integer arithmetic on
// coordinates that are small dyadic numbers), and on the tiny triangles that the sphere maps of
// real shapes produce.
#include <doctest.h>

#include "mesh/predicates.h"

#include <Eigen/Geometry>

#include <cmath>
#include <random>

using namespace smap;

namespace {

using Int3 = Eigen::Matrix<long long, 3, 1>;

// det[a, b, c] for integer vectors of magnitude below 2^20: each product is below 2^60, so the sum
// of six is exact in 128 bits.
int integer_orientation(const Int3& a, const Int3& b, const Int3& c) {
    const __int128 d = __int128(a[0]) * b[1] * c[2] - __int128(a[0]) * b[2] * c[1] + __int128(a[1]) * b[2] * c[0] -
                       __int128(a[1]) * b[0] * c[2] + __int128(a[2]) * b[0] * c[1] - __int128(a[2]) * b[1] * c[0];
    return d > 0 ? 1 : (d < 0 ? -1 : 0);
}

Vec3 scaled(const Int3& v) { return v.cast<double>() * std::ldexp(1.0, -20); }

int naive_sign(const Vec3& a, const Vec3& b, const Vec3& c) {
    const double d = a.dot(b.cross(c));
    return d > 0 ? 1 : (d < 0 ? -1 : 0);
}

}  // namespace

TEST_SUITE("mesh") {

TEST_CASE("orientation_matches_exact_integer_determinants_on_near_coplanar_triples") {
    // c = p a + q b + (a small integer perturbation): det is 0 or a few units, with terms of
    // 2^58, far below the naive formula's rounding of the terms.
    std::mt19937_64 rng(11);
    std::uniform_int_distribution<long long> coordinate(-(1 << 18), 1 << 18);
    std::uniform_int_distribution<long long> factor(-3, 3), noise(-1, 1);
    int checked = 0, zero = 0, naive_wrong = 0, wrong = 0;
    for (int i = 0; i < 20000; ++i) {
        const Int3 a{coordinate(rng), coordinate(rng), coordinate(rng)};
        const Int3 b{coordinate(rng), coordinate(rng), coordinate(rng)};
        const long long fa = factor(rng), fb = factor(rng);
        const Int3 c = fa * a + fb * b + Int3{noise(rng), noise(rng), noise(rng)};
        if (c.cwiseAbs().maxCoeff() >= (1 << 20)) continue;
        const int expected = integer_orientation(a, b, c);
        const Vec3 x = scaled(a), y = scaled(b), z = scaled(c);
        ++checked;
        if (expected == 0) ++zero;
        if (orientation(x, y, z) != expected) ++wrong;
        // Every even permutation gives the same sign, every odd one the opposite.
        if (orientation(y, z, x) != expected || orientation(z, x, y) != expected ||
            orientation(y, x, z) != -expected)
            ++wrong;
        if (naive_sign(x, y, z) != expected) ++naive_wrong;
    }
    MESSAGE(checked << " triples, " << zero << " exactly coplanar, naive triple product wrong on " << naive_wrong);
    CHECK(checked > 10000);
    CHECK(zero > 100);
    CHECK(naive_wrong > 10);  // the cases are hard: the naive sign is not enough here
    CHECK(wrong == 0);
}

TEST_CASE("orientation_is_exact_on_tiny_spherical_triangles") {
    // Triangles of edge 1e-9 .. 1e-13 on the unit sphere (a squeezed protrusion's, and
    // smaller), counter-clockwise by construction: p, p + e t1, p + e t2 normalized, with t1 x
    // t2 along p.
    std::mt19937 rng(5);
    std::normal_distribution<double> normal;
    int wrong = 0, naive_wrong = 0, total = 0;
    for (double e : {1e-9, 1e-11, 1e-13})
        for (int i = 0; i < 2000; ++i) {
            const Vec3 p = Vec3{normal(rng), normal(rng), normal(rng)}.normalized();
            const Vec3 t1 = p.unitOrthogonal(), t2 = p.cross(t1);
            const double angle = 0.3 + 2.5 * (i % 97) / 97.0;  // between the two edges
            const Vec3 a = p;
            const Vec3 b = (p + e * t1).normalized();
            const Vec3 c = (p + e * (std::cos(angle) * t1 + std::sin(angle) * t2)).normalized();
            total += 2;
            if (orientation(a, b, c) != 1) ++wrong;
            if (orientation(a, c, b) != -1) ++wrong;
            if (naive_sign(a, b, c) != 1) ++naive_wrong;
            // The value is accurate too: det = e^2 sin(angle) up to O(e^2) relative, and up to
            // the rounding of b and c themselves (1e-16 of an edge of e, amplified by the
            // angle's condition); the naive formula errs by 1e-16 absolute, 100 times det.
            double value = 0.0;
            orientation(a, b, c, &value);
            const double expected = e * e * std::sin(angle);
            if (!(std::abs(value - expected) <= 1e3 * 1.1e-16 / e * expected)) ++wrong;
        }
    MESSAGE(total << " orientations, naive triple product wrong on " << naive_wrong);
    CHECK(naive_wrong > 100);
    CHECK(wrong == 0);
}

TEST_CASE("orientation_of_degenerate_and_non_finite_input_is_zero") {
    const Vec3 a(0.375, -0.25, 0.875), b(0.125, 0.75, -0.5);  // dyadic: a + b is exact
    CHECK(orientation(a, a, b) == 0);
    CHECK(orientation(a, b, a + b) == 0);
    CHECK(orientation(a, b, Vec3(NAN, 0.0, 1.0)) == 0);
    CHECK(orientation(Vec3::Zero(), a, b) == 0);
}

}  // TEST_SUITE
