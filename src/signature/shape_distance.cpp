#include "signature/shape_distance.h"

#include "core/error.h"

#include <algorithm>
#include <cmath>

namespace smap::signature {

namespace {

constexpr double kSignatureDegree = M_PI / 180.0;
constexpr double kDistinctRotation = 30.0 * kSignatureDegree;
constexpr int kMaxSearchEvaluations = 60;

struct Terms {
    double lambda = 0.0, curvature = 0.0;
};

Terms integrate(const SphereGrid& first, const SphereGrid& second, const Eigen::Matrix3d& R) {
    Terms t;
    for (size_t c = 0; c < first.centres.size(); ++c) {
        double l, h;
        second.sample(R * first.centres[c], l, h);
        const double dl = first.lambda[c] - l, dh = first.mean_curvature[c] - h;
        t.lambda += first.weights[c] * dl * dl;
        t.curvature += first.weights[c] * dh * dh;
    }
    return t;
}

double angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
    return std::acos(std::clamp(0.5 * ((a.transpose() * b).trace() - 1.0), -1.0, 1.0));
}

// A fixed order of representations, so that a pair is always searched the same way round.
bool precedes(const ConformalRepresentation& a, const ConformalRepresentation& b) {
    if (a.vertices != b.vertices) return a.vertices < b.vertices;
    if (a.faces != b.faces) return a.faces < b.faces;
    return std::lexicographical_compare(a.fine.lambda.begin(), a.fine.lambda.end(), b.fine.lambda.begin(),
                                        b.fine.lambda.end());
}

}  // namespace

ShapeDistance shape_distance(const ConformalRepresentation& a, const ConformalRepresentation& b,
                             const ShapeDistanceOptions& o) {
    if (!(o.beta >= 0.0) || !std::isfinite(o.beta))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "shape distance: beta must be a finite number >= 0");
    if (o.spread_rotations < 0 || o.refined < 1)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "shape distance: spread_rotations must be >= 0 and refined >= 1");
    if (a.fine.rows != b.fine.rows || a.coarse.rows != b.coarse.rows || a.fine.rows == 0)
        fail(SMAP_ERROR_SIZE_MISMATCH, "shape distance: the representations' grids differ (" +
                                           std::to_string(a.fine.rows) + " and " + std::to_string(b.fine.rows) +
                                           " latitudes); compute them with one grid size");
    const bool swapped = precedes(b, a);
    const ConformalRepresentation& first = swapped ? b : a;
    const ConformalRepresentation& second = swapped ? a : b;
    const auto energy = [&](const SphereGrid& g1, const SphereGrid& g2) {
        return [&g1, &g2, beta = o.beta](const Eigen::Matrix3d& R) {
            const Terms t = integrate(g1, g2, R);
            return t.lambda + beta * t.curvature;
        };
    };
    const auto coarse = energy(first.coarse, second.coarse);

    struct Candidate {
        Eigen::Matrix3d rotation;
        double score;
    };
    std::vector<Candidate> candidates;
    const Eigen::Matrix3d from_first = first.axes.axes.transpose() * first.frame;
    const Eigen::Matrix3d to_second = second.frame.transpose() * second.axes.axes;
    for (const Eigen::Matrix3d& G : surfacemap::signed_permutations())
        candidates.push_back({to_second * G * from_first, 0.0});
    for (const Eigen::Matrix3d& R : surfacemap::spread_rotations(o.spread_rotations)) candidates.push_back({R, 0.0});
    for (Candidate& c : candidates) c.score = coarse(c.rotation);
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& x, const Candidate& y) { return x.score < y.score; });

    ShapeDistance result;
    result.evaluations = int(candidates.size());
    const std::vector<Vec3> axes = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
    surfacemap::RotationSearch best{Eigen::Matrix3d::Identity(), INFINITY, 0};
    std::vector<Eigen::Matrix3d> refined;
    for (const Candidate& c : candidates) {
        if (int(refined.size()) >= o.refined) break;
        bool distinct = true;
        for (const Eigen::Matrix3d& R : refined)
            distinct = distinct && angle_between(R, c.rotation) >= kDistinctRotation;
        if (!distinct) continue;
        refined.push_back(c.rotation);
        const surfacemap::RotationSearch rough = surfacemap::pattern_search_rotation(
            coarse, c.rotation, axes, 8.0 * kSignatureDegree, 1.0 * kSignatureDegree, kMaxSearchEvaluations);
        result.evaluations += rough.evaluations;
        if (rough.score < best.score) best = rough;
    }
    // Only the best is refined further, on the medium grid.
    const auto medium = energy(first.medium, second.medium);
    const surfacemap::RotationSearch close = surfacemap::pattern_search_rotation(
        medium, best.rotation, axes, 1.0 * kSignatureDegree, 0.1 * kSignatureDegree, kMaxSearchEvaluations);
    result.evaluations += close.evaluations;
    result.rotation = close.rotation;
    const Terms t = integrate(first.fine, second.fine, result.rotation);
    result.lambda_energy = t.lambda;
    result.curvature_energy = t.curvature;
    result.energy = t.lambda + o.beta * t.curvature;
    result.distance = std::sqrt(result.energy);
    if (swapped) result.rotation.transposeInPlace();
    return result;
}

std::vector<double> difference_field(const ConformalRepresentation& first, const ConformalRepresentation& second,
                                     const ShapeDistance& distance, double beta) {
    if (!(beta >= 0.0) || !std::isfinite(beta))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "difference field: beta must be a finite number >= 0");
    std::vector<double> field(first.vertex_sphere.size());
    for (size_t v = 0; v < field.size(); ++v) {
        const Vec3& x = first.vertex_sphere[v];
        double l1, h1, l2, h2;
        first.fine.sample(x, l1, h1);
        second.fine.sample(distance.rotation * x, l2, h2);
        field[v] = (l1 - l2) * (l1 - l2) + beta * (h1 - h2) * (h1 - h2);
    }
    return field;
}

}  // namespace smap::signature
