#include "volume/least_squares.h"

#include "core/eigen_tuning.h"
#include "core/error.h"
#include "core/timing.h"
#include "volume/messages.h"
#include "core/parallel.h"

#include <Eigen/SVD>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

namespace smap::volume {

namespace {

struct NamedMethod {
    LeastSquaresMethod method;
    const char* name;
    const char* short_name;
};
constexpr NamedMethod kMethods[] = {{LeastSquaresMethod::RegularizedQr, "regularized-qr", "regularized"},
                                    {LeastSquaresMethod::HouseholderQr, "householder-qr", "qr"},
                                    {LeastSquaresMethod::CompleteOrthogonal, "complete-orthogonal", "cod"},
                                    {LeastSquaresMethod::TruncatedSvd, "truncated-svd", "svd"}};

}  // namespace

const char* method_name(LeastSquaresMethod method) {
    for (const NamedMethod& m : kMethods)
        if (m.method == method) return m.name;
    return "unknown";
}

LeastSquaresMethod method_named(const std::string& name, const std::string& what) {
    std::string known;
    for (const NamedMethod& m : kMethods) {
        if (name == m.name || name == m.short_name) return m.method;
        known += std::string(known.empty() ? "" : ", ") + m.short_name + " (" + m.name + ")";
    }
    fail(SMAP_ERROR_INVALID_ARGUMENT, "unknown " + what + " '" + name + "': " + known);
}

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// Wider panels mean fewer passes of the trailing update over the matrix, each with more flops
// per element loaded. On 4000 x 3000 MFS matrices 96 was the best of 32, 64, 96 and 128: as
// fast as 32 natively (2.3 to 2.7 s on two threads) and 1.2 times faster in wasm (8.4 -> 6.8 s),
// whose products are scalar and depend more on memory traffic.
constexpr int kPanel = 96;

// Hager-Higham estimate of ||R^-1||_1 for an upper-triangular R (a lower bound, usually within
// a factor of 3), from a few triangular solves with R and R^T.
double inverse_one_norm_estimate(const Eigen::Ref<const MatrixXd>& r) {
    const Eigen::Index n = r.cols();
    if (n == 0) return 0.0;
    const auto upper = r.triangularView<Eigen::Upper>();
    VectorXd x = VectorXd::Constant(n, 1.0 / double(n));
    double estimate = 0.0;
    for (int iteration = 0; iteration < 5; ++iteration) {
        const VectorXd y = upper.solve(x);
        const double norm = y.lpNorm<1>();
        if (!std::isfinite(norm)) return std::numeric_limits<double>::infinity();
        if (iteration > 0 && norm <= estimate) break;
        estimate = norm;
        const VectorXd sign = y.unaryExpr([](double v) { return v < 0.0 ? -1.0 : 1.0; });
        const VectorXd z = upper.transpose().solve(sign);
        Eigen::Index j = 0;
        const double zmax = z.cwiseAbs().maxCoeff(&j);
        if (!std::isfinite(zmax)) return std::numeric_limits<double>::infinity();
        if (iteration > 0 && zmax <= z.dot(x)) break;
        x.setZero();
        x(j) = 1.0;
    }
    // Higham's extra probe with alternating, growing entries catches cases the iteration misses.
    VectorXd alternating(n);
    for (Eigen::Index i = 0; i < n; ++i)
        alternating(i) = (i % 2 == 0 ? 1.0 : -1.0) * (1.0 + double(i) / double(std::max<Eigen::Index>(1, n - 1)));
    const double extra = 2.0 * upper.solve(alternating).lpNorm<1>() / (3.0 * double(n));
    if (!std::isfinite(extra)) return std::numeric_limits<double>::infinity();
    return std::max(estimate, extra);
}

double one_norm(const Eigen::Ref<const MatrixXd>& a) { return a.cwiseAbs().colwise().sum().maxCoeff(); }

// Largest singular value by power iteration on A^T A from a fixed start: 20 steps give it to a
// few parts in a thousand on MFS matrices, whose top singular values are well separated (the
// smooth kernel makes the first singular vector dominant); the regularization parameter only
// needs its order of magnitude.
double largest_singular_value(const MatrixXd& a) {
    VectorXd x = VectorXd::Constant(a.cols(), 1.0 / std::sqrt(double(a.cols())));
    double sigma = 0.0;
    for (int iteration = 0; iteration < 20; ++iteration) {
        const VectorXd y = a.transpose() * (a * x);
        const double norm = y.norm();
        if (!(norm > 0.0)) return 0.0;
        sigma = std::sqrt(norm);
        x = y / norm;
    }
    return sigma;
}

// Effective rank of a Tikhonov solution, sum_i s_i^2 / (s_i^2 + lambda^2) over the singular
// values of A = n - lambda^2 trace((R^T R)^-1) with R the factor of [A; lambda I]. The trace is
// exact for small n (the columns of R^-T) and otherwise Hutchinson's estimate with 32 fixed
// Rademacher probes (E |R^-T z|^2 = trace), within a few percent of n - rank on MFS matrices.
double tikhonov_effective_rank(const MatrixXd& r, double lambda) {
    const Eigen::Index n = r.cols();
    const auto lower = r.triangularView<Eigen::Upper>().transpose();
    double trace = 0.0;
    if (n <= 256) {
        MatrixXd y = MatrixXd::Identity(n, n);
        lower.solveInPlace(y);
        trace = y.squaredNorm();
    } else {
        constexpr int kProbes = 32;
        uint64_t state = 0x9e3779b97f4a7c15ull;
        MatrixXd z(n, kProbes);
        for (Eigen::Index j = 0; j < z.cols(); ++j)
            for (Eigen::Index i = 0; i < n; ++i) {
                state = state * 6364136223846793005ull + 1442695040888963407ull;
                z(i, j) = (state >> 63) != 0 ? 1.0 : -1.0;
            }
        lower.solveInPlace(z);
        trace = z.squaredNorm() / kProbes;
    }
    return std::clamp(double(n) - lambda * lambda * trace, 0.0, double(n));
}

}  // namespace

