// Shapes and comparisons shared by the conformal-map tests.
#pragma once

#include "mesh/mesh.h"
#include "mesh/primitives.h"

#include <Eigen/Dense>

#include <cmath>
#include <vector>

namespace smap::test {

// Unit icosphere with the radius modulated by a smooth, non-convex bump field.
inline Mesh bumpy_sphere(int subdivisions) {
    Mesh m = make_icosphere(1.0, subdivisions);
    for (Vec3& p : m.positions) p *= 1.0 + 0.15 * std::sin(5 * p.x()) * std::sin(4 * p.y()) * std::sin(3 * p.z() + 0.5);
    return m;
}

// Planar unit disk pushed radially into a five-pointed star, r -> r (1 + 0.2 cos 5 theta): a
// non-convex domain.
inline Mesh star_disk(int resolution) {
    Mesh m = make_disk(1.0, resolution);
    for (Vec3& p : m.positions) {
        const double t = std::atan2(p.y(), p.x());
        p.head<2>() *= 1.0 + 0.2 * std::cos(5.0 * t);
    }
    return m;
}

// The vertex nearest to a point.
inline int nearest_vertex(const Mesh& m, const Vec3& q) {
    int best = 0;
    for (int v = 1; v < m.vertex_count(); ++v)
        if ((m.positions[size_t(v)] - q).squaredNorm() < (m.positions[size_t(best)] - q).squaredNorm()) best = v;
    return best;
}

// Rotation R minimizing sum |R a_i - b_i|^2 (Kabsch).
inline Eigen::Matrix3d best_rotation(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    for (size_t i = 0; i < a.size(); ++i) H += a[i] * b[i].transpose();
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
    if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) d(2, 2) = -1.0;
    return svd.matrixV() * d * svd.matrixU().transpose();
}

inline double max_distance(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
    double d = 0.0;
    for (size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
    return d;
}

}  // namespace smap::test
