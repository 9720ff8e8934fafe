// smap uniformization: the two model geometries of uniformized surfaces (dissertation 5.2.4, 5.4).
//
// Flat metrics are laid out in the complex plane, hyperbolic ones in the Poincare disk
// {|z| < 1} with ds = 2 |dz| / (1 - |z|^2) (curvature -1). Both kinds of rigid motion are
// Moebius transformations (moebius/moebius.h): translations z -> z + t in the plane, and
// z -> e^{i theta} (z - z0) / (1 - conj(z0) z) in the disk (matrices [[p, q], [conj q, conj p]]);
// composition is a matrix product, which is how deck transformations and moves between copies
// of the fundamental domain are chained.
#pragma once

#include "moebius/moebius.h"

#include <array>
#include <complex>
#include <vector>

namespace smap::uniformization {

using smap::Complex;

enum class Geometry { Euclidean = 0, Hyperbolic = 1 };

// The rigid motions are the shared Moebius transformations (moebius/moebius.h).
using smap::Moebius;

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

// Angles of the geodesic triangle (a, b, c) of the Poincare disk at its three corners, positive
// when it is counter-clockwise and negative when clockwise (each computed at the origin after
// moving its corner there, where the two sides are straight rays). The signed area is
// sign * (pi - |sum of the angles|) (Gauss-Bonnet for curvature -1).
std::array<double, 3> disk_triangle_angles(Complex a, Complex b, Complex c);
double disk_triangle_signed_area(Complex a, Complex b, Complex c);
// The inverse of barycentric_point: the weights (summing to 1) of z in the triangle p, all >= 0
// exactly when z lies in the (geodesic) triangle. In the disk they are the weights of the
// corners' hyperboloid-model vectors whose combination points at z's; like barycentric_point
// they are the same in every copy and chart. A point outside the model, or a degenerate
// triangle, gives NaN weights.
std::array<double, 3> barycentric_coordinates(Geometry geometry, const std::array<Complex, 3>& p, Complex z);
// Centre of mass of points of the Poincare disk with equal weights, taken on the hyperboloid
// (so it commutes with isometries).
Complex disk_centroid(const std::vector<Complex>& points);

}  // namespace smap::uniformization
