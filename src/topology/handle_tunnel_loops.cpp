// smap topology: handle and tunnel loops by linking numbers.
#include "topology/handle_tunnel_loops.h"

#include "mesh/connectivity.h"
#include "mesh/geometry.h"
#include "mesh/topology_summary.h"
#include "topology/intersection_number.h"
#include "topology/shortest_paths.h"
#include "topology/system_of_loops.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace smap::topology {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Removes the tree tail a greedy loop shares with itself: [x, a, .., c, .., c, .., a, x] -> the
// simple loop from c.
std::vector<int> strip_tail(const std::vector<int>& loop) {
    size_t t = 0;
    const size_t n = loop.size();
    while (t + 1 < n - 1 - t && loop[t + 1] == loop[n - 2 - t]) ++t;
    return std::vector<int>(loop.begin() + long(t), loop.end() - long(t));
}

struct Candidate {
    std::vector<int> loop;
    double length = 0.0;
    Eigen::VectorXi coordinates;  // in the reference basis
};

}  // namespace

double linking_number(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    double total = 0.0;
    const size_t na = a.size(), nb = b.size();
    for (size_t i = 0; i < na; ++i) {
        const Vec3& p1 = a[i];
        const Vec3& p2 = a[(i + 1) % na];
        const Vec3 r12 = p2 - p1;
        if (r12.squaredNorm() == 0.0) continue;
        for (size_t j = 0; j < nb; ++j) {
            const Vec3& p3 = b[j];
            const Vec3& p4 = b[(j + 1) % nb];
            const Vec3 r13 = p3 - p1, r14 = p4 - p1, r23 = p3 - p2, r24 = p4 - p2, r34 = p4 - p3;
            const Vec3 c1 = r13.cross(r14), c2 = r14.cross(r24), c3 = r24.cross(r23), c4 = r23.cross(r13);
            const double l1 = c1.norm(), l2 = c2.norm(), l3 = c3.norm(), l4 = c4.norm();
            if (l1 == 0.0 || l2 == 0.0 || l3 == 0.0 || l4 == 0.0) continue;  // coplanar: no solid angle
            const Vec3 n1 = c1 / l1, n2 = c2 / l2, n3 = c3 / l3, n4 = c4 / l4;
            auto asin_clamped = [](double x) { return std::asin(std::clamp(x, -1.0, 1.0)); };
            const double omega = asin_clamped(n1.dot(n2)) + asin_clamped(n2.dot(n3)) + asin_clamped(n3.dot(n4)) +
                                 asin_clamped(n4.dot(n1));
            const double orientation = r34.cross(r12).dot(r13);
            total += orientation > 0 ? omega : orientation < 0 ? -omega : 0.0;
        }
    }
    return total / (4.0 * kPi);
}

void reorder_pairs(HandleTunnelLoops& loops, const std::vector<int>& order) {
    const size_t g = loops.handles.size();
    std::vector<char> seen(g, 0);
    if (order.size() != g) fail(SMAP_ERROR_SIZE_MISMATCH, "reorder_pairs: the order must list every pair once");
    for (int i : order) {
        if (i < 0 || size_t(i) >= g || seen[size_t(i)])
            fail(SMAP_ERROR_INVALID_ARGUMENT, "reorder_pairs: " + std::to_string(i) + " is not a pair index or repeats");
        seen[size_t(i)] = 1;
    }
    HandleTunnelLoops r = loops;
    for (size_t k = 0; k < g; ++k) {
        const size_t i = size_t(order[k]);
        r.handles[k] = loops.handles[i];
        r.tunnels[k] = loops.tunnels[i];
        r.handle_lengths[k] = loops.handle_lengths[i];
        r.tunnel_lengths[k] = loops.tunnel_lengths[i];
    }
    loops = std::move(r);
}

