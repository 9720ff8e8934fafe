#include "conformal/moebius.h"

#include "core/error.h"

#include <Eigen/Dense>

#include <cmath>

namespace smap::conformal {

namespace {

Complex to_complex(const Vec2& p) { return Complex(p.x(), p.y()); }
Vec2 to_vec(Complex z) { return Vec2(z.real(), z.imag()); }

// The image under the disk map of a 3D tangent vector at the marker: the affine map of the fan
// face whose corner angle at the marker contains the vector's projection.
Complex push_forward_tangent(const std::vector<Vec2>& uv, const Mesh& mesh, const Connectivity& c, int marker,
                             const Vec3& tangent) {
    const Vec3& p = mesh.positions[size_t(marker)];
    Complex best = 0.0;
    double best_score = -1e300;
    c.for_each_outgoing(marker, [&](int h) {
        const int a = c.to(h), b = c.apex(h);
        const Vec3 ea = mesh.positions[size_t(a)] - p, eb = mesh.positions[size_t(b)] - p;
        const Vec3 n = ea.cross(eb);
        if (n.squaredNorm() == 0.0) return;
        // t = alpha ea + beta eb in the face plane; inside the corner when both are >= 0.
        const Vec3 t = tangent - n * (tangent.dot(n) / n.squaredNorm());
        Eigen::Matrix<double, 3, 2> E;
        E.col(0) = ea;
        E.col(1) = eb;
        const Eigen::Vector2d coef = (E.transpose() * E).ldlt().solve(E.transpose() * t);
        const double score = std::min(coef[0], coef[1]) / (std::abs(coef[0]) + std::abs(coef[1]) + 1e-300);
        if (score > best_score) {
            best_score = score;
            best = coef[0] * (to_complex(uv[size_t(a)]) - to_complex(uv[size_t(marker)])) +
                   coef[1] * (to_complex(uv[size_t(b)]) - to_complex(uv[size_t(marker)]));
        }
    });
    return best;
}

// The Moebius transformation sending three distinct points of the sphere to 0, 1 and infinity.
Moebius to_zero_one_infinity(const std::array<Homogeneous, 3>& z) {
    auto det = [](const Homogeneous& p, const Homogeneous& q) { return p[0] * q[1] - p[1] * q[0]; };
    const Complex k1 = det(z[1], z[2]), k2 = det(z[1], z[0]);
    return Moebius::from_coefficients(k1 * z[0][1], -k1 * z[0][0], k2 * z[2][1], -k2 * z[2][0]);
}

}  // namespace

Moebius normalize_disk(std::vector<Vec2>& uv, const Mesh& mesh, const Connectivity& c, const DiskNormalization& n) {
    const int V = int(uv.size());
    if (n.marker < 0 || n.marker >= V)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "disk marker " + std::to_string(n.marker) + " is not a vertex");
    if (c.is_boundary_vertex(n.marker))
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "disk marker " + std::to_string(n.marker) + " is on the boundary; it must be an interior vertex");
    const Complex a = to_complex(uv[size_t(n.marker)]);
    if (!(std::abs(a) < 1.0))
        fail(SMAP_ERROR_NUMERICAL, "the marker's image is not inside the unit disk");
    Complex direction;
    if (n.tangent.squaredNorm() > 0.0) {
        // The derivative of z -> (z - a) / (1 - conj(a) z) at a is 1 / (1 - |a|^2) > 0: the
        // direction's angle is unchanged.
        direction = push_forward_tangent(uv, mesh, c, n.marker, n.tangent);
    } else {
        int q = n.direction_vertex;
        if (q < 0) q = c.to(c.vertex_halfedge(n.marker));
        if (q >= V || q == n.marker)
            fail(SMAP_ERROR_INVALID_ARGUMENT, "direction vertex " + std::to_string(q) + " is not a vertex other than the marker");
        direction = Moebius::disk_recentre(a)(to_complex(uv[size_t(q)]));
    }
    if (std::abs(direction) == 0.0) fail(SMAP_ERROR_NUMERICAL, "the direction at the disk marker has a zero image");
    const Moebius m = Moebius::disk_recentre(a, std::conj(direction) / std::abs(direction));
    for (Vec2& p : uv) p = to_vec(m(to_complex(p)));
    // The boundary stays on the unit circle, but rounding can put a point a unit in the last
    // place outside it; back on the circle by its angle (|cos|, |sin| <= 1 exactly).
    for (int v = 0; v < V; ++v)
        if (c.is_boundary_vertex(v)) {
            const double angle = std::atan2(uv[size_t(v)].y(), uv[size_t(v)].x());
            uv[size_t(v)] = Vec2(std::cos(angle), std::sin(angle));
        }
    return m;
}

