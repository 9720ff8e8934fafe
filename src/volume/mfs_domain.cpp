#include "volume/mfs_domain.h"

#include "core/error.h"
#include "core/numbers.h"
#include "core/timing.h"
#include "mesh/geometry.h"
#include "volume/feature_size.h"
#include "volume/messages.h"
#include "core/parallel.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

namespace smap::volume {

const char* placement_name(SourcePlacement placement) {
    switch (placement) {
        case SourcePlacement::OffsetSurface: return "offset-surface";
        case SourcePlacement::BoundingSphere: return "bounding-sphere";
        case SourcePlacement::FeatureAdaptive:
            return "feature-adaptive";
    }
    return "unknown";
}

namespace {

constexpr int kMaxHeldOut = 20000;
// Held-out error of the identity map (relative to the model size) below which a domain with
// ratio-derived counts is not refined: with it the corpus's affine maps come back inside to
// 1e-6 to 1e-9 of the model size.
constexpr double kRefinementTarget = 1e-5;

std::string point_text(const Vec3& p) {
    return "(" + message_number(p.x()) + ", " + message_number(p.y()) + ", " + message_number(p.z()) + ")";
}

void check_ratio(double value, const char* name, bool allow_zero) {
    if (!std::isfinite(value) || value < 0.0 || (!allow_zero && value == 0.0))
        fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(name) + " must be " + (allow_zero ? ">= 0" : "> 0") +
                                              " and finite, got " + message_number(value));
}

// Feature-adaptive placement. A part whose inner medial radius h is below a third of the offset
// (a leg, an ear, a finger) gets sources at 3 h (no nearer than a tenth of the offset), spaced
// in proportion to that distance as the offset surface's are to the offset: a source nearer
// than its neighbours are apart makes a bump between them. They take what that spacing needs,
// up to a quarter of the sources, the offset surface keeps the rest; collocation points there
// are offset / distance times closer (at most 4). Chosen on the closed meshes of
// ../shared/meshes with bench_volume_placement (mfs_domain.h has the figures).
constexpr double kNearDistancePerRadius = 3.0;
constexpr double kNearDistanceFloor = 0.1;  // of the offset distance
constexpr double kNearSourceMaxShare = 0.25;
constexpr double kNearCollocationDensityCap = 4.0;

// Per boundary vertex, the source distance its part asks for (the offset distance where the
// part is thick), and the outward normal along which a near source is put.
struct FeatureScale {
    std::vector<double> distance;
    std::vector<Vec3> normals;
};

FeatureScale feature_scale(const Solid& solid, double offset_distance, int threads) {
    const Mesh& mesh = solid.boundary();
    FeatureScale scale;
    scale.normals = vertex_normals(mesh);
    const std::vector<double> radius = inner_medial_radii(
        solid, scale.normals, offset_distance / kNearDistancePerRadius, mean_edge_length(mesh), threads);
    scale.distance.resize(radius.size());
    for (size_t v = 0; v < radius.size(); ++v)
        scale.distance[v] =
            std::clamp(kNearDistancePerRadius * radius[v], kNearDistanceFloor * offset_distance, offset_distance);
    return scale;
}

std::vector<double> feature_collocation_weights(const FeatureScale& scale, double offset_distance) {
    std::vector<double> weights(scale.distance.size());
    for (size_t v = 0; v < weights.size(); ++v)
        weights[v] = std::min(kNearCollocationDensityCap, offset_distance / scale.distance[v]);
    return weights;
}

Eigen::SparseMatrix<double> interpolation_matrix(const std::vector<SurfaceSample>& samples, const Mesh& mesh) {
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(3 * samples.size());
    for (size_t i = 0; i < samples.size(); ++i)
#if defined(SMAP_MUTANT) && SMAP_MUTANT == 5  // scripts/mutants.sh only: a corner's term dropped
        for (int k = 0; k < 2; ++k)
#else
        for (int k = 0; k < 3; ++k)
#endif
            if (samples[i].barycentric[k] != 0.0)
                entries.emplace_back(int(i), mesh.faces[size_t(samples[i].face)][size_t(k)], samples[i].barycentric[k]);
    Eigen::SparseMatrix<double> m(int(samples.size()), mesh.vertex_count());
    m.setFromTriplets(entries.begin(), entries.end());
    return m;
}

PointMatrix positions_of(const std::vector<SurfaceSample>& samples, const Mesh& mesh) {
    PointMatrix p(Eigen::Index(samples.size()), 3);
    for (size_t i = 0; i < samples.size(); ++i)
        p.row(Eigen::Index(i)) = sample_position(mesh.positions, mesh.faces, samples[i]).transpose();
    return p;
}

// Collocation density by curvature: a vertex whose mean curvature radius 1 / |H| is smaller than
// the spacing h = sqrt(area / count) of uniform points gets weight sqrt(1 + (h H)^2), capped at
// 3, so the farthest-point subset spaces points up to three times closer where the boundary
// bends within one spacing (edges, ears, fingers) and leaves flat and gently curved parts
// uniform.
std::vector<double> curvature_weights(const Mesh& mesh, int count) {
    double area = 0.0;
    for (int f = 0; f < mesh.face_count(); ++f) area += face_area(mesh, f);
    const double spacing = std::sqrt(area / std::max(1, count));
    const std::vector<double> curvature = mean_curvature(mesh);
    std::vector<double> weights(curvature.size(), 1.0);
    for (size_t v = 0; v < curvature.size(); ++v) {
        const double bend = std::isfinite(curvature[v]) ? spacing * curvature[v] : 0.0;
        weights[v] = std::min(3.0, std::sqrt(1.0 + bend * bend));
    }
    return weights;
}

// Farthest-point subset of the vertices (denser where the boundary curves); with more points than vertices, all vertices plus a
// farthest-point subset of area samples.
std::vector<SurfaceSample> place_collocation(const Mesh& mesh, int count, Random& random,
                                             const std::vector<double>& feature_weights) {
    std::vector<SurfaceSample> corner_of(static_cast<size_t>(mesh.vertex_count()));
    for (int f = mesh.face_count() - 1; f >= 0; --f)
        for (int k = 0; k < 3; ++k) {
            SurfaceSample s{f, Vec3::Zero()};
            s.barycentric[k] = 1.0;
            corner_of[size_t(mesh.faces[size_t(f)][size_t(k)])] = s;
        }
    std::vector<SurfaceSample> out;
    if (count <= mesh.vertex_count()) {
        std::vector<double> weights = curvature_weights(mesh, count);
        for (size_t v = 0; v < feature_weights.size(); ++v) weights[v] = std::max(weights[v], feature_weights[v]);
        for (int v : farthest_point_subset(mesh.positions, count, {}, weights)) out.push_back(corner_of[size_t(v)]);
        return out;
    }
    out = corner_of;
    const int extra = count - mesh.vertex_count();
    const std::vector<SurfaceSample> candidates = sample_by_area(mesh.positions, mesh.faces, 4 * extra, random);
    std::vector<Vec3> candidate_points;
    candidate_points.reserve(candidates.size());
    for (const SurfaceSample& s : candidates) candidate_points.push_back(sample_position(mesh.positions, mesh.faces, s));
    for (int i : farthest_point_subset(candidate_points, extra, mesh.positions)) out.push_back(candidates[size_t(i)]);
    return out;
}

std::vector<SurfaceSample> place_held_out(const Mesh& mesh) {
    std::vector<SurfaceSample> out;
    const int stride = std::max(1, (mesh.face_count() + kMaxHeldOut - 1) / kMaxHeldOut);
    for (int f = 0; f < mesh.face_count(); f += stride) out.push_back({f, Vec3::Constant(1.0 / 3.0)});
    return out;
}

// Sources on the offset surface. Each component gets a share of them in proportion to the
// boundary vertices nearest to it, so that every part of the boundary (an outer surface, a
// cavity) is fitted by as many sources as it has points to fit, but at most four times its
// share of the offset area: a cavity whose offset is small would otherwise crowd its sources
// until the system is rank deficient. Within a component, area samples are pushed onto the
// exact level set and thinned by farthest-point sampling.
std::vector<Vec3> place_on_offset(const Solid& solid, const OffsetSurface& offset, int count, Random& random,
                                  int threads) {
    const Mesh& surface = offset.mesh;
    if (surface.faces.empty())
        fail(SMAP_ERROR_NUMERICAL, "the offset surface at distance " + message_number(offset.distance) + " is empty");
    const int components = offset.component_count;
    std::vector<double> vertex_share(static_cast<size_t>(components), 0.0), area_share(static_cast<size_t>(components), 0.0);
    {
        const location::TriangleTree offset_tree(surface.positions, surface.faces);
        std::vector<int> nearest(solid.boundary().positions.size(), -1);
        parallel_for(std::ptrdiff_t(nearest.size()), threads, 256, [&](std::ptrdiff_t b, std::ptrdiff_t e) {
            for (std::ptrdiff_t v = b; v < e; ++v) {
                const location::ClosestPoint c = offset_tree.closest(solid.boundary().positions[size_t(v)]);
                if (c.face >= 0) nearest[size_t(v)] = offset.face_component[size_t(c.face)];
            }
        });
        for (int c : nearest)
            if (c >= 0) vertex_share[size_t(c)] += 1.0 / double(nearest.size());
        double total_area = 0.0;
        for (size_t f = 0; f < surface.faces.size(); ++f) {
            const double a = face_area(surface, int(f));
            area_share[size_t(offset.face_component[f])] += a;
            total_area += a;
        }
        for (double& a : area_share) a /= total_area;
    }
    std::vector<double> weight(static_cast<size_t>(components));
    double weight_sum = 0.0;
    for (int c = 0; c < components; ++c) {
        weight[size_t(c)] = std::min(vertex_share[size_t(c)], 4.0 * area_share[size_t(c)]);
        weight_sum += weight[size_t(c)];
    }
    // Largest-remainder rounding of count * weight / weight_sum.
    std::vector<int> quota(static_cast<size_t>(components), 0);
    std::vector<std::pair<double, int>> remainders;
    int assigned = 0;
    for (int c = 0; c < components; ++c) {
        const double exact = count * weight[size_t(c)] / weight_sum;
        quota[size_t(c)] = int(std::floor(exact));
        assigned += quota[size_t(c)];
        remainders.emplace_back(exact - std::floor(exact), c);
    }
    std::sort(remainders.begin(), remainders.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    for (size_t i = 0; assigned < count && i < remainders.size(); ++i, ++assigned) ++quota[size_t(remainders[i].second)];

    std::vector<Vec3> sources;
    sources.reserve(size_t(count));
    for (int c = 0; c < components; ++c) {
        if (quota[size_t(c)] == 0) continue;
        std::vector<Face> faces;
        for (size_t f = 0; f < surface.faces.size(); ++f)
            if (offset.face_component[f] == c) faces.push_back(surface.faces[f]);
        const auto samples = sample_by_area(surface.positions, faces, std::max(8 * quota[size_t(c)], 64), random);
        std::vector<Vec3> candidates(samples.size());
        parallel_for(std::ptrdiff_t(samples.size()), threads, 256, [&](std::ptrdiff_t b, std::ptrdiff_t e) {
            for (std::ptrdiff_t i = b; i < e; ++i) {
                // The polygonized surface is only as accurate as its grid: step onto the level set.
                Vec3 p = sample_position(surface.positions, faces, samples[size_t(i)]);
                const location::ClosestPoint near = solid.tree().closest(p);
                const Vec3 direction = p - near.point;
                if (near.face >= 0 && direction.norm() > 0.0) {
                    const Vec3 projected = near.point + offset.distance * direction.normalized();
                    if (solid.tree().closest(projected).distance >= 0.5 * offset.distance) p = projected;
                }
                candidates[size_t(i)] = p;
            }
        });
        for (int i : farthest_point_subset(candidates, quota[size_t(c)])) sources.push_back(candidates[size_t(i)]);
    }
    return sources;
}

// Near sources for the thin parts: each thin vertex's point at its part's distance along the
// normal, kept where the boundary's nearest point is still about that far (so that a concave
// fold does not put it next to another part) and outside the solid.
// Their weights make farthest-point sampling space them by their distance.
struct NearCandidates {
    std::vector<Vec3> points;
    std::vector<double> weights;
};

NearCandidates near_candidates(const Solid& solid, const FeatureScale& scale, double offset_distance) {
    const Mesh& mesh = solid.boundary();
    NearCandidates near;
    for (int v = 0; v < mesh.vertex_count(); ++v) {
        const double d = scale.distance[size_t(v)];
        if (!(d < offset_distance)) continue;
        const Vec3 p = mesh.positions[size_t(v)] + d * scale.normals[size_t(v)];
        if (solid.tree().closest(p).distance < 0.5 * d || solid.contains(p)) continue;
        near.points.push_back(p);
        near.weights.push_back(offset_distance / d);
    }
    return near;
}

// The caller's sources, or sources on a bounding sphere, on the offset surface, or on it and in
// front of thin parts; records the placement's figures in `info` and keeps the offset surface
// in `offset_mesh`.
std::vector<Vec3> place_sources(const Solid& solid, const MfsOptions& options, int source_count, Random& random,
                                int threads, const Progress& progress, MfsInfo& info, Mesh& offset_mesh,
                                const FeatureScale& scale) {
    const double offset_distance = options.offset_ratio * solid.size();
    if (!options.sources.empty()) return options.sources;
    if (options.placement == SourcePlacement::BoundingSphere) {
        const Vec3 center = solid.box().center();
        double radius = options.sphere_radius_ratio * solid.size();
        if (!(radius > 0.0)) {
            double far = 0.0;
            for (const Vec3& v : solid.boundary().positions) far = std::max(far, (v - center).norm());
            radius = far + offset_distance;
        }
        info.sphere_radius = radius;
        return fibonacci_sphere(source_count, center, radius);
    }
    const OffsetSurface offset = offset_surface(solid, offset_distance, progress.sub(0.0, 0.2));
    info.offset_distance = offset_distance;
    info.offset_component_count = offset.component_count;
    info.offset_face_count = offset.mesh.face_count();
    offset_mesh = offset.mesh;
    if (options.placement == SourcePlacement::OffsetSurface)
        return place_on_offset(solid, offset, source_count, random, threads);
    const NearCandidates near = near_candidates(solid, scale, offset_distance);
    std::vector<Vec3> sources = place_on_offset(solid, offset, source_count, random, threads);
    if (near.points.empty()) return sources;
    // Near sources as many as their spacing needs (given the offset sources they join), then
    // the offset surface's again with that many fewer, and the near ones joined to those.
    const double far_spacing = std::sqrt(total_area(offset.mesh) / double(source_count));
    const int most = int(std::lround(kNearSourceMaxShare * source_count));
    const int near_count = int(farthest_point_subset(near.points, most, sources, near.weights, far_spacing).size());
    if (near_count == 0) return sources;
    sources = place_on_offset(solid, offset, source_count - near_count, random, threads);
    const std::vector<int> chosen = farthest_point_subset(near.points, near_count, sources, near.weights);
    for (int i : chosen) sources.push_back(near.points[size_t(i)]);
    info.near_source_count = near_count;
    return sources;
}

// Every source must be outside the solid: the field is harmonic only away from them. Returns
// the distance of the closest source to the boundary.
double check_sources_outside(const Solid& solid, const std::vector<Vec3>& sources, int threads) {
    std::vector<double> winding(sources.size()), distance(sources.size());
    parallel_for(std::ptrdiff_t(sources.size()), threads, 64, [&](std::ptrdiff_t b, std::ptrdiff_t e) {
        for (std::ptrdiff_t i = b; i < e; ++i) {
            winding[size_t(i)] = solid.winding_number(sources[size_t(i)]);
            distance[size_t(i)] = solid.tree().closest(sources[size_t(i)]).distance;
        }
    });
    double closest = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < sources.size(); ++i) {
        if (!sources[i].allFinite())
            fail(SMAP_ERROR_NON_FINITE_COORDINATE, "source point " + std::to_string(i) + " is not finite");
        if (winding[i] > 0.5)
            fail(SMAP_ERROR_BAD_GEOMETRY, "source point " + std::to_string(i) + " at " + point_text(sources[i]) +
                                              " lies inside the solid (winding number " + message_number(winding[i]) +
                                              "); sources must be outside M1");
        if (!(distance[i] > 1e-9 * solid.size()))
            fail(SMAP_ERROR_BAD_GEOMETRY, "source point " + std::to_string(i) + " at " + point_text(sources[i]) +
                                              " lies on the boundary surface; sources must be outside M1");
        closest = std::min(closest, distance[i]);
    }
    return closest;
}

std::shared_ptr<const PointMatrix> source_rows(const std::vector<Vec3>& sources) {
    auto rows = std::make_shared<PointMatrix>(Eigen::Index(sources.size()), 3);
    for (size_t i = 0; i < sources.size(); ++i) rows->row(Eigen::Index(i)) = sources[i].transpose();
    return rows;
}

// A(u, v) = K(P_u, Q_v), the fundamental solution at collocation point u of source v.
Eigen::MatrixXd kernel_matrix(const PointMatrix& collocation, const PointMatrix& sources, int threads) {
    const Eigen::Index m = collocation.rows(), n = sources.rows();
    Eigen::MatrixXd a(m, n);
    parallel_for(n, threads, 32, [&](std::ptrdiff_t b, std::ptrdiff_t e) {
        for (Eigen::Index j = Eigen::Index(b); j < Eigen::Index(e); ++j) {
            const Eigen::RowVector3d s = sources.row(j);
            a.col(j) = kInverseFourPi * (collocation.rowwise() - s).rowwise().norm().cwiseInverse();
        }
    });
    return a;
}

LeastSquaresOptions solver_options(const MfsOptions& options, int threads) {
    LeastSquaresOptions solver;
    solver.method = options.method;
    solver.rank_tolerance = options.rank_tolerance;
    solver.regularization = options.regularization;
    solver.allow_rank_deficient = options.allow_rank_deficient;
    solver.threads = threads;
    return solver;
}

}  // namespace

