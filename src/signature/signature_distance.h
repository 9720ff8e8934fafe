// smap signature: distance between two curve signatures modulo the Moebius equivalence of the
// dissertation's equation (3).
//
// Two signatures Psi1, Psi2 (sampled at the same N angles theta_k, curve_signature.h) are
// equivalent when Psi2 = tau o Psi1 for a disk automorphism tau(z) = e^{i t} (z - a) / (1 - conj(a) z),
// |a| < 1: the free side's conformal map is unique only up to such tau. The distance is
//
//     d(Psi1, Psi2) = min over tau of sqrt( (1 / N) sum_k |tau(e^{i Psi1(theta_k)}) - e^{i Psi2(theta_k)}|^2 ),
//
// the root-mean-square chordal distance on the unit circle between the two maps' values, which
// for small differences is the RMS angle between them in radians (at most 2). It measures how
// far the two curves are from being conformally equivalent with the + sides' normalizations
// (marker and direction) corresponding; 0 exactly when Psi2 is a Moebius image of Psi1 (at the
// sample points). With `fit_rotation` the + side's rotation is freed too (the minimum is also
// over s in Psi1(theta + s)), for curves whose direction vertices do not correspond; the marker
// positions still must. It is not symmetric in general (tau acts on Psi1's values); `symmetric`
// returns the mean of both orders.
//
// Discretization: the samples interpolate the piecewise-linear maps, so the distance between
// signatures of one curve on two triangulations is the maps' boundary error, measured in
// tests/signature (it falls under refinement).
//
// Minimization: Levenberg-Marquardt over (Re a, Im a, t[, s]) on the 2N real residuals, from
// the algebraic Moebius fit of the sample pairs (surfacemap/moebius.h, projected onto the disk
// automorphisms) and from `starts` rotations with a = 0; the best result wins. Each run stops
// when a step changes the cost by less than `tolerance` relative (default 1e-12) or after
// max_iterations; `converged` says whether the winning run met the tolerance.
#pragma once

#include "moebius/moebius.h"

#include <vector>

namespace smap::signature {

struct SignatureDistanceOptions {
    int starts = 8;
    int max_iterations = 100;
    double tolerance = 1e-12;
    bool fit_rotation = false;  // also minimize over a rotation of Psi1's domain
    bool symmetric = false;     // mean of d(Psi1, Psi2) and d(Psi2, Psi1)
};

struct SignatureDistance {
    double distance = 0.0;
    Complex a = 0.0;            // tau's centre
    double rotation = 0.0;      // tau's angle t
    double domain_shift = 0.0;  // s (0 unless fit_rotation)
    Moebius tau;                // the disk automorphism, as a matrix
    int iterations = 0;         // of the winning run
    bool converged = true;
};

// SMAP_ERROR_SIZE_MISMATCH when the sample counts differ; SMAP_ERROR_INVALID_ARGUMENT for
// samples that are not a signature (check_signature_samples) or bad options.
SignatureDistance signature_distance(const std::vector<double>& psi1, const std::vector<double>& psi2,
                                     const SignatureDistanceOptions& options = {});

}  // namespace smap::signature
