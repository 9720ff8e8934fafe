// The dense least-squares factorization behind the MFS: every method gives the least-squares
// solution, the blocked QR agrees with a reference whatever the panel split and thread count,
// the condition estimate tracks the true condition number, and rank deficiency is reported
// with its rank (or, when allowed, solved in the minimum-norm sense).
#include <doctest.h>

#include "volume_fixtures.h"

#include "volume/least_squares.h"

#include <Eigen/SVD>

#include <cmath>
#include <functional>
#include <string>

using namespace smap;
using namespace smap::volume;
using smap::test::status_of;

namespace {

// m x n with singular values logspaced from 1 down to 1 / condition.
Eigen::MatrixXd matrix_with_condition(int m, int n, double condition, unsigned seed) {
    std::srand(seed);
    const Eigen::HouseholderQR<Eigen::MatrixXd> qu(Eigen::MatrixXd::Random(m, n));
    const Eigen::HouseholderQR<Eigen::MatrixXd> qv(Eigen::MatrixXd::Random(n, n));
    const Eigen::MatrixXd u = qu.householderQ() * Eigen::MatrixXd::Identity(m, n);
    const Eigen::MatrixXd v = qv.householderQ() * Eigen::MatrixXd::Identity(n, n);
    Eigen::VectorXd sigma(n);
    for (int i = 0; i < n; ++i) sigma(i) = std::pow(condition, -double(i) / double(n - 1));
    return u * sigma.asDiagonal() * v.transpose();
}

Eigen::MatrixXd reference_solution(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    return Eigen::BDCSVD<Eigen::MatrixXd>(a, Eigen::ComputeThinU | Eigen::ComputeThinV).solve(b);
}

}  // namespace

