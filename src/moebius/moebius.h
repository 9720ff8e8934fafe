// smap moebius: Moebius transformations z -> (a z + b) / (c z + d), the one home for them.
//
// They are the conformal automorphisms of every domain smap maps onto, in three forms:
//  - the plane and the Poincare disk (complex numbers): the disk's isometries are
//    z -> e^{i theta} (z - z0) / (1 - conj(z0) z), the plane's translations z -> z + t, and the
//    Cayley transform takes the upper half-plane onto the disk;
//  - the unit sphere, as the Riemann sphere by stereographic projection from the north pole
//    (0, 0, 1): p -> (x + i y) / (1 - p_z). Points are handled in homogeneous coordinates
//    [z1 : z2] so that the pole and infinity need no special case.
// Matrices are kept with determinant 1 (ad - bc = 1), so that two matrices of one map differ
// at most by a sign (distance() accounts for it) and long chains of compositions (deck
// transformations, moves between copies of a fundamental domain) do not drift.
#pragma once

#include "core/complex_arithmetic.h"
#include "mesh/mesh.h"

#include <Eigen/Core>

#include <complex>

namespace smap {

using Complex = std::complex<double>;
using Homogeneous = Eigen::Vector2cd;  // [z1 : z2], the point z1 / z2 of the Riemann sphere

// Homogeneous coordinates of a unit vector's stereographic image, of unit norm: of the two
// equal ratios (x + iy) / (1 - z) and (1 + z) / (x - iy), the one away from 0 / 0.
Homogeneous to_homogeneous(const Vec3& p);
// The unit vector of [z1 : z2] (any non-zero scale).
Vec3 from_homogeneous(const Homogeneous& h);
// Stereographic projection from the north pole and its inverse.
Complex stereographic(const Vec3& p);
Vec3 inverse_stereographic(Complex z);

struct Moebius {
    Complex a = 1.0, b = 0.0, c = 0.0, d = 1.0;

    static Moebius identity() { return {}; }
    static Moebius translation(Complex t) { return Moebius{1.0, t, 0.0, 1.0}; }
    // The disk isometry z -> rotation * (z - z0) / (1 - conj(z0) z), |z0| < 1, |rotation| = 1.
    static Moebius disk_recentre(Complex z0, Complex rotation = 1.0);
    // The Cayley transform z -> (z - i) / (z + i), upper half-plane onto the unit disk.
    static Moebius cayley();
    // The normalized matrix of (a z + b) / (c z + d); SMAP_ERROR_NUMERICAL if ad - bc is 0 or
    // not finite.
    static Moebius from_coefficients(Complex a, Complex b, Complex c, Complex d);

    Complex operator()(Complex z) const { return plain_quotient(plain_product(a, z) + b, plain_product(c, z) + d); }
    Homogeneous operator()(const Homogeneous& h) const { return Homogeneous(a * h[0] + b * h[1], c * h[0] + d * h[1]); }
    // On the sphere: a unit vector to a unit vector.
    Vec3 operator()(const Vec3& p) const { return from_homogeneous((*this)(to_homogeneous(p))); }

    Moebius operator*(const Moebius& right) const;  // (this o right)(z) = this(right(z)), normalized
    Moebius inverse() const { return Moebius{d, -b, -c, a}; }
    // Largest coefficient difference to `other`, minimized over the sign ambiguity.
    double distance(const Moebius& other) const;
    // How far the map is from an isometry of the Poincare disk: max(|d - conj a|, |c - conj b|).
    double disk_isometry_defect() const;
};

}  // namespace smap
