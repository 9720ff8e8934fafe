#include "uniformization/poincare_disk.h"

#include "core/complex_arithmetic.h"
#include "core/error.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace smap::uniformization {

namespace {

Complex unit(Complex z) { return z / std::abs(z); }

}  // namespace

double disk_distance(Complex z, Complex w) {
    const double ratio = std::sqrt(std::norm(z - w) / std::norm(1.0 - plain_product(std::conj(w), z)));
    return 2.0 * std::atanh(std::min(ratio, 1.0));
}

double model_distance(Geometry geometry, Complex z, Complex w) {
    return geometry == Geometry::Euclidean ? std::abs(z - w) : disk_distance(z, w);
}

double disk_radius_of_distance(double r) { return std::tanh(0.5 * r); }

Moebius rigid_motion(Geometry geometry, Complex p0, Complex p1, Complex q0, Complex q1) {
    if (geometry == Geometry::Euclidean) {
        const Complex rotation = unit((q1 - q0) / (p1 - p0));
        return Moebius::from_coefficients(rotation, q0 - rotation * p0, 0.0, 1.0);
    }
    // Each recentring sends its first point to 0 and its second onto the positive real axis.
    const Complex wp = (p1 - p0) / (1.0 - std::conj(p0) * p1);
    const Complex wq = (q1 - q0) / (1.0 - std::conj(q0) * q1);
    const Moebius to_p = Moebius::disk_recentre(p0, std::conj(unit(wp)));
    const Moebius to_q = Moebius::disk_recentre(q0, std::conj(unit(wq)));
    return to_q.inverse() * to_p;
}

Complex place_third_vertex(Geometry geometry, Complex A, Complex B, double b, double angle_at_a) {
    const Complex turn = std::polar(1.0, angle_at_a);
    if (geometry == Geometry::Euclidean) return A + b * turn * unit(B - A);
    const Complex wb = (B - A) / (1.0 - std::conj(A) * B);
    const Moebius to_origin = Moebius::disk_recentre(A, std::conj(unit(wb)));
    return to_origin.inverse()(disk_radius_of_distance(b) * turn);
}

namespace {

// Weighted sum of hyperboloid-model vectors (t, x, y) = (1 + |z|^2, 2 z) / (1 - |z|^2), projected
// back onto the hyperboloid and then to the disk; isometries act linearly on the hyperboloid.
template <class Weight>
Complex hyperboloid_mean(const Complex* p, size_t count, Weight weight) {
    double t = 0.0;
    Complex xy = 0.0;
    for (size_t k = 0; k < count; ++k) {
        const double scale = weight(k) / (1.0 - std::norm(p[k]));
        t += (1.0 + std::norm(p[k])) * scale;
        xy += 2.0 * p[k] * scale;
    }
    const double norm = std::sqrt(t * t - std::norm(xy));
    return (xy / norm) / (1.0 + t / norm);
}

}  // namespace

Complex barycentric_point(Geometry geometry, const std::array<Complex, 3>& p, const std::array<double, 3>& w) {
    if (geometry == Geometry::Euclidean) return w[0] * p[0] + w[1] * p[1] + w[2] * p[2];
    return hyperboloid_mean(p.data(), 3, [&w](size_t k) { return w[k]; });
}

std::array<double, 3> disk_triangle_angles(Complex a, Complex b, Complex c) {
    const std::array<Complex, 3> p = {a, b, c};
    std::array<double, 3> angles;
    for (int k = 0; k < 3; ++k) {
        const Moebius to_origin = Moebius::disk_recentre(p[size_t(k)]);
        const Complex next = to_origin(p[size_t((k + 1) % 3)]), previous = to_origin(p[size_t((k + 2) % 3)]);
        // Counter-clockwise at every corner: from the ray to the next corner to the ray to the
        // previous one.
        angles[size_t(k)] = std::arg(previous / next);
    }
    return angles;
}

double disk_triangle_signed_area(Complex a, Complex b, Complex c) {
    const std::array<double, 3> angles = disk_triangle_angles(a, b, c);
    const double sum = angles[0] + angles[1] + angles[2];
    if (sum == 0.0) return 0.0;
    return (sum > 0.0 ? 1.0 : -1.0) * (M_PI - std::abs(sum));
}

std::array<double, 3> barycentric_coordinates(Geometry geometry, const std::array<Complex, 3>& given, Complex z_given) {
    // In the disk the triangle is first moved to the origin (the coordinates are the same in
    // every chart): near the rim, where a domain's far corners lie, the hyperboloid vectors of
    // three close points are nearly parallel and their determinants lose every digit.
    std::array<Complex, 3> p = given;
    Complex z = z_given;
    if (geometry == Geometry::Hyperbolic) {
        const Moebius to_origin = Moebius::disk_recentre(given[0]);
        for (Complex& q : p) q = to_origin(q);
        p[0] = 0.0;
        z = to_origin(z_given);
    }
    // Solve sum_k mu_k P_k = Z by Cramer's rule: affine coordinates (1, x, y) in the plane,
    // hyperboloid vectors (1 + |z|^2, 2 x, 2 y) / (1 - |z|^2) in the disk (any positive scale
    // of each column or of Z leaves the normalized weights unchanged, so the factors
    // 1 / (1 - |z|^2) are left out of the columns and put back into the weights).
    auto column = [geometry](Complex q) {
        return geometry == Geometry::Euclidean ? Eigen::Vector3d(1.0, q.real(), q.imag())
                                               : Eigen::Vector3d(1.0 + std::norm(q), 2.0 * q.real(), 2.0 * q.imag());
    };
    Eigen::Matrix3d m;
    for (int k = 0; k < 3; ++k) m.col(k) = column(p[size_t(k)]);
    const Eigen::Vector3d target = column(z);
    const double determinant = m.determinant();
    std::array<double, 3> w;
    double sum = 0.0;
    for (int k = 0; k < 3; ++k) {
        Eigen::Matrix3d replaced = m;
        replaced.col(k) = target;
        w[size_t(k)] = replaced.determinant() / determinant;
        if (geometry == Geometry::Hyperbolic) w[size_t(k)] *= 1.0 - std::norm(p[size_t(k)]);
        sum += w[size_t(k)];
    }
    const bool outside_model = geometry == Geometry::Hyperbolic && !(std::norm(z_given) < 1.0);
    for (double& x : w) x = outside_model ? std::numeric_limits<double>::quiet_NaN() : x / sum;
    return w;
}

Complex disk_centroid(const std::vector<Complex>& points) {
    if (points.empty()) return 0.0;
    return hyperboloid_mean(points.data(), points.size(), [](size_t) { return 1.0; });
}

}  // namespace smap::uniformization