struct LeastSquares::Impl {
    LeastSquaresMethod method = LeastSquaresMethod::HouseholderQr;
    int rows = 0, cols = 0;
    int factored_rows = 0;  // rows + cols for RegularizedQr (the rows of lambda I), else rows
    VectorXd scale;  // column scaling: w = scale .* y
    int threads = 1;

    // Householder QR: one panel of reflectors in compact WY form, I - V T V^T.
    struct Panel {
        int start = 0;
        MatrixXd v;  // (rows - start) x width, unit lower trapezoidal
        MatrixXd t;  // width x width, upper triangular
    };
    std::vector<Panel> panels;
    MatrixXd r;  // cols x cols upper triangular

    // c <- R^-1 c (many columns).
    void solve_r(Eigen::Ref<MatrixXd> c) const { r.triangularView<Eigen::Upper>().solveInPlace(c); }
    std::optional<Eigen::CompleteOrthogonalDecomposition<MatrixXd>> r_cod;  // rank-deficient R

    std::optional<Eigen::CompleteOrthogonalDecomposition<MatrixXd>> cod;  // CompleteOrthogonal

    MatrixXd svd_u, svd_v;  // TruncatedSvd, kept columns only
    VectorXd svd_inverse_sigma;

    // c <- Q^T c, panel by panel (many columns: matrix products).
    void apply_qt(MatrixXd& c) const {
        MatrixXd w;
        for (const Panel& p : panels) {
            auto block = c.middleRows(p.start, p.v.rows());
            w.noalias() = p.v.transpose() * block;
            w = p.t.triangularView<Eigen::Upper>().transpose() * w;
            block.noalias() -= p.v * w;
        }
    }

