#include "surfacemap/connectivity_refinement.h"

#include "core/error.h"
#include "mesh/geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <unordered_map>

namespace smap::surfacemap {

namespace {

uint64_t undirected_edge_key(int a, int b) {
    if (a > b) std::swap(a, b);
    return (uint64_t(uint32_t(a)) << 32) | uint32_t(b);
}

// A point of the source by its weights on source vertices (one, two or three of them).
using VertexWeights = std::array<std::pair<int, double>, 3>;

VertexWeights weights_of(const Mesh& mesh, const SurfacePoint& p) {
    const Face& f = mesh.faces[size_t(p.face)];
    return {{{f[0], p.bary[0]}, {f[1], p.bary[1]}, {f[2], p.bary[2]}}};
}

// The midpoint of two source points that share a source face (a refined edge lies in one), in
// that face's coordinates.
SurfacePoint source_midpoint(const Mesh& source, const std::vector<std::vector<int>>& vertex_faces,
                             const SurfacePoint& p, const SurfacePoint& q) {
    const VertexWeights wp = weights_of(source, p), wq = weights_of(source, q);
    std::vector<int> support;
    for (const VertexWeights* w : {&wp, &wq})
        for (const auto& [v, weight] : *w)
            if (weight > 1e-14) support.push_back(v);
    for (int f : vertex_faces[size_t(support.front())]) {
        const Face& face = source.faces[size_t(f)];
        if (!std::all_of(support.begin(), support.end(),
                         [&](int v) { return std::find(face.begin(), face.end(), v) != face.end(); }))
            continue;
        SurfacePoint m{f, Vec3::Zero()};
        for (const VertexWeights* w : {&wp, &wq})
            for (const auto& [v, weight] : *w)
                for (int k = 0; k < 3; ++k)
                    if (face[size_t(k)] == v) m.bary[k] += 0.5 * weight;
        return m;
    }
    fail(SMAP_ERROR_INTERNAL, "connectivity refinement: an edge's ends share no source face");
}

struct SplitCandidate {
    uint64_t key = 0;
    double deviation = 0.0, error = 0.0;
    SurfacePoint source_point, target_point;
};

}  // namespace

RefinedImage refine_connectivity(const SurfaceMap& map, const ConnectivityRefinementOptions& options) {
    if (!(options.tolerance > 0.0) || !std::isfinite(options.tolerance))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "connectivity refinement: tolerance must be positive");
    if (options.max_rounds < 0) fail(SMAP_ERROR_INVALID_ARGUMENT, "connectivity refinement: max_rounds must be >= 0");
    if (!(options.max_growth >= 0.0))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "connectivity refinement: max_growth must be >= 0");
    const Mesh& source = map.source();
    const Mesh& target = map.target();
    const double diagonal = std::max(bounding_box(target).diagonal(), 1e-300);
    const std::vector<Vec3> target_normals = vertex_normals(target);
    std::vector<std::vector<int>> vertex_faces(size_t(source.vertex_count()));
    for (int f = 0; f < source.face_count(); ++f)
        for (int v : source.faces[size_t(f)]) vertex_faces[size_t(v)].push_back(f);

    RefinedImage r;
    r.source_points = vertex_points(source);
    r.target_points = map.forward();
    std::vector<Face> faces = source.faces;
    std::vector<Vec3> image;
    for (const SurfacePoint& t : r.target_points) image.push_back(position_of(target, t));
    auto normal_at = [&](const SurfacePoint& t) {
        return interpolate(target_normals, target.faces[size_t(t.face)], t.bary).normalized();
    };
    const size_t cap = size_t(std::floor(double(source.vertex_count()) * (1.0 + options.max_growth)));

    // Every edge's deviation (and, for those over the tolerance, its split), once per round; an
    // edge that a round leaves whole keeps its ends and images, so its midpoint is evaluated once.
    std::unordered_map<uint64_t, SplitCandidate> evaluated;
    auto measure = [&](std::vector<SplitCandidate>& over) {
        std::unordered_map<uint64_t, char> seen;
        double worst = 0.0, mean_length = 0.0;
        for (const Face& f : faces)
            for (int k = 0; k < 3; ++k)
                mean_length += (image[size_t(f[size_t(k)])] - image[size_t(f[(k + 1) % 3])]).norm();
        mean_length /= std::max<size_t>(1, 3 * faces.size());
        for (const Face& f : faces)
            for (int k = 0; k < 3; ++k) {
                const int a = f[size_t(k)], b = f[(k + 1) % 3];
                const uint64_t key = undirected_edge_key(a, b);
                if (!seen.emplace(key, 1).second) continue;
                auto found = evaluated.find(key);
                if (found == evaluated.end()) {
                    SplitCandidate fresh;
                    fresh.key = key;
                    fresh.source_point =
                        source_midpoint(source, vertex_faces, r.source_points[size_t(a)], r.source_points[size_t(b)]);
                    fresh.target_point = map.evaluate(fresh.source_point);
                    fresh.deviation =
                        (position_of(target, fresh.target_point) - 0.5 * (image[size_t(a)] + image[size_t(b)])).norm() /
                        diagonal;
                    found = evaluated.emplace(key, fresh).first;
                }
                SplitCandidate c = found->second;
                worst = std::max(worst, c.deviation);
                if (c.deviation <= options.tolerance) continue;
                const double length = (image[size_t(a)] - image[size_t(b)]).norm() / std::max(mean_length, 1e-300);
                c.error =
                    length +
                    0.5 * (1.0 - normal_at(r.target_points[size_t(a)]).dot(normal_at(r.target_points[size_t(b)])));
                over.push_back(std::move(c));
            }
        return worst;
    };

    std::vector<SplitCandidate> over;
    r.initial_deviation = r.final_deviation = measure(over);
    while (!over.empty() && r.rounds < options.max_rounds && size_t(image.size()) < cap) {
        std::sort(over.begin(), over.end(),
                  [](const SplitCandidate& x, const SplitCandidate& y) { return x.error > y.error; });
        over.resize(std::min(over.size(), cap - image.size()));
        std::unordered_map<uint64_t, int> split;  // edge -> its new vertex
        for (SplitCandidate& c : over) {
            split.emplace(c.key, int(image.size()));
            image.push_back(position_of(target, c.target_point));
            r.source_points.push_back(c.source_point);
            r.target_points.push_back(c.target_point);
        }
        std::vector<Face> next;
        next.reserve(faces.size() * 2);
        for (const Face& f : faces) {
            std::array<int, 3> mid;
            int count = 0;
            for (int k = 0; k < 3; ++k) {
                const auto it = split.find(undirected_edge_key(f[size_t(k)], f[(k + 1) % 3]));
                mid[size_t(k)] = it == split.end() ? -1 : it->second;
                count += it != split.end();
            }
            if (count == 0) {
                next.push_back(f);
                continue;
            }
            // Rotated so that edge 0 (corner 0 -> 1) is split and, with two, edge 2 is not.
            int s = 0;
            while (mid[size_t(s)] < 0 || (count == 2 && mid[size_t((s + 2) % 3)] >= 0)) ++s;
            const int a = f[size_t(s)], b = f[size_t((s + 1) % 3)], c = f[size_t((s + 2) % 3)];
            const int ab = mid[size_t(s)], bc = mid[size_t((s + 1) % 3)], ca = mid[size_t((s + 2) % 3)];
            if (count == 1) {
                next.push_back({a, ab, c});
                next.push_back({ab, b, c});
            } else if (count == 2) {
                next.push_back({ab, b, bc});
                next.push_back({a, ab, bc});
                next.push_back({a, bc, c});
            } else {
                next.push_back({a, ab, ca});
                next.push_back({ab, b, bc});
                next.push_back({ca, bc, c});
                next.push_back({ab, bc, ca});
            }
        }
        faces = std::move(next);
        ++r.rounds;
        over.clear();
        r.final_deviation = measure(over);
    }
    r.reached = r.final_deviation <= options.tolerance;
    r.added_vertices = int(image.size()) - source.vertex_count();
    r.mesh.positions = std::move(image);
    r.mesh.faces = std::move(faces);
    return r;
}

}  // namespace smap::surfacemap