MfsDomain::MfsDomain(const Mesh& boundary, const MfsOptions& options, const Progress& progress) : solid_(boundary) {
    threads_ = resolve_threads(options.threads);
    const Mesh& mesh = solid_.boundary();
    const int vertex_count = mesh.vertex_count();
    check_ratio(options.offset_ratio, "offset_ratio", options.placement != SourcePlacement::OffsetSurface);
    check_ratio(options.sphere_radius_ratio, "sphere_radius_ratio", true);
    check_ratio(options.source_ratio, "source_ratio", options.source_count > 0 || !options.sources.empty());
    check_ratio(options.collocation_ratio, "collocation_ratio", options.collocation_count > 0);
    if (options.source_count < 0 || options.collocation_count < 0)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "source_count and collocation_count must be >= 0");

    info_.boundary_vertex_count = vertex_count;
    info_.boundary_face_count = mesh.face_count();
    info_.boundary_component_count = solid_.component_count();
    info_.model_size = solid_.size();
    info_.placement = options.placement;
    info_.custom_sources = !options.sources.empty();

    if (options.max_sources < 0) fail(SMAP_ERROR_INVALID_ARGUMENT, "max_sources must be >= 0");
    check_ratio(options.held_out_tolerance, "held_out_tolerance", true);
    info_.held_out_tolerance = options.held_out_tolerance;
    // Counts from the ratios, capped at max_sources; the cap scales both ratios alike, so the
    // collocation points keep their proportion.
    const bool derived_counts =
        options.refine && options.sources.empty() && options.source_count == 0 && options.collocation_count == 0;
    const double cap = options.max_sources > 0 ? double(options.max_sources) : std::numeric_limits<double>::infinity();
    double ratio_scale = std::min(1.0, cap / (options.source_ratio * vertex_count));
    for (int attempt = 0;; ++attempt) {
        const int source_count = !options.sources.empty() ? int(options.sources.size())
                                 : options.source_count > 0
                                     ? options.source_count
                                     : std::max(4, int(std::lround(ratio_scale * options.source_ratio * vertex_count)));
        const int collocation_count =
            options.collocation_count > 0
                ? options.collocation_count
                : std::max(1, int(std::lround(ratio_scale * options.collocation_ratio * vertex_count)));
        if (options.method == LeastSquaresMethod::HouseholderQr && collocation_count < source_count)
            fail(SMAP_ERROR_INVALID_ARGUMENT,
                 "fewer collocation points (" + std::to_string(collocation_count) + ") than source points (" +
                     std::to_string(source_count) +
                     "): the QR method fits an overdetermined system; raise collocation_ratio or use the COD or SVD "
                     "method");
        build(options, source_count, collocation_count, attempt == 0 ? progress : Progress{});
        // A coarse mesh (a few hundred vertices) has too few vertices for the ratios to resolve
        // its shape: the identity then misses the held-out points between them. Such a solid
        // gets twice the points, up to the cap, until the fit reaches kRefinementTarget.
        const bool capped = double(source_count) >= cap;
        if (!derived_counts || capped || info_.probe.held_out_max <= kRefinementTarget || attempt >= 4) break;
        ratio_scale = std::min(2.0 * ratio_scale, cap / (options.source_ratio * vertex_count));
    }
    progress.report(1.0);
    if (options.held_out_tolerance > 0.0 && !(info_.probe.held_out_max <= options.held_out_tolerance))
        fail(SMAP_ERROR_NUMERICAL,
             "the MFS fit misses the boundary between collocation points: the identity map comes back with an error of " +
                 message_number(info_.probe.held_out_max) + " of the model size at " +
                 std::to_string(info_.held_out_count) + " held-out boundary points (collocation residual " +
                 message_number(info_.probe.collocation_max) + "), above the tolerance " +
                 message_number(options.held_out_tolerance) + "; use more source and collocation points (source_ratio, collocation_ratio, max_sources)");
}

