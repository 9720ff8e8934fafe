#include "conformal/solvers.h"

namespace smap::conformal {

namespace {

// The entries of the compressed L in rows with row_index[row] >= 0 and columns with
// column_index[col] >= 0, renumbered by those indices (both increasing where >= 0, so the rows
// stay sorted): rows x columns, assembled straight into compressed storage, no triplet list.
SparseMatrix dirichlet_block(const SparseMatrix& L, const std::vector<int>& row_index, int rows,
                             const std::vector<int>& column_index, int columns) {
    SparseMatrix block(rows, columns);
    std::vector<int> outer(size_t(columns) + 1, 0);
    for (int col = 0; col < L.outerSize(); ++col) {
        const int c = column_index[size_t(col)];
        if (c < 0) continue;
        for (SparseMatrix::InnerIterator it(L, col); it; ++it) outer[size_t(c) + 1] += row_index[size_t(it.row())] >= 0;
    }
    for (size_t c = 0; c < size_t(columns); ++c) outer[c + 1] += outer[c];
    block.resizeNonZeros(outer[size_t(columns)]);
    std::copy(outer.begin(), outer.end(), block.outerIndexPtr());
    for (int col = 0; col < L.outerSize(); ++col) {
        const int c = column_index[size_t(col)];
        if (c < 0) continue;
        int at = outer[size_t(c)];
        for (SparseMatrix::InnerIterator it(L, col); it; ++it) {
            const int r = row_index[size_t(it.row())];
            if (r < 0) continue;
            block.innerIndexPtr()[at] = r;
            block.valuePtr()[at++] = it.value();
        }
    }
    return block;
}

}  // namespace

DirichletSystem::DirichletSystem(const SparseMatrix& L, const std::vector<char>& fixed, const std::string& what) {
    const int n = int(L.rows());
    if (int(fixed.size()) != n) fail(SMAP_ERROR_INTERNAL, what + ": fixed mask size mismatch");
    index_.assign(size_t(n), -1);
    for (int i = 0; i < n; ++i)
        if (!fixed[size_t(i)]) {
            index_[size_t(i)] = int(free_.size());
            free_.push_back(i);
        }
    const int m = int(free_.size());
    // The free block and the coupling to the fixed columns, read straight out of L (whose rows
    // must be sorted within columns, as Eigen's compressed matrices keep them).
    SparseMatrix sorted;
    const SparseMatrix* source = &L;
    if (!L.isCompressed()) {
        sorted = L;
        sorted.makeCompressed();
        source = &sorted;
    }
    std::vector<int> fixed_column(size_t(n), -1);
    for (int i = 0; i < n; ++i)
        if (index_[size_t(i)] < 0) fixed_column[size_t(i)] = i;
    free_block_ = dirichlet_block(*source, index_, m, index_, m);
    coupling_ = dirichlet_block(*source, index_, m, fixed_column, n);
    if (m == 0) return;
    if (!solver_.compute(free_block_))
        fail(SMAP_ERROR_NUMERICAL, what + ": the Laplacian is singular or indefinite (" + std::to_string(m) +
                                       " unknowns; degenerate triangles, or a component with no fixed vertex?)");
}

Eigen::VectorXd DirichletSystem::solve(const Eigen::VectorXd& values, const Eigen::VectorXd& source,
                                       double* relative_residual) const {
    const int n = int(index_.size());
    Eigen::VectorXd fixed_values = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < n; ++i)
        if (index_[size_t(i)] < 0) fixed_values[i] = values[i];
    Eigen::VectorXd rhs = -(coupling_ * fixed_values);
    if (source.size() == n)
        for (size_t k = 0; k < free_.size(); ++k) rhs[Eigen::Index(k)] += source[free_[k]];
    Eigen::VectorXd x = fixed_values;
    if (!free_.empty()) {
        const Eigen::VectorXd y = solver_.solve(rhs);
        for (size_t k = 0; k < free_.size(); ++k) x[free_[k]] = y[Eigen::Index(k)];
        if (relative_residual) {
            const double norm = rhs.norm();
            *relative_residual = norm > 0.0 ? (free_block_ * y - rhs).norm() / norm : (free_block_ * y).norm();
        }
    } else if (relative_residual) {
        *relative_residual = 0.0;
    }
    return x;
}

}  // namespace smap::conformal
