// smap topology: shortest homotopic cycles by the cylinder construction.
#include "topology/homotopic_cycles.h"

#include "mesh/editing.h"
#include "mesh/topology_summary.h"
#include "topology/refinement.h"
#include "topology/shortest_paths.h"

#include <algorithm>
#include <deque>
#include <string>
#include <unordered_map>

namespace smap::topology {

namespace {

// The vertices next to the listed loops (but on none of them): a path kept off them leaves a
// cycle room to pass between the path and those loops.
std::vector<char> beside_loops(const Connectivity& c, const std::vector<std::vector<int>>& loops,
                               const std::vector<int>& which) {
    std::vector<char> on(size_t(c.vertex_count()), 0), beside(size_t(c.vertex_count()), 0);
    for (const std::vector<int>& loop : loops)
        for (const int v : loop) on[size_t(v)] = 1;
    for (const int i : which)
        for (const int v : loops[size_t(i)])
            c.for_each_neighbor(v, [&](int u) {
                if (!on[size_t(u)]) beside[size_t(u)] = 1;
            });
    return beside;
}

// Edge weights of a mesh derived from the input by cuts: an edge (a, b) weighs what input edge
// (orig[a], orig[b]) weighs (Euclidean length when no metric is given).
class DerivedMetric {
public:
    DerivedMetric(const Mesh& input, const Connectivity& c, const std::vector<double>& metric) {
        if (metric.empty()) return;
        if (int(metric.size()) != c.edge_count())
            fail(SMAP_ERROR_SIZE_MISMATCH, "edge metric has " + std::to_string(metric.size()) + " weights for " +
                                               std::to_string(c.edge_count()) + " edges");
        for (int e = 0; e < c.edge_count(); ++e) {
            const int h = c.edge_halfedge(e);
            weights_[edge_key(c.from(h), c.to(h))] = metric[size_t(e)];
        }
    }
    std::vector<double> weights(const Mesh& mesh, const Connectivity& c, const std::vector<int>& to_input) const {
        std::vector<double> w(size_t(c.edge_count()));
        for (int e = 0; e < c.edge_count(); ++e) {
            const int h = c.edge_halfedge(e);
            const int a = c.from(h), b = c.to(h);
            if (weights_.empty()) {
                w[size_t(e)] = (mesh.positions[size_t(a)] - mesh.positions[size_t(b)]).norm();
            } else {
                auto it = weights_.find(edge_key(to_input[size_t(a)], to_input[size_t(b)]));
                w[size_t(e)] = it == weights_.end() ? (mesh.positions[size_t(a)] - mesh.positions[size_t(b)]).norm()
                                                    : it->second;
            }
        }
        return w;
    }

private:
    std::unordered_map<uint64_t, double> weights_;
};

std::vector<int> identity(int n) {
    std::vector<int> v(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) v[size_t(i)] = i;
    return v;
}

std::vector<int> compose(const std::vector<int>& outer_to_middle, const std::vector<int>& middle_to_input) {
    std::vector<int> result(outer_to_middle.size());
    for (size_t i = 0; i < result.size(); ++i)
        result[i] = outer_to_middle[i] < 0 ? -1 : middle_to_input[size_t(outer_to_middle[i])];
    return result;
}

void require_boundary_index(const std::vector<std::vector<int>>& loops, int index, const char* what) {
    if (index < 0 || index >= int(loops.size()))
        fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, std::string(what) + ": boundary " + std::to_string(index) +
                                                " does not exist (the surface has " + std::to_string(loops.size()) +
                                                " boundary loops)");
}

void require_genus_zero(const Mesh& mesh, const Connectivity& c, const char* what) {
    const TopologySummary t = summarize_topology(mesh, c);
    if (t.component_count != 1 || t.genus != 0 || t.boundary_loop_count < 2)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, std::string(what) + ": needs one genus-0 surface with at least two boundary "
                                                            "loops (got " + std::to_string(t.component_count) +
                                                            " components, genus " + std::to_string(t.genus) + ", " +
                                                            std::to_string(t.boundary_loop_count) + " boundaries)");
}