HandleTunnelLoops handle_tunnel_loops(const Mesh& surface, const HandleTunnelOptions& options, const Progress& progress) {
    if (surface.face_count() == 0) fail(SMAP_ERROR_EMPTY_MESH, "handle_tunnel_loops: the mesh has no faces");
    const Connectivity c(surface);
    const TopologySummary topology = summarize_topology(surface, c);
    if (topology.component_count != 1 || topology.boundary_loop_count != 0)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "handle_tunnel_loops: needs one closed surface (got " +
                                            std::to_string(topology.component_count) + " components, " +
                                            std::to_string(topology.boundary_loop_count) + " boundary loops)");
    HandleTunnelLoops result;
    result.genus = int(topology.genus);
    if (result.genus == 0) return result;
    const int g = result.genus, n2 = 2 * g;

    // Outward normals: the enclosed volume is positive when the faces wind outward.
    double volume = 0.0;
    for (const Face& f : surface.faces)
        volume += surface.positions[size_t(f[0])].dot(surface.positions[size_t(f[1])].cross(surface.positions[size_t(f[2])]));
    std::vector<Vec3> normals = vertex_normals(surface);
    if (volume < 0)
        for (Vec3& n : normals) n = -n;
    const std::vector<double> lengths = edge_lengths(surface, c);
    const double mean_edge = std::accumulate(lengths.begin(), lengths.end(), 0.0) / double(lengths.size());
    const double push = options.push_fraction * mean_edge;

    auto simple_greedy_loops = [&](int base) {
        std::vector<std::vector<int>> loops;
        for (const auto& loop : greedy_loops(c, lengths, base)) loops.push_back(strip_tail(loop));
        return loops;
    };
    auto pushed = [&](const std::vector<int>& loop, double sign) {
        std::vector<Vec3> points;
        for (size_t k = 0; k + 1 < loop.size(); ++k)
            points.push_back(surface.positions[size_t(loop[k])] + sign * push * normals[size_t(loop[k])]);
        return points;
    };

    // Reference basis, its intersection form and its linking matrix.
    const std::vector<std::vector<int>> reference = simple_greedy_loops(c.faces()[0][0]);
    Eigen::MatrixXd omega(n2, n2);
    Eigen::MatrixXi linking(n2, n2);
    for (int i = 0; i < n2; ++i) {
        const std::vector<Vec3> inner = pushed(reference[size_t(i)], -1.0);
        for (int j = 0; j < n2; ++j) {
            omega(i, j) = intersection_number(c, reference[size_t(i)], reference[size_t(j)]);
            const double lk = linking_number(inner, pushed(reference[size_t(j)], +1.0));
            const double rounded = std::round(lk);
            if (std::abs(lk - rounded) > 0.1)
                fail(SMAP_ERROR_BAD_GEOMETRY, "handle_tunnel_loops: linking number " + std::to_string(lk) +
                                                  " of reference loops " + std::to_string(i) + " and " +
                                                  std::to_string(j) + " is not near an integer (self-intersecting surface?)");
            linking(i, j) = int(rounded);
        }
    }
    progress.report(0.2);
    const Eigen::FullPivLU<Eigen::MatrixXd> omega_lu(omega.transpose());
    if (omega_lu.rank() != n2)
        fail(SMAP_ERROR_INTERNAL, "handle_tunnel_loops: the reference loops are not a homology basis");
    result.linking_matrix.assign(size_t(n2), std::vector<int>(size_t(n2)));
    for (int i = 0; i < n2; ++i)
        for (int j = 0; j < n2; ++j) result.linking_matrix[size_t(i)][size_t(j)] = linking(i, j);

    // Candidates and their classes.
    std::vector<Candidate> handles_pool, tunnels_pool;
    auto consider = [&](const std::vector<std::vector<int>>& loops) {
        for (const auto& loop : loops) {
            Eigen::VectorXd s(n2);
            for (int j = 0; j < n2; ++j) s(j) = intersection_number(c, loop, reference[size_t(j)]);
            const Eigen::VectorXd x = omega_lu.solve(s);
            Candidate candidate;
            candidate.loop = loop;
            candidate.length = path_length(surface, loop);
            candidate.coordinates = x.array().round().cast<int>();
            if (candidate.coordinates.isZero()) continue;
            const Eigen::VectorXi left = candidate.coordinates.transpose() * linking;
            const Eigen::VectorXi right = linking * candidate.coordinates;
            if (left.isZero()) handles_pool.push_back(candidate);
            if (right.isZero()) tunnels_pool.push_back(candidate);
        }
    };
    // Spread base points (farthest-point sampling in space).
    std::vector<int> seeds{c.faces()[0][0]};
    std::vector<double> distance(size_t(surface.vertex_count()), 1e300);
    for (int round = 0; round < std::max(1, options.seed_count); ++round) {
        const Vec3 p = surface.positions[size_t(seeds.back())];
        int far = seeds.back();
        for (int v = 0; v < surface.vertex_count(); ++v) {
            if (c.is_isolated(v)) continue;
            distance[size_t(v)] = std::min(distance[size_t(v)], (surface.positions[size_t(v)] - p).squaredNorm());
            if (distance[size_t(v)] > distance[size_t(far)]) far = v;
        }
        if (round + 1 < options.seed_count) seeds.push_back(far);
    }
    consider(reference);
    for (size_t k = 0; k < seeds.size(); ++k) {
        consider(simple_greedy_loops(seeds[k]));
        progress.report(0.2 + 0.4 * double(k + 1) / double(seeds.size()));
    }

    // The g shortest independent classes of each kernel.
    auto select = [&](std::vector<Candidate>& pool) {
        std::stable_sort(pool.begin(), pool.end(), [](const Candidate& a, const Candidate& b) { return a.length < b.length; });
        std::vector<Candidate> chosen;
        Eigen::MatrixXd span(n2, 0);
        for (const Candidate& candidate : pool) {
            Eigen::MatrixXd trial(n2, span.cols() + 1);
            trial << span, candidate.coordinates.cast<double>();
            if (Eigen::FullPivLU<Eigen::MatrixXd>(trial).rank() == trial.cols()) {
                span = trial;
                chosen.push_back(candidate);
                if (int(chosen.size()) == g) break;
            }
        }
        return chosen;
    };
    std::vector<Candidate> handles = select(handles_pool), tunnels = select(tunnels_pool);
    // Second round: base points along the best loops, where shorter loops of the other classes cross.
    std::vector<int> more;
    for (const auto* chosen : {&handles, &tunnels})
        for (const Candidate& candidate : *chosen) {
            const size_t m = candidate.loop.size() - 1;
            const size_t step = std::max<size_t>(1, m / size_t(std::max(1, options.refine_seeds)));
            for (size_t k = 0; k < m; k += step) more.push_back(candidate.loop[k]);
        }
    for (size_t k = 0; k < more.size(); ++k) {
        consider(simple_greedy_loops(more[k]));
        progress.report(0.6 + 0.35 * double(k + 1) / double(more.size()));
    }
    handles = select(handles_pool);
    tunnels = select(tunnels_pool);
    if (int(handles.size()) != g || int(tunnels.size()) != g)
        fail(SMAP_ERROR_INTERNAL, "handle_tunnel_loops: found " + std::to_string(handles.size()) + " handle and " +
                                      std::to_string(tunnels.size()) + " tunnel classes for genus " + std::to_string(g));

    // Pair each handle with the tunnel it crosses once; orient tunnels so h_i . t_i = +1.
    std::vector<int> partner(static_cast<size_t>(g), -1);
    std::vector<char> used(static_cast<size_t>(g), 0);
    for (int i = 0; i < g; ++i)
        for (int j = 0; j < g && partner[size_t(i)] < 0; ++j)
            if (!used[size_t(j)] && std::abs(intersection_number(c, handles[size_t(i)].loop, tunnels[size_t(j)].loop)) == 1) {
                partner[size_t(i)] = j;
                used[size_t(j)] = 1;
            }
    for (int i = 0; i < g; ++i)
        if (partner[size_t(i)] < 0)
            for (int j = 0; j < g; ++j)
                if (!used[size_t(j)]) {
                    partner[size_t(i)] = j;
                    used[size_t(j)] = 1;
                    break;
                }
    std::vector<Candidate> paired_tunnels;
    for (int i = 0; i < g; ++i) {
        Candidate t = tunnels[size_t(partner[size_t(i)])];
        if (intersection_number(c, handles[size_t(i)].loop, t.loop) < 0) std::reverse(t.loop.begin(), t.loop.end());
        paired_tunnels.push_back(std::move(t));
    }
    result.paired = true;
    for (int i = 0; i < g; ++i)
        for (int j = 0; j < g; ++j)
            result.paired = result.paired &&
                            intersection_number(c, handles[size_t(i)].loop, paired_tunnels[size_t(j)].loop) == (i == j ? 1 : 0);

    // Default order (4.4.7): by the angle of each pair's centre in the xy-plane.
    std::vector<Vec2> centres(static_cast<size_t>(g));
    Vec2 centroid = Vec2::Zero();
    for (int i = 0; i < g; ++i) {
        Vec2 sum = Vec2::Zero();
        int count = 0;
        for (const auto* loop : {&handles[size_t(i)].loop, &paired_tunnels[size_t(i)].loop})
            for (int v : *loop) {
                sum += surface.positions[size_t(v)].head<2>();
                ++count;
            }
        centres[size_t(i)] = sum / double(count);
        centroid += centres[size_t(i)] / double(g);
    }
    std::vector<int> order(static_cast<size_t>(g));
    std::iota(order.begin(), order.end(), 0);
    std::vector<double> angle(static_cast<size_t>(g));
    for (int i = 0; i < g; ++i) {
        const Vec2 d = centres[size_t(i)] - centroid;
        angle[size_t(i)] = std::atan2(d.y(), d.x());
    }
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return angle[size_t(a)] < angle[size_t(b)]; });
    for (int i = 0; i < g; ++i) {
        result.handles.push_back(handles[size_t(i)].loop);
        result.handle_lengths.push_back(handles[size_t(i)].length);
        result.tunnels.push_back(paired_tunnels[size_t(i)].loop);
        result.tunnel_lengths.push_back(paired_tunnels[size_t(i)].length);
    }
    reorder_pairs(result, order);
    progress.report(1.0);
    return result;
}

}  // namespace smap::topology
