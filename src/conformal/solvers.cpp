#include "conformal/solvers.h"

namespace smap::conformal {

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
    std::vector<Eigen::Triplet<double>> a, c;
    a.reserve(size_t(L.nonZeros()));
    for (int col = 0; col < L.outerSize(); ++col)
        for (SparseMatrix::InnerIterator it(L, col); it; ++it) {
            const int r = index_[size_t(it.row())];
            if (r < 0) continue;
            const int cf = index_[size_t(it.col())];
            if (cf >= 0)
                a.emplace_back(r, cf, it.value());
            else
                c.emplace_back(r, int(it.col()), it.value());
        }
    SparseMatrix A(m, m);
    A.setFromTriplets(a.begin(), a.end());
    coupling_.resize(m, n);
    coupling_.setFromTriplets(c.begin(), c.end());
    free_block_ = A;
    if (m == 0) return;
    if (!solver_.compute(A))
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