// Vertices reachable from `seeds` inside `allowed` without entering `wall` (wall vertices are
// added to the region, seeds on the wall are skipped).
std::vector<char> flood(const Connectivity& c, const std::vector<char>& allowed, const std::vector<char>& wall,
                        const std::vector<int>& seeds) {
    std::vector<char> region(allowed.size(), 0);
    std::deque<int> queue;
    for (int s : seeds)
        if (allowed[size_t(s)] && !wall[size_t(s)] && !region[size_t(s)]) {
            region[size_t(s)] = 1;
            queue.push_back(s);
        }
    while (!queue.empty()) {
        const int v = queue.front();
        queue.pop_front();
        c.for_each_neighbor(v, [&](int u) {
            if (!allowed[size_t(u)] || region[size_t(u)] || wall[size_t(u)]) return;
            region[size_t(u)] = 1;
            queue.push_back(u);
        });
    }
    for (size_t v = 0; v < wall.size(); ++v)
        if (wall[v] && allowed[v]) region[v] = 1;
    return region;
}

}  // namespace

HomotopicCycle shortest_cycle_homotopic_to_boundary(const Mesh& mesh, int boundary,
                                                    const std::vector<double>& edge_metric, const Progress& progress) {
    const char* what = "shortest_cycle_homotopic_to_boundary";
    const Connectivity c0(mesh);
    require_genus_zero(mesh, c0, what);
    const std::vector<std::vector<int>> loops = c0.boundary_vertex_loops();
    require_boundary_index(loops, boundary, what);
    const DerivedMetric metric(mesh, c0, edge_metric);
    const std::vector<double> w0 = metric.weights(mesh, c0, identity(mesh.vertex_count()));

    // 1. Join the other boundaries into one by shortest paths between boundary loops.
    std::vector<int> loop_of(size_t(mesh.vertex_count()), -1);
    for (size_t i = 0; i < loops.size(); ++i)
        for (int v : loops[i]) loop_of[size_t(v)] = int(i);
    std::vector<char> blocked(size_t(mesh.vertex_count()), 0);
    for (int v = 0; v < mesh.vertex_count(); ++v) blocked[size_t(v)] = loop_of[size_t(v)] >= 0;
    std::vector<int> others;
    for (int i = 0; i < int(loops.size()); ++i)
        if (i != boundary) others.push_back(i);
    std::vector<char> joined(loops.size(), 0);
    joined[size_t(others[0])] = 1;
    const std::vector<char> near_c = beside_loops(c0, loops, {boundary});
    std::vector<int> cut_edges;
    for (size_t round = 1; round < others.size(); ++round) {
        std::vector<int> from, to;
        for (int i : others)
            for (int v : loops[size_t(i)]) (joined[size_t(i)] ? from : to).push_back(v);
        // Kept off c where it can be, so that the cycle around c has room between them.
        std::vector<char> off_c = blocked;
        for (size_t v = 0; v < off_c.size(); ++v) off_c[v] = off_c[v] || near_c[v];
        std::vector<int> path = shortest_path(c0, w0, from, to, off_c);
        if (path.empty()) path = shortest_path(c0, w0, from, to, blocked);
        if (path.empty())
            fail(SMAP_ERROR_BAD_GEOMETRY, std::string(what) + ": cannot join the boundary loops other than " +
                                              std::to_string(boundary) + " without touching a boundary");
        joined[size_t(loop_of[size_t(path.back())])] = 1;
        for (size_t k = 1; k < path.size(); ++k) cut_edges.push_back(find_edge(c0, path[k - 1], path[k]));
        for (int v : path) blocked[size_t(v)] = 1;
    }
    progress.report(0.1);
    MeshEdit cylinder = cut_edges.empty() ? MeshEdit{mesh, identity(mesh.vertex_count()), identity(mesh.face_count())}
                                          : cut_along_edges(mesh, c0, cut_edges);
    const Connectivity c1(cylinder.mesh);
    const std::vector<int> to_input1 = cylinder.vertex_to_original;

    // 2. gamma: shortest path from c to c' through the interior.
    std::vector<char> boundary1(size_t(cylinder.mesh.vertex_count()), 0);
    std::vector<int> on_c, on_other;
    for (int v = 0; v < cylinder.mesh.vertex_count(); ++v) boundary1[size_t(v)] = c1.is_boundary_vertex(v) ? 1 : 0;
    for (int v = 0; v < cylinder.mesh.vertex_count(); ++v)
        if (boundary1[size_t(v)]) (loop_of[size_t(to_input1[size_t(v)])] == boundary ? on_c : on_other).push_back(v);
    const std::vector<double> w1 = metric.weights(cylinder.mesh, c1, to_input1);
    const std::vector<int> gamma = shortest_interior_path(c1, w1, on_c, on_other, boundary1);
    if (gamma.size() < 3)
        fail(SMAP_ERROR_BAD_GEOMETRY, std::string(what) + ": no interior path from boundary " +
                                          std::to_string(boundary) + " to the others (split_dangerous_edges first)");
    progress.report(0.2);

    // 3. Slice gamma: a disk; its interior points come in pairs (P_i, P~_i).
    const MeshEdit disk = cut_along_path(cylinder.mesh, c1, gamma, false);
    const Connectivity cd(disk.mesh);
    const std::vector<int> to_input = compose(disk.vertex_to_original, to_input1);
    const int nd = disk.mesh.vertex_count();
    std::vector<int> copy_of(size_t(cylinder.mesh.vertex_count()), -1);
    for (int v = cylinder.mesh.vertex_count(); v < nd; ++v) copy_of[size_t(disk.vertex_to_original[size_t(v)])] = v;
    const int k = int(gamma.size()) - 2;
    std::vector<int> side(static_cast<size_t>(k)), other_side(static_cast<size_t>(k));
    for (int i = 0; i < k; ++i) {
        side[size_t(i)] = gamma[size_t(i + 1)];
        other_side[size_t(i)] = copy_of[size_t(gamma[size_t(i + 1)])];
        if (other_side[size_t(i)] < 0)
            fail(SMAP_ERROR_INTERNAL, std::string(what) + ": slice point " + std::to_string(gamma[size_t(i + 1)]) +
                                          " was not split");
    }
    // The true boundaries stay blocked; the two sides of the slit may be passed.
    std::vector<char> blocked_d(size_t(nd), 0);
    for (int v = 0; v < nd; ++v) blocked_d[size_t(v)] = boundary1[size_t(disk.vertex_to_original[size_t(v)])];
    const std::vector<double> wd = metric.weights(disk.mesh, cd, to_input);

    // 4. Divide and conquer over the pairs.
    HomotopicCycle result;
    result.slice_points = k;
    std::vector<double> pair_length(static_cast<size_t>(k), kUnreachable);
    std::vector<std::vector<int>> pair_path(static_cast<size_t>(k));
    struct Task {
        int lo, hi;
        std::vector<char> allowed;
    };
    std::vector<Task> stack;
    stack.push_back({0, k - 1, std::vector<char>(size_t(nd), 1)});
    int done = 0;
    while (!stack.empty()) {
        Task task = std::move(stack.back());
        stack.pop_back();
        if (task.lo > task.hi) continue;
        const int mid = (task.lo + task.hi) / 2;
        DijkstraOptions options;
        options.blocked = blocked_d;
        for (int v = 0; v < nd; ++v)
            if (!task.allowed[size_t(v)]) options.blocked[size_t(v)] = 1;
        options.targets = {other_side[size_t(mid)]};
        const ShortestPathTree tree = dijkstra(cd, wd, {side[size_t(mid)]}, options);
        ++result.dijkstra_runs;
        for (int v = 0; v < nd; ++v) result.settled_vertices += tree.reached(v) ? 1 : 0;
        std::vector<char> wall(size_t(nd), 0);
        if (tree.reached(other_side[size_t(mid)])) {
            pair_length[size_t(mid)] = tree.distance[size_t(other_side[size_t(mid)])];
            pair_path[size_t(mid)] = tree.path_to(other_side[size_t(mid)]);
            for (int v : pair_path[size_t(mid)]) wall[size_t(v)] = 1;
        }
        progress.report(0.2 + 0.8 * double(++done) / double(k));
        // Each half: the part of the region on its side of the dividing path, seeded from the
        // slit points of its pairs.
        for (int half = 0; half < 2; ++half) {
            const int lo = half == 0 ? task.lo : mid + 1;
            const int hi = half == 0 ? mid - 1 : task.hi;
            if (lo > hi) continue;
            std::vector<int> seeds;
            for (int i = lo; i <= hi; ++i) {
                seeds.push_back(side[size_t(i)]);
                seeds.push_back(other_side[size_t(i)]);
            }
            bool any_seed = false;
            for (int s : seeds) any_seed = any_seed || (!wall[size_t(s)] && task.allowed[size_t(s)]);
            std::vector<char> region = any_seed && !pair_path[size_t(mid)].empty()
                                           ? flood(cd, task.allowed, wall, seeds)
                                           : task.allowed;
            stack.push_back({lo, hi, std::move(region)});
        }
    }
    int best = -1;
    for (int i = 0; i < k; ++i)
        if (pair_length[size_t(i)] < kUnreachable && (best < 0 || pair_length[size_t(i)] < pair_length[size_t(best)]))
            best = i;
    if (best < 0)
        fail(SMAP_ERROR_BAD_GEOMETRY, std::string(what) + ": no cycle around boundary " + std::to_string(boundary) +
                                          " avoids the boundaries (split_dangerous_edges first)");
    for (int v : pair_path[size_t(best)]) result.cycle.push_back(to_input[size_t(v)]);
    result.length = pair_length[size_t(best)];
    return result;
}

