#include "signature/assignment.h"

#include "core/error.h"

#include <cmath>
#include <limits>
#include <string>

namespace smap::signature {

Assignment solve_assignment(const std::vector<double>& cost, int rows, int columns) {
    if (rows < 0 || columns < 0 || size_t(rows) * size_t(columns) != cost.size())
        fail(SMAP_ERROR_INVALID_ARGUMENT, "assignment: a " + std::to_string(rows) + " x " + std::to_string(columns) +
                                              " matrix needs that many costs, got " + std::to_string(cost.size()));
    for (int i = 0; i < rows; ++i)
        for (int j = 0; j < columns; ++j)
            if (!std::isfinite(cost[size_t(i) * size_t(columns) + size_t(j)]))
                fail(SMAP_ERROR_INVALID_ARGUMENT, "assignment: the cost of row " + std::to_string(i) + ", column " +
                                                      std::to_string(j) + " is not finite");
    Assignment result;
    result.column_of_row.assign(size_t(rows), -1);
    if (rows == 0 || columns == 0) return result;
    // Rows of the working matrix are the smaller side, so every one of them is assigned.
    const bool transposed = rows > columns;
    const int n = transposed ? columns : rows, m = transposed ? rows : columns;
    const auto c = [&](int i, int j) {  // 1-based in the working matrix
        return transposed ? cost[size_t(j - 1) * size_t(columns) + size_t(i - 1)]
                          : cost[size_t(i - 1) * size_t(columns) + size_t(j - 1)];
    };
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    std::vector<double> u(size_t(n) + 1, 0.0), v(size_t(m) + 1, 0.0);
    std::vector<int> row_of_column(size_t(m) + 1, 0), way(size_t(m) + 1, 0);
    for (int i = 1; i <= n; ++i) {
        // Grow a shortest augmenting path from row i (column 0 is the virtual start).
        row_of_column[0] = i;
        int j0 = 0;
        std::vector<double> slack(size_t(m) + 1, kInfinity);
        std::vector<char> used(size_t(m) + 1, 0);
        do {
            used[size_t(j0)] = 1;
            const int i0 = row_of_column[size_t(j0)];
            double delta = kInfinity;
            int j1 = 0;
            for (int j = 1; j <= m; ++j) {
                if (used[size_t(j)]) continue;
                const double reduced = c(i0, j) - u[size_t(i0)] - v[size_t(j)];
                if (reduced < slack[size_t(j)]) {
                    slack[size_t(j)] = reduced;
                    way[size_t(j)] = j0;
                }
                if (slack[size_t(j)] < delta) {
                    delta = slack[size_t(j)];
                    j1 = j;
                }
            }
            for (int j = 0; j <= m; ++j) {
                if (used[size_t(j)]) {
                    u[size_t(row_of_column[size_t(j)])] += delta;
                    v[size_t(j)] -= delta;
                } else {
                    slack[size_t(j)] -= delta;
                }
            }
            j0 = j1;
        } while (row_of_column[size_t(j0)] != 0);
        do {  // flip the path
            const int j1 = way[size_t(j0)];
            row_of_column[size_t(j0)] = row_of_column[size_t(j1)];
            j0 = j1;
        } while (j0 != 0);
    }
    for (int j = 1; j <= m; ++j) {
        const int i = row_of_column[size_t(j)];
        if (i == 0) continue;
        if (transposed)
            result.column_of_row[size_t(j - 1)] = i - 1;
        else
            result.column_of_row[size_t(i - 1)] = j - 1;
    }
    for (int i = 0; i < rows; ++i)
        if (result.column_of_row[size_t(i)] >= 0)
            result.total_cost += cost[size_t(i) * size_t(columns) + size_t(result.column_of_row[size_t(i)])];
    return result;
}

}  // namespace smap::signature
