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
    return from_coefficients(rotation, -rotation * z0, -std::conj(z0), 1.0);
}

Moebius Moebius::cayley() {
    const Complex i(0.0, 1.0);
    return from_coefficients(1.0, -i, 1.0, i);
}

Moebius Moebius::operator*(const Moebius& r) const {
    // The product of two determinant-1 matrices has determinant 1; renormalizing anyway stops
    // rounding from drifting over long chains of compositions.
    return from_coefficients(a * r.a + b * r.c, a * r.b + b * r.d, c * r.a + d * r.c, c * r.b + d * r.d);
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