BalanceResult balance_on_sphere(std::vector<Vec3>& points, const std::vector<double>& weights, double tolerance,
                                int max_iterations, const std::function<bool(const std::vector<Vec3>&)>& admissible) {
    BalanceResult r;
    double total = 0.0;
    for (double w : weights) total += w;
    auto centroid = [&](const std::vector<Vec3>& x, Eigen::Matrix3d* second) {
        Vec3 c = Vec3::Zero();
        if (second) second->setZero();
        for (size_t i = 0; i < x.size(); ++i) {
            c += weights[i] * x[i];
            if (second) *second += weights[i] * x[i] * x[i].transpose();
        }
        if (second) *second /= total;
        return Vec3(c / total);
    };
    // Hyperbolic translation of the ball taking b to the origin, restricted to the sphere:
    // x -> (1 - |b|^2) (x - b) / |x - b|^2 - b. Near b = 0 it moves x by -2 (I - x x^T) b.
    auto translate = [](const std::vector<Vec3>& x, const Vec3& b) {
        std::vector<Vec3> y(x.size());
        const double s = 1.0 - b.squaredNorm();
        for (size_t i = 0; i < x.size(); ++i) {
            const Vec3 d = x[i] - b;
            y[i] = (s * d / d.squaredNorm() - b).normalized();
        }
        return y;
    };
    Eigen::Matrix3d second;
    Vec3 c = centroid(points, &second);
    r.residual = c.norm();
    while (r.residual > tolerance && r.iterations < max_iterations) {
        ++r.iterations;
        Vec3 b = (2.0 * (Eigen::Matrix3d::Identity() - second)).ldlt().solve(c);
        const double limit = 0.9;
        if (b.norm() > limit) b *= limit / b.norm();
        // Backtrack until the centroid shrinks (the Newton model is first order in b).
        bool moved = false;
        for (int tries = 0; tries < 30; ++tries) {
            std::vector<Vec3> y = translate(points, b);
            Eigen::Matrix3d s2;
            const Vec3 cy = centroid(y, &s2);
            const bool allowed = !admissible || admissible(y);
            if (allowed && (cy.norm() < r.residual || (tries == 29 && !admissible))) {
                moved = true;
                points.swap(y);
                c = cy;
                second = s2;
                r.residual = cy.norm();
                break;
            }
            b *= 0.5;
        }
        if (!moved) {
            r.constrained = bool(admissible);
            break;
        }
    }
    return r;
}

void three_point_normalize(std::vector<Vec3>& points, const std::array<int, 3>& markers,
                           const std::array<Vec3, 3>& targets) {
    std::array<Homogeneous, 3> from, to;
    for (int k = 0; k < 3; ++k) {
        const int m = markers[size_t(k)];
        if (m < 0 || m >= int(points.size()))
            fail(SMAP_ERROR_INVALID_ARGUMENT, "sphere marker " + std::to_string(m) + " is not a vertex");
        from[size_t(k)] = to_homogeneous(points[size_t(m)]);
        const Vec3& t = targets[size_t(k)];
        if (!(std::abs(t.norm() - 1.0) < 1e-9))
            fail(SMAP_ERROR_INVALID_ARGUMENT, "sphere target point " + std::to_string(k) + " is not a unit vector");
        to[size_t(k)] = to_homogeneous(t);
    }
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j) {
            if (markers[size_t(i)] == markers[size_t(j)])
                fail(SMAP_ERROR_INVALID_ARGUMENT, "the three sphere markers must be distinct vertices");
            if ((targets[size_t(i)] - targets[size_t(j)]).norm() < 1e-9)
                fail(SMAP_ERROR_INVALID_ARGUMENT, "the three sphere target points must be distinct");
        }
    const Moebius m = to_zero_one_infinity(to).inverse() * to_zero_one_infinity(from);
    for (Vec3& p : points) p = m(p);
    for (int k = 0; k < 3; ++k) points[size_t(markers[size_t(k)])] = targets[size_t(k)];
}

void rotate_to_positive_real(std::vector<Vec2>& uv, int marker) {
    if (marker < 0 || marker >= int(uv.size()))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "marker " + std::to_string(marker) + " is not a vertex");
    const Complex z = to_complex(uv[size_t(marker)]);
    if (std::abs(z) == 0.0) fail(SMAP_ERROR_NUMERICAL, "the marker's image is the origin");
    const Complex r = std::conj(z) / std::abs(z);
    for (Vec2& p : uv) p = to_vec(r * to_complex(p));
}

}  // namespace smap::conformal
