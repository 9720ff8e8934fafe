// Shared solids, boundary conditions and interior samples for the volume tests.
#pragma once

#include "test_support.h"

#include "core/error.h"
#include "mesh/mesh.h"
#include "mesh/primitives.h"
#include "volume/harmonic_field.h"
#include "volume/sampling.h"
#include "volume/solid.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <utility>

namespace smap::test::volume {

using smap::volume::PointMatrix;

// A hollow ball: the outer sphere outward, the inner one reversed so it faces the cavity.
inline Mesh hollow_sphere(double outer, double inner, int outer_subdivisions, int inner_subdivisions) {
    Mesh m = make_icosphere(outer, outer_subdivisions);
    Mesh cavity = make_icosphere(inner, inner_subdivisions);
    for (Face& f : cavity.faces) std::swap(f[1], f[2]);
    append_mesh(m, cavity);
    return m;
}

inline Mesh flipped(Mesh m) {
    for (Face& f : m.faces) std::swap(f[1], f[2]);
    return m;
}

// Uniform random points inside the solid (rejection sampling in its box).
inline PointMatrix interior_points(const smap::volume::Solid& solid, int count, uint64_t seed = 11) {
    smap::volume::Random random(seed);
    PointMatrix p(count, 3);
    const Vec3 lo = solid.box().min, extent = solid.box().max - solid.box().min;
    for (int i = 0; i < count;) {
        const Vec3 q = lo + Vec3{random.uniform(), random.uniform(), random.uniform()}.cwiseProduct(extent);
        if (solid.contains(q)) p.row(i++) = q.transpose();
    }
    return p;
}

using ScalarFunction = std::function<double(const Vec3&)>;

inline Eigen::MatrixXd vertex_values(const Mesh& m, const std::vector<ScalarFunction>& functions) {
    Eigen::MatrixXd v(m.vertex_count(), Eigen::Index(functions.size()));
    for (int i = 0; i < m.vertex_count(); ++i)
        for (size_t c = 0; c < functions.size(); ++c) v(i, Eigen::Index(c)) = functions[c](m.positions[size_t(i)]);
    return v;
}

inline Eigen::MatrixXd function_values(const PointMatrix& p, const std::vector<ScalarFunction>& functions) {
    Eigen::MatrixXd v(p.rows(), Eigen::Index(functions.size()));
    for (Eigen::Index i = 0; i < p.rows(); ++i)
        for (size_t c = 0; c < functions.size(); ++c) v(i, Eigen::Index(c)) = functions[c](p.row(i).transpose());
    return v;
}

// An affine map x -> A x + t with positive determinant, far from a similarity.
struct Affine {
    Eigen::Matrix3d a;
    Vec3 t;
    Vec3 operator()(const Vec3& x) const { return a * x + t; }
};

inline Affine test_affine() {
    Affine f;
    f.a << 1.2, 0.3, -0.1, 0.2, 0.9, 0.4, -0.3, 0.1, 1.1;
    f.t = Vec3(0.5, -0.2, 0.3);
    return f;
}

inline Eigen::MatrixXd mapped_vertices(const Mesh& m, const std::function<Vec3(const Vec3&)>& f) {
    Eigen::MatrixXd v(m.vertex_count(), 3);
    for (int i = 0; i < m.vertex_count(); ++i) v.row(i) = f(m.positions[size_t(i)]).transpose();
    return v;
}

inline PointMatrix mapped_points(const PointMatrix& p, const std::function<Vec3(const Vec3&)>& f) {
    PointMatrix out(p.rows(), 3);
    for (Eigen::Index i = 0; i < p.rows(); ++i) out.row(i) = f(p.row(i).transpose()).transpose();
    return out;
}


// max |actual - expected| / max |expected| over all entries.
inline double relative_max_error(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected) {
    return (actual - expected).cwiseAbs().maxCoeff() / expected.cwiseAbs().maxCoeff();
}

}  // namespace smap::test::volume