void MfsDomain::build(const MfsOptions& options, int source_count, int collocation_count, const Progress& progress) {
    const auto started = std::chrono::steady_clock::now();
    const Mesh& mesh = solid_.boundary();
    Random random(options.seed);
    const bool adaptive = options.placement == SourcePlacement::FeatureAdaptive && options.sources.empty();
    const double offset_distance = options.offset_ratio * solid_.size();
    const FeatureScale scale = adaptive ? feature_scale(solid_, offset_distance, threads_) : FeatureScale{};
    collocation_samples_ =
        place_collocation(mesh, collocation_count, random,
                          adaptive ? feature_collocation_weights(scale, offset_distance) : std::vector<double>{});
    collocation_points_ = positions_of(collocation_samples_, mesh);
    collocation_interpolation_ = interpolation_matrix(collocation_samples_, mesh);
    const std::vector<SurfaceSample> held_out = place_held_out(mesh);
    held_out_points_ = positions_of(held_out, mesh);
    held_out_interpolation_ = interpolation_matrix(held_out, mesh);

    const std::vector<Vec3> sources =
        place_sources(solid_, options, source_count, random, threads_, progress, info_, offset_mesh_, scale);
    progress.report(0.2);
    info_.min_source_distance = check_sources_outside(solid_, sources, threads_);
    sources_ = source_rows(sources);
    info_.source_count = int(sources.size());
    info_.collocation_count = int(collocation_samples_.size());
    info_.held_out_count = int(held_out.size());
    info_.placement_seconds = seconds_since(started);

    const auto matrix_started = std::chrono::steady_clock::now();
    Eigen::MatrixXd a = kernel_matrix(collocation_points_, *sources_, threads_);
    info_.matrix_seconds = seconds_since(matrix_started);
    progress.report(0.25);

    const LeastSquaresOptions solver = solver_options(options, threads_);
    factorization_ = std::make_unique<LeastSquares>(std::move(a), solver, progress.sub(0.25, 0.9));
    info_.factorization = factorization_->info();
    probe_identity();
    // The default parameter suits every closed mesh of the corpus; a solid it does not suit
    // (the identity missed between collocation points) gets the neighbouring parameters, a
    // hundred times stronger and weaker, and keeps the one that fits best.
    if (options.method == LeastSquaresMethod::RegularizedQr && options.held_out_tolerance > 0.0 &&
        info_.probe.held_out_max > options.held_out_tolerance) {
        for (const double factor : {1e2, 1e-2}) {
            LeastSquaresOptions retry = solver;
            retry.regularization = std::min(0.1, options.regularization * factor);
            auto candidate =
                std::make_unique<LeastSquares>(kernel_matrix(collocation_points_, *sources_, threads_), retry);
            std::swap(candidate, factorization_);
            const ProbeFit previous = info_.probe;
            const LeastSquaresInfo previous_info = info_.factorization;
            info_.factorization = factorization_->info();
            probe_identity();
            if (!(info_.probe.held_out_max < previous.held_out_max)) {
                std::swap(candidate, factorization_);
                info_.probe = previous;
                info_.factorization = previous_info;
            }
        }
    }
}

