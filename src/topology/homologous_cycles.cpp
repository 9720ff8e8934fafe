// smap topology: shortest walks in a homology class by Dijkstra on the lazily built homology cover.
#include "topology/homologous_cycles.h"

#include "core/error.h"
#include "mesh/editing.h"
#include "topology/intersection_number.h"
#include "topology/shortest_paths.h"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <queue>
#include <string>
#include <unordered_map>

namespace smap::topology {

namespace {

struct VectorHash {
    size_t operator()(const std::vector<int>& v) const {
        uint64_t h = 0x9e3779b97f4a7c15ull;
        for (int x : v) h = (h ^ uint64_t(uint32_t(x))) * 0x100000001b3ull + (h >> 29);
        return size_t(h);
    }
};

// The cover's fibres: each distinct vector of cocycle sums gets a small id.
class FibreTable {
public:
    int id(const std::vector<int>& sums) {
        auto it = ids_.find(sums);
        if (it != ids_.end()) return it->second;
        const int id = int(sums_.size());
        ids_.emplace(sums, id);
        sums_.push_back(sums);
        return id;
    }
    const std::vector<int>& sums(int id) const { return sums_[size_t(id)]; }

private:
    std::unordered_map<std::vector<int>, int, VectorHash> ids_;
    std::vector<std::vector<int>> sums_;
};

struct State {
    int vertex, fibre, parent;
    double distance;
};

bool visits_a_vertex_twice(const std::vector<int>& cycle, int vertex_count) {
    std::vector<char> seen(size_t(vertex_count), 0);
    for (size_t k = 0; k + 1 < cycle.size(); ++k) {
        if (seen[size_t(cycle[k])]) return true;
        seen[size_t(cycle[k])] = 1;
    }
    return false;
}

}  // namespace

IntersectionCocycles::IntersectionCocycles(const Connectivity& c, const std::vector<std::vector<int>>& basis) {
    dimension = int(basis.size());
    edge_row.assign(size_t(c.edge_count()), -1);
    for (size_t j = 0; j < basis.size(); ++j) {
        const std::vector<int> values = intersection_cocycle(c, basis[j]);
        for (int e = 0; e < c.edge_count(); ++e) {
            if (values[size_t(e)] == 0) continue;
            if (edge_row[size_t(e)] < 0) {
                edge_row[size_t(e)] = int(rows.size());
                rows.emplace_back(basis.size(), 0);
            }
            rows[size_t(edge_row[size_t(e)])][j] = values[size_t(e)];
        }
    }
}

std::vector<int> IntersectionCocycles::numbers(const Connectivity& c, const std::vector<int>& walk) const {
    std::vector<int> sums(size_t(dimension), 0);
    for (size_t k = 1; k < walk.size(); ++k) {
        const int h = find_halfedge(c, walk[k - 1], walk[k]);
        if (h < 0)
            fail(SMAP_ERROR_INVALID_ARGUMENT, "intersection numbers: no edge (" + std::to_string(walk[k - 1]) + ", " +
                                                  std::to_string(walk[k]) + ") on the walk");
        const int e = c.edge_of(h);
        const int row = edge_row[size_t(e)];
        if (row < 0) continue;
        const int sign = c.edge_halfedge(e) == h ? 1 : -1;
        for (int j = 0; j < dimension; ++j) sums[size_t(j)] += sign * rows[size_t(row)][size_t(j)];
    }
    return sums;
}

HomologousCycle shortest_homologous_cycle(const Connectivity& c, const std::vector<double>& lengths,
                                          const IntersectionCocycles& cocycles, const std::vector<int>& target,
                                          const std::vector<int>& starts, long state_budget,
                                          const std::vector<char>& allowed) {
    if (int(target.size()) != cocycles.dimension)
        fail(SMAP_ERROR_SIZE_MISMATCH, "shortest_homologous_cycle: the target has " + std::to_string(target.size()) +
                                           " numbers for a basis of " + std::to_string(cocycles.dimension));
    if (!allowed.empty() && int(allowed.size()) != c.vertex_count())
        fail(SMAP_ERROR_SIZE_MISMATCH, "shortest_homologous_cycle: `allowed` needs one entry per vertex");
    auto permitted = [&](int v) { return allowed.empty() || allowed[size_t(v)] != 0; };
    FibreTable fibres;
    const int zero = fibres.id(std::vector<int>(size_t(cocycles.dimension), 0));
    const int goal = fibres.id(target);
    HomologousCycle best, best_simple;
    best.length = best_simple.length = kUnreachable;
    bool complete = true;
    std::vector<int> sums;
    long explored = 0;
    for (int start : starts) {
        if (!permitted(start)) continue;
        std::vector<State> states{{start, zero, -1, 0.0}};
        std::unordered_map<uint64_t, int> index{{(uint64_t(uint32_t(zero)) << 32) | uint32_t(start), 0}};
        using Entry = std::pair<double, int>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
        queue.push({0.0, 0});
        int reached = -1;
        while (!queue.empty()) {
            // No structured binding: clang 14 (Emscripten, the fuzzers) cannot capture one in a lambda.
            const double d = queue.top().first;
            const int s = queue.top().second;
            queue.pop();
            if (d > states[size_t(s)].distance) continue;
            if (d >= best_simple.length) break;  // nothing through this start beats the best simple walk
            const State here = states[size_t(s)];
            if (here.vertex == start && here.fibre == goal && s != 0) {
                reached = s;
                break;
            }
            if (explored + long(states.size()) > state_budget) {
                complete = false;
                break;
            }
            c.for_each_outgoing(here.vertex, [&](int h) {
                const int v = c.to(h), e = c.edge_of(h);
                if (!permitted(v)) return;
                const double nd = d + lengths[size_t(e)];
                if (nd >= best_simple.length) return;
                int fibre = here.fibre;
                const int row = cocycles.edge_row[size_t(e)];
                if (row >= 0) {
                    const int sign = c.edge_halfedge(e) == h ? 1 : -1;
                    sums = fibres.sums(here.fibre);
                    for (int j = 0; j < cocycles.dimension; ++j) sums[size_t(j)] += sign * cocycles.rows[size_t(row)][size_t(j)];
                    fibre = fibres.id(sums);
                }
                const uint64_t key = (uint64_t(uint32_t(fibre)) << 32) | uint32_t(v);
                auto [it, inserted] = index.emplace(key, int(states.size()));
                if (inserted) {
                    states.push_back({v, fibre, s, nd});
                } else if (nd < states[size_t(it->second)].distance) {
                    states[size_t(it->second)].distance = nd;
                    states[size_t(it->second)].parent = s;
                } else {
                    return;
                }
                queue.push({nd, it->second});
            });
        }
        explored += long(states.size());
        if (!complete) break;
        if (reached < 0) continue;
        HomologousCycle found;
        for (int s = reached; s >= 0; s = states[size_t(s)].parent) found.cycle.push_back(states[size_t(s)].vertex);
        std::reverse(found.cycle.begin(), found.cycle.end());
        found.length = states[size_t(reached)].distance;
        found.simple = !visits_a_vertex_twice(found.cycle, c.vertex_count());
        if (found.length < best.length) best = found;
        if (found.simple && found.length < best_simple.length) best_simple = found;
    }
    HomologousCycle result = best_simple.cycle.empty() ? best : best_simple;
    result.explored_states = explored;
    result.shortest = complete && !best.cycle.empty() && result.length == best.length;
    if (result.cycle.empty()) result.length = 0.0;
    return result;
}

}  // namespace smap::topology
