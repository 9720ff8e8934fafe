// smap surfacemap: the Moebius transformation of the sphere that best takes one set of points
// onto another.
//
// Moebius transformations (moebius/moebius.h) are the six-dimensional group that relates any
// two conformal sphere maps of one surface, which is why aligning two surfaces' sphere maps
// means choosing one of them; landmark pairs choose it by this fit.
#pragma once

#include "mesh/mesh.h"
#include "moebius/moebius.h"

#include <vector>

namespace smap::surfacemap {

using smap::Complex;
using smap::Moebius;

struct MoebiusFit {
    Moebius transform;
    double rms_residual = 0.0;  // chordal distance |M(source_i) - target_i|, root mean square
    double max_residual = 0.0;
    int iterations = 0;         // of the Levenberg-Marquardt refinement (0 for three pairs)
};

// Fits M with M(source[i]) close to target[i] (unit vectors) in the least-squares sense:
// first the algebraic solution (the smallest right singular vector of the linear system
// (a p1 + b p2) q2 - (c p1 + d p2) q1 = 0, one row per pair), then, for more than three pairs,
// Levenberg-Marquardt on the sum of squared chordal distances. Three pairs of distinct points
// determine M exactly. Throws SMAP_ERROR_INVALID_ARGUMENT for fewer than three pairs and
// SMAP_ERROR_BAD_GEOMETRY (naming the pair) when two source or two target points coincide.
MoebiusFit fit_moebius(const std::vector<Vec3>& source, const std::vector<Vec3>& target);

}  // namespace smap::surfacemap
