#include "surfacemap/spatial_alignment.h"

#include "core/error.h"
#include "location/triangle_tree.h"
#include "mesh/geometry.h"
#include "surfacemap/alignment.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace smap::surfacemap {

namespace {

constexpr int kSamples = 384;
constexpr int kRefined = 3;
constexpr int kIcpRounds = 20;

// Every k-th vertex, about `count` of them.
std::vector<Vec3> sample_vertices(const Mesh& mesh, int count) {
    std::vector<Vec3> samples;
    const int n = mesh.vertex_count();
    const int stride = std::max(1, n / std::max(1, count));
    for (int v = 0; v < n; v += stride) samples.push_back(mesh.positions[size_t(v)]);
    return samples;
}

struct Pose {
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Vec3 shift = Vec3::Zero();  // added to the target centroid
    std::string candidate;
    double distance = 0.0;
};

class Scorer {
public:
    Scorer(const Mesh& source, const Mesh& target, const PrincipalAxes& s, const PrincipalAxes& t, double scale)
        : source_tree_(source.positions, source.faces),
          target_tree_(target.positions, target.faces),
          source_samples_(sample_vertices(source, kSamples)),
          target_samples_(sample_vertices(target, kSamples)),
          s_(s),
          t_(t),
          scale_(scale) {}

    Vec3 forward(const Pose& p, const Vec3& x) const {
        return t_.centroid + p.shift + scale_ * (p.rotation * (x - s_.centroid));
    }
    Vec3 backward(const Pose& p, const Vec3& y) const {
        return s_.centroid + p.rotation.transpose() * (y - t_.centroid - p.shift) / scale_;
    }

    // Root mean square closest-point distance both ways, in target units.
    double distance(const Pose& p) const {
        double sum = 0.0;
        for (const Vec3& x : source_samples_) {
            const double d = target_tree_.closest(forward(p, x)).distance;
            sum += d * d;
        }
        for (const Vec3& y : target_samples_) {
            const double d = scale_ * source_tree_.closest(backward(p, y)).distance;
            sum += d * d;
        }
        return std::sqrt(sum / double(source_samples_.size() + target_samples_.size()));
    }

    // One round of iterated closest points: the rotation and shift that best carry the source
    // samples onto their closest target points and the target samples' closest source points
    // onto them (Kabsch on both sets of pairs).
    Pose refine_once(const Pose& p) const {
        std::vector<std::pair<Vec3, Vec3>> pairs;  // (source point centred and scaled, target point)
        pairs.reserve(source_samples_.size() + target_samples_.size());
        for (const Vec3& x : source_samples_)
            pairs.emplace_back(scale_ * (x - s_.centroid), target_tree_.closest(forward(p, x)).point);
        for (const Vec3& y : target_samples_)
            pairs.emplace_back(scale_ * (source_tree_.closest(backward(p, y)).point - s_.centroid), y);
        Vec3 mean_a = Vec3::Zero(), mean_b = Vec3::Zero();
        for (const auto& [a, b] : pairs) mean_a += a, mean_b += b;
        mean_a /= double(pairs.size());
        mean_b /= double(pairs.size());
        Eigen::Matrix3d cross = Eigen::Matrix3d::Zero();
        for (const auto& [a, b] : pairs) cross += (b - mean_b) * (a - mean_a).transpose();
        const Eigen::JacobiSVD<Eigen::Matrix3d> svd(cross, Eigen::ComputeFullU | Eigen::ComputeFullV);
        Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
        if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0) d(2, 2) = -1.0;
        Pose next = p;
        next.rotation = svd.matrixU() * d * svd.matrixV().transpose();
        next.shift = mean_b - t_.centroid - next.rotation * mean_a;
        next.distance = distance(next);
        return next;
    }

private:
    location::TriangleTree source_tree_, target_tree_;
    std::vector<Vec3> source_samples_, target_samples_;
    const PrincipalAxes& s_;
    const PrincipalAxes& t_;
    double scale_;
};

}  // namespace

SpatialAlignment align_in_space(const Mesh& source, const Mesh& target) {
    const PrincipalAxes s = principal_axes(source), t = principal_axes(target);
    const double scale = std::sqrt(t.area / s.area);
    const Scorer scorer(source, target, s, t, scale);

    std::vector<Pose> candidates;
    Pose kept;
    kept.candidate = "poses kept";
    kept.distance = scorer.distance(kept);
    candidates.push_back(kept);
    const std::array<std::array<int, 3>, 6> permutations = {
        {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
    for (const auto& permutation : permutations)
        for (int signs = 0; signs < 8; ++signs) {
            // Source axis k goes to +-target axis permutation[k].
            Eigen::Matrix3d image;
            std::string label = "principal axes";
            for (int k = 0; k < 3; ++k) {
                const double sign = (signs >> k) & 1 ? -1.0 : 1.0;
                image.col(k) = sign * t.axes.col(permutation[size_t(k)]);
                label +=
                    " " + std::to_string(k) + "->" + (sign < 0 ? "-" : "+") + std::to_string(permutation[size_t(k)]);
            }
            Pose p;
            p.rotation = image * s.axes.transpose();
            if (p.rotation.determinant() < 0.0) continue;
            p.candidate = label;
            p.distance = scorer.distance(p);
            candidates.push_back(p);
        }
    std::sort(candidates.begin() + 1, candidates.end(),
              [](const Pose& a, const Pose& b) { return a.distance < b.distance; });

    auto refined = [&](Pose p) {
        for (int round = 0; round < kIcpRounds; ++round) {
            const Pose next = scorer.refine_once(p);
            if (!(next.distance < p.distance * (1.0 - 1e-6))) break;
            p = next;
        }
        return p;
    };
    Pose pose_kept = refined(candidates[0]);
    Pose best = pose_kept;
    for (size_t c = 1; c < candidates.size() && c <= size_t(kRefined); ++c) {
        const Pose p = refined(candidates[c]);
        if (p.distance < best.distance) best = p;
    }
    if (pose_kept.distance <= best.distance * (1.0 + kPoseTie)) best = pose_kept;

    SpatialAlignment a;
    a.rotation = best.rotation;
    a.scale = scale;
    a.source_centroid = s.centroid;
    a.target_centroid = t.centroid + best.shift;
    a.candidate = best.candidate;
    a.relative_distance = best.distance / std::max(bounding_box(target).diagonal(), 1e-300);
    return a;
}

}  // namespace smap::surfacemap
