#include "surfacemap/alignment.h"

#include "core/error.h"
#include "mesh/geometry.h"
#include "location/sphere_locator.h"
#include "mesh/surface_point.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <set>
#include <string>

namespace smap::surfacemap {

namespace {

constexpr double kDegree = M_PI / 180.0;
// Two eigenvalues closer than this fraction of the largest leave their axes undetermined.
constexpr double kEigenGap = 0.05;
// Turns about a degenerate axis: steps below a quarter turn (the 24 axis candidates hold those).
constexpr double kTurnStep = 15.0 * kDegree;
// Rotations spread over SO(3) for surfaces whose axes are all undetermined.
constexpr int kDenseRotations = 1000;
// Sample vertices per surface for scoring all candidates, and for refining the best.
constexpr int kCoarseSamples = 192;
constexpr int kFineSamples = 512;
// Candidates refined (besides the pose-keeping one), chosen at least this far apart; a
// candidate is refined only while its coarse distance is within kRefineWindow of the best.
constexpr int kRefinedCandidates = 2;
constexpr double kDistinctAngle = 30.0 * kDegree;
constexpr double kRefineWindow = 0.05;
// Pattern search: first step, the step where the coarse sample hands over to the fine one, the
// last step, and a cap on distance evaluations per stage.
constexpr double kFirstStep = 8.0 * kDegree;
constexpr double kHandoverStep = 0.25 * kDegree;
constexpr double kLastStep = 0.01 * kDegree;
constexpr int kMaxEvaluations = 120;

const char* axes_name(AxesKind kind) {
    switch (kind) {
        case AxesKind::Distinct:
            return "distinct";
        case AxesKind::OneDegeneratePair:
            return "one degenerate pair";
        case AxesKind::AllEqual:
            return "all equal";
    }
    return "";
}

}  // namespace

PrincipalAxes principal_axes(const Mesh& mesh) {
    const std::vector<double> areas = face_areas(mesh);
    double total = 0.0;
    Vec3 centroid = Vec3::Zero();
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        const Face& t = mesh.faces[f];
        total += areas[f];
        centroid += areas[f] / 3.0 *
                    (mesh.positions[size_t(t[0])] + mesh.positions[size_t(t[1])] + mesh.positions[size_t(t[2])]);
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
    if (p.axes.determinant() < 0.0) p.axes.col(2) *= -1.0;
    const double l0 = std::max(p.eigenvalues[0], 1e-300);
    const bool upper_equal = p.eigenvalues[0] - p.eigenvalues[1] < kEigenGap * l0;
    const bool lower_equal = p.eigenvalues[1] - p.eigenvalues[2] < kEigenGap * l0;
    if (upper_equal && lower_equal)
        p.kind = AxesKind::AllEqual;
    else if (upper_equal || lower_equal) {
        p.kind = AxesKind::OneDegeneratePair;
        p.distinct_axis = upper_equal ? 2 : 0;
    }
    p.centroid = centroid;
    p.area = total;
    return p;
}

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

namespace {

// Nearest rotation (orthogonal polar factor): undoes the drift of long products of rotations.
Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& m) {
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d U = svd.matrixU();
    if ((U * svd.matrixV().transpose()).determinant() < 0.0) U.col(2) *= -1.0;
    return U * svd.matrixV().transpose();
}

Vec3 rotate(const Vec3& x, const Vec3& axis, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return x * c + axis.cross(x) * s + axis * (axis.dot(x) * (1.0 - c));
}

double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

double rotation_angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
    const double c = 0.5 * ((a * b.transpose()).trace() - 1.0);
    return std::acos(std::clamp(c, -1.0, 1.0));
}

// The canonical order of a pair (vertex count, face count, then coordinates and faces), so the
// search runs the same way whichever surface is the source.
bool precedes(const Mesh& a, const Mesh& b) {
    if (a.vertex_count() != b.vertex_count()) return a.vertex_count() < b.vertex_count();
    if (a.face_count() != b.face_count()) return a.face_count() < b.face_count();
    for (size_t v = 0; v < a.positions.size(); ++v)
        for (int k = 0; k < 3; ++k)
            if (a.positions[v][k] != b.positions[v][k]) return a.positions[v][k] < b.positions[v][k];
    for (size_t f = 0; f < a.faces.size(); ++f)
        if (a.faces[f] != b.faces[f]) return a.faces[f] < b.faces[f];
    return false;
}

