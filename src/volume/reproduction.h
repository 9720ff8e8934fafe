// smap volume: known-answer checks of a factorized MFS domain.
//
// A map whose components are harmonic everywhere is its own harmonic extension, so its
// boundary values must come back at interior points: the affine map A x + t exactly, and a
// harmonic polynomial map x + e P(x) (P's components are harmonic polynomials of degree 2 and
// 3). The check gives both maps at the collocation points, solves them with the domain's one
// factorization and measures, at the cell centres of a grid inside the solid,
//  - the affine error relative to the model size (bounding-box diagonal),
//  - the polynomial map's error relative to its largest displacement there.
// Both errors of a harmonic field are largest on the boundary (maximum principle), so the
// interior figures are bounded by the boundary ones; the check reports both.
#pragma once

#include "volume/mfs_domain.h"

namespace smap::volume {

// What smap promises with default settings on closed real meshes, in the units above.
constexpr double kAffineReproductionTolerance = 1e-5;
constexpr double kPolynomialReproductionTolerance = 1e-3;

struct ReproductionError {
    double interior_max = 0.0;    // max |F(p) - f(p)| / scale over interior points
    double interior_rms = 0.0;
    double held_out_max = 0.0;    // at the held-out boundary points, / scale
    double collocation_max = 0.0; // at the collocation points, / scale
    double scale = 0.0;           // model size (affine) or largest displacement (polynomial)
};

struct ReproductionCheck {
    int interior_points = 0;
    ReproductionError affine, harmonic_polynomial;

    bool passed() const {
        return affine.interior_max <= kAffineReproductionTolerance &&
               harmonic_polynomial.interior_max <= kPolynomialReproductionTolerance;
    }
};

// The affine map and the harmonic polynomial map the check uses, at a point of the domain.
Vec3 check_affine_map(const Solid& solid, const Vec3& p);
Vec3 check_polynomial_map(const Solid& solid, const Vec3& p);

// grid_resolution: cells along the longest side of the solid's box (interior points).
ReproductionCheck reproduction_check(const MfsDomain& domain, int grid_resolution = 24);

}  // namespace smap::volume