void MfsDomain::probe_identity() {
    const Mesh& mesh = solid_.boundary();
    Eigen::MatrixXd values(mesh.vertex_count(), 3);
    for (int v = 0; v < mesh.vertex_count(); ++v) values.row(v) = mesh.positions[size_t(v)].transpose();
    const HarmonicField identity(sources_, factorization_->solve(collocation_interpolation_ * values, threads_));
    const double size = solid_.size();
    info_.probe.collocation_max =
        (identity.map_points(collocation_points_, threads_) - collocation_interpolation_ * values).rowwise().norm().maxCoeff() / size;
    info_.probe.held_out_max =
        (identity.map_points(held_out_points_, threads_) - held_out_interpolation_ * values).rowwise().norm().maxCoeff() / size;
}

void MfsDomain::check_values(const Eigen::MatrixXd& vertex_values) const {
    if (vertex_values.rows() != info_.boundary_vertex_count)
        fail(SMAP_ERROR_SIZE_MISMATCH, "the boundary condition has " + std::to_string(vertex_values.rows()) +
                                           " vertex values, the source boundary has " +
                                           std::to_string(info_.boundary_vertex_count) + " vertices");
    if (vertex_values.cols() == 0) fail(SMAP_ERROR_INVALID_ARGUMENT, "the boundary condition has no components");
    for (Eigen::Index v = 0; v < vertex_values.rows(); ++v)
        if (!vertex_values.row(v).allFinite())
            fail(SMAP_ERROR_NON_FINITE_COORDINATE, "the boundary value of vertex " + std::to_string(v) + " is not finite");
}

