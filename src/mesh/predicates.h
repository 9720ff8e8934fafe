// smap mesh: orientation predicates with exact signs.
//
// Conformal maps of real shapes squeeze protrusions exponentially: on the sphere map of an arm the
// hand's triangles have edges of 1e-7 and areas of 1e-15, where the textbook triple product a . (b
// x c) of unit vectors is all rounding (its terms are of order 1) and its sign is noise. Everything
// that decides a flip or a containment goes through these instead:
//
//  - triple_product(a, b, c) = det[a, b, c], evaluated as a . ((b - a) x (c - a)): the same
//    determinant (columns b and c minus column a), but from the short edge vectors, so its relative
//    error is a few ulps times the triangle's aspect, not times 1 / area.
//  - orientation(a, b, c) = sign of det[a, b, c], exact for any doubles (barring underflow of
//    products below 1e-300): the value above when it is farther from zero than its rounding bound,
//    else the determinant summed exactly in floating-point expansions (Shewchuk 1997). For points
//    on the unit sphere it is +1 when the spherical triangle (a, b, c) is counter-clockwise seen
//    from outside, and for a query d, orientation(d, b, c) >= 0, orientation(a, d, c) >= 0 and
//    orientation(a, b, d) >= 0 is exact containment of d in the cone over the triangle (on an edge
//    or a vertex counts as inside).
#pragma once

#include "mesh/mesh.h"

namespace smap {

double triple_product(const Vec3& a, const Vec3& b, const Vec3& c);

// -1, 0 or +1: the exact sign of det[a, b, c]; 0 as well when a coordinate is not finite. *value
// (optional) receives triple_product(a, b, c), whose sign may differ from the exact one only when
// both are within rounding of zero.
int orientation(const Vec3& a, const Vec3& b, const Vec3& c, double* value = nullptr);

}  // namespace smap
