#include "moebius/moebius.h"

#include "core/error.h"

#include <algorithm>
#include <cmath>

namespace smap {

Homogeneous to_homogeneous(const Vec3& p) {
    const Homogeneous h = p.z() <= 0.0 ? Homogeneous(Complex(p.x(), p.y()), Complex(1.0 - p.z(), 0.0))
                                       : Homogeneous(Complex(1.0 + p.z(), 0.0), Complex(p.x(), -p.y()));
    return h / h.norm();
}

Vec3 from_homogeneous(const Homogeneous& h) {
    const double n1 = std::norm(h[0]), n2 = std::norm(h[1]);
    const Complex w = h[0] * std::conj(h[1]);
    return Vec3(2.0 * w.real(), 2.0 * w.imag(), n1 - n2) / (n1 + n2);
}

Complex stereographic(const Vec3& p) {
    const Homogeneous h = to_homogeneous(p);
    return h[0] / h[1];
}

Vec3 inverse_stereographic(Complex z) { return from_homogeneous(Homogeneous(z, Complex(1.0, 0.0))); }

Moebius Moebius::from_coefficients(Complex a, Complex b, Complex c, Complex d) {
    const Complex det = a * d - b * c;
    if (std::abs(det) == 0.0 || !std::isfinite(std::abs(det)))
        fail(SMAP_ERROR_NUMERICAL, "Moebius transformation with zero or non-finite determinant");
    const Complex s = std::sqrt(det);
    return Moebius{a / s, b / s, c / s, d / s};
}

Moebius Moebius::disk_recentre(Complex z0, Complex rotation) {
    // Determinant rotation (1 - |z0|^2): for the plain recentring (rotation 1) its square root is
    // the real sqrt(1 - |z0|^2), which needs no complex root; other rotations take the general way.
    const double radial = 1.0 - std::norm(z0);
    if (rotation != Complex(1.0, 0.0) || !(radial > 0.0))
        return from_coefficients(rotation, -plain_product(rotation, z0), -std::conj(z0), 1.0);
    const double scale = 1.0 / std::sqrt(radial);
    return Moebius{scale, -scale * z0, -scale * std::conj(z0), scale};
}

Moebius Moebius::cayley() {
    const Complex i(0.0, 1.0);
    return from_coefficients(1.0, -i, 1.0, i);
}

Moebius Moebius::operator*(const Moebius& r) const {
    // The product of two determinant-1 matrices has determinant 1; renormalizing anyway stops
    // rounding from drifting over long chains of compositions. Its determinant is 1 + e with e
    // at rounding level, so 1 / sqrt(1 + e) = 1 - e / 2 + 3 e^2 / 8 exactly to rounding (the next
    // term is below 1e-16 for |e| < 1e-5), without a complex square root and four quotients.
    const Complex pa = plain_product(a, r.a) + plain_product(b, r.c),
                  pb = plain_product(a, r.b) + plain_product(b, r.d);
    const Complex pc = plain_product(c, r.a) + plain_product(d, r.c),
                  pd = plain_product(c, r.b) + plain_product(d, r.d);
    const Complex e = plain_product(pa, pd) - plain_product(pb, pc) - 1.0;
    if (!(std::norm(e) < 1e-10)) return from_coefficients(pa, pb, pc, pd);
    const Complex scale = 1.0 - 0.5 * e + 0.375 * plain_product(e, e);
    return Moebius{plain_product(pa, scale), plain_product(pb, scale), plain_product(pc, scale),
                   plain_product(pd, scale)};
}

double Moebius::distance(const Moebius& o) const {
    const double same = std::max({std::abs(a - o.a), std::abs(b - o.b), std::abs(c - o.c), std::abs(d - o.d)});
    const double flipped = std::max({std::abs(a + o.a), std::abs(b + o.b), std::abs(c + o.c), std::abs(d + o.d)});
    return std::min(same, flipped);
}

double Moebius::disk_isometry_defect() const {
    return std::max(std::abs(d - std::conj(a)), std::abs(c - std::conj(b)));
}

}  // namespace smap