HomotopicCycle shortest_cycle_homotopic_to_boundary_product(const Mesh& mesh, int boundary_a, int boundary_b,
                                                            const std::vector<double>& edge_metric,
                                                            const Progress& progress) {
    const char* what = "shortest_cycle_homotopic_to_boundary_product";
    const Connectivity c0(mesh);
    require_genus_zero(mesh, c0, what);
    const std::vector<std::vector<int>> loops = c0.boundary_vertex_loops();
    require_boundary_index(loops, boundary_a, what);
    require_boundary_index(loops, boundary_b, what);
    if (boundary_a == boundary_b) fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(what) + ": the two boundaries are the same");
    // The bridge is kept off the other boundaries where it can be: the cycle passes between them.
    std::vector<int> others;
    for (int i = 0; i < int(loops.size()); ++i)
        if (i != boundary_a && i != boundary_b) others.push_back(i);
    std::vector<int> bridge = shortest_path_between_boundaries(mesh, c0, boundary_a, boundary_b,
                                                               beside_loops(c0, loops, others), edge_metric);
    if (bridge.empty()) bridge = shortest_path_between_boundaries(mesh, c0, boundary_a, boundary_b, {}, edge_metric);
    if (bridge.empty())
        fail(SMAP_ERROR_BAD_GEOMETRY, std::string(what) + ": boundaries " + std::to_string(boundary_a) + " and " +
                                          std::to_string(boundary_b) + " cannot be joined through the interior");
    const MeshEdit merged = cut_along_path(mesh, c0, bridge, false);
    const Connectivity c1(merged.mesh);
    // The merged loop is the one through the bridge's first vertex.
    const std::vector<std::vector<int>> loops1 = c1.boundary_vertex_loops();
    int merged_index = -1;
    for (size_t i = 0; i < loops1.size(); ++i)
        if (std::find(loops1[i].begin(), loops1[i].end(), bridge.front()) != loops1[i].end()) merged_index = int(i);
    // Carry the metric onto the cut mesh.
    std::vector<double> metric1;
    if (!edge_metric.empty()) {
        const DerivedMetric derived(mesh, c0, edge_metric);
        metric1 = derived.weights(merged.mesh, c1, merged.vertex_to_original);
    }
    HomotopicCycle result = shortest_cycle_homotopic_to_boundary(merged.mesh, merged_index, metric1, progress);
    for (int& v : result.cycle) v = merged.vertex_to_original[size_t(v)];
    return result;
}

