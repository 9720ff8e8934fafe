#include "conformal/cholesky.h"
#include "core/parallel.h"
#include "mesh/geometry.h"
#include "mesh/primitives.h"

#include <doctest.h>

#include <Eigen/SparseCholesky>

#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

using namespace smap;

namespace {

// L + diag(shift * mass): symmetric positive definite, with the pattern of the Laplacian.
SparseMatrix shifted_laplacian(const Mesh& mesh, double shift) {
    SparseMatrix A = cotan_laplacian(mesh) + shift * lumped_mass(mesh);
    A.makeCompressed();
    return SparseMatrix(A.triangularView<Eigen::Lower>());
}

double solve_error(const conformal::SparseCholesky& cholesky, const SparseMatrix& lower, const Eigen::VectorXd& x) {
    const SparseMatrix full = lower.selfadjointView<Eigen::Lower>();
    const Eigen::VectorXd b = full * x;
    return (cholesky.solve(b) - x).lpNorm<Eigen::Infinity>() / x.lpNorm<Eigen::Infinity>();
}

}  // namespace

TEST_SUITE("conformal") {

TEST_CASE("cholesky_refactoring_a_matrix_of_the_same_pattern_solves_it_exactly") {
    // The second and third factorizations reuse the first one's ordering and symbolic
    // factorization; each must solve its own matrix, not the first one's.
    const Mesh mesh = make_icosphere(1.0, 4);
    const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(mesh.vertex_count(), -1.0, 2.0);
    conformal::SparseCholesky reused;
    for (double shift : {1.0, 10.0, 0.01}) {
        const SparseMatrix A = shifted_laplacian(mesh, shift);
        REQUIRE(reused.compute(A));
        CHECK(reused.factorization_threads() == 1);  // too little work to start a thread for
        conformal::SparseCholesky fresh;
        REQUIRE(fresh.compute(A));
        CAPTURE(shift);
        CHECK(solve_error(reused, A, x) < 1e-9);
        CHECK((reused.solve(Eigen::VectorXd(x)) - fresh.solve(Eigen::VectorXd(x))).lpNorm<Eigen::Infinity>() <
              1e-12 * fresh.solve(Eigen::VectorXd(x)).lpNorm<Eigen::Infinity>());
    }
    // A different pattern (another mesh) is analyzed afresh.
    const Mesh other = make_torus(1.0, 0.4, 24);
    const SparseMatrix B = shifted_laplacian(other, 1.0);
    REQUIRE(reused.compute(B));
    CHECK(reused.rows() == other.vertex_count());
    CHECK(solve_error(reused, B, Eigen::VectorXd::Ones(other.vertex_count())) < 1e-9);
    // Not positive definite: refused, also on a reused analysis.
    REQUIRE(reused.compute(B));
    CHECK_FALSE(reused.compute(SparseMatrix(-B)));
}

TEST_CASE("cholesky_solves_every_number_of_right_hand_sides_as_a_reference_factorization") {
    // One to four columns take the substitution that reads the factor once for all of them,
    // more take the blocked products; both must agree with Eigen's simplicial factorization,
    // column by column, to the conditioning of the system.
    const Mesh mesh = make_icosphere(1.0, 5);
    const SparseMatrix A = shifted_laplacian(mesh, 0.1);
    conformal::SparseCholesky cholesky;
    REQUIRE(cholesky.compute(A));
    Eigen::SimplicialLLT<SparseMatrix, Eigen::Lower> reference(A);
    REQUIRE(reference.info() == Eigen::Success);
    const int n = mesh.vertex_count();
    for (int columns : {1, 2, 3, 4, 6}) {
        Eigen::MatrixXd b(n, columns);
        for (int q = 0; q < columns; ++q)
            for (int i = 0; i < n; ++i) b(i, q) = std::sin(0.37 * i + q) + 0.1 * q;
        const Eigen::MatrixXd x = cholesky.solve(b);
        const Eigen::MatrixXd expected = reference.solve(b);
        CAPTURE(columns);
        REQUIRE(x.cols() == columns);
        CHECK((x - expected).lpNorm<Eigen::Infinity>() < 1e-10 * expected.lpNorm<Eigen::Infinity>());
        const SparseMatrix full = A.selfadjointView<Eigen::Lower>();
        CHECK((full * x - b).lpNorm<Eigen::Infinity>() < 1e-10 * b.lpNorm<Eigen::Infinity>());
    }
}

TEST_CASE("cholesky_split_between_threads_solves_as_the_reference_and_refuses_an_indefinite_matrix") {
    // Large enough for the subtrees of the elimination tree to be factored on every core.
    const Mesh mesh = make_icosphere(1.0, 6);
    const SparseMatrix A = shifted_laplacian(mesh, 0.1);
    conformal::SparseCholesky cholesky;
    REQUIRE(cholesky.compute(A));
    CHECK(cholesky.factorization_threads() == smap::resolve_threads(0));
    Eigen::SimplicialLLT<SparseMatrix, Eigen::Lower> reference(A);
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(mesh.vertex_count(), -1.0, 3.0);
    const Eigen::VectorXd expected = reference.solve(b);
    for (int round = 0; round < 3; ++round) {  // a refactorization reuses the schedule
        CAPTURE(round);
        CHECK((cholesky.solve(b) - expected).lpNorm<Eigen::Infinity>() < 1e-10 * expected.lpNorm<Eigen::Infinity>());
        REQUIRE(cholesky.compute(A));
    }
    // Indefinite matrices are refused, whichever thread meets the first bad pivot.
    CHECK_FALSE(cholesky.compute(SparseMatrix(-A)));
    SparseMatrix last_bad = A;
    last_bad.coeffRef(mesh.vertex_count() - 1, mesh.vertex_count() - 1) = -1e6;
    CHECK_FALSE(cholesky.compute(last_bad));
    REQUIRE(cholesky.compute(A));
    CHECK((cholesky.solve(b) - expected).lpNorm<Eigen::Infinity>() < 1e-10 * expected.lpNorm<Eigen::Infinity>());
}

TEST_CASE("cholesky_of_patterns_unlike_a_mesh_solves_as_the_reference") {
    // The symbolic factorization counts the columns of L from the elimination tree: a forest of
    // several components, a path (one supernode), an arrow (a dense last row) and random patterns
    // each give it another tree shape; every one must solve as Eigen's simplicial factorization.
    auto diagonally_dominant = [](int n, const std::vector<std::pair<int, int>>& edges) {
        std::vector<Eigen::Triplet<double>> t;
        Eigen::VectorXd diagonal = Eigen::VectorXd::Constant(n, 1.0);
        for (const auto& [i, j] : edges) {
            if (i == j) continue;
            const double w = -0.5 - 0.01 * ((i * 7 + j * 13) % 17);
            t.emplace_back(std::max(i, j), std::min(i, j), w);
            diagonal[i] -= w;
            diagonal[j] -= w;
        }
        for (int i = 0; i < n; ++i) t.emplace_back(i, i, diagonal[i]);
        SparseMatrix lower(n, n);
        lower.setFromTriplets(t.begin(), t.end());
        lower.makeCompressed();
        return lower;
    };
    std::vector<std::pair<std::string, SparseMatrix>> cases;
    {
        std::vector<std::pair<int, int>> e;  // three separate paths and an isolated vertex
        for (int c = 0; c < 3; ++c)
            for (int i = 0; i < 39; ++i) e.emplace_back(40 * c + i, 40 * c + i + 1);
        cases.emplace_back("forest", diagonally_dominant(121, e));
    }
    {
        std::vector<std::pair<int, int>> e;
        for (int i = 0; i + 1 < 500; ++i) e.emplace_back(i, i + 1);
        cases.emplace_back("path", diagonally_dominant(500, e));
    }
    {
        std::vector<std::pair<int, int>> e;
        for (int i = 0; i + 1 < 300; ++i) e.emplace_back(i, 299);
        cases.emplace_back("arrow", diagonally_dominant(300, e));
    }
    std::mt19937 rng(5);
    for (int density : {2, 6, 20}) {
        const int n = 700;
        std::uniform_int_distribution<int> vertex(0, n - 1);
        std::vector<std::pair<int, int>> e;
        for (int k = 0; k < density * n / 2; ++k) {
            const int i = vertex(rng);
            e.emplace_back(i, vertex(rng));
        }
        cases.emplace_back("random, " + std::to_string(density) + " per row", diagonally_dominant(n, e));
    }
    for (const auto& named : cases) {
        const std::string& name = named.first;  // not a structured binding: CAPTURE's lambda takes it
        const SparseMatrix& A = named.second;
        CAPTURE(name);
        conformal::SparseCholesky cholesky;
        REQUIRE(cholesky.compute(A));
        Eigen::SimplicialLLT<SparseMatrix, Eigen::Lower> reference(A);
        REQUIRE(reference.info() == Eigen::Success);
        const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 2.0);
        const Eigen::VectorXd expected = reference.solve(b);
        CHECK((cholesky.solve(b) - expected).lpNorm<Eigen::Infinity>() < 1e-12 * expected.lpNorm<Eigen::Infinity>());
        // The column counts, from the tree alone, against L's columns in Eigen's factor of the
        // same matrix in its own order (Eigen keeps the symbolic pattern, cancellations too).
        Eigen::SimplicialLLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>> natural(A);
        REQUIRE(natural.info() == Eigen::Success);
        const SparseMatrix L = natural.matrixL();
        const std::vector<int> counts = conformal::factor_column_counts(A);
        int wrong = 0;
        for (int j = 0; j < int(A.cols()); ++j) wrong += counts[size_t(j)] != int(L.col(j).nonZeros());
        CHECK(wrong == 0);
    }
}

}  // TEST_SUITE
