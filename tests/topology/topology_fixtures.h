// Shared helpers for the topology tests.
#pragma once

#include "mesh/connectivity.h"
#include "mesh/mesh.h"
#include "mesh/topology_summary.h"
#include "topology/intersection_number.h"

#include <Eigen/Dense>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace smap::test {

// What keeps `disk` (a cut of `surface`) from being one disk with the surface's holes: one
// component, one boundary loop more than the surface has, Euler characteristic 1 - holes; "" if
// nothing does.
inline std::string not_one_disk(const Mesh& surface, const Mesh& disk) {
    const TopologySummary d = summarize_topology(disk, Connectivity(disk));
    const int holes = summarize_topology(surface, Connectivity(surface)).boundary_loop_count;
    if (d.component_count == 1 && d.boundary_loop_count == 1 + holes && d.euler_characteristic == 1 - holes) return "";
    return std::to_string(d.component_count) + " components, " + std::to_string(d.boundary_loop_count) +
           " boundary loops, Euler characteristic " + std::to_string(d.euler_characteristic) + " for a surface with " +
           std::to_string(holes) + " holes";
}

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

// Linking number of two closed polygons counted from a generic projection: the signed
// crossings where `a` passes over `b` (independent of the solid-angle Gauss integral the
// library evaluates). Sign convention: +1 for a crossing whose directions (a', b') turn
// counter-clockwise seen from the viewer.
inline int crossing_linking_number(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    const Vec3 view = Vec3(0.2718281828, 0.5772156649, 0.7390851332).normalized();  // generic direction
    const Vec3 u = view.cross(Vec3(0.0, 0.0, 1.0)).normalized(), w = view.cross(u);
    auto flat = [&](const Vec3& p) { return Eigen::Vector2d(p.dot(u), p.dot(w)); };
    auto cross2 = [](const Eigen::Vector2d& x, const Eigen::Vector2d& y) { return x.x() * y.y() - x.y() * y.x(); };
    int total = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        const Vec3 &p0 = a[i], &p1 = a[(i + 1) % a.size()];
        const Eigen::Vector2d P = flat(p0), dP = flat(p1) - P;
        for (size_t j = 0; j < b.size(); ++j) {
            const Vec3 &q0 = b[j], &q1 = b[(j + 1) % b.size()];
            const Eigen::Vector2d Q = flat(q0), dQ = flat(q1) - Q;
            const double denominator = cross2(dP, dQ);
            if (denominator == 0.0) continue;
            // Half-open segments [start, end) so a crossing at a shared end counts once.
            const double s = cross2(Q - P, dQ) / denominator, t = cross2(Q - P, dP) / denominator;
            if (s < 0.0 || s >= 1.0 || t < 0.0 || t >= 1.0) continue;
            const double height_a = (p0 + s * (p1 - p0)).dot(view), height_b = (q0 + t * (q1 - q0)).dot(view);
            if (height_a > height_b) total += denominator > 0 ? 1 : -1;
        }
    }
    return total;
}

}  // namespace smap::test
