// smap conformal (internal): the sparse solves every map here is built from.
//
// DirichletSystem factors the free block of a symmetric positive semidefinite Laplacian once
// (supernodal Cholesky, conformal/cholesky.h) and then solves L x = b with the values at the
// fixed vertices prescribed, for as many right-hand sides as a method needs.
#pragma once

#include "conformal/cholesky.h"
#include "core/error.h"
#include "core/numbers.h"
#include "mesh/geometry.h"

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace smap::conformal {

// A direct sparse solve counts as converged when its relative residual is below this: the
// Cholesky factorization reaches about condition number times 1e-16, and the Laplacians of real
// meshes stay below 1e7.
inline constexpr double kDirectSolveTolerance = 1e-8;
// A balanced sphere map counts as centred when its weighted centroid is this close to the origin
// (balance_on_sphere aims at 1e-12; rounding of the centroid over a million vertices is 1e-10).
inline constexpr double kBalanceTolerance = 1e-9;

class DirichletSystem {
public:
    // fixed[i] != 0 marks a vertex whose value is prescribed. At least one vertex must be fixed
    // in every connected component (otherwise L's free block is singular).
    DirichletSystem(const SparseMatrix& laplacian, const std::vector<char>& fixed, const std::string& what);

    // Solves (L x)_i = source_i at free vertices with x_i = values_i at fixed ones; `values` is
    // read only at fixed vertices, `source` (may be empty: zero) only at free ones. With
    // `relative_residual`, the solve is checked: |A y - b| / |b| of the free block (0 for b = 0)
    // is stored there, the figure the direct routes' `converged` flags are set from.
    Eigen::VectorXd solve(const Eigen::VectorXd& values, const Eigen::VectorXd& source = Eigen::VectorXd(),
                          double* relative_residual = nullptr) const;

    int free_count() const { return int(free_.size()); }

private:
    std::vector<int> index_;  // vertex -> free index, or -1
    std::vector<int> free_;
    SparseMatrix coupling_;   // free rows, fixed columns (all vertices as columns)
    SparseMatrix free_block_;
    SparseCholesky solver_;
};

}  // namespace smap::conformal