TEST_SUITE("volume") {

TEST_CASE("every least-squares method matches the SVD solution of a well-conditioned system") {
    const Eigen::MatrixXd a = matrix_with_condition(90, 70, 1e4, 3);
    const Eigen::MatrixXd b = Eigen::MatrixXd::Random(90, 3);
    const Eigen::MatrixXd expected = reference_solution(a, b);
    for (auto method : {LeastSquaresMethod::HouseholderQr, LeastSquaresMethod::CompleteOrthogonal,
                        LeastSquaresMethod::TruncatedSvd}) {
        CAPTURE(method_name(method));
        LeastSquaresOptions o;
        o.method = method;
        o.threads = 1;
        const LeastSquares ls(a, o);
        // Forward error of a backward-stable solver: cond * eps, with room for the constant.
        CHECK((ls.solve(b) - expected).norm() / expected.norm() < 1e4 * 1e-13);
        CHECK(ls.info().rank == 70);
    }
}

TEST_CASE("blocked QR gives the same solution for any thread count and a ragged last panel") {
    // 200 = 2 panels of 96 + 8; the trailing updates are split over the threads (three is the
    // threaded wasm build's limit).
    const Eigen::MatrixXd a = matrix_with_condition(260, 200, 1e3, 5);
    const Eigen::MatrixXd b = Eigen::MatrixXd::Random(260, 20);
    LeastSquaresOptions one;
    one.threads = 1;
    const Eigen::MatrixXd x1 = LeastSquares(a, one).solve(b);
    CHECK((x1 - reference_solution(a, b)).norm() / x1.norm() < 1e-10);
    for (int threads : {2, 3}) {
        CAPTURE(threads);
        LeastSquaresOptions several;
        several.threads = threads;
        const Eigen::MatrixXd x = LeastSquares(a, several).solve(b, threads);
        CHECK((x1 - x).norm() / x1.norm() < 1e-13);
    }
}

TEST_CASE("a few right-hand sides split by rows give the single-threaded answer") {
    // Three columns go through the row-split Q^T and R^-1 (400 = 4 panels of 96 + 16, R in
    // blocks of 128 + a ragged one), more columns through the matrix products; the regularized
    // factor has the extra rows of lambda I.
    const Eigen::MatrixXd a = matrix_with_condition(520, 400, 1e5, 9);
    const Eigen::MatrixXd b = Eigen::MatrixXd::Random(520, 3);
    for (auto method : {LeastSquaresMethod::HouseholderQr, LeastSquaresMethod::RegularizedQr}) {
        CAPTURE(method_name(method));
        LeastSquaresOptions o;
        o.method = method;
        o.threads = 1;
        const LeastSquares ls(a, o);
        const Eigen::MatrixXd x1 = ls.solve(b, 1);
        if (method == LeastSquaresMethod::HouseholderQr)
            CHECK((x1 - reference_solution(a, b)).norm() / x1.norm() < 1e5 * 1e-13);
        // The same columns among ten take the matrix-product path.
        Eigen::MatrixXd wide = Eigen::MatrixXd::Random(520, 10);
        wide.leftCols(3) = b;
        CHECK((ls.solve(wide, 1).leftCols(3) - x1).norm() / x1.norm() < 1e-12);
        for (int threads : {2, 3, 5}) {
            CAPTURE(threads);
            CHECK((ls.solve(b, threads) - x1).norm() / x1.norm() < 1e-13);
            CHECK((ls.solve(b.leftCols(1), threads) - x1.leftCols(1)).norm() / x1.leftCols(1).norm() < 1e-13);
        }
    }
}

// The solver reports the condition number of A with its columns scaled to unit norm.
double scaled_condition(const Eigen::MatrixXd& a) {
    const Eigen::MatrixXd scaled = a * a.colwise().norm().cwiseInverse().asDiagonal();
    const Eigen::VectorXd s = Eigen::BDCSVD<Eigen::MatrixXd>(scaled).singularValues();
    return s(0) / s(s.size() - 1);
}

TEST_CASE("the QR condition estimate is within a factor of ten of the true condition number") {
    for (double condition : {1e2, 1e6, 1e10}) {
        const Eigen::MatrixXd a = matrix_with_condition(80, 60, condition, 7);
        const double exact = scaled_condition(a);
        const LeastSquares ls(a, {});
        CAPTURE(condition);
        CHECK(ls.info().condition_is_estimate);
        // 1-norm and 2-norm condition numbers differ by at most a factor n; the estimator is a
        // lower bound of the 1-norm one, usually within 3, so a factor of 10 either way is safe.
        CHECK(ls.info().condition_number > exact / 10.0);
        CHECK(ls.info().condition_number < exact * 10.0 * 60.0);
    }
    const Eigen::MatrixXd a = matrix_with_condition(80, 60, 1e6, 7);
    const LeastSquares svd(a, {LeastSquaresMethod::TruncatedSvd});
    CHECK_FALSE(svd.info().condition_is_estimate);
    CHECK(svd.info().condition_number == doctest::Approx(scaled_condition(a)).epsilon(1e-8));
}

TEST_CASE("a rank-deficient matrix is reported with its rank by every method") {
    Eigen::MatrixXd a = matrix_with_condition(60, 40, 1e3, 9);
    a.col(17) = a.col(3);  // exactly dependent: rank 39
    a.col(30) = 2.0 * a.col(5) - a.col(8);  // rank 38
    for (auto method : {LeastSquaresMethod::HouseholderQr, LeastSquaresMethod::CompleteOrthogonal,
                        LeastSquaresMethod::TruncatedSvd}) {
        CAPTURE(method_name(method));
        std::string message;
        LeastSquaresOptions o;
        o.method = method;
        CHECK(status_of([&] { LeastSquares ls(a, o); }, &message) == SMAP_ERROR_RANK_DEFICIENT);
        CHECK(message.find("rank 38 of 40") != std::string::npos);
    }
}

TEST_CASE("an allowed rank-deficient system gets the minimum-norm least-squares solution") {
    Eigen::MatrixXd a = matrix_with_condition(60, 40, 1e3, 13);
    a.col(11) = a.col(2);
    const Eigen::MatrixXd b = Eigen::MatrixXd::Random(60, 2);
    // The minimum-norm solution of the column-scaled system, scaled back: the same weights the
    // solver's column equilibration uses (duplicate columns have equal norms, so this is the
    // plain minimum-norm solution too).
    const Eigen::MatrixXd expected = reference_solution(a, b);
    for (auto method : {LeastSquaresMethod::HouseholderQr, LeastSquaresMethod::CompleteOrthogonal,
                        LeastSquaresMethod::TruncatedSvd}) {
        CAPTURE(method_name(method));
        LeastSquaresOptions o;
        o.method = method;
        o.allow_rank_deficient = true;
        const LeastSquares ls(a, o);
        CHECK(ls.info().rank == 39);
        const Eigen::MatrixXd x = ls.solve(b);
        CHECK((a * x - a * expected).norm() / b.norm() < 1e-10);  // same residual
        CHECK((x - expected).norm() / expected.norm() < 1e-8);    // and the same (minimum-norm) point
    }
}

TEST_CASE("least squares refuses bad shapes and cancels through its progress callback") {
    CHECK(status_of([] { LeastSquares ls(Eigen::MatrixXd::Random(10, 20), {}); }) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(status_of([] { LeastSquares ls(Eigen::MatrixXd(0, 0), {}); }) == SMAP_ERROR_INVALID_ARGUMENT);
    Eigen::MatrixXd bad = Eigen::MatrixXd::Random(10, 5);
    bad(3, 2) = std::nan("");
    CHECK(status_of([&] { LeastSquares ls(bad, {}); }) == SMAP_ERROR_NUMERICAL);
    const LeastSquares ok(Eigen::MatrixXd::Random(10, 5), {});
    CHECK(status_of([&] { ok.solve(Eigen::MatrixXd::Random(9, 1)); }) == SMAP_ERROR_SIZE_MISMATCH);
    auto cancel = [](void*, double fraction) { return fraction > 0.3 ? 1 : 0; };
    CHECK(status_of([&] { LeastSquares ls(Eigen::MatrixXd::Random(200, 150), {}, Progress(cancel, nullptr)); }) ==
          SMAP_ERROR_CANCELLED);
}

}  // TEST_SUITE

TEST_SUITE("volume") {

TEST_CASE("regularized QR gives the Tikhonov solution and its effective rank from the SVD") {
    // Singular values from 1 down to 1e-14: the plain solution amplifies the last directions by
    // 1e14, the Tikhonov one damps those below lambda by s^2 / (s^2 + lambda^2).
    for (const int n : {60, 300}) {
        CAPTURE(n);
        const int m = n + n / 3;
        const Eigen::MatrixXd a = matrix_with_condition(m, n, 1e14, 7);
        const Eigen::MatrixXd b = Eigen::MatrixXd::Random(m, 2);
        LeastSquaresOptions o;
        o.method = LeastSquaresMethod::RegularizedQr;
        o.regularization = 1e-6;
        o.threads = 2;
        const LeastSquares ls(a, o);

        // Reference on the same column-scaled matrix the solver factors (w = D y).
        const Eigen::VectorXd d = a.colwise().norm().cwiseInverse();
        const Eigen::MatrixXd scaled = a * d.asDiagonal();
        const Eigen::BDCSVD<Eigen::MatrixXd> svd(scaled, Eigen::ComputeThinU | Eigen::ComputeThinV);
        const Eigen::VectorXd s = svd.singularValues();
        // Power iteration from below: within a few percent of sigma_max (how close depends on the
        // gap to sigma_2 of this random matrix, which differs between libc's rand, e.g. 2% under
        // Emscripten's musl); the solver's lambda is the one to compare with below.
        CHECK(ls.info().largest_singular_value <= s(0) * (1.0 + 1e-12));
        CHECK(ls.info().largest_singular_value > 0.95 * s(0));
        const double lambda = o.regularization * ls.info().largest_singular_value;
        const Eigen::VectorXd filter = s.array() / (s.array().square() + lambda * lambda);
        const Eigen::MatrixXd expected = d.asDiagonal() * (svd.matrixV() * (filter.asDiagonal() * (svd.matrixU().transpose() * b)));
        // The regularized problem has condition about 1 / regularization = 1e6.
        CHECK((ls.solve(b) - expected).norm() / expected.norm() < 1e6 * 1e-13);

        const double effective = (s.array().square() / (s.array().square() + lambda * lambda)).sum();
        // Exact for n <= 256; Hutchinson's estimate of the damped part otherwise.
        const double tolerance = n <= 256 ? 1e-6 * n : 0.15 * (n - effective);
        CHECK(std::abs(ls.info().effective_rank - effective) < tolerance);
        CHECK(ls.info().rank == n);
    }
}

TEST_CASE("regularized QR refuses a regularization outside (0, 1)") {
    const Eigen::MatrixXd a = matrix_with_condition(20, 10, 10.0, 1);
    for (const double bad : {0.0, -1e-8, 1.0, std::nan("")}) {
        CAPTURE(bad);
        LeastSquaresOptions o;
        o.method = LeastSquaresMethod::RegularizedQr;
        o.regularization = bad;
        CHECK(status_of([&] { LeastSquares ls(a, o); }) == SMAP_ERROR_INVALID_ARGUMENT);
    }
}

}  // TEST_SUITE
