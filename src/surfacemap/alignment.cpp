#include "surfacemap/alignment.h"

#include "core/error.h"
#include "mesh/geometry.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

namespace smap::surfacemap {

namespace {

// Two eigenvalues closer than this fraction of the largest leave the axes undetermined.
constexpr double kEigenGap = 0.05;
// A normalized third moment below this does not decide an axis's sign.
constexpr double kSkewThreshold = 0.02;

struct PrincipalAxes {
    Eigen::Matrix3d axes;  // columns, by decreasing eigenvalue
    Vec3 eigenvalues;
    Vec3 skew;             // third moment along each axis / eigenvalue^1.5
    bool distinct = false;
};

// Complete homogeneous symmetric polynomial of degree 3: integrating a linear function t over a
// triangle of area A gives integral t^3 = A / 10 * h3(t0, t1, t2).
double h3(double a, double b, double c) {
    return a * a * a + b * b * b + c * c * c + a * a * (b + c) + b * b * (a + c) + c * c * (a + b) + a * b * c;
}

PrincipalAxes principal_axes(const Mesh& mesh) {
    const std::vector<double> areas = face_areas(mesh);
    double total = 0.0;
    Vec3 centroid = Vec3::Zero();
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        const Face& t = mesh.faces[f];
        total += areas[f];
        centroid += areas[f] / 3.0 * (mesh.positions[size_t(t[0])] + mesh.positions[size_t(t[1])] + mesh.positions[size_t(t[2])]);
    }
    if (!(total > 0.0)) fail(SMAP_ERROR_BAD_GEOMETRY, "alignment: the surface has zero area");
    centroid /= total;
    // Exact surface integral of y y^T over each triangle: A / 12 (sum y_i y_i^T + s s^T), s = sum y_i.
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        const Face& t = mesh.faces[f];
        Vec3 s = Vec3::Zero();
        for (int k = 0; k < 3; ++k) {
            const Vec3 y = mesh.positions[size_t(t[size_t(k)])] - centroid;
            covariance += areas[f] / 12.0 * y * y.transpose();
            s += y;
        }
        covariance += areas[f] / 12.0 * s * s.transpose();
    }
    covariance /= total;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
    PrincipalAxes p;
    for (int k = 0; k < 3; ++k) {
        p.eigenvalues[k] = eigen.eigenvalues()[2 - k];
        p.axes.col(k) = eigen.eigenvectors().col(2 - k);
    }
    const double l0 = std::max(p.eigenvalues[0], 1e-300);
    p.distinct = p.eigenvalues[0] - p.eigenvalues[1] > kEigenGap * l0 && p.eigenvalues[1] - p.eigenvalues[2] > kEigenGap * l0;
    for (int k = 0; k < 3; ++k) {
        const Vec3 axis = p.axes.col(k);
        double moment = 0.0;
        for (size_t f = 0; f < mesh.faces.size(); ++f) {
            const Face& t = mesh.faces[f];
            moment += areas[f] / 10.0 *
                      h3(axis.dot(mesh.positions[size_t(t[0])] - centroid), axis.dot(mesh.positions[size_t(t[1])] - centroid),
                         axis.dot(mesh.positions[size_t(t[2])] - centroid));
        }
        p.skew[k] = moment / total / std::pow(std::max(p.eigenvalues[k], 1e-300), 1.5);
    }
    return p;
}

// Orthogonal polar factor of the area-weighted least-squares fit x ~ c + C s.
Eigen::Matrix3d sphere_frame(const Mesh& mesh, const std::vector<Vec3>& sphere) {
    const std::vector<double> areas = vertex_areas(mesh);
    double total = 0.0;
    Vec3 mx = Vec3::Zero(), ms = Vec3::Zero();
    for (size_t v = 0; v < sphere.size(); ++v) {
        total += areas[v];
        mx += areas[v] * mesh.positions[v];
        ms += areas[v] * sphere[v];
    }
    mx /= total;
    ms /= total;
    Eigen::Matrix3d xs = Eigen::Matrix3d::Zero(), ss = Eigen::Matrix3d::Zero();
    for (size_t v = 0; v < sphere.size(); ++v) {
        const Vec3 x = mesh.positions[v] - mx, s = sphere[v] - ms;
        xs += areas[v] * x * s.transpose();
        ss += areas[v] * s * s.transpose();
    }
    const Eigen::Matrix3d C = xs * ss.inverse();
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(C, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d U = svd.matrixU();
    if ((U * svd.matrixV().transpose()).determinant() < 0.0) U.col(2) *= -1.0;
    return U * svd.matrixV().transpose();
}

Vec3 rotate(const Vec3& x, const Vec3& axis, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return x * c + axis.cross(x) * s + axis * (axis.dot(x) * (1.0 - c));
}

double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

}  // namespace

