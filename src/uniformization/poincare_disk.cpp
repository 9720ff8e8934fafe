#include "uniformization/poincare_disk.h"

#include "core/error.h"

#include <algorithm>
#include <cmath>

namespace smap::uniformization {

namespace {

Complex unit(Complex z) { return z / std::abs(z); }

}  // namespace

double disk_distance(Complex z, Complex w) {
    const double ratio = std::abs(z - w) / std::abs(1.0 - std::conj(w) * z);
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

Complex disk_centroid(const std::vector<Complex>& points) {
    if (points.empty()) return 0.0;
    return hyperboloid_mean(points.data(), points.size(), [](size_t) { return 1.0; });
}

}  // namespace smap::uniformization
