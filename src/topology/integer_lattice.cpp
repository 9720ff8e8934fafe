// smap topology: exact integer lattices by unimodular row operations.
#include "topology/integer_lattice.h"

#include "core/error.h"

#include <cstdlib>
#include <utility>

namespace smap::topology {

namespace {

long long checked_multiply_subtract(long long a, long long q, long long b) {
    long long product = 0, result = 0;
    if (__builtin_mul_overflow(q, b, &product) || __builtin_sub_overflow(a, product, &result))
        fail(SMAP_ERROR_INTERNAL, "integer lattice: an entry overflows 64 bits");
    return result;
}

}  // namespace

IntegerEchelon integer_echelon(const IntegerMatrix& v) {
    const long n = v.rows(), k = v.cols();
    IntegerEchelon e;
    e.reduced = v;
    e.transform = IntegerMatrix::Identity(n, n);
    e.inverse = IntegerMatrix::Identity(n, n);
    IntegerMatrix& m = e.reduced;
    long r = 0;
    for (long c = 0; c < k && r < n; ++c) {
        for (;;) {
            // Euclid's algorithm down the column: the smallest non-zero entry becomes the pivot.
            long best = -1;
            for (long i = r; i < n; ++i)
                if (m(i, c) != 0 && (best < 0 || std::llabs(m(i, c)) < std::llabs(m(best, c)))) best = i;
            if (best < 0) break;
            if (best != r) {
                m.row(best).swap(m.row(r));
                e.transform.row(best).swap(e.transform.row(r));
                e.inverse.col(best).swap(e.inverse.col(r));
                e.sign = -e.sign;
            }
            bool done = true;
            for (long i = r + 1; i < n; ++i) {
                if (m(i, c) == 0) continue;
                const long long q = m(i, c) / m(r, c);
                // row_i -= q row_r; W^-1 gets column_r += q column_i.
                for (long j = 0; j < k; ++j) m(i, j) = checked_multiply_subtract(m(i, j), q, m(r, j));
                for (long j = 0; j < n; ++j) e.transform(i, j) = checked_multiply_subtract(e.transform(i, j), q, e.transform(r, j));
                for (long j = 0; j < n; ++j) e.inverse(j, r) = checked_multiply_subtract(e.inverse(j, r), -q, e.inverse(j, i));
                if (m(i, c) != 0) done = false;
            }
            if (done) {
                ++r;
                break;
            }
        }
    }
    e.rank = int(r);
    return e;
}

bool integer_solve(const IntegerMatrix& a, const IntegerVector& b, IntegerVector& x) {
    const long k = a.rows(), n = a.cols();
    if (b.size() != k || k > n) return false;
    const IntegerEchelon e = integer_echelon(a.transpose());
    if (e.rank != k) return false;
    // A W^T = R^T, whose first k columns are the lower triangular L = R(0..k-1, :)^T.
    IntegerVector y = IntegerVector::Zero(n);
    for (long c = 0; c < k; ++c) {
        long long rest = b(c);
        for (long j = 0; j < c; ++j) rest = checked_multiply_subtract(rest, e.reduced(j, c), y(j));
        if (rest % e.reduced(c, c) != 0) return false;
        y(c) = rest / e.reduced(c, c);
    }
    x = IntegerVector::Zero(n);
    for (long i = 0; i < n; ++i)
        for (long j = 0; j < k; ++j) x(i) = checked_multiply_subtract(x(i), -e.transform(j, i), y(j));
    return true;
}

IntegerMatrix integer_kernel(const IntegerMatrix& a) {
    // W A^T = [R; 0]: the rows of W below the rank are orthogonal to every row of A, and being
    // rows of a unimodular matrix they are a basis of that lattice.
    const IntegerEchelon e = integer_echelon(a.transpose());
    const long n = a.cols();
    return e.transform.bottomRows(n - e.rank).transpose();
}

bool is_primitive(const IntegerMatrix& v) {
    const IntegerEchelon e = integer_echelon(v);
    if (e.rank != v.cols()) return false;
    for (long i = 0; i < v.cols(); ++i)
        if (std::llabs(e.reduced(i, i)) != 1) return false;
    return true;
}

IntegerMatrix complete_to_basis(const IntegerMatrix& v) {
    if (!is_primitive(v)) fail(SMAP_ERROR_INVALID_ARGUMENT, "complete_to_basis: the vectors are not primitive");
    // V = W^-1 [T; 0] with T unimodular, so V and the last columns of W^-1 form a basis.
    const IntegerEchelon e = integer_echelon(v);
    return e.inverse.rightCols(v.rows() - v.cols());
}

bool lattice_coordinates(const IntegerMatrix& basis, const IntegerVector& x, IntegerVector& y) {
    const long n = basis.rows(), k = basis.cols();
    if (x.size() != n) return false;
    const IntegerEchelon e = integer_echelon(basis);
    if (e.rank != k) return false;
    IntegerVector u = IntegerVector::Zero(n);
    for (long i = 0; i < n; ++i)
        for (long j = 0; j < n; ++j) u(i) = checked_multiply_subtract(u(i), -e.transform(i, j), x(j));
    for (long i = k; i < n; ++i)
        if (u(i) != 0) return false;
    // Back substitution in the upper triangular R (rank k: its pivots are on the diagonal).
    y = IntegerVector::Zero(k);
    for (long i = k - 1; i >= 0; --i) {
        long long rest = u(i);
        for (long j = i + 1; j < k; ++j) rest = checked_multiply_subtract(rest, e.reduced(i, j), y(j));
        if (rest % e.reduced(i, i) != 0) return false;
        y(i) = rest / e.reduced(i, i);
    }
    return true;
}

long long integer_determinant(const IntegerMatrix& a) {
    if (a.rows() != a.cols()) fail(SMAP_ERROR_INVALID_ARGUMENT, "integer_determinant: the matrix is not square");
    const IntegerEchelon e = integer_echelon(a);
    if (e.rank != a.rows()) return 0;
    long long det = e.sign;
    for (long i = 0; i < a.rows(); ++i) det = checked_multiply_subtract(0, -det, e.reduced(i, i));
    return det;
}

IntegerMatrix unimodular_inverse(const IntegerMatrix& a) {
    if (a.rows() != a.cols() || std::llabs(integer_determinant(a)) != 1)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "unimodular_inverse: the determinant is not +-1");
    const long n = a.rows();
    IntegerMatrix inverse(n, n);
    for (long j = 0; j < n; ++j) {
        IntegerVector y;
        lattice_coordinates(a, IntegerVector::Unit(n, j), y);
        inverse.col(j) = y;
    }
    return inverse;
}

}  // namespace smap::topology
