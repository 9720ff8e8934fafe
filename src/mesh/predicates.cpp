#include "mesh/predicates.h"

#include <cmath>
#include <limits>

namespace smap {

namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon() / 2.0;  // unit roundoff

// a + b = s + e exactly (Knuth's two-sum; no branch on the magnitudes).
inline void two_sum(double a, double b, double& s, double& e) {
    s = a + b;
    const double bv = s - a;
    const double av = s - bv;
    e = (a - av) + (b - bv);
}

// a * b = p + e exactly. With a hardware fused multiply-add, by it; else by Dekker's splitting
// (Veltkamp's split into 26-bit halves), which needs no library call: WebAssembly has no fma
// instruction, and the libm fallback that Emscripten links recursed without end. Without
// hardware fma the compiler cannot contract the splitting's products either.
inline void two_product(double a, double b, double& p, double& e) {
    p = a * b;
#if defined(__FMA__) || defined(FP_FAST_FMA)
    e = std::fma(a, b, -p);
#else
    constexpr double kSplitter = 134217729.0;  // 2^27 + 1
    const double ca = kSplitter * a, a_high = ca - (ca - a), a_low = a - a_high;
    const double cb = kSplitter * b, b_high = cb - (cb - b), b_low = b - b_high;
    e = ((a_high * b_high - p) + a_high * b_low + a_low * b_high) + a_low * b_low;
#endif
}

// A sum of non-overlapping doubles in increasing magnitude (Shewchuk's expansions); the sign of the
// sum is the sign of the largest non-zero component.
class Expansion {
public:
    // Adds b exactly (Shewchuk's GROW-EXPANSION with zero elimination).
    void add(double b) {
        double q = b;
        int kept = 0;
        for (int i = 0; i < size_; ++i) {
            double s, e;
            two_sum(q, terms_[i], s, e);
            if (e != 0.0) terms_[kept++] = e;
            q = s;
        }
        terms_[kept++] = q;
        size_ = kept;
    }
    // x * y * z exactly, as four doubles.
    void add_product(double x, double y, double z) {
        double p, e;
        two_product(x, y, p, e);
        double p1, e1, p2, e2;
        two_product(p, z, p1, e1);
        two_product(e, z, p2, e2);
        add(e2);
        add(e1);
        add(p2);
        add(p1);
    }
    int sign() const {
        for (int i = size_ - 1; i >= 0; --i)
            if (terms_[i] != 0.0) return terms_[i] > 0.0 ? 1 : -1;
        return 0;
    }

private:
    // 24 products of four terms each, and one more for the running sum.
    double terms_[100];
    int size_ = 0;
};

int exact_orientation(const Vec3& a, const Vec3& b, const Vec3& c) {
    if (!a.allFinite() || !b.allFinite() || !c.allFinite()) return 0;
    Expansion sum;
    sum.add_product(a[0], b[1], c[2]);
    sum.add_product(-a[0], b[2], c[1]);
    sum.add_product(a[1], b[2], c[0]);
    sum.add_product(-a[1], b[0], c[2]);
    sum.add_product(a[2], b[0], c[1]);
    sum.add_product(-a[2], b[1], c[0]);
    return sum.sign();
}

// det[a, a + u, a + v] = a . (u x v).
inline double edge_form(const Vec3& a, const Vec3& u, const Vec3& v) {
    return a[0] * (u[1] * v[2] - u[2] * v[1]) + a[1] * (u[2] * v[0] - u[0] * v[2]) + a[2] * (u[0] * v[1] - u[1] * v[0]);
}

}  // namespace

double triple_product(const Vec3& a, const Vec3& b, const Vec3& c) { return edge_form(a, b - a, c - a); }

int orientation(const Vec3& a, const Vec3& b, const Vec3& c, double* value_out) {
    const Vec3 u = b - a, v = c - a;
    const double value = edge_form(a, u, v);
    if (value_out) *value_out = value;
    // Rounding bound of the value: every term a_k u_i v_j passes through at most seven roundings
    // (the two differences, the product, the cross product's difference, the scaling by a_k and two
    // sums), so the error is below 7 ulps of the permanent; 10 leaves room for the second order.
    // Points that are not finite fall through to the exact sum, which reports 0.
    const double permanent = std::abs(a[0]) * (std::abs(u[1] * v[2]) + std::abs(u[2] * v[1])) +
                             std::abs(a[1]) * (std::abs(u[2] * v[0]) + std::abs(u[0] * v[2])) +
                             std::abs(a[2]) * (std::abs(u[0] * v[1]) + std::abs(u[1] * v[0]));
    const double bound = 10.0 * kEpsilon * permanent;
    if (value > bound) return 1;
    if (value < -bound) return -1;
    return exact_orientation(a, b, c);
}

}  // namespace smap
