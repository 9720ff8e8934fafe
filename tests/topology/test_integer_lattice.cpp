// Exact integer lattices: kernels, primitive sets, completions and inverses against hand-made
// answers.
#include "core/error.h"
#include "topology/integer_lattice.h"

#include <doctest.h>

using namespace smap;
using namespace smap::topology;

namespace {

IntegerMatrix matrix(int rows, int cols, std::initializer_list<long long> entries) {
    IntegerMatrix m(rows, cols);
    auto it = entries.begin();
    for (int i = 0; i < rows; ++i)
        for (int j = 0; j < cols; ++j) m(i, j) = *it++;
    return m;
}

}  // namespace

TEST_SUITE("topology") {

TEST_CASE("integer_kernel_is_a_lattice_basis_not_only_a_rational_one") {
    // x + 2y + 3z = 0 over Z: the kernel is spanned by (2, -1, 0) and (3, 0, -1), which a
    // rational method might return as (4, -2, 0) and (3, 0, -1) (index 2).
    const IntegerMatrix a = matrix(1, 3, {1, 2, 3});
    const IntegerMatrix k = integer_kernel(a);
    REQUIRE(k.cols() == 2);
    CHECK((a * k).isZero());
    CHECK(is_primitive(k));
    IntegerVector y;
    CHECK(lattice_coordinates(k, (IntegerVector(3) << 2, -1, 0).finished(), y));
    CHECK(lattice_coordinates(k, (IntegerVector(3) << 3, 0, -1).finished(), y));
    CHECK(!lattice_coordinates(k, (IntegerVector(3) << 1, 1, 1).finished(), y));
    // Rank-deficient: a 2 x 4 of rank 1 has a rank-3 kernel.
    const IntegerMatrix b = matrix(2, 4, {2, 4, 0, 6, 1, 2, 0, 3});
    const IntegerMatrix kb = integer_kernel(b);
    CHECK(kb.cols() == 3);
    CHECK((b * kb).isZero());
    CHECK(is_primitive(kb));
}

TEST_CASE("primitive_vectors_complete_to_a_unimodular_basis") {
    // (2, 3) is primitive although neither unit vector completes it.
    const IntegerMatrix v = matrix(2, 1, {2, 3});
    CHECK(is_primitive(v));
    IntegerMatrix basis(2, 2);
    basis << v, complete_to_basis(v);
    CHECK(std::llabs(integer_determinant(basis)) == 1);
    // (2, 4) is not (its half is integral); neither are two vectors spanning index 2.
    CHECK(!is_primitive(matrix(2, 1, {2, 4})));
    CHECK(!is_primitive(matrix(3, 2, {1, 1, 1, -1, 0, 0})));
    CHECK(is_primitive(matrix(3, 2, {1, 1, 1, 0, 0, 0})));
    CHECK_THROWS_AS(complete_to_basis(matrix(2, 1, {2, 4})), Error);
}

TEST_CASE("integer_determinant_and_unimodular_inverse_are_exact") {
    const IntegerMatrix a = matrix(3, 3, {2, 3, 1, 1, 2, 1, 0, 1, 3});
    CHECK(integer_determinant(a) == 2);  // 2 (6 - 1) - 3 (3 - 0) + 1 (1 - 0)
    const IntegerMatrix u = matrix(3, 3, {1, 4, 7, 0, 1, 5, 2, 8, 15});
    REQUIRE(std::llabs(integer_determinant(u)) == 1);
    CHECK((u * unimodular_inverse(u)).isIdentity());
    CHECK(integer_determinant(matrix(2, 2, {1, 2, 2, 4})) == 0);
    CHECK_THROWS_AS(unimodular_inverse(matrix(2, 2, {2, 0, 0, 1})), Error);
}

}  // TEST_SUITE
