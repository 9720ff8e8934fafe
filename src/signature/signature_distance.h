// smap signature: distances between two curve signatures modulo the Moebius equivalence of the
// dissertation's equation (3): the L2 distance (default) and a Weil-Petersson-type distance.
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
// the linearized fit of the sample pairs (w (1 - conj(a) z) = e^{it} (z - a), linear least
// squares) and from `starts` rotations with a = 0; the best result wins. Each run stops when a
// step changes the cost, or the Gauss-Newton model predicts it would change it, by less than
// `tolerance` relative (default 1e-12), or after max_iterations; `converged` says whether the
// winning run met the tolerance.
//
// The Weil-Petersson-type distance (metric = WeilPetersson; Sharon and Mumford 2006, section 3):
// signatures are points of PSL(2, R) \ Diff(S^1) (here the Moebius group acts on the values,
// Psi ~ tau o Psi), and Sharon and Mumford's metric there is right-invariant, so the distance of
// [Psi1] and [Psi2] is that of [id] and [phi], phi = Psi2 o Psi1^{-1}. (With the Moebius group on
// the domain, as in their paper, phi = Psi1^{-1} o Psi2 instead; the value action is the one this
// library's signatures have.) To first order at the identity phi = id + v, v(theta) =
// phi(theta) - theta periodic, and the metric is the Weil-Petersson norm of that tangent vector:
//
//     d_WP(Psi1, Psi2) = sqrt( sum_{n >= 2} (n^3 - n) |v_n|^2 ),   v_n = (1 / 2 pi) int v e^{-i n theta},
//
// (v real: the negative frequencies are counted once, by their positive twins), which kills the
// Moebius modes n = 0, +-1 (the Lie algebra of the disk automorphisms) exactly. For
// v = eps sin(k theta), d_WP = eps sqrt((k^3 - k) / 4). It is an H^{3/2} seminorm: it weighs a
// wiggle of frequency n by n^{3/2}, where the L2 distance weighs all alike, so it tells smooth
// differences from fine ones.
// Computed as: the L2 fit above first (tau, and s with fit_rotation), so that
// phi = tau^{-1} o Psi2 o (Psi1 o R_s)^{-1} is near the identity (this only removes the Moebius
// part, which the norm kills anyway, from the linearization: a Moebius image of Psi1 is at
// distance 0 to the fit's tolerance, not to second order); v known exactly at the nodes
// Psi1(theta_j), where the samples give phi's graph (phi(Psi1(theta_j)) = tau^{-1}(Psi2(theta_j))),
// and interpolated linearly onto the N angles theta_k; v's coefficients by the FFT
// (core/fourier.h); the sum up to n < N / 2.
// What it is not, and its errors:
//  - First order: it is the norm of the tangent vector phi - id, not the geodesic distance of
//    the right-invariant metric; for a pair at distance d the two differ by O(d^2) (relative
//    O(d)), and d(Psi1, Psi2) and d(Psi2, Psi1) differ by as much (v and phi^{-1} - id agree to
//    first order). Use it for close signatures, as matching does.
//  - Interpolation: v is exact at the nodes and linear between them, an error of
//    O(dx^2 |v''|) (dx the node spacing, 2 pi / N times Psi1's density) that the n^3 weight
//    amplifies: on analytic signatures at N = 512 (tests/signature) the WP distance of a wiggle
//    eps sin(k theta) is within 3e-4 relative of its exact value for k = 2 to 8.
//  - Spectral truncation: frequencies n >= N / 2 are not summed and alias onto lower ones; for a
//    smooth v that costs sum_{n >= N/2} n^3 |v_n|^2. Signatures of mesh curves are only
//    piecewise smooth (their density jumps at the curve's vertices, |v_n| ~ 1 / n^2 up to the
//    mesh scale), so their WP distance grows like sqrt(log N) with the sample count instead of
//    converging: compare WP distances at one N.
#pragma once

#include "moebius/moebius.h"

#include <vector>

namespace smap::signature {

// The distance measured: the RMS chordal distance modulo Moebius (the default), or the
// Weil-Petersson-type distance above.
enum class SignatureMetric { MoebiusL2, WeilPetersson };

struct SignatureDistanceOptions {
    SignatureMetric metric = SignatureMetric::MoebiusL2;
    int starts = 8;
    int max_iterations = 100;
    double tolerance = 1e-12;
    bool fit_rotation = false;  // also minimize over a rotation of Psi1's domain
    bool symmetric = false;     // mean of d(Psi1, Psi2) and d(Psi2, Psi1)
};

struct SignatureDistance {
    double distance = 0.0;      // in the metric asked for
    double l2_distance = 0.0;   // the RMS chordal distance modulo Moebius (the fit's), whichever metric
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

// The Weil-Petersson norm sqrt(sum_{n >= 2} (n^3 - n) |v_n|^2) of the periodic samples v_k =
// v(2 pi k / N) (the sum up to n < N / 2), the part of d_WP after phi is sampled.
double weil_petersson_norm(const std::vector<double>& v);

}  // namespace smap::signature