    // c <- Q^T c, then R^-1 c unless R is rank deficient, for a few columns (a map's three
    // coordinates). Matrix-vector products: a matrix product would pack each panel (a full extra
    // pass over it) to use it three times. Both passes are memory bound, one read of the stored
    // reflectors and of R, and two threads still read about twice as fast as one (a 96 MB
    // transposed product measured 1.95 to 2.15 times faster on two cores), so the rows of every
    // panel, and of every block of R above the diagonal, are split over a team that meets twice
    // per panel: once to add up the partial V^T c, once before the next panel's rows are read.
    // R^-1 goes by blocks of rows from the bottom, the updates above each block done as
    // matrix-vector products (1.7 times faster than Eigen's triangular solve for three columns).
    void apply_qt_solve_r_narrow(MatrixXd& c, int threads) const {
        const Eigen::Index k = c.cols();
        const int members = std::max(1, std::min(threads, 8));
        std::vector<MatrixXd> partial(size_t(members), MatrixXd(kPanel, k));
        const bool with_r = !r_cod;
        parallel_team(members, [&](int member, int size, TeamBarrier& barrier) {
            auto share = [&](Eigen::Index rows) {
                return std::make_pair(rows * member / size, rows * (member + 1) / size);
            };
            MatrixXd w(kPanel, k);
            for (const Panel& p : panels) {
                const Eigen::Index width = p.v.cols();
                const auto [b, e] = share(p.v.rows());
                const auto v_rows = p.v.middleRows(b, e - b);
                auto block = c.middleRows(p.start + b, e - b);
                auto mine = partial[size_t(member)].topRows(width);
                for (Eigen::Index j = 0; j < k; ++j) mine.col(j).noalias() = v_rows.transpose() * block.col(j);
                barrier.arrive_and_wait();
                auto sum = w.topRows(width);
                sum = partial[0].topRows(width);
                for (int other = 1; other < size; ++other) sum += partial[size_t(other)].topRows(width);
                sum = p.t.triangularView<Eigen::Upper>().transpose() * sum;
                for (Eigen::Index j = 0; j < k; ++j) block.col(j).noalias() -= v_rows * sum.col(j);
                barrier.arrive_and_wait();
            }
            if (!with_r) return;
            constexpr int kBlock = 128;
            for (int end = cols; end > 0; end -= kBlock) {
                const int begin = std::max(0, end - kBlock), width = end - begin;
                if (member == 0)
                    r.block(begin, begin, width, width)
                        .triangularView<Eigen::Upper>()
                        .solveInPlace(c.middleRows(begin, width));
                barrier.arrive_and_wait();
                if (begin == 0) break;
                const auto [rb, re] = share(begin);
                const auto r_rows = r.block(rb, begin, re - rb, width);
                for (Eigen::Index j = 0; j < k; ++j)
                    c.col(j).segment(rb, re - rb).noalias() -= r_rows * c.col(j).segment(begin, width);
                barrier.arrive_and_wait();
            }
        });
    }
};

LeastSquares::~LeastSquares() = default;
LeastSquares::LeastSquares(LeastSquares&&) noexcept = default;
LeastSquares& LeastSquares::operator=(LeastSquares&&) noexcept = default;

