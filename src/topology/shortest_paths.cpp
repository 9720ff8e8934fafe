// smap topology: Dijkstra on the edge graph.
#include "topology/shortest_paths.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <string>
#include <utility>

namespace smap::topology {

std::vector<double> edge_lengths(const Mesh& mesh, const Connectivity& connectivity) {
    std::vector<double> lengths(size_t(connectivity.edge_count()));
    for (int e = 0; e < connectivity.edge_count(); ++e) {
        const int h = connectivity.edge_halfedge(e);
        lengths[size_t(e)] =
            (mesh.positions[size_t(connectivity.from(h))] - mesh.positions[size_t(connectivity.to(h))]).norm();
    }
    return lengths;
}

std::vector<int> ShortestPathTree::path_to(int v) const {
    std::vector<int> path;
    if (v < 0 || size_t(v) >= distance.size() || !reached(v)) return path;
    for (int u = v; u >= 0; u = parent[size_t(u)]) path.push_back(u);
    std::reverse(path.begin(), path.end());
    return path;
}

namespace {

void require_vertex(int v, int vertex_count, const char* what) {
    if (v < 0 || v >= vertex_count)
        fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, std::string(what) + " vertex " + std::to_string(v) +
                                                " is outside [0, " + std::to_string(vertex_count) + ")");
}

}  // namespace

ShortestPathTree dijkstra(const Connectivity& connectivity, const std::vector<double>& edge_weights,
                          const std::vector<int>& sources, const DijkstraOptions& options,
                          const Progress& progress) {
    const int n = connectivity.vertex_count();
    if (int(edge_weights.size()) != connectivity.edge_count())
        fail(SMAP_ERROR_SIZE_MISMATCH, "edge metric has " + std::to_string(edge_weights.size()) +
                                           " weights for " + std::to_string(connectivity.edge_count()) + " edges");
    if (!options.blocked.empty() && int(options.blocked.size()) != n)
        fail(SMAP_ERROR_SIZE_MISMATCH, "blocked mask has " + std::to_string(options.blocked.size()) +
                                           " entries for " + std::to_string(n) + " vertices");
    if (!options.source_offsets.empty() && options.source_offsets.size() != sources.size())
        fail(SMAP_ERROR_SIZE_MISMATCH, "source_offsets must have one entry per source");
    for (int s : sources) require_vertex(s, n, "source");
    for (int t : options.targets) require_vertex(t, n, "target");
    for (size_t e = 0; e < edge_weights.size(); ++e) {
        const double w = edge_weights[e];
        if (!(w >= 0.0) || !std::isfinite(w))
            fail(SMAP_ERROR_INVALID_ARGUMENT, "edge metric: weight of edge " + std::to_string(e) + " is " +
                                                  std::to_string(w) + " (must be finite and >= 0)");
    }

    ShortestPathTree tree;
    tree.distance.assign(size_t(n), kUnreachable);
    tree.parent.assign(size_t(n), -1);
    tree.parent_edge.assign(size_t(n), -1);
    tree.source.assign(size_t(n), -1);
    std::vector<char> settled(size_t(n), 0);
    std::vector<char> is_target(size_t(n), 0);
    std::vector<char> is_source(size_t(n), 0);
    int targets_left = 0;
    for (int t : options.targets)
        if (!is_target[size_t(t)]) {
            is_target[size_t(t)] = 1;
            ++targets_left;
        }
    const bool has_targets = targets_left > 0;
    const bool has_blocked = !options.blocked.empty();

    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    for (size_t i = 0; i < sources.size(); ++i) {
        const int s = sources[i];
        is_source[size_t(s)] = 1;
        const double d0 = options.source_offsets.empty() ? 0.0 : options.source_offsets[i];
        if (d0 < tree.distance[size_t(s)]) {
            tree.distance[size_t(s)] = d0;
            tree.source[size_t(s)] = int(i);
            queue.push({d0, s});
        }
    }

    size_t settled_count = 0;
    while (!queue.empty()) {
        const Entry top = queue.top();
        queue.pop();
        const double d = top.first;
        const int v = top.second;
        if (settled[size_t(v)] || d > tree.distance[size_t(v)]) continue;
        settled[size_t(v)] = 1;
        if ((++settled_count & 0xffff) == 0) progress.report(double(settled_count) / double(n));
        if (has_targets && is_target[size_t(v)] && (--targets_left == 0 || options.stop_at_first_target)) break;
        // A blocked vertex may end a path (as a source or a target) but never carries one on.
        if (has_blocked && options.blocked[size_t(v)] && !is_source[size_t(v)]) continue;
        const int start = connectivity.vertex_halfedge(v);
        if (start < 0) continue;
        auto relax = [&](int u, int edge) {
            if (settled[size_t(u)]) return;
            if (has_blocked && options.blocked[size_t(u)] && !is_target[size_t(u)]) return;
            const double nd = d + edge_weights[size_t(edge)];
            if (nd < tree.distance[size_t(u)]) {
                tree.distance[size_t(u)] = nd;
                tree.parent[size_t(u)] = v;
                tree.parent_edge[size_t(u)] = edge;
                tree.source[size_t(u)] = tree.source[size_t(v)];
                queue.push({nd, u});
            }
        };
        int h = start;
        for (;;) {
            relax(connectivity.to(h), connectivity.edge_of(h));
            const int p = Connectivity::prev(h);
            const int o = connectivity.opposite(p);
            if (o < 0) {
                relax(connectivity.from(p), connectivity.edge_of(p));  // the far boundary neighbour
                break;
            }
            h = o;
            if (h == start) break;
        }
    }
    return tree;
}