// An area-weighted sample of vertices: `count` indices visited with a stride near the golden
// ratio of the vertex count (coprime with it, so all distinct and spread over the vertex order),
// weights proportional to the vertex areas, summing to 1.
struct VertexSample {
    std::vector<int> vertices;
    std::vector<double> weights;
};

VertexSample sample_vertices(const std::vector<double>& areas, int count) {
    const size_t n = areas.size();
    VertexSample s;
    if (size_t(count) >= n) {
        s.vertices.resize(n);
        std::iota(s.vertices.begin(), s.vertices.end(), 0);
    } else {
        size_t stride = std::max<size_t>(1, size_t(0.6180339887498949 * double(n)));
        while (std::gcd(stride, n) != 1) ++stride;
        for (size_t i = 0; i < size_t(count); ++i) s.vertices.push_back(int((i * stride) % n));
    }
    double total = 0.0;
    for (int v : s.vertices) total += areas[size_t(v)];
    for (int v : s.vertices)
        s.weights.push_back(total > 0.0 ? areas[size_t(v)] / total : 1.0 / double(s.vertices.size()));
    return s;
}

// Residual of the best similarity b ~ s Q a + t (Q a rotation), both point sets centred and
// scaled to unit weighted RMS radius first: in [0, 1], 0 when b is a similar copy of a.
double similarity_residual(const std::vector<Vec3>& a, const std::vector<Vec3>& b, const std::vector<double>& w) {
    Vec3 ca = Vec3::Zero(), cb = Vec3::Zero();
    for (size_t i = 0; i < a.size(); ++i) {
        ca += w[i] * a[i];
        cb += w[i] * b[i];
    }
    double ra = 0.0, rb = 0.0;
    for (size_t i = 0; i < a.size(); ++i) {
        ra += w[i] * (a[i] - ca).squaredNorm();
        rb += w[i] * (b[i] - cb).squaredNorm();
    }
    if (!(ra > 0.0) || !(rb > 0.0)) return 1.0;
    ra = std::sqrt(ra);
    rb = std::sqrt(rb);
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    for (size_t i = 0; i < a.size(); ++i) M += w[i] * ((b[i] - cb) / rb) * ((a[i] - ca) / ra).transpose();
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
    if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0) D(2, 2) = -1.0;
    const Eigen::Matrix3d Q = svd.matrixU() * D * svd.matrixV().transpose();
    const double scale = svd.singularValues().dot(D.diagonal());
    double residual = 0.0;
    for (size_t i = 0; i < a.size(); ++i)
        residual += w[i] * ((b[i] - cb) / rb - scale * (Q * ((a[i] - ca) / ra))).squaredNorm();
    return std::min(residual, 1.0);
}

// One surface as the distance sees it: mesh, sphere map, locator on it, vertex areas.
struct ScoredSurface {
    const Mesh& mesh;
    const std::vector<Vec3>& sphere;
    location::SphereLocator locator;
    std::vector<double> areas;

    ScoredSurface(const Mesh& m, const std::vector<Vec3>& s)
        : mesh(m), sphere(s), locator(s, m.faces), areas(vertex_areas(m)) {}
};

// The shape distance d(R) on fixed vertex samples of both surfaces.
class ShapeDistance {
public:
    ShapeDistance(const ScoredSurface& a, const ScoredSurface& b, int samples)
        : a_(a), b_(b), a_sample_(sample_vertices(a.areas, samples)), b_sample_(sample_vertices(b.areas, samples)) {}

