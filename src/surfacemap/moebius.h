// smap surfacemap: Moebius transformations of the unit sphere and their fit to point pairs.
//
// The sphere is the Riemann sphere through stereographic projection from the north pole
// (0, 0, 1): p -> z = (x + i y) / (1 - p_z). A Moebius transformation z -> (a z + b) / (c z + d)
// (ad - bc = 1) is a conformal, orientation-preserving bijection of the sphere; they form the
// six-dimensional group that relates any two conformal sphere maps of one surface, which is why
// aligning two surfaces' sphere maps means choosing one of them. Points are handled in
// homogeneous coordinates [z1 : z2] so the pole and infinity need no special case.
#pragma once

#include "mesh/mesh.h"

#include <complex>
#include <vector>

namespace smap::surfacemap {

using Complex = std::complex<double>;

struct Moebius {
    Complex a{1.0}, b{0.0}, c{0.0}, d{1.0};

    Vec3 apply(const Vec3& p) const;  // p a unit vector; the result is one too
    Moebius inverse() const;
    // this after first: (this * first)(p) = this(first(p))
    Moebius operator*(const Moebius& first) const;
};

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
