// Shared helpers for the topology tests.
#pragma once

#include "mesh/connectivity.h"
#include "mesh/mesh.h"
#include "topology/intersection_number.h"

#include <cmath>
#include <vector>

namespace smap::test {

// Determinant of a small integer matrix by Gaussian elimination with partial pivoting, rounded.
inline long integer_determinant(const std::vector<std::vector<int>>& m) {
    const size_t n = m.size();
    std::vector<std::vector<double>> a(n, std::vector<double>(n));
    for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < n; ++j) a[i][j] = m[i][j];
    double det = 1.0;
    for (size_t col = 0; col < n; ++col) {
        size_t pivot = col;
        for (size_t r = col + 1; r < n; ++r)
            if (std::abs(a[r][col]) > std::abs(a[pivot][col])) pivot = r;
        if (std::abs(a[pivot][col]) < 1e-12) return 0;
        if (pivot != col) {
            std::swap(a[pivot], a[col]);
            det = -det;
        }
        det *= a[col][col];
        for (size_t r = col + 1; r < n; ++r) {
            const double factor = a[r][col] / a[col][col];
            for (size_t j = col; j < n; ++j) a[r][j] -= factor * a[col][j];
        }
    }
    return std::lround(det);
}

// All pairwise intersection numbers, both orders computed (so antisymmetry is a real check).
inline std::vector<std::vector<int>> full_intersection_matrix(const Connectivity& c,
                                                              const std::vector<std::vector<int>>& curves) {
    std::vector<std::vector<int>> m(curves.size(), std::vector<int>(curves.size()));
    for (size_t i = 0; i < curves.size(); ++i)
        for (size_t j = 0; j < curves.size(); ++j) m[i][j] = topology::intersection_number(c, curves[i], curves[j]);
    return m;
}

inline bool antisymmetric(const std::vector<std::vector<int>>& m) {
    for (size_t i = 0; i < m.size(); ++i)
        for (size_t j = 0; j < m.size(); ++j)
            if (m[i][j] != -m[j][i]) return false;
    return true;
}

}  // namespace smap::test