    double operator()(const Eigen::Matrix3d& rotation) const {
        const double forward = one_way(a_, a_sample_, b_, rotation);
        const double backward = one_way(b_, b_sample_, a_, rotation.transpose());
        return std::sqrt(0.5 * (forward + backward));
    }

private:
    // Residual of the sampled points of `from` against their images on `to`.
    static double one_way(const ScoredSurface& from, const VertexSample& sample, const ScoredSurface& to,
                          const Eigen::Matrix3d& rotation) {
        std::vector<Vec3> points(sample.vertices.size()), images(sample.vertices.size());
        for (size_t i = 0; i < sample.vertices.size(); ++i) {
            const size_t v = size_t(sample.vertices[i]);
            points[i] = from.mesh.positions[v];
            images[i] = position_of(to.mesh, to.locator.locate((rotation * from.sphere[v]).normalized()).point);
        }
        return similarity_residual(points, images, sample.weights);
    }

    const ScoredSurface& a_;
    const ScoredSurface& b_;
    VertexSample a_sample_, b_sample_;
};

struct Candidate {
    Eigen::Matrix3d rotation;  // of the sphere: R = Q2^T W Q1
    std::string label;
    double score = 0.0;
};

// "principal axes 0->+1 1->-0 2->+2": where each source axis goes (G as seen from the source).
std::string permutation_label(const Eigen::Matrix3d& G) {
    std::string label = "principal axes";
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 3; ++i)
            if (G(i, k) != 0.0) {
                char text[32];
                std::snprintf(text, sizeof text, " %d->%c%d", k, G(i, k) > 0.0 ? '+' : '-', i);
                label += text;
            }
    return label;
}

struct Refined {
    Eigen::Matrix3d rotation;
    double score;
};

// One or two landmark pairs in the search's order: sphere positions on the first surface and
// where they must go on the second's.
struct Pins {
    std::vector<Vec3> from, to;

