// smap conformal (internal): supernodal sparse Cholesky factorization A = L L^T of a symmetric
// positive definite matrix, for the Laplacian systems of the conformal maps.
//
// Why not Eigen::SimplicialLLT alone: its column-by-column kernel runs at a fraction of the
// machine's speed, and a 100k-vertex mesh Laplacian needs about 10^9 flops, which made the
// factorization alone exceed the one-second budget of the disk and annulus maps. This is the
// classical multifrontal method: Eigen's AMD ordering, the elimination tree in postorder,
// fundamental supernodes merged with small parents (relaxed amalgamation), and for each
// supernode a dense frontal matrix factored with Eigen's dense LLT, triangular solve and
// rank-k update, so that almost all flops run in dense kernels. Disjoint subtrees of the
// elimination tree share no data until their parents: natively (and in the threaded wasm
// build) the factorization and the solves split the largest between the cores, then run the
// supernodes above them on the calling thread.
#pragma once

#include "mesh/geometry.h"

#include <Eigen/Core>

#include <vector>

namespace smap::conformal {

// Nonzeros of each column of the Cholesky factor L of the matrix given by its lower triangle,
// diagonal included, in its own column order (no fill-reducing permutation): the column counts
// the symbolic factorization finds its supernodes by, exposed for testing against a reference.
std::vector<int> factor_column_counts(const SparseMatrix& lower);

class SparseCholesky {
public:
    SparseCholesky() = default;
    // Factors A (symmetric; only the lower triangle, row >= column, is read). Returns false if
    // A is not numerically positive definite. A matrix with the sparsity pattern of the previous
    // call (compressed, the same index arrays) reuses its ordering and symbolic factorization.
    bool compute(const SparseMatrix& A);

    // Solves A x = b for each column of b.
    Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const;
    Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

    int rows() const { return n_; }
    long factor_nonzeros() const;
    // How many threads the numeric factorization of the analyzed pattern splits its subtrees
    // between (1 for small matrices and without threads).
    int factorization_threads() const { return int(thread_subtrees_.size()); }

private:
    bool same_pattern(const SparseMatrix& A) const;
    void analyze(const SparseMatrix& A);
    bool factorize(const SparseMatrix& A);
    void schedule_subtrees();
    struct Front;
    bool factor_supernode(int s, const SparseMatrix& C, Front& front);
    template <int C>
    void substitute(double* y) const;
    template <int C>
    Eigen::MatrixXd solve_few(const Eigen::MatrixXd& b) const;

    int n_ = 0;
    std::vector<int> pattern_outer_, pattern_inner_;  // of the analyzed matrix
    std::vector<int> super_parent_, child_count_;    // supernodal elimination tree
    std::vector<int> new_of_old_;              // permutation applied to rows and columns
    std::vector<int> first_;                   // supernode s has columns [first_[s], first_[s+1])
    std::vector<std::vector<int>> rows_;       // rows below the supernode's diagonal block
    std::vector<Eigen::MatrixXd> blocks_;      // (k + r) x k: L11 (lower) stacked on L21
    // The schedule: subtrees (given by their roots, each the contiguous supernodes
    // [subtree_first_[root], root]) handed to each thread, and the supernodes above them.
    std::vector<int> subtree_first_;
    std::vector<std::vector<int>> thread_subtrees_;
    std::vector<int> above_subtrees_;
    std::vector<char> subtree_root_;     // its update matrix is passed to the parent by hand, not on a stack
    std::vector<int> subtree_children_;  // per supernode: how many of its children are such roots
    std::vector<int> above_index_;       // per column of a supernode above all subtrees: its index among them, else -1
    int above_columns_ = 0;
};

}  // namespace smap::conformal