Eigen::Matrix3d default_alignment_rotation(const Mesh& source, const std::vector<Vec3>& source_sphere, const Mesh& target,
                                           const std::vector<Vec3>& target_sphere, bool* principal_axes_used) {
    const Eigen::Matrix3d Q1 = sphere_frame(source, source_sphere);
    const Eigen::Matrix3d Q2 = sphere_frame(target, target_sphere);
    const PrincipalAxes p1 = principal_axes(source);
    const PrincipalAxes p2 = principal_axes(target);
    Eigen::Matrix3d W = Eigen::Matrix3d::Identity();
    const bool use_axes = p1.distinct && p2.distinct;
    if (use_axes) {
        double best = -1e300;
        for (int signs = 0; signs < 8; ++signs) {
            Eigen::Matrix3d D = Eigen::Matrix3d::Zero();
            for (int k = 0; k < 3; ++k) D(k, k) = (signs >> k) & 1 ? -1.0 : 1.0;
            const Eigen::Matrix3d candidate = p2.axes * D * p1.axes.transpose();
            if (candidate.determinant() < 0.0) continue;
            // Agreement with the third-moment signs dominates; the trace (closeness to the
            // identity) decides what the moments leave open.
            double score = candidate.trace();
            for (int k = 0; k < 3; ++k) {
                const double weight = std::min(std::abs(p1.skew[k]), std::abs(p2.skew[k]));
                if (weight < kSkewThreshold) continue;
                const double wanted = (p1.skew[k] > 0.0) == (p2.skew[k] > 0.0) ? 1.0 : -1.0;
                if (D(k, k) == wanted) score += 100.0 * weight;
            }
            if (score > best) {
                best = score;
                W = candidate;
            }
        }
    }
    if (principal_axes_used) *principal_axes_used = use_axes;
    return Q2.transpose() * W * Q1;
}

int warp_to_targets(std::vector<Vec3>& points, const std::vector<int>& moving, const std::vector<Vec3>& targets) {
    const size_t n = moving.size();
    if (targets.size() != n)
        fail(SMAP_ERROR_SIZE_MISMATCH, "landmark warp: " + std::to_string(n) + " moving points and " +
                                           std::to_string(targets.size()) + " targets");
    constexpr int kMaxSteps = 2000;
    int steps = 0;
    std::vector<double> radius(n), cos_radius(n), step(n);
    std::vector<Vec3> axis(n), centre(n);
    for (;; ++steps) {
        double remaining = 0.0;
        for (size_t i = 0; i < n; ++i) remaining = std::max(remaining, angle_between(points[size_t(moving[i])], targets[i]));
        if (remaining < 1e-14) break;
        if (steps == kMaxSteps)
            fail(SMAP_ERROR_NOT_CONVERGED, "landmark warp: landmarks did not reach their targets in " +
                                               std::to_string(kMaxSteps) + " steps (their paths cross on the sphere)");
        for (size_t i = 0; i < n; ++i) {
            const Vec3 p = points[size_t(moving[i])];
            centre[i] = p;
            double nearest = M_PI;
            for (size_t j = 0; j < n; ++j)
                if (j != i) nearest = std::min(nearest, angle_between(p, points[size_t(moving[j])]));
            // Disjoint supports: radius_i + radius_j < distance(i, j), and no other landmark
            // inside a support, so each twist moves only its own landmark.
            radius[i] = std::min(0.5 * M_PI, 0.45 * nearest);
            cos_radius[i] = std::cos(radius[i]);
            const double theta = angle_between(p, targets[i]);
            step[i] = std::min(theta, 0.5 * radius[i]);
            Vec3 a = p.cross(targets[i]);
            if (a.norm() < 1e-300) a = p.unitOrthogonal();
            axis[i] = a.normalized();
        }
        for (Vec3& x : points)
            for (size_t i = 0; i < n; ++i) {
                if (step[i] == 0.0 || x.dot(centre[i]) <= cos_radius[i]) continue;
                const double t = angle_between(x, centre[i]) / radius[i];
                if (t >= 1.0) continue;
                // Bump (1 - t^2)^2 has slope at most 1.54, so with step <= radius / 2 the twist's
                // Jacobian stays positive.
                const double bump = (1.0 - t * t) * (1.0 - t * t);
                x = rotate(x, axis[i], step[i] * bump).normalized();
                break;  // supports are disjoint
            }
    }
    for (size_t i = 0; i < n; ++i) points[size_t(moving[i])] = targets[i];
    return steps;
}