    // The rotation that carries the pins onto their targets, nearest to R: for one pair the
    // shortest turn after R; for two the least-squares rotation of the pairs (R plays no part).
    Eigen::Matrix3d snap(const Eigen::Matrix3d& R) const {
        if (from.empty()) return R;
        if (from.size() == 1)
            return nearest_rotation(Eigen::Quaterniond::FromTwoVectors(R * from[0], to[0]).toRotationMatrix() * R);
        Eigen::Matrix3d cross = Eigen::Matrix3d::Zero();
        for (size_t i = 0; i < from.size(); ++i) cross += to[i] * from[i].transpose();
        return nearest_rotation(cross);
    }
    // Axes the refinement may turn about without moving the pins.
    std::vector<Vec3> free_axes() const {
        if (from.empty()) return {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
        if (from.size() == 1) return {to[0]};
        return {};
    }
};

Refined pattern_search(const ShapeDistance& distance, const Eigen::Matrix3d& start, const std::vector<Vec3>& axes,
                       double first_step, double last_step) {
    const RotationSearch r = pattern_search_rotation(distance, start, axes, first_step, last_step, kMaxEvaluations);
    return Refined{r.rotation, r.score};
}

// Coarse sample down to kHandoverStep, then the fine one down to kLastStep; the result is
// scored on the fine sample.
Refined refine(const ShapeDistance& coarse, const ShapeDistance& fine, const Eigen::Matrix3d& start, const Pins& pins) {
    const std::vector<Vec3> axes = pins.free_axes();
    const Refined rough = pattern_search(coarse, start, axes, kFirstStep, kHandoverStep);
    return pattern_search(fine, rough.rotation, axes, 0.5 * kHandoverStep, kLastStep);
}

// The search on the pair in canonical order. `swapped`: the pair is (target, source), so labels
// are written from the real source's side (the permutations transposed).
Eigen::Matrix3d search_rotation(const Mesh& first, const std::vector<Vec3>& first_sphere, const Mesh& second,
                                const std::vector<Vec3>& second_sphere, const Pins& pins, bool swapped,
                                AlignmentChoice& choice, bool& principal_axes_used) {
    const Eigen::Matrix3d Q1 = sphere_frame(first, first_sphere);
    const Eigen::Matrix3d Q2 = sphere_frame(second, second_sphere);
    const PrincipalAxes p1 = principal_axes(first);
    const PrincipalAxes p2 = principal_axes(second);
    choice.source_axes = axes_name(swapped ? p2.kind : p1.kind);
    choice.target_axes = axes_name(swapped ? p1.kind : p2.kind);
    principal_axes_used = p1.kind == AxesKind::Distinct && p2.kind == AxesKind::Distinct;
    auto sphere_rotation = [&](const Eigen::Matrix3d& W) {
        return pins.snap(nearest_rotation(Q2.transpose() * W * Q1));
    };
    const ScoredSurface a(first, first_sphere), b(second, second_sphere);
    const ShapeDistance coarse(a, b, kCoarseSamples);
    const ShapeDistance fine(a, b, kFineSamples);
    if (pins.from.size() >= 2) {
        // Two pairs leave no freedom: the least-squares rotation of the pairs.
        const Eigen::Matrix3d R = pins.snap(Eigen::Matrix3d::Identity());
        choice.candidate = "fitted to the landmark pairs";
        choice.score = fine(R);
        choice.candidates = 1;
        return R;
    }

    std::vector<Candidate> candidates;
    candidates.push_back(Candidate{sphere_rotation(Eigen::Matrix3d::Identity()), "poses kept"});
    const std::vector<Eigen::Matrix3d> permutations = signed_permutations();
    for (const Eigen::Matrix3d& G : permutations)
        candidates.push_back(Candidate{sphere_rotation(p2.axes * G * p1.axes.transpose()),
                                       permutation_label(swapped ? Eigen::Matrix3d(G.transpose()) : G)});
    const bool first_pair = p1.kind == AxesKind::OneDegeneratePair,
               second_pair = p2.kind == AxesKind::OneDegeneratePair;
    const bool dense = p1.kind == AxesKind::AllEqual || p2.kind == AxesKind::AllEqual || (first_pair && second_pair);
    if (!dense && (first_pair || second_pair)) {
        const PrincipalAxes& p = first_pair ? p1 : p2;
        const Vec3 axis = p.axes.col(p.distinct_axis);
        const bool source_side = first_pair != swapped;
        for (size_t g = 0; g < permutations.size(); ++g)
            for (double angle = kTurnStep; angle < 0.5 * M_PI - 1e-9; angle += kTurnStep) {
                const Eigen::Matrix3d turn = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
                const Eigen::Matrix3d W = p2.axes * permutations[g] * p1.axes.transpose();
                char text[96];
                std::snprintf(text, sizeof text, ", turned %.0f deg about the %s's axis %d", angle / kDegree,
                              source_side ? "source" : "target", p.distinct_axis);
                candidates.push_back(
                    Candidate{sphere_rotation(first_pair ? Eigen::Matrix3d(W * turn) : Eigen::Matrix3d(turn * W)),
                              candidates[g + 1].label + text});
            }
    }
    if (dense) {
        const std::vector<Eigen::Matrix3d> spread = spread_rotations(kDenseRotations);
        for (size_t i = 0; i < spread.size(); ++i)
            candidates.push_back(Candidate{sphere_rotation(spread[i]), "spread rotation " + std::to_string(i) + " of " +
                                                                           std::to_string(kDenseRotations)});
    }

    for (Candidate& c : candidates) c.score = coarse(c.rotation);
    choice.candidates = int(candidates.size());

    std::vector<size_t> order(candidates.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t i, size_t j) { return candidates[i].score < candidates[j].score; });
    // The pose-keeping candidate is refined too when it is within reach of the best.
    const double best_coarse = candidates[order[0]].score;
    std::vector<size_t> starts;
    if (candidates[0].score <= best_coarse + kRefineWindow) starts.push_back(0);
    int picked = 0;
    for (size_t i : order) {
        if (picked == kRefinedCandidates || candidates[i].score > best_coarse + kRefineWindow) break;
        bool far = true;
        for (size_t s : starts)
            if (s != i && rotation_angle(candidates[i].rotation, candidates[s].rotation) < kDistinctAngle) far = false;
        if (!far) continue;
        ++picked;
        if (i != 0 || starts.empty() || starts[0] != 0) starts.push_back(i);
    }

