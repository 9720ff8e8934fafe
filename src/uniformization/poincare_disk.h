// smap uniformization: the two model geometries of uniformized surfaces (dissertation 5.2.4, 5.4).
//
// Flat metrics are laid out in the complex plane, hyperbolic ones in the Poincare disk
// {|z| < 1} with ds = 2 |dz| / (1 - |z|^2) (curvature -1). Both kinds of rigid motion are
// Moebius transformations z -> (a z + b) / (c z + d): translations z -> z + t in the plane, and
// z -> e^{i theta} (z - z0) / (1 - conj(z0) z) in the disk (matrices [[p, q], [conj q, conj p]]).
// Keeping them as normalized 2x2 complex matrices makes composition a matrix product, which is
// how deck transformations and moves between copies of the fundamental domain are chained.
#pragma once

#include <array>
#include <complex>
#include <vector>

namespace smap::uniformization {

using Complex = std::complex<double>;

enum class Geometry { Euclidean = 0, Hyperbolic = 1 };

// A Moebius transformation, stored with determinant 1 (ad - bc = 1) so that two matrices of
// the same map differ at most by a sign; distance() accounts for that sign.
struct Moebius {
    Complex a = 1.0, b = 0.0, c = 0.0, d = 1.0;

    static Moebius identity() { return {}; }
    static Moebius translation(Complex t) { return Moebius{1.0, t, 0.0, 1.0}; }
    // The disk isometry z -> rotation * (z - z0) / (1 - conj(z0) z), |z0| < 1, |rotation| = 1.
    static Moebius disk_recentre(Complex z0, Complex rotation = 1.0);
    // Builds the normalized matrix of (a z + b) / (c z + d); throws if ad - bc is 0.
    static Moebius from_coefficients(Complex a, Complex b, Complex c, Complex d);

    Complex operator()(Complex z) const { return (a * z + b) / (c * z + d); }
    Moebius operator*(const Moebius& right) const;  // (this o right)(z) = this(right(z))
    Moebius inverse() const { return Moebius{d, -b, -c, a}; }
    // Largest coefficient difference to `other`, minimized over the sign ambiguity.
    double distance(const Moebius& other) const;
    // How far the map is from an isometry of the Poincare disk: max(|d - conj a|, |c - conj b|).
    double disk_isometry_defect() const;
};

// Hyperbolic distance between two points of the Poincare disk.
double disk_distance(Complex z, Complex w);
// Distance in the model geometry: |z - w| in the plane, disk_distance in the disk.
double model_distance(Geometry geometry, Complex z, Complex w);
// |z| of the point at hyperbolic distance r from the origin: tanh(r / 2).
double disk_radius_of_distance(double r);

// The rigid motion of the model geometry taking p0 to q0 and the direction towards p1 at p0
// to the direction towards q1 at q0 (p0 != p1, q0 != q1). When d(p0, p1) = d(q0, q1) it maps
// p1 onto q1; otherwise p1 lands on the geodesic through q0 and q1.
Moebius rigid_motion(Geometry geometry, Complex p0, Complex p1, Complex q0, Complex q1);

// Third vertex of a triangle with side lengths |AB| = c, |BC| = a, |CA| = b placed with A, B
// given and C to the left of the directed segment A -> B (counter-clockwise triangle).
// `angle_at_a` is the triangle's angle at A (computed from the same lengths by the caller).
Complex place_third_vertex(Geometry geometry, Complex A, Complex B, double b, double angle_at_a);

// Point with barycentric coordinates w in the triangle p[0..2]: the affine combination in the
// plane; in the disk the combination of the corners' hyperboloid-model vectors, projected back
// onto the hyperboloid. Isometries act linearly on the hyperboloid, so this commutes with every
// rigid motion (the same point in every copy and every chart); the point lies in the geodesic
// triangle and the edges (one zero weight) map onto geodesics.
Complex barycentric_point(Geometry geometry, const std::array<Complex, 3>& p, const std::array<double, 3>& w);

// Centre of mass of points of the Poincare disk with equal weights, taken on the hyperboloid
// (so it commutes with isometries).
Complex disk_centroid(const std::vector<Complex>& points);

}  // namespace smap::uniformization