std::vector<int> shortest_path(const Connectivity& connectivity, const std::vector<double>& edge_weights,
                               const std::vector<int>& from, const std::vector<int>& to,
                               const std::vector<char>& blocked) {
    DijkstraOptions options;
    options.targets = to;
    options.blocked = blocked;
    options.stop_at_first_target = true;
    const ShortestPathTree tree = dijkstra(connectivity, edge_weights, from, options);
    int best = -1;
    for (int t : to)
        if (tree.reached(t) && (best < 0 || tree.distance[size_t(t)] < tree.distance[size_t(best)])) best = t;
    return best < 0 ? std::vector<int>{} : tree.path_to(best);
}

std::vector<int> shortest_interior_path(const Connectivity& c, const std::vector<double>& w,
                                        const std::vector<int>& from, const std::vector<int>& to,
                                        const std::vector<char>& blocked_or_none) {
    if (int(w.size()) != c.edge_count())
        fail(SMAP_ERROR_SIZE_MISMATCH, "shortest_interior_path: " + std::to_string(w.size()) + " edge weights for " +
                                           std::to_string(c.edge_count()) + " edges");
    if (!blocked_or_none.empty() && int(blocked_or_none.size()) != c.vertex_count())
        fail(SMAP_ERROR_SIZE_MISMATCH, "shortest_interior_path: the blocked mask has " +
                                           std::to_string(blocked_or_none.size()) + " entries for " +
                                           std::to_string(c.vertex_count()) + " vertices");
    const std::vector<char> blocked =
        blocked_or_none.empty() ? std::vector<char>(size_t(c.vertex_count()), 0) : blocked_or_none;
    for (const std::vector<int>* ends : {&from, &to})
        for (const int v : *ends)
            if (v < 0 || v >= c.vertex_count())
                fail(SMAP_ERROR_INVALID_ARGUMENT,
                     "shortest_interior_path: vertex " + std::to_string(v) + " is out of range");
    std::vector<int> sources, entry;
    std::vector<double> offsets;
    for (const int x : from)
        c.for_each_outgoing(x, [&](int h) {
            const int u = c.to(h);
            if (blocked[size_t(u)]) return;
            sources.push_back(u);
            entry.push_back(x);
            offsets.push_back(w[size_t(c.edge_of(h))]);
        });
    if (sources.empty()) return {};
    DijkstraOptions options;
    options.blocked = blocked;
    options.source_offsets = offsets;
    const ShortestPathTree tree = dijkstra(c, w, sources, options);
    double best = kUnreachable;
    int last = -1, end = -1;
    for (const int z : to)
        c.for_each_outgoing(z, [&](int h) {
            const int y = c.to(h);
            if (blocked[size_t(y)] || !tree.reached(y)) return;
            const double total = tree.distance[size_t(y)] + w[size_t(c.edge_of(h))];
            if (total < best) {
                best = total;
                last = y;
                end = z;
            }
        });
    if (last < 0) return {};
    std::vector<int> path{entry[size_t(tree.source[size_t(last)])]};
    for (const int v : tree.path_to(last)) path.push_back(v);
    path.push_back(end);
    return path;
}

double path_length(const Mesh& mesh, const std::vector<int>& path) {
    double length = 0.0;
    for (size_t i = 1; i < path.size(); ++i)
        length += (mesh.positions[size_t(path[i])] - mesh.positions[size_t(path[i - 1])]).norm();
    return length;
}

}  // namespace smap::topology