LeastSquares::LeastSquares(MatrixXd a, const LeastSquaresOptions& options, const Progress& progress)
    : impl_(std::make_unique<Impl>()) {
    tune_eigen_blocking();
    const auto started = std::chrono::steady_clock::now();
    Impl& s = *impl_;
    s.method = options.method;
    s.rows = int(a.rows());
    s.cols = int(a.cols());
    s.threads = resolve_threads(options.threads);
    const int m = s.rows, n = s.cols;
    if (m == 0 || n == 0) fail(SMAP_ERROR_INVALID_ARGUMENT, "least squares: the matrix is empty");
    if (!a.allFinite()) fail(SMAP_ERROR_NUMERICAL, "least squares: the coefficient matrix has non-finite entries");
    if (s.method == LeastSquaresMethod::HouseholderQr && m < n)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "least squares: the QR method needs at least as many rows (" +
                                              std::to_string(m) + ") as columns (" + std::to_string(n) +
                                              "); use more collocation points or the COD/SVD method");
    if (!(options.rank_tolerance >= 0.0) || !std::isfinite(options.rank_tolerance))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "rank_tolerance must be finite and >= 0");
    const double tolerance = options.rank_tolerance > 0.0
                                 ? options.rank_tolerance
                                 : double(std::max(m, n)) * std::numeric_limits<double>::epsilon();
    info_.method = s.method;
    info_.rows = m;
    info_.cols = n;
    info_.rank_tolerance = tolerance;

    s.scale.resize(n);
    for (int j = 0; j < n; ++j) {
        // A zero column stays as it is; the rank check below counts it out.
        const double norm = a.col(j).norm();
        s.scale(j) = norm > 0.0 ? 1.0 / norm : 1.0;
        a.col(j) *= s.scale(j);
    }
    progress.report(0.0);

    auto rank_failure = [&](int rank, double condition) {
        fail(SMAP_ERROR_RANK_DEFICIENT,
             "the MFS coefficient matrix (" + std::to_string(m) + " x " + std::to_string(n) +
                 ") is rank deficient: numerical rank " + std::to_string(rank) + " of " + std::to_string(n) +
                 " at tolerance " + message_number(tolerance) + " (condition number about " +
                 message_number(condition) +
                 "); use fewer source points, a larger offset, or allow rank-deficient solutions");
    };

    const bool regularized = s.method == LeastSquaresMethod::RegularizedQr;
    s.factored_rows = regularized ? m + n : m;
    if (regularized) {
        if (!(options.regularization > 0.0) || !std::isfinite(options.regularization) || options.regularization >= 1.0)
            fail(SMAP_ERROR_INVALID_ARGUMENT, "regularization must be in (0, 1), got " +
                                                  message_number(options.regularization));
        // [A; lambda I]: the QR of the stacked matrix solves min |A w - b|^2 + lambda^2 |w|^2
        // without forming A^T A, so nothing is squared.
        info_.largest_singular_value = largest_singular_value(a);
        info_.regularization = options.regularization;
        const double lambda = options.regularization * info_.largest_singular_value;
        a.conservativeResize(m + n, n);
        a.bottomRows(n).setZero();
        a.bottomRows(n).diagonal().setConstant(lambda);
    }

    if (s.method == LeastSquaresMethod::HouseholderQr || regularized) {
        // Rows the panel at column k touches: all of A's rows from k, and of the rows of
        // lambda I only the first k + width, the others being still zero in these columns (row
        // i of lambda I fills in only once column i is reached).
        auto window_end = [&](int k, int width) { return regularized ? m + k + width : m; };
        double total_work = 0.0;
        for (int k = 0; k < n; k += kPanel)
            total_work += double(window_end(k, std::min(kPanel, n - k)) - k) * double(n - k) * double(std::min(kPanel, n - k));
        double done_work = 0.0;
        std::vector<double> workspace(static_cast<size_t>(n));
        for (int k = 0; k < n; k += kPanel) {
            const int width = std::min(kPanel, n - k);
            const int end = window_end(k, width);
            const int height = end - k;
            Eigen::VectorXd tau(width);
            for (int j = 0; j < width; ++j) {
                const int c = k + j;
                double beta = 0.0;
                a.col(c).segment(c, end - c).makeHouseholderInPlace(tau(j), beta);
                a(c, c) = beta;
                if (j + 1 < width)
                    a.block(c, c + 1, end - c, width - j - 1)
                        .applyHouseholderOnTheLeft(a.col(c).segment(c + 1, end - c - 1), tau(j), workspace.data());
            }
            Impl::Panel panel;
            panel.start = k;
            panel.v = MatrixXd::Zero(height, width);
            for (int j = 0; j < width; ++j) {
                panel.v(j, j) = 1.0;
                panel.v.col(j).tail(height - j - 1) = a.col(k + j).segment(k + j + 1, height - j - 1);
            }
            // H_1 ... H_w = I - V T V^T, built column by column: T(0:j, j) = -tau_j T V^T v_j.
            panel.t = MatrixXd::Zero(width, width);
            for (int j = 0; j < width; ++j) {
                panel.t(j, j) = tau(j);
                if (j > 0) {
                    const VectorXd vtv = -tau(j) * (panel.v.leftCols(j).transpose() * panel.v.col(j));
                    panel.t.col(j).head(j) = panel.t.topLeftCorner(j, j).triangularView<Eigen::Upper>() * vtv;
                }
            }
            const int trailing = n - k - width;
            if (trailing > 0) {
                // Q_panel^T A2 = A2 - V T^T (V^T A2), split by columns over the threads.
                const MatrixXd& v = panel.v;
                const MatrixXd& t = panel.t;
                parallel_for(trailing, s.threads, 64, [&](std::ptrdiff_t b, std::ptrdiff_t e) {
                    auto block = a.block(k, k + width + int(b), height, int(e - b));
                    MatrixXd w = v.transpose() * block;
                    w = t.triangularView<Eigen::Upper>().transpose() * w;
                    block.noalias() -= v * w;
                });
            }
            s.panels.push_back(std::move(panel));
            done_work += double(height) * double(n - k) * double(width);
            progress.report(std::min(0.95, done_work / total_work));
        }
        s.r = a.topRows(n).triangularView<Eigen::Upper>();
        a.resize(0, 0);
        const double condition = one_norm(s.r) * inverse_one_norm_estimate(s.r);
        info_.condition_number = condition;
        info_.condition_is_estimate = true;
        info_.rank = n;
        if (regularized)
            info_.effective_rank = tikhonov_effective_rank(s.r, options.regularization * info_.largest_singular_value);
        // The estimate (within a small factor of the 2-norm condition number for these matrices)
        // only triggers the rank-revealing check, which costs as much again as the QR; the
        // check decides.
        if (!regularized && !(condition * tolerance < 1.0)) {
            Eigen::CompleteOrthogonalDecomposition<MatrixXd> cod(n, n);
            cod.setThreshold(tolerance);
            cod.compute(s.r);
            info_.rank = int(cod.rank());
            if (info_.rank < n) {
                if (!options.allow_rank_deficient) rank_failure(info_.rank, condition);
                s.r_cod.emplace(std::move(cod));
            }
        }
    } else if (s.method == LeastSquaresMethod::CompleteOrthogonal) {
        s.cod.emplace(m, n);
        s.cod->setThreshold(tolerance);
        s.cod->compute(a);
        a.resize(0, 0);
        info_.rank = int(s.cod->rank());
        const int rank = info_.rank;
        info_.condition_is_estimate = true;
        if (rank < n) {
            info_.condition_number = std::numeric_limits<double>::infinity();
            if (!options.allow_rank_deficient) {
                const MatrixXd t = s.cod->matrixT().topLeftCorner(rank, rank);
                rank_failure(rank, one_norm(t) * inverse_one_norm_estimate(t));
            }
        } else {
            const MatrixXd t = s.cod->matrixT().topLeftCorner(n, n);
            info_.condition_number = one_norm(t) * inverse_one_norm_estimate(t);
        }
    } else {
        Eigen::BDCSVD<MatrixXd> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
        a.resize(0, 0);
        const VectorXd& sigma = svd.singularValues();
        const double largest = sigma.size() > 0 ? sigma(0) : 0.0;
        int rank = 0;
        while (rank < sigma.size() && sigma(rank) > tolerance * largest) ++rank;
        info_.rank = rank;
        info_.condition_is_estimate = false;
        const double smallest = sigma.size() > 0 ? sigma(sigma.size() - 1) : 0.0;
        info_.condition_number = smallest > 0.0 ? largest / smallest : std::numeric_limits<double>::infinity();
        if (rank < n && !options.allow_rank_deficient) rank_failure(rank, info_.condition_number);
        s.svd_u = svd.matrixU().leftCols(rank);
        s.svd_v = svd.matrixV().leftCols(rank);
        s.svd_inverse_sigma = sigma.head(rank).cwiseInverse();
    }
    if (!regularized) info_.effective_rank = info_.rank;
    progress.report(1.0);
    info_.seconds = seconds_since(started);
}

