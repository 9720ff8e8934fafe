// smap signature: optimal one-to-one assignment (the Hungarian algorithm).
//
// Input: a rows x columns cost matrix (row-major, finite values). Output: for each row its column,
// or -1 when there are more rows than columns and the row is left out; every column used at most
// once and the total cost minimal among all such assignments of min(rows, columns) pairs. The
// shortest-augmenting-path form with row and column potentials (Kuhn-Munkres, Jonker-Volgenant
// style), O(n^2 m) for n = min(rows, columns), m = max; exact for any real costs (no tolerance).
// SMAP_ERROR_INVALID_ARGUMENT for a non-finite cost (naming its row and column) or a size that
// disagrees with the matrix.
#pragma once

#include <vector>

namespace smap::signature {

struct Assignment {
    std::vector<int> column_of_row;
    double total_cost = 0.0;
};

Assignment solve_assignment(const std::vector<double>& cost, int rows, int columns);

}  // namespace smap::signature
