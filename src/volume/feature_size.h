// smap volume: the local feature size of a solid's boundary, as the inner medial radius.
//
// The inner medial radius of a boundary vertex v is the radius of the largest ball inside the
// solid that touches the boundary at v: half the thickness of a thin part (a leg, an ear, a
// handle's tube), the curvature radius at a convex tip. We estimate it as the largest distance
// to the boundary along v's inward normal ray, h(v) = max_t d(v - t n). Balls tangent at v
// (shrinking balls, Ma, Bae and Choi 2012) give the same radius for exact normals, but a
// normal tilted by an angle a lets no tangent ball inside a sphere at all, and the discrete
// ball shrinks by far more than a (8% on an icosphere of 642 vertices); along the ray the
// error is a's first order, the ray's miss of the medial axis.
//
// The distance along the ray is 1-Lipschitz: it grows like t up to the medial axis and falls
// behind it. We march with steps of a quarter of the distance (no faster than half an edge),
// then find the maximum in the bracket of the first one by Piyavskii's method for 1-Lipschitz
// functions, to a thousandth of an edge (at most 40 more distance queries; usually one to three,
// the distance being a kink at the medial axis).
#pragma once

#include "volume/solid.h"

#include <vector>

namespace smap::volume {

// Inner medial radius of every boundary vertex, at most cap. `normals` are the boundary's unit
// outward vertex normals (a vertex without one gets cap); edge_length is the boundary's typical
// (mean) edge length.
std::vector<double> inner_medial_radii(const Solid& solid, const std::vector<Vec3>& normals, double cap,
                                       double edge_length, int threads);

}  // namespace smap::volume
