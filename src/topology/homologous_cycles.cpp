// smap topology: shortest walks in a homology class by Dijkstra on the lazily built homology cover,
// meeting in the middle.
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
    int find(const std::vector<int>& sums) const {  // -1 when no state has these sums yet
        auto it = ids_.find(sums);
        return it == ids_.end() ? -1 : it->second;
    }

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
                                          const std::vector<int>& starts, const CycleSearch& search) {
    const int dimension = cocycles.dimension;
    if (int(target.size()) != dimension)
        fail(SMAP_ERROR_SIZE_MISMATCH, "shortest_homologous_cycle: the target has " + std::to_string(target.size()) +
                                           " numbers for a basis of " + std::to_string(dimension));
    const std::vector<char>& allowed = search.allowed;
    if (!allowed.empty() && int(allowed.size()) != c.vertex_count())
        fail(SMAP_ERROR_SIZE_MISMATCH, "shortest_homologous_cycle: `allowed` needs one entry per vertex");
    if (std::all_of(target.begin(), target.end(), [](int k) { return k == 0; }))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "shortest_homologous_cycle: the target class is trivial");
    auto permitted = [&](int v) { return allowed.empty() || allowed[size_t(v)] != 0; };
    FibreTable fibres;
    const int zero = fibres.id(std::vector<int>(size_t(dimension), 0));
    HomologousCycle best, best_simple;
    best.length = best_simple.length = std::min(kUnreachable, search.upper_bound);
    bool complete = true;
    long explored = 0;
    // The cocycle sums after crossing halfedge h, and the same shifted by `shift` times the target.
    std::vector<int> after, paired;
    auto step = [&](const std::vector<int>& sums, int h) {
        after = sums;
        const int e = c.edge_of(h), row = cocycles.edge_row[size_t(e)];
        if (row < 0) return;
        const int sign = c.edge_halfedge(e) == h ? 1 : -1;
        for (int j = 0; j < dimension; ++j) after[size_t(j)] += sign * cocycles.rows[size_t(row)][size_t(j)];
    };
    auto shifted = [&](int shift) {
        paired = after;
        for (int j = 0; j < dimension; ++j) paired[size_t(j)] += shift * target[size_t(j)];
        return fibres.find(paired);
    };
    auto key_of = [](int fibre, int vertex) { return (uint64_t(uint32_t(fibre)) << 32) | uint32_t(vertex); };

    for (int start : starts) {
        if (!permitted(start)) continue;
        // Half-walks from the start, by Dijkstra on the cover, out to half the best length.
        std::vector<State> states{{start, zero, -1, 0.0}};
        std::vector<char> settled{0};
        std::unordered_map<uint64_t, int> index{{key_of(zero, start), 0}};
        using Entry = std::pair<double, int>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
        queue.push({0.0, 0});
        // A closed walk of the class: the half-walk to `first`, the edge to `second`'s vertex,
        // and `second`'s half-walk backwards.
        auto consider = [&](int first, int second, double length) {
            if (length >= best.length && length >= best_simple.length) return;
            HomologousCycle found;
            for (int t = first; t >= 0; t = states[size_t(t)].parent) found.cycle.push_back(states[size_t(t)].vertex);
            std::reverse(found.cycle.begin(), found.cycle.end());
            for (int t = second; t >= 0; t = states[size_t(t)].parent) found.cycle.push_back(states[size_t(t)].vertex);
            found.length = length;
            found.simple = !visits_a_vertex_twice(found.cycle, c.vertex_count());
            if (found.length < best.length) best = found;
            if (found.simple && found.length < best_simple.length) best_simple = found;
        };
        while (!queue.empty()) {
            // No structured binding: clang 14 (Emscripten, the fuzzers) cannot capture one in a lambda.
            const double d = queue.top().first;
            const int s = queue.top().second;
            queue.pop();
            if (settled[size_t(s)] || d > states[size_t(s)].distance) continue;
            // A closed walk shorter than the best splits at an edge into two half-walks from the
            // start, each shorter than half the best: both are settled before this bound.
            if (2.0 * d >= best_simple.length) break;
            settled[size_t(s)] = 1;
            if (explored + long(states.size()) > search.state_budget) {
                complete = false;
                break;
            }
            const State here = states[size_t(s)];
            const std::vector<int> sums = fibres.sums(here.fibre);
            c.for_each_outgoing(here.vertex, [&](int h) {
                const int v = c.to(h);
                if (!permitted(v)) return;
                const double l = lengths[size_t(c.edge_of(h))];
                step(sums, h);
                // Pair with settled half-walks ending at v: this one then the edge then that one
                // backwards closes with sums after - theirs = target; or theirs, the edge
                // backwards and this one backwards, with theirs - after... = target.
                for (const int shift : {-1, 1}) {
                    const int fibre = shifted(shift);
                    if (fibre < 0) continue;
                    auto it = index.find(key_of(fibre, v));
                    if (it == index.end() || !settled[size_t(it->second)]) continue;
                    const double length = here.distance + l + states[size_t(it->second)].distance;
                    if (shift < 0) consider(s, it->second, length);
                    else consider(it->second, s, length);
                }
                const double nd = here.distance + l;
                if (2.0 * nd >= best_simple.length) return;
                const int fibre = fibres.id(after);
                auto [it, inserted] = index.emplace(key_of(fibre, v), int(states.size()));
                if (inserted) {
                    states.push_back({v, fibre, s, nd});
                    settled.push_back(0);
                } else if (!settled[size_t(it->second)] && nd < states[size_t(it->second)].distance) {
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
    }
    const bool found_any = best.length < std::min(kUnreachable, search.upper_bound);
    const bool found_simple = best_simple.length < std::min(kUnreachable, search.upper_bound);
    HomologousCycle result = found_simple ? best_simple : (found_any ? best : HomologousCycle{});
    result.explored_states = explored;
    // With a finite bound and nothing below it, the caller's walk is the shortest.
    const bool bounded = search.upper_bound < kUnreachable;
    result.shortest = complete && (found_any ? result.length == best.length : bounded);
    if (result.cycle.empty()) result.length = 0.0;
    return result;
}

}  // namespace smap::topology