std::vector<int> shortest_path_between_boundaries(const Mesh& mesh, const Connectivity& c, int boundary_a,
                                                  int boundary_b, const std::vector<char>& blocked,
                                                  const std::vector<double>& edge_metric) {
    const std::vector<std::vector<int>> loops = c.boundary_vertex_loops();
    require_boundary_index(loops, boundary_a, "shortest_path_between_boundaries");
    require_boundary_index(loops, boundary_b, "shortest_path_between_boundaries");
    std::vector<char> mask = blocked.empty() ? std::vector<char>(size_t(mesh.vertex_count()), 0) : blocked;
    if (int(mask.size()) != mesh.vertex_count())
        fail(SMAP_ERROR_SIZE_MISMATCH, "shortest_path_between_boundaries: blocked mask has the wrong size");
    for (int v = 0; v < mesh.vertex_count(); ++v)
        if (c.is_boundary_vertex(v)) mask[size_t(v)] = 1;
    const std::vector<double> w = edge_metric.empty() ? edge_lengths(mesh, c) : edge_metric;
    return shortest_path(c, w, loops[size_t(boundary_a)], loops[size_t(boundary_b)], mask);
}

std::vector<int> shortest_path_to_curve(const Mesh& mesh, const Connectivity& c, int from,
                                        const std::vector<int>& curve, const std::vector<char>& blocked,
                                        const std::vector<double>& edge_metric) {
    const std::vector<double> w = edge_metric.empty() ? edge_lengths(mesh, c) : edge_metric;
    return shortest_path(c, w, {from}, curve, blocked);
}

}  // namespace smap::topology