Alignment align_sphere_maps(const Mesh& source, std::vector<Vec3> source_sphere, const Mesh& target,
                            const std::vector<Vec3>& target_sphere, const std::vector<Landmark>& landmarks) {
    std::set<int> used_source, used_target;
    for (size_t i = 0; i < landmarks.size(); ++i) {
        const Landmark& l = landmarks[i];
        const std::string which = "landmark pair " + std::to_string(i) + " (" + std::to_string(l.source_vertex) +
                                  ", " + std::to_string(l.target_vertex) + ")";
        if (l.source_vertex < 0 || l.source_vertex >= source.vertex_count())
            fail(SMAP_ERROR_INVALID_ARGUMENT, which + ": source vertex out of range (the source has " +
                                                  std::to_string(source.vertex_count()) + " vertices)");
        if (l.target_vertex < 0 || l.target_vertex >= target.vertex_count())
            fail(SMAP_ERROR_INVALID_ARGUMENT, which + ": target vertex out of range (the target has " +
                                                  std::to_string(target.vertex_count()) + " vertices)");
        if (!used_source.insert(l.source_vertex).second)
            fail(SMAP_ERROR_INVALID_ARGUMENT, which + ": source vertex already used by another pair");
        if (!used_target.insert(l.target_vertex).second)
            fail(SMAP_ERROR_INVALID_ARGUMENT, which + ": target vertex already used by another pair");
    }

    Alignment result;
    if (landmarks.size() >= 3) {
        std::vector<Vec3> from, to;
        for (const Landmark& l : landmarks) {
            from.push_back(source_sphere[size_t(l.source_vertex)]);
            to.push_back(target_sphere[size_t(l.target_vertex)]);
        }
        const MoebiusFit fit = fit_moebius(from, to);
        result.moebius = fit.transform;
        result.landmark_rms_residual = fit.rms_residual;
        result.landmark_max_residual = fit.max_residual;
        for (Vec3& s : source_sphere) s = fit.transform.apply(s);
        result.method = "moebius-landmarks";
    } else {
        result.rotation = default_alignment_rotation(source, source_sphere, target, target_sphere, &result.principal_axes_used);
        for (Vec3& s : source_sphere) s = (result.rotation * s).normalized();
        result.method = landmarks.empty() ? "principal-axes" : "landmark-warp";
    }
    if (!landmarks.empty()) {
        std::vector<int> moving;
        std::vector<Vec3> goals;
        double sum = 0.0, worst = 0.0;
        for (const Landmark& l : landmarks) {
            moving.push_back(l.source_vertex);
            goals.push_back(target_sphere[size_t(l.target_vertex)]);
            const double e = (source_sphere[size_t(l.source_vertex)] - goals.back()).norm();
            sum += e * e;
            worst = std::max(worst, e);
        }
        if (landmarks.size() < 3) {
            result.landmark_rms_residual = std::sqrt(sum / double(landmarks.size()));
            result.landmark_max_residual = worst;
        }
        result.warp_steps = warp_to_targets(source_sphere, moving, goals);
    }
    result.source_sphere = std::move(source_sphere);
    return result;
}

}  // namespace smap::surfacemap
