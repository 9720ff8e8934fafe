// smap topology: exact integer linear algebra on small lattices (homology classes of loops).
//
// Homology coordinates of loops are integer vectors of length 2g and the questions about them
// are questions over Z, not over Q: whether classes form a basis of a lattice (not merely an
// independent set), which integer combinations lie in a kernel, the inverse of a unimodular
// matrix. Everything here is exact 64-bit integer arithmetic by unimodular row operations
// (the Hermite-style echelon form); an entry that would overflow throws SMAP_ERROR_INTERNAL.
// Sizes are 2g x 2g, so cost is no concern.
#pragma once

#include <Eigen/Core>

namespace smap::topology {

using IntegerMatrix = Eigen::Matrix<long long, Eigen::Dynamic, Eigen::Dynamic>;
using IntegerVector = Eigen::Matrix<long long, Eigen::Dynamic, 1>;

// W V = R with W unimodular (inverse kept) and R in echelon form: column c's pivot row holds
// the gcd of that column's entries at and below it, zeros below. rank = number of pivots.
struct IntegerEchelon {
    IntegerMatrix reduced;    // R, n x k
    IntegerMatrix transform;  // W, n x n
    IntegerMatrix inverse;    // W^-1
    int rank = 0;
    int sign = 1;             // det W
};
IntegerEchelon integer_echelon(const IntegerMatrix& v);

// Columns: a basis over Z of {x in Z^n : A x = 0}.
IntegerMatrix integer_kernel(const IntegerMatrix& a);

// The columns of v are part of a basis of Z^n: independent and spanning a sublattice with no
// integer points between them (every invariant factor 1).
bool is_primitive(const IntegerMatrix& v);
// n - k columns that complete the primitive columns of v to a basis of Z^n.
IntegerMatrix complete_to_basis(const IntegerMatrix& v);

// y with basis * y = x, if x lies in the lattice the columns of `basis` span (independent columns).
bool lattice_coordinates(const IntegerMatrix& basis, const IntegerVector& x, IntegerVector& y);

// An integer solution x of A x = b for A of full row rank (k x n, k <= n), if one exists: by the
// echelon form of A^T, A W^T = [L 0] with L lower triangular, so every solution is W^T y and
// L y_top = b decides (exactly) whether one is integral. False when none is, or A's rows are
// dependent.
bool integer_solve(const IntegerMatrix& a, const IntegerVector& b, IntegerVector& x);

long long integer_determinant(const IntegerMatrix& a);
// Exact inverse of a square matrix of determinant +-1; throws SMAP_ERROR_INVALID_ARGUMENT otherwise.
IntegerMatrix unimodular_inverse(const IntegerMatrix& a);

}  // namespace smap::topology