MatrixXd LeastSquares::solve(const MatrixXd& b, int threads) const {
    const Impl& s = *impl_;
    if (b.rows() != s.rows)
        fail(SMAP_ERROR_SIZE_MISMATCH, "least squares: the right-hand side has " + std::to_string(b.rows()) +
                                           " rows, the matrix " + std::to_string(s.rows));
    const int workers = threads > 0 ? resolve_threads(threads) : s.threads;
    MatrixXd y(s.cols, b.cols());
    // Right-hand sides are independent: split them over the threads when there are many. A few
    // columns are split by rows instead (apply_qt_solve_r_narrow).
    const bool narrow = b.cols() <= 4;
    parallel_for(b.cols(), narrow ? 1 : workers, 8, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
        const int k0 = int(begin), count = int(end - begin);
        if (s.method == LeastSquaresMethod::HouseholderQr || s.method == LeastSquaresMethod::RegularizedQr) {
            MatrixXd c = MatrixXd::Zero(s.factored_rows, count);
            c.topRows(s.rows) = b.middleCols(k0, count);
            if (narrow) {
                s.apply_qt_solve_r_narrow(c, workers);
            } else {
                s.apply_qt(c);
                if (!s.r_cod) s.solve_r(c.topRows(s.cols));
            }
            if (s.r_cod)
                y.middleCols(k0, count) = s.r_cod->solve(c.topRows(s.cols));
            else
                y.middleCols(k0, count) = c.topRows(s.cols);
        } else if (s.method == LeastSquaresMethod::CompleteOrthogonal) {
            y.middleCols(k0, count) = s.cod->solve(b.middleCols(k0, count));
        } else {
            const MatrixXd projected = s.svd_u.transpose() * b.middleCols(k0, count);
            y.middleCols(k0, count) = s.svd_v * (s.svd_inverse_sigma.asDiagonal() * projected);
        }
    });
    return s.scale.asDiagonal() * y;
}

}  // namespace smap::volume
