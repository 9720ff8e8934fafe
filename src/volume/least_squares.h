// smap volume: a dense least-squares factorization computed once and applied to many
// right-hand sides, for the ill-conditioned coefficient matrices of the method of fundamental
// solutions.
//
// min ||A w - b|| for an m x n matrix A (m >= n for the QR method) and any number of columns
// of b. Columns of A are first scaled to unit norm (the solution is scaled back), which removes
// the part of the ill-conditioning that only comes from sources at different distances.
//
// Methods (measured on 4000 x 3000 MFS matrices, bench_volume):
//  - RegularizedQr (the MFS default): min |A w - b|^2 + lambda^2 |w|^2 by the blocked
//    Householder QR below applied to [A; lambda I], lambda = regularization * sigma_max
//    (power iteration). The rows of lambda I join each panel only from its own columns on, so
//    the cost is about a third more than the QR of A, not twice. The factor is never singular:
//    directions with singular values below lambda are damped instead of amplified, which is
//    what keeps the MFS weights small and the field accurate between collocation points. A
//    truncated SVD or column-pivoted QR would do the same, but Eigen's are unblocked: on R
//    (1500 x 1500) they took 5.6 s and 1.2 s here, which n^3 makes 45 s and 10 s at the
//    3000 sources of a 5k-vertex boundary.
//  - HouseholderQr: blocked Householder QR (compact WY, panels of 96 columns) whose trailing
//    updates run on all cores; backward stable, like the SVD, for the least-squares residual.
//    Its condition number is estimated (Hager-Higham 1-norm estimator on R); when the estimate
//    exceeds 1 / rank_tolerance, the numerical rank is measured by a rank-revealing complete
//    orthogonal decomposition of R. Full rank: solve with R. Rank deficient: SMAP_ERROR_RANK_DEFICIENT
//    naming the rank, or, if allowed, the minimum-norm solution on that rank.
//  - CompleteOrthogonal: Eigen's column-pivoted COD of A itself (rank revealing, unblocked, so
//    several times slower).
//  - TruncatedSvd: Eigen's BDCSVD, singular values below rank_tolerance * sigma_max dropped (the
//    dissertation's method; exact condition number; the slowest by far).
// Normal equations (A^T A + alpha I with Cholesky) were measured too and rejected: they square
// the condition number, and on sphere-like 4000 x 3000 systems (cond ~ 1e9) the Cholesky
// factor is meaningless unless alpha is so large that the fit loses several digits.
//
// Reuse: solve() costs one application of Q^T (memory bound, one pass over the stored
// reflectors) and one triangular solve, their rows split over the threads for a few right-hand
// sides; nothing is refactored.
#pragma once

#include "core/progress.h"

#include <Eigen/Dense>

#include <memory>
#include <string>
#include <vector>

namespace smap::volume {

enum class LeastSquaresMethod { HouseholderQr = 0, CompleteOrthogonal = 1, TruncatedSvd = 2, RegularizedQr = 3 };

// Tikhonov parameter of RegularizedQr relative to the largest singular value of the scaled
// matrix. Measured on the closed meshes of ../shared/meshes (MFS, offset 0.1, sRatio 0.6,
// cRatio 0.8): the interior error of an affine map falls with the parameter down to about
// 1e-8 (a smoother fit) and rises again below it (weights that cancel), by a factor of 10 at
// 1e-10; 1e-8 damps singular values a hundred million times below the largest.
constexpr double kDefaultRegularization = 1e-8;

const char* method_name(LeastSquaresMethod method);
// The method of a name: method_name's, or its short form (regularized, qr, cod, svd). Refuses
// others with SMAP_ERROR_INVALID_ARGUMENT naming `what` and the known names.
LeastSquaresMethod method_named(const std::string& name, const std::string& what = "least-squares method");

struct LeastSquaresOptions {
    LeastSquaresMethod method = LeastSquaresMethod::HouseholderQr;
    // Singular values (or pivots) below rank_tolerance * the largest count as zero;
    // 0 selects max(m, n) * machine epsilon, the usual numerical-rank threshold.
    double rank_tolerance = 0.0;
    bool allow_rank_deficient = false;
    // RegularizedQr: lambda = regularization * sigma_max (in (0, 1)).
    double regularization = kDefaultRegularization;
    int threads = 0;  // 0: all hardware threads (1 in wasm without threads)
};

struct LeastSquaresInfo {
    LeastSquaresMethod method = LeastSquaresMethod::HouseholderQr;
    int rows = 0, cols = 0;
    int rank = 0;                       // numerical rank used by solve()
    double condition_number = 0.0;      // 2-norm (SVD) or 1-norm estimate (QR, COD) of scaled A
    bool condition_is_estimate = true;
    double rank_tolerance = 0.0;        // the threshold actually used
    // sum_i s_i^2 / (s_i^2 + lambda^2) for RegularizedQr (the directions the solution keeps,
    // an estimate when cols > 256), the rank otherwise.
    double effective_rank = 0.0;
    double regularization = 0.0;          // RegularizedQr: lambda / sigma_max
    double largest_singular_value = 0.0;  // RegularizedQr: sigma_max of the scaled matrix
    double seconds = 0.0;               // factorization wall time
};

class LeastSquares {
public:
    // Factorizes a (consumed). Reports progress; cancellation throws SMAP_ERROR_CANCELLED.
    LeastSquares(Eigen::MatrixXd a, const LeastSquaresOptions& options, const Progress& progress = {});
    ~LeastSquares();
    LeastSquares(LeastSquares&&) noexcept;
    LeastSquares& operator=(LeastSquares&&) noexcept;

    // Least-squares (minimum-norm if rank deficient and allowed) solution for each column of b
    // (b has `rows` rows); threads as in the options, or the given count if > 0.
    Eigen::MatrixXd solve(const Eigen::MatrixXd& b, int threads = 0) const;

    const LeastSquaresInfo& info() const { return info_; }

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    LeastSquaresInfo info_;
};

}  // namespace smap::volume