    std::vector<Refined> refined;
    for (size_t s : starts) refined.push_back(refine(coarse, fine, candidates[s].rotation, pins));
    size_t best = 0;
    for (size_t k = 1; k < refined.size(); ++k)
        if (refined[k].score < refined[best].score) best = k;
    // The poses as they are, unrefined, when the distance cannot tell them from the best (the
    // refinement would only drift along the distance's flat directions).
    const double pose_score = fine(candidates[0].rotation);
    Eigen::Matrix3d chosen = refined[best].rotation;
    choice.candidate = candidates[starts[best]].label;
    choice.score = refined[best].score;
    choice.pose_kept = starts[best] == 0;
    choice.refinement_degrees = rotation_angle(chosen, candidates[starts[best]].rotation) / kDegree;
    if (pose_score <= refined[best].score * (1.0 + kPoseTie)) {
        chosen = candidates[0].rotation;
        choice.candidate = candidates[0].label;
        choice.score = pose_score;
        choice.pose_kept = true;
        choice.refinement_degrees = 0.0;
    }

    // Runner-up: the best alternative at least kDistinctAngle from the choice, refined if it was
    // refined, else the best such candidate scored on the fine sample.
    choice.runner_up_score = INFINITY;
    for (size_t k = 0; k < refined.size(); ++k)
        if (rotation_angle(refined[k].rotation, chosen) >= kDistinctAngle &&
            refined[k].score < choice.runner_up_score) {
            choice.runner_up_score = refined[k].score;
            choice.runner_up = candidates[starts[k]].label + " (refined)";
        }
    for (size_t i : order)
        if (rotation_angle(candidates[i].rotation, chosen) >= kDistinctAngle) {
            if (std::find(starts.begin(), starts.end(), i) == starts.end()) {
                const double score = fine(candidates[i].rotation);
                if (score < choice.runner_up_score) {
                    choice.runner_up_score = score;
                    choice.runner_up = candidates[i].label;
                }
            }
            break;
        }
    if (!std::isfinite(choice.runner_up_score)) choice.runner_up_score = NAN;
    return chosen;
}

}  // namespace

std::vector<Eigen::Matrix3d> signed_permutations() {
    std::vector<Eigen::Matrix3d> out;
    std::array<int, 3> order = {0, 1, 2};
    do {
        for (int signs = 0; signs < 8; ++signs) {
            Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
            for (int k = 0; k < 3; ++k) G(order[size_t(k)], k) = (signs >> k) & 1 ? -1.0 : 1.0;
            if (G.determinant() > 0.0) out.push_back(G);
        }
    } while (std::next_permutation(order.begin(), order.end()));
    return out;
}

std::vector<Eigen::Matrix3d> spread_rotations(int count) {
    const double phi = std::sqrt(2.0), psi = 1.533751168755204288118041;
    std::vector<Eigen::Matrix3d> out;
    for (int i = 0; i < count; ++i) {
        const double s = double(i) + 0.5;
        const double r = std::sqrt(s / double(count)), big = std::sqrt(1.0 - s / double(count));
        const double alpha = 2.0 * M_PI * s / phi, beta = 2.0 * M_PI * s / psi;
        const Eigen::Quaterniond q(big * std::cos(beta), r * std::sin(alpha), r * std::cos(alpha),
                                   big * std::sin(beta));
        out.push_back(q.normalized().toRotationMatrix());
    }
    return out;
}

double shape_distance(const Mesh& source, const std::vector<Vec3>& source_sphere, const Mesh& target,
                      const std::vector<Vec3>& target_sphere, const Eigen::Matrix3d& rotation, int samples) {
    if (source_sphere.size() != source.positions.size() || target_sphere.size() != target.positions.size())
        fail(SMAP_ERROR_SIZE_MISMATCH, "shape distance: a sphere map does not have one position per vertex");
    if (samples < 1) fail(SMAP_ERROR_INVALID_ARGUMENT, "shape distance: samples must be at least 1");
    const ScoredSurface a(source, source_sphere), b(target, target_sphere);
    return ShapeDistance(a, b, samples)(rotation);
}