Eigen::MatrixXd MfsDomain::collocation_values(const Eigen::MatrixXd& vertex_values) const {
    check_values(vertex_values);
    return collocation_interpolation_ * vertex_values;
}

Eigen::MatrixXd MfsDomain::held_out_values(const Eigen::MatrixXd& vertex_values) const {
    check_values(vertex_values);
    return held_out_interpolation_ * vertex_values;
}

HarmonicField MfsDomain::solve(const Eigen::MatrixXd& vertex_values) const {
    return HarmonicField(sources_, factorization_->solve(collocation_values(vertex_values), threads_));
}

HarmonicField MfsDomain::solve_collocation_values(const Eigen::MatrixXd& values) const {
    if (values.rows() != info_.collocation_count || values.cols() == 0)
        fail(SMAP_ERROR_SIZE_MISMATCH, "the boundary condition has " + std::to_string(values.rows()) + " x " +
                                           std::to_string(values.cols()) + " values; the domain has " +
                                           std::to_string(info_.collocation_count) + " collocation points");
    if (!values.allFinite()) fail(SMAP_ERROR_NON_FINITE_COORDINATE, "a boundary value is not finite");
    return HarmonicField(sources_, factorization_->solve(values, threads_));
}

HarmonicField MfsDomain::solve_positions(const std::vector<Vec3>& targets) const {
    Eigen::MatrixXd values(Eigen::Index(targets.size()), 3);
    for (size_t v = 0; v < targets.size(); ++v) values.row(Eigen::Index(v)) = targets[v].transpose();
    return solve(values);
}

}  // namespace smap::volume
