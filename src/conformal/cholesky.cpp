#include "conformal/cholesky.h"

#include "core/eigen_tuning.h"
#include "core/parallel.h"

#include <Eigen/Dense>
#include <Eigen/OrderingMethods>

#include <algorithm>

namespace smap::conformal {

namespace {

// Lower triangle (row >= column) of P A P^T, with new index new_of_old[old], assembled straight
// into compressed storage (count, fill, sort each column) rather than through triplets: this
// runs three times per factorization of a new pattern.
SparseMatrix permuted_lower(const SparseMatrix& A, const std::vector<int>& new_of_old) {
    const int n = int(A.rows());
    SparseMatrix B(A.rows(), A.cols());
    int* outer = B.outerIndexPtr();
    for (int c = 0; c < A.outerSize(); ++c)
        for (SparseMatrix::InnerIterator it(A, c); it; ++it)
            if (it.row() >= c) ++outer[std::min(new_of_old[size_t(it.row())], new_of_old[size_t(c)]) + 1];
    for (int j = 0; j < n; ++j) outer[j + 1] += outer[j];
    B.resizeNonZeros(outer[n]);
    int* rows = B.innerIndexPtr();
    double* values = B.valuePtr();
    std::vector<int> cursor(outer, outer + n);
    for (int c = 0; c < A.outerSize(); ++c)
        for (SparseMatrix::InnerIterator it(A, c); it; ++it) {
            if (it.row() < c) continue;
            const int i = new_of_old[size_t(it.row())], j = new_of_old[size_t(c)];
            const int at = cursor[size_t(std::min(i, j))]++;
            rows[at] = std::max(i, j);
            values[at] = it.value();
        }
    for (int j = 0; j < n; ++j)  // insertion sort of each (short) column by row
        for (int a = outer[j] + 1; a < outer[j + 1]; ++a)
            for (int b = a; b > outer[j] && rows[b - 1] > rows[b]; --b) {
                std::swap(rows[b - 1], rows[b]);
                std::swap(values[b - 1], values[b]);
            }
    return B;
}

// Elimination tree of a matrix given by its lower triangle (Liu's algorithm with path
// compression). parent[j] = -1 for roots.
std::vector<int> elimination_tree(const SparseMatrix& lower) {
    const int n = int(lower.rows());
    const SparseMatrix upper = lower.transpose();  // column k: rows i <= k
    std::vector<int> parent(size_t(n), -1), ancestor(size_t(n), -1);
    for (int k = 0; k < n; ++k) {
        for (SparseMatrix::InnerIterator it(upper, k); it; ++it) {
            int i = int(it.row());
            while (i != -1 && i < k) {
                const int next = ancestor[size_t(i)];
                ancestor[size_t(i)] = k;
                if (next == -1) parent[size_t(i)] = k;
                i = next;
            }
        }
    }
    return parent;
}

std::vector<int> postorder(const std::vector<int>& parent) {
    const int n = int(parent.size());
    std::vector<int> head(size_t(n), -1), next(size_t(n), -1), order;
    order.reserve(size_t(n));
    for (int j = n - 1; j >= 0; --j)
        if (parent[size_t(j)] >= 0) {
            next[size_t(j)] = head[size_t(parent[size_t(j)])];
            head[size_t(parent[size_t(j)])] = j;
        }
    std::vector<int> stack;
    for (int root = 0; root < n; ++root) {
        if (parent[size_t(root)] != -1) continue;
        stack.push_back(root);
        while (!stack.empty()) {
            const int top = stack.back();
            const int child = head[size_t(top)];
            if (child == -1) {
                order.push_back(top);
                stack.pop_back();
            } else {
                head[size_t(top)] = next[size_t(child)];
                stack.push_back(child);
            }
        }
    }
    return order;
}

// AMD's fill-reducing order, then the elimination tree's postorder on top of it, so that every
// subtree is a contiguous range of columns and fundamental supernodes are contiguous.
std::vector<int> fill_reducing_order(const SparseMatrix& A) {
    const int n = int(A.rows());
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> amd_inverse;
    {
        // The self-adjoint overload copies the pattern once; the general one would symmetrize a
        // full copy as A^T + A, three matrices' worth of fresh memory.
        Eigen::AMDOrdering<int> amd;
        amd(A.selfadjointView<Eigen::Lower>(), amd_inverse);
    }
    std::vector<int> amd_new(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) amd_new[size_t(amd_inverse.indices()[k])] = k;
    const std::vector<int> post = postorder(elimination_tree(permuted_lower(A, amd_new)));
    std::vector<int> post_new(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) post_new[size_t(post[size_t(k)])] = k;
    std::vector<int> new_of_old(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) new_of_old[size_t(i)] = post_new[size_t(amd_new[size_t(i)])];
    return new_of_old;
}

// The supernodal elimination tree with each supernode's row structure.
struct Supernodes {
    std::vector<int> first;              // supernode s has columns [first[s], first[s + 1])
    std::vector<std::vector<int>> rows;  // rows below the supernode's diagonal block
    std::vector<int> parent;             // -1 for roots
};

// Nonzeros of each column of L, diagonal included, without forming L: a column's count is the
// number of row subtrees of the elimination tree that hold it, counted by the leaves of each row
// subtree and the least common ancestors of consecutive leaves (Gilbert, Ng and Peyton), in
// O(nnz(C) alpha(n)). C is given by its lower triangle with its columns in a postorder of the
// tree (as fill_reducing_order leaves them), so that each subtree is a range of columns.
std::vector<int> column_counts(const SparseMatrix& C, const std::vector<int>& parent) {
    const int n = int(C.rows());
    std::vector<int> count(size_t(n), 0), first_descendant(size_t(n), -1), max_first(size_t(n), -1),
        previous_leaf(size_t(n), -1), ancestor(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) {
        if (first_descendant[size_t(k)] == -1) count[size_t(k)] = 1;  // a leaf of the tree
        for (int j = k; j != -1 && first_descendant[size_t(j)] == -1; j = parent[size_t(j)])
            first_descendant[size_t(j)] = k;
        ancestor[size_t(k)] = k;
    }
    for (int j = 0; j < n; ++j) {
        if (parent[size_t(j)] != -1) --count[size_t(parent[size_t(j)])];
        for (SparseMatrix::InnerIterator it(C, j); it; ++it) {
            const int i = int(it.row());
            // j is a leaf of row i's subtree unless one of its descendants came before it.
            if (i <= j || first_descendant[size_t(j)] <= max_first[size_t(i)]) continue;
            max_first[size_t(i)] = first_descendant[size_t(j)];
            const int previous = previous_leaf[size_t(i)];
            previous_leaf[size_t(i)] = j;
            ++count[size_t(j)];
            if (previous == -1) continue;
            int lca = previous;  // of the previous leaf and j: the root of the previous leaf's set
            while (lca != ancestor[size_t(lca)]) lca = ancestor[size_t(lca)];
            for (int x = previous; x != lca;) {
                const int up = ancestor[size_t(x)];
                ancestor[size_t(x)] = lca;
                x = up;
            }
            --count[size_t(lca)];
        }
        if (parent[size_t(j)] != -1) ancestor[size_t(j)] = parent[size_t(j)];
    }
    for (int j = 0; j < n; ++j)  // children precede their parents
        if (parent[size_t(j)] != -1) count[size_t(parent[size_t(j)])] += count[size_t(j)];
    return count;
}

// Symbolic factorization into fundamental supernodes: column j joins j - 1's supernode when
// j - 1 is j's only child and L(:, j - 1) has one entry more than L(:, j), which the column
// counts decide. Only the supernodes' row structures are formed: supernode s of columns
// [f, l] holds the rows below l of C(:, f..l) and of its children's structures. That is the
// size of the supernodal factor's index, a small fraction of L's entries.
Supernodes fundamental_supernodes(const SparseMatrix& C, const std::vector<int>& parent) {
    const int n = int(C.rows());
    const std::vector<int> count = column_counts(C, parent);
    std::vector<int> child_count(size_t(n), 0);
    for (int j = 0; j < n; ++j)
        if (parent[size_t(j)] >= 0) ++child_count[size_t(parent[size_t(j)])];
    Supernodes fundamental;
    std::vector<int> supernode_of(static_cast<size_t>(n));
    for (int j = 0; j < n; ++j) {
        const bool joins = j > 0 && parent[size_t(j - 1)] == j && child_count[size_t(j)] == 1 &&
                           count[size_t(j - 1)] == count[size_t(j)] + 1;
        if (!joins) fundamental.first.push_back(j);
        supernode_of[size_t(j)] = int(fundamental.first.size()) - 1;
    }
    const int S = int(fundamental.first.size());
    fundamental.first.push_back(n);
    fundamental.rows.resize(static_cast<size_t>(S));
    fundamental.parent.assign(static_cast<size_t>(S), -1);
    // Children of each supernode as linked lists; a child always precedes its parent.
    std::vector<int> first_child(size_t(S), -1), next_sibling(size_t(S), -1);
    for (int s = 0; s < S; ++s) {
        const int last = fundamental.first[size_t(s) + 1] - 1;
        if (parent[size_t(last)] < 0) continue;
        const int p = supernode_of[size_t(parent[size_t(last)])];
        fundamental.parent[size_t(s)] = p;
        next_sibling[size_t(s)] = first_child[size_t(p)];
        first_child[size_t(p)] = s;
    }
    std::vector<int> mark(size_t(n), -1);
    for (int s = 0; s < S; ++s) {
        const int last = fundamental.first[size_t(s) + 1] - 1;
        std::vector<int>& rows = fundamental.rows[size_t(s)];
        rows.reserve(size_t(count[size_t(last)] - 1));
        auto take = [&](int i) {
            if (i > last && mark[size_t(i)] != s) {
                mark[size_t(i)] = s;
                rows.push_back(i);
            }
        };
        for (int j = fundamental.first[size_t(s)]; j <= last; ++j)
            for (SparseMatrix::InnerIterator it(C, j); it; ++it) take(int(it.row()));
        for (int c = first_child[size_t(s)]; c != -1; c = next_sibling[size_t(c)])
            for (int i : fundamental.rows[size_t(c)]) take(i);
        std::sort(rows.begin(), rows.end());
    }
    return fundamental;
}

// Whether a child supernode of kc columns and rc rows below them merges into its parent (kp, rp),
// given the explicit zeros each already holds; `zeros` is set to those of the merged block.
bool worth_merging(long kc, long rc, long zeros_c, long kp, long rp, long zeros_p, long& zeros) {
    auto dense_size = [](long k, long r) { return k * (k + 1) / 2 + k * r; };
    const long after = dense_size(kc + kp, rp);
    zeros = zeros_c + zeros_p + after - dense_size(kc, rc) - dense_size(kp, rp);
    const double fraction = double(zeros) / double(after);
    const long k = kc + kp;
    return k <= 4 || (k <= 16 && fraction < 0.8) || (k <= 48 && fraction < 0.1) || fraction < 0.05;
}

// Relaxed amalgamation: merge a supernode into its parent when it immediately precedes it
// (the parent's last child, in postorder) and the merged dense block adds few explicit zeros.
// Fewer, larger dense blocks run much faster than many tiny ones.
Supernodes amalgamated(Supernodes fundamental, int n) {
    const int S = int(fundamental.rows.size());
    const std::vector<int>& first = fundamental.first;
    std::vector<std::vector<int>>& rows = fundamental.rows;
    std::vector<int> group_first(static_cast<size_t>(S)), absorbed_into(static_cast<size_t>(S), -1);
    std::vector<long> zeros(static_cast<size_t>(S), 0);
    std::vector<int> heads;  // group heads (topmost old supernode of each group), in column order
    for (int s = 0; s < S; ++s) {
        group_first[size_t(s)] = first[size_t(s)];
        while (!heads.empty() && fundamental.parent[size_t(heads.back())] == s) {
            const int c = heads.back();
            long z = 0;
            if (!worth_merging(first[size_t(c) + 1] - group_first[size_t(c)], long(rows[size_t(c)].size()),
                               zeros[size_t(c)], first[size_t(s) + 1] - group_first[size_t(s)],
                               long(rows[size_t(s)].size()), zeros[size_t(s)], z))
                break;
            group_first[size_t(s)] = group_first[size_t(c)];
            zeros[size_t(s)] = z;
            absorbed_into[size_t(c)] = s;
            std::vector<int>().swap(rows[size_t(c)]);
            heads.pop_back();
        }
        heads.push_back(s);
    }
    std::vector<int> group_index(static_cast<size_t>(S), -1);
    for (size_t g = 0; g < heads.size(); ++g) group_index[size_t(heads[g])] = int(g);
    auto head_of = [&](int x) {
        while (absorbed_into[size_t(x)] >= 0) x = absorbed_into[size_t(x)];
        return x;
    };
    Supernodes merged;
    for (int h : heads) {
        merged.first.push_back(group_first[size_t(h)]);
        merged.rows.push_back(std::move(rows[size_t(h)]));
        const int p = fundamental.parent[size_t(h)];
        merged.parent.push_back(p >= 0 ? group_index[size_t(head_of(p))] : -1);
    }
    merged.first.push_back(n);
    return merged;
}

}  // namespace

std::vector<int> factor_column_counts(const SparseMatrix& lower) {
    const int n = int(lower.rows());
    // Relabelled in a postorder of the elimination tree, which column_counts needs; the
    // relabelling is an equivalent ordering, so every column keeps its count.
    const std::vector<int> post = postorder(elimination_tree(lower));
    std::vector<int> new_of_old(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) new_of_old[size_t(post[size_t(k)])] = k;
    const SparseMatrix C = permuted_lower(lower, new_of_old);
    const std::vector<int> counts = column_counts(C, elimination_tree(C));
    std::vector<int> by_old(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) by_old[size_t(i)] = counts[size_t(new_of_old[size_t(i)])];
    return by_old;
}

bool SparseCholesky::same_pattern(const SparseMatrix& A) const {
    if (int(A.rows()) != n_ || A.cols() != A.rows() || !A.isCompressed() ||
        size_t(A.nonZeros()) != pattern_inner_.size() || pattern_outer_.size() != size_t(n_) + 1)
        return false;
    return std::equal(pattern_outer_.begin(), pattern_outer_.end(), A.outerIndexPtr()) &&
           std::equal(pattern_inner_.begin(), pattern_inner_.end(), A.innerIndexPtr());
}

bool SparseCholesky::compute(const SparseMatrix& A) {
    // Newton's method and other repeated solves factor matrices of one sparsity pattern many
    // times: the ordering and the symbolic factorization depend on the pattern only.
    if (!same_pattern(A)) analyze(A);
    return factorize(A);
}

void SparseCholesky::analyze(const SparseMatrix& A) {
    n_ = int(A.rows());
    // Released first so that the previous pattern's structure and the new one never coexist.
    first_.clear();
    rows_.clear();
    blocks_.clear();
    pattern_outer_.clear();
    pattern_inner_.clear();
    // 1. Fill-reducing order in postorder; 2. symbolic factorization into supernodes.
    new_of_old_ = fill_reducing_order(A);
    const SparseMatrix C = permuted_lower(A, new_of_old_);
    Supernodes supernodes = amalgamated(fundamental_supernodes(C, elimination_tree(C)), n_);
    first_ = std::move(supernodes.first);
    rows_ = std::move(supernodes.rows);
    super_parent_ = std::move(supernodes.parent);
    child_count_.assign(rows_.size(), 0);
    for (int p : super_parent_)
        if (p >= 0) ++child_count_[size_t(p)];
    schedule_subtrees();
    if (A.isCompressed()) {
        pattern_outer_.assign(A.outerIndexPtr(), A.outerIndexPtr() + n_ + 1);
        pattern_inner_.assign(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
    }
}

namespace {

// Flops of factoring supernode s's front (k columns, r rows below): LLT, solve, rank-k update.
double front_work(long k, long r) {
    return double(k) * double(k) * double(k) / 3.0 + double(k) * double(k) * double(r) +
           double(k) * double(r) * double(r);
}

}  // namespace

// Picks subtrees for the threads: starting from the roots, the heaviest subtree is replaced by
// its children (its root joins the supernodes done last) until it weighs less than a third of
// all subtrees left, and those are dealt to the threads heaviest first, each to the least
// loaded. Matrices too small to gain from threads keep one subtree list.
void SparseCholesky::schedule_subtrees() {
    const int G = int(rows_.size());
    std::vector<double> work(static_cast<size_t>(G));
    subtree_first_.resize(size_t(G));
    for (int s = 0; s < G; ++s) subtree_first_[size_t(s)] = s;
    double total = 0.0;
    for (int s = 0; s < G; ++s) {
        work[size_t(s)] += front_work(first_[size_t(s) + 1] - first_[size_t(s)], long(rows_[size_t(s)].size()));
        total += front_work(first_[size_t(s) + 1] - first_[size_t(s)], long(rows_[size_t(s)].size()));
        const int p = super_parent_[size_t(s)];
        if (p >= 0) {
            work[size_t(p)] += work[size_t(s)];  // children precede parents: work becomes the subtree's
            subtree_first_[size_t(p)] = std::min(subtree_first_[size_t(p)], subtree_first_[size_t(s)]);
        }
    }
    std::vector<std::vector<int>> children(static_cast<size_t>(G));
    std::vector<int> candidates;
    for (int s = 0; s < G; ++s) {
        const int p = super_parent_[size_t(s)];
        if (p >= 0)
            children[size_t(p)].push_back(s);
        else
            candidates.push_back(s);
    }
    const int threads = resolve_threads(0);
    constexpr double kParallelFlops = 2e7;  // below this a thread would start for too little work
    const bool parallel = threads > 1 && total >= kParallelFlops;
    thread_subtrees_.assign(size_t(parallel ? threads : 1), {});
    above_subtrees_.clear();
    subtree_root_.assign(size_t(G), 0);
    if (!parallel) {
        for (int root : candidates) thread_subtrees_[0].push_back(root);
    } else {
        double left = 0.0;
        for (int c : candidates) left += work[size_t(c)];
        for (int round = 0; round < 4 * G; ++round) {
            const auto heaviest = std::max_element(candidates.begin(), candidates.end(),
                                                   [&](int a, int b) { return work[size_t(a)] < work[size_t(b)]; });
            const int h = *heaviest;
            if (work[size_t(h)] <= left / 3.0 || children[size_t(h)].empty()) break;
            candidates.erase(heaviest);
            above_subtrees_.push_back(h);
            left -= work[size_t(h)];
            for (int c : children[size_t(h)]) {
                candidates.push_back(c);
                left += work[size_t(c)];
            }
        }
        std::sort(candidates.begin(), candidates.end(),
                  [&](int a, int b) { return work[size_t(a)] > work[size_t(b)]; });
        std::vector<double> load(static_cast<size_t>(threads), 0.0);
        for (int c : candidates) {
            const size_t t = size_t(std::min_element(load.begin(), load.end()) - load.begin());
            load[t] += work[size_t(c)];
            thread_subtrees_[t].push_back(c);
        }
        std::sort(above_subtrees_.begin(), above_subtrees_.end());  // postorder among themselves
    }
    above_index_.assign(size_t(n_), -1);
    above_columns_ = 0;
    for (int a : above_subtrees_)
        for (int j = first_[size_t(a)]; j < first_[size_t(a) + 1]; ++j) above_index_[size_t(j)] = above_columns_++;
    subtree_children_.assign(size_t(G), 0);
    for (const std::vector<int>& roots : thread_subtrees_)
        for (int root : roots)
            if (super_parent_[size_t(root)] >= 0) {
                subtree_root_[size_t(root)] = 1;
                ++subtree_children_[size_t(super_parent_[size_t(root)])];
            }
}

// One thread's state: its frontal workspace, the row positions of the current front, and the
// update matrices of the supernodes it factored whose parents it has not reached yet; the
// subtree roots' update matrices go to the shared `root_updates` (one slot per supernode).
struct SparseCholesky::Front {
    std::vector<Eigen::MatrixXd>* root_updates = nullptr;
    struct Update {
        Eigen::MatrixXd matrix;  // lower triangle used
        int supernode;
    };
    std::vector<double> workspace;
    std::vector<int> position;
    std::vector<Update> stack;
};

bool SparseCholesky::factor_supernode(int s, const SparseMatrix& C, Front& front) {
    const int f = first_[size_t(s)], l = first_[size_t(s) + 1], k = l - f;
    const std::vector<int>& R = rows_[size_t(s)];
    const int r = int(R.size()), m = k + r;
    std::vector<int>& position = front.position;
    for (int t = 0; t < k; ++t) position[size_t(f + t)] = t;
    for (int t = 0; t < r; ++t) position[size_t(R[size_t(t)])] = k + t;
    if (front.workspace.size() < size_t(m) * size_t(m)) front.workspace.resize(size_t(m) * size_t(m));
    Eigen::Map<Eigen::MatrixXd> F(front.workspace.data(), m, m);
    F.setZero();
    for (int j = f; j < l; ++j)
        for (SparseMatrix::InnerIterator it(C, j); it; ++it) F(position[size_t(it.row())], j - f) += it.value();
    auto assemble = [&](const Eigen::MatrixXd& update, int child) {
        const std::vector<int>& Rc = rows_[size_t(child)];
        const int rc = int(Rc.size());
        for (int b = 0; b < rc; ++b) {
            const int pb = position[size_t(Rc[size_t(b)])];
            for (int a = b; a < rc; ++a) F(position[size_t(Rc[size_t(a)])], pb) += update(a, b);
        }
    };
    // Children in this thread's subtree are on its stack, the last ones pushed; the roots of
    // other threads' subtrees left theirs in root_updates.
    const int stacked = child_count_[size_t(s)] - subtree_children_[size_t(s)];
    for (int c = 0; c < stacked; ++c) {
        assemble(front.stack.back().matrix, front.stack.back().supernode);
        front.stack.pop_back();
    }
    if (subtree_children_[size_t(s)] > 0)
        for (int c = subtree_first_[size_t(s)]; c < s; ++c)
            if (subtree_root_[size_t(c)] && super_parent_[size_t(c)] == s) {
                std::vector<Eigen::MatrixXd>& root_updates = *front.root_updates;
                assemble(root_updates[size_t(c)], c);
                Eigen::MatrixXd().swap(root_updates[size_t(c)]);
            }
    Eigen::Ref<Eigen::MatrixXd> diagonal = F.topLeftCorner(k, k);
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(diagonal);
    if (llt.info() != Eigen::Success) return false;
    if (r > 0) {
        auto L21 = F.bottomLeftCorner(r, k);
        F.topLeftCorner(k, k).triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(L21);
        if (super_parent_[size_t(s)] >= 0) {
            Eigen::MatrixXd update = F.bottomRightCorner(r, r);
            update.selfadjointView<Eigen::Lower>().rankUpdate(L21, -1.0);
            if (subtree_root_[size_t(s)])
                (*front.root_updates)[size_t(s)] = std::move(update);
            else
                front.stack.push_back({std::move(update), s});
        }
    }
    blocks_[size_t(s)] = F.leftCols(k);
    return true;
}

bool SparseCholesky::factorize(const SparseMatrix& A) {
    tune_eigen_blocking();  // the supernodes' dense kernels
    // 3. Numeric factorization, multifrontal: supernodes in postorder, children's update
    //    matrices on a stack; the scheduled subtrees first, one list per thread, then the
    //    supernodes above them.
    const SparseMatrix C = permuted_lower(A, new_of_old_);
    const int G = int(rows_.size());
    blocks_.assign(static_cast<size_t>(G), Eigen::MatrixXd());
    std::vector<Eigen::MatrixXd> root_updates(static_cast<size_t>(G));
    const int lists = int(thread_subtrees_.size());
    std::vector<char> ok(static_cast<size_t>(lists), 1);
    parallel_team(lists, [&](int member, int team, TeamBarrier&) {
        Front front;
        front.root_updates = &root_updates;
        front.position.assign(size_t(n_), -1);
        for (int list = member; list < lists; list += team)
            for (int root : thread_subtrees_[size_t(list)])
                for (int s = subtree_first_[size_t(root)]; s <= root && ok[size_t(list)]; ++s)
                    if (!factor_supernode(s, C, front)) ok[size_t(list)] = 0;
    });
    if (std::find(ok.begin(), ok.end(), 0) != ok.end()) return false;
    Front front;
    front.root_updates = &root_updates;
    front.position.assign(size_t(n_), -1);
    for (int s : above_subtrees_)
        if (!factor_supernode(s, C, front)) return false;
    return true;
}

long SparseCholesky::factor_nonzeros() const {
    long nnz = 0;
    for (const auto& b : blocks_) nnz += long(b.rows()) * long(b.cols());
    return nnz;
}

// Forward and backward substitution for C right-hand sides in one pass over the factor each
// way. Eigen's matrix products would pack every supernode's block for a product with C columns,
// which costs as much as the product; here each entry of L is read once and used C times, and
// the right-hand sides are rows of C contiguous values. The scheduled subtrees run on the
// threads as in the factorization: going forward, a subtree's updates to the rows of the
// supernodes above all subtrees are summed in a buffer per thread, added in after; going
// backward, the supernodes above come first and every subtree only reads them.
template <int C>
void SparseCholesky::substitute(double* y) const {
    auto forward = [&](int s, double* above_delta, std::vector<double>& buffer) {
        const int f = first_[size_t(s)], k = first_[size_t(s) + 1] - f;
        const std::vector<int>& R = rows_[size_t(s)];
        const int r = int(R.size()), m = k + r;
        buffer.assign(size_t(r) * C, 0.0);
        const double* B = blocks_[size_t(s)].data();
        for (int j = 0; j < k; ++j) {
            const double* column = B + size_t(j) * size_t(m);
            double* xj = y + size_t(f + j) * C;
            double x[C];
            for (int q = 0; q < C; ++q) x[q] = xj[q] / column[j];
            for (int q = 0; q < C; ++q) xj[q] = x[q];
            for (int i = j + 1; i < k; ++i)
                for (int q = 0; q < C; ++q) y[size_t(f + i) * C + q] -= column[i] * x[q];
            double* acc = buffer.data();
            for (int t = 0; t < r; ++t)
                for (int q = 0; q < C; ++q) acc[size_t(t) * C + q] -= column[k + t] * x[q];
        }
        for (int t = 0; t < r; ++t) {
            const int row = R[size_t(t)], above = above_delta ? above_index_[size_t(row)] : -1;
            double* target = above >= 0 ? above_delta + size_t(above) * C : y + size_t(row) * C;
            for (int q = 0; q < C; ++q) target[q] += buffer[size_t(t) * C + q];
        }
    };
    auto backward = [&](int s, std::vector<double>& buffer) {
        const int f = first_[size_t(s)], k = first_[size_t(s) + 1] - f;
        const std::vector<int>& R = rows_[size_t(s)];
        const int r = int(R.size()), m = k + r;
        buffer.resize(size_t(r) * C);
        for (int t = 0; t < r; ++t)
            for (int q = 0; q < C; ++q) buffer[size_t(t) * C + q] = y[size_t(R[size_t(t)]) * C + q];
        const double* B = blocks_[size_t(s)].data();
        for (int j = k - 1; j >= 0; --j) {
            const double* column = B + size_t(j) * size_t(m);
            double x[C];
            for (int q = 0; q < C; ++q) x[q] = y[size_t(f + j) * C + q];
            for (int i = j + 1; i < k; ++i)
                for (int q = 0; q < C; ++q) x[q] -= column[i] * y[size_t(f + i) * C + q];
            const double* g = buffer.data();
            for (int t = 0; t < r; ++t)
                for (int q = 0; q < C; ++q) x[q] -= column[k + t] * g[size_t(t) * C + q];
            for (int q = 0; q < C; ++q) y[size_t(f + j) * C + q] = x[q] / column[j];
        }
    };
    const int lists = int(thread_subtrees_.size());
    std::vector<std::vector<double>> above_delta(static_cast<size_t>(lists));
    parallel_team(lists, [&](int member, int team, TeamBarrier&) {
        std::vector<double> buffer;
        for (int list = member; list < lists; list += team) {
            std::vector<double>& delta = above_delta[size_t(list)];
            delta.assign(size_t(above_columns_) * C, 0.0);
            for (int root : thread_subtrees_[size_t(list)])
                for (int s = subtree_first_[size_t(root)]; s <= root; ++s) forward(s, delta.data(), buffer);
        }
    });
    for (int column = 0; column < n_; ++column) {
        const int above = above_index_[size_t(column)];
        if (above < 0) continue;
        for (const std::vector<double>& delta : above_delta)
            for (int q = 0; q < C; ++q) y[size_t(column) * C + q] += delta[size_t(above) * C + q];
    }
    std::vector<double> buffer;
    for (int s : above_subtrees_) forward(s, nullptr, buffer);
    for (auto s = above_subtrees_.rbegin(); s != above_subtrees_.rend(); ++s) backward(*s, buffer);
    parallel_team(lists, [&](int member, int team, TeamBarrier&) {
        std::vector<double> own;
        for (int list = member; list < lists; list += team)
            for (int root : thread_subtrees_[size_t(list)])
                for (int s = root; s >= subtree_first_[size_t(root)]; --s) backward(s, own);
    });
}

template <int C>
Eigen::MatrixXd SparseCholesky::solve_few(const Eigen::MatrixXd& b) const {
    std::vector<double> y(size_t(n_) * C);
    for (int i = 0; i < n_; ++i)
        for (int q = 0; q < C; ++q) y[size_t(new_of_old_[size_t(i)]) * C + q] = b(i, q);
    substitute<C>(y.data());
    Eigen::MatrixXd out(n_, C);
    for (int i = 0; i < n_; ++i)
        for (int q = 0; q < C; ++q) out(i, q) = y[size_t(new_of_old_[size_t(i)]) * C + q];
    return out;
}

Eigen::MatrixXd SparseCholesky::solve(const Eigen::MatrixXd& b) const {
    switch (b.cols()) {
        case 1:
            return solve_few<1>(b);
        case 2:
            return solve_few<2>(b);
        case 3:
            return solve_few<3>(b);
        case 4:
            return solve_few<4>(b);
        default:
            break;
    }
    const int S = int(blocks_.size());
    Eigen::MatrixXd y(n_, b.cols());
    for (int i = 0; i < n_; ++i) y.row(new_of_old_[size_t(i)]) = b.row(i);
    Eigen::MatrixXd gathered;
    for (int s = 0; s < S; ++s) {
        const int f = first_[size_t(s)], k = first_[size_t(s) + 1] - f;
        const Eigen::MatrixXd& B = blocks_[size_t(s)];
        auto x = y.middleRows(f, k);
        B.topRows(k).triangularView<Eigen::Lower>().solveInPlace(x);
        const std::vector<int>& R = rows_[size_t(s)];
        if (R.empty()) continue;
        gathered.noalias() = B.bottomRows(Eigen::Index(R.size())) * x;
        for (size_t t = 0; t < R.size(); ++t) y.row(R[t]) -= gathered.row(Eigen::Index(t));
    }
    for (int s = S - 1; s >= 0; --s) {
        const int f = first_[size_t(s)], k = first_[size_t(s) + 1] - f;
        const Eigen::MatrixXd& B = blocks_[size_t(s)];
        auto x = y.middleRows(f, k);
        const std::vector<int>& R = rows_[size_t(s)];
        if (!R.empty()) {
            gathered.resize(Eigen::Index(R.size()), y.cols());
            for (size_t t = 0; t < R.size(); ++t) gathered.row(Eigen::Index(t)) = y.row(R[t]);
            x.noalias() -= B.bottomRows(Eigen::Index(R.size())).transpose() * gathered;
        }
        B.topRows(k).triangularView<Eigen::Lower>().transpose().solveInPlace(x);
    }
    Eigen::MatrixXd out(n_, b.cols());
    for (int i = 0; i < n_; ++i) out.row(i) = y.row(new_of_old_[size_t(i)]);
    return out;
}

Eigen::VectorXd SparseCholesky::solve(const Eigen::VectorXd& b) const {
    return solve(Eigen::MatrixXd(b)).col(0);
}

}  // namespace smap::conformal