Eigen::Matrix3d default_alignment_rotation(const Mesh& source, const std::vector<Vec3>& source_sphere,
                                           const Mesh& target, const std::vector<Vec3>& target_sphere,
                                           const std::vector<Landmark>& landmarks, AlignmentChoice* choice,
                                           bool* principal_axes_used) {
    if (landmarks.size() > 2)
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "default alignment: at most two landmark pairs (three or more fit a Moebius transformation)");
    for (const Landmark& l : landmarks)
        if (l.source_vertex < 0 || l.source_vertex >= source.vertex_count() || l.target_vertex < 0 ||
            l.target_vertex >= target.vertex_count())
            fail(SMAP_ERROR_INVALID_ARGUMENT, "default alignment: landmark pair (" + std::to_string(l.source_vertex) +
                                                  ", " + std::to_string(l.target_vertex) + ") is out of range");
    AlignmentChoice c;
    bool used = false;
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    bool pins_fixed = true;  // every pair pins a vertex to itself
    for (const Landmark& l : landmarks) pins_fixed = pins_fixed && l.source_vertex == l.target_vertex;
    const bool swapped = precedes(target, source);
    Pins pins;
    for (const Landmark& l : landmarks) {
        pins.from.push_back(swapped ? target_sphere[size_t(l.target_vertex)] : source_sphere[size_t(l.source_vertex)]);
        pins.to.push_back(swapped ? source_sphere[size_t(l.source_vertex)] : target_sphere[size_t(l.target_vertex)]);
    }
    if (pins_fixed && !precedes(source, target) && !swapped && source_sphere == target_sphere) {
        // One surface with one sphere map: the identity, exactly (a search would land on it up
        // to rounding, which the sphere map's area distortion can amplify far beyond rounding).
        c.candidate = "same surface";
        c.pose_kept = true;
        c.source_axes = c.target_axes = "not computed";
    } else if (swapped)
        R = search_rotation(target, target_sphere, source, source_sphere, pins, true, c, used).transpose();
    else
        R = search_rotation(source, source_sphere, target, target_sphere, pins, false, c, used);
    if (choice) *choice = c;
    if (principal_axes_used) *principal_axes_used = used;
    return R;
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
        for (size_t i = 0; i < n; ++i)
            remaining = std::max(remaining, angle_between(points[size_t(moving[i])], targets[i]));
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

void check_landmarks(const std::vector<Landmark>& landmarks, int source_vertices, int target_vertices) {
    std::set<int> used_source, used_target;
    for (size_t i = 0; i < landmarks.size(); ++i) {
        const Landmark& l = landmarks[i];
        const std::string which = "landmark pair " + std::to_string(i) + " (" + std::to_string(l.source_vertex) + ", " +
                                  std::to_string(l.target_vertex) + ")";
        if (l.source_vertex < 0 || l.source_vertex >= source_vertices)
            fail(SMAP_ERROR_INVALID_ARGUMENT, which + ": source vertex out of range (the source has " +
                                                  std::to_string(source_vertices) + " vertices)");
        if (l.target_vertex < 0 || l.target_vertex >= target_vertices)
            fail(SMAP_ERROR_INVALID_ARGUMENT, which + ": target vertex out of range (the target has " +
                                                  std::to_string(target_vertices) + " vertices)");
        if (!used_source.insert(l.source_vertex).second)
            fail(SMAP_ERROR_INVALID_ARGUMENT, which + ": source vertex already used by another pair");
        if (!used_target.insert(l.target_vertex).second)
            fail(SMAP_ERROR_INVALID_ARGUMENT, which + ": target vertex already used by another pair");
    }
}

Alignment align_sphere_maps(const Mesh& source, std::vector<Vec3> source_sphere, const Mesh& target,
                            const std::vector<Vec3>& target_sphere, const std::vector<Landmark>& landmarks) {
    check_landmarks(landmarks, source.vertex_count(), target.vertex_count());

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
        for (Vec3& s : source_sphere) s = fit.transform(s);
        result.method = "moebius-landmarks";
    } else {
        result.rotation = default_alignment_rotation(source, source_sphere, target, target_sphere, landmarks,
                                                     &result.choice, &result.principal_axes_used);
        if (result.rotation != Eigen::Matrix3d::Identity())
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
