#include "pants/handle_patches.h"

#include "core/error.h"
#include "mesh/connectivity.h"
#include "mesh/editing.h"
#include "mesh/topology_summary.h"
#include "topology/handle_tunnel_loops.h"
#include "topology/homologous_cycles.h"
#include "topology/homotopic_cycles.h"
#include "topology/shortest_paths.h"
#include "topology/slice.h"

#include <algorithm>
#include <limits>
#include <string>
#include <unordered_map>

namespace smap::pants {

namespace {

// Homology-cover states per mesh vertex for one representative (the handle and tunnel loops'
// own search uses 400; a re-trace around blocked pairs explores about as much).
constexpr long kStatesPerVertex = 400;
// Starting vertices tried for the path across a sliced handle loop.
constexpr int kAcrossCandidates = 8;
// How much cheaper an edge of a handle patch is at the far end from the patch's boundary than
// beside it, for the handle cycle: enough to settle near ties (the meridians of a ring, within
// the few percent an edge path's length varies by), too little to move a clearly shortest one.
constexpr double kTieBreak = 0.1;

std::vector<int> without_repeat(std::vector<int> closed) {
    if (closed.size() > 1 && closed.front() == closed.back()) closed.pop_back();
    return closed;
}

std::vector<int> with_repeat(std::vector<int> open) {
    if (!open.empty()) open.push_back(open.front());
    return open;
}

bool stays_clear(const std::vector<int>& cycle, const std::vector<char>& blocked) {
    for (const int v : cycle)
        if (blocked[size_t(v)]) return false;
    return true;
}

bool visits_each_once(const std::vector<int>& cycle) {
    std::vector<int> sorted = cycle;
    std::sort(sorted.begin(), sorted.end());
    return std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
}

double handle_loop_length(const Mesh& mesh, const std::vector<int>& cycle) {
    return topology::path_length(mesh, with_repeat(cycle));
}

std::string handle_name(int i) { return "handle " + std::to_string(i); }

// A simple loop of `loop`'s integer homology class through the unblocked vertices: the loop
// itself where it is clear, otherwise the shortest walk of the class there, which passes
// through a vertex of `meeting` (a loop it crosses algebraically).
std::vector<int> class_representative(const Connectivity& c, const std::vector<double>& lengths,
                                      const topology::IntersectionCocycles& cocycles, const std::vector<int>& loop,
                                      const std::vector<int>& meeting, const std::vector<char>& blocked,
                                      const std::string& what, bool again = false) {
    const std::vector<int> open = without_repeat(loop);
    const bool usable = stays_clear(open, blocked) && visits_each_once(open);
    if (!again && usable) return open;
    topology::CycleSearch search;
    search.state_budget = kStatesPerVertex * long(c.vertex_count());
    // Traced again: only walks cheaper than the loop itself are searched (a bound that keeps the
    // meet-in-the-middle search within half its length), and the loop stays if none is.
    if (usable) {
        const std::vector<int> closed = with_repeat(open);
        double cost = 0.0;
        for (size_t k = 1; k < closed.size(); ++k) cost += lengths[size_t(find_edge(c, closed[k - 1], closed[k]))];
        search.upper_bound = cost * (1.0 + 1e-12);
    }
    search.allowed.resize(blocked.size());
    for (size_t v = 0; v < blocked.size(); ++v) search.allowed[v] = !blocked[v];
    std::vector<int> starts;
    for (const int v : without_repeat(meeting))
        if (!blocked[size_t(v)]) starts.push_back(v);
    topology::HomologousCycle found;
    if (!starts.empty())
        found = topology::shortest_homologous_cycle(c, lengths, cocycles, cocycles.numbers(c, with_repeat(open)),
                                                    starts, search);
    if (usable && (found.cycle.empty() || !found.simple)) return open;
    if (found.cycle.empty() || !found.simple)
        fail(SMAP_ERROR_BAD_GEOMETRY, "pants decomposition: no simple " + what +
                                          " of its class stays clear of the handles before it and of the markers' "
                                          "caps (the mesh is too coarse between them)");
    return without_repeat(found.cycle);
}

// Whether b meets a at exactly one vertex and passes from one side of a to the other there.
bool crosses_once(const Connectivity& c, const std::vector<int>& a, const std::vector<int>& b, int& crossing) {
    std::unordered_map<int, int> on_a;
    for (size_t k = 0; k < a.size(); ++k) on_a[a[k]] = int(k);
    int count = 0, at = -1;
    for (size_t k = 0; k < b.size(); ++k)
        if (on_a.count(b[k])) {
            ++count;
            at = int(k);
        }
    if (count != 1) return false;
    const int v = b[size_t(at)], ia = on_a[v];
    const int na = int(a.size()), nb = int(b.size());
    const int a_prev = a[size_t((ia + na - 1) % na)], a_next = a[size_t((ia + 1) % na)];
    const int b_prev = b[size_t((at + nb - 1) % nb)], b_next = b[size_t((at + 1) % nb)];
    std::vector<int> ring;
    c.for_each_outgoing(v, [&](int h) { ring.push_back(c.to(h)); });
    const auto position = [&](int x) { return int(std::find(ring.begin(), ring.end(), x) - ring.begin()); };
    const int m = int(ring.size());
    const int from = position(a_next), to = position(a_prev), p = position(b_prev), q = position(b_next);
    if (from == m || to == m || p == m || q == m) return false;
    // The ring from a_next round to a_prev is one side of a.
    const auto on_first_side = [&](int x) { return (x - from + m) % m < (to - from + m) % m; };
    if (on_first_side(p) == on_first_side(q)) return false;
    crossing = v;
    return true;
}

// Shortest loop crossing `a` once, as a path on the surface sliced along a between the two
// copies of one of its vertices, whose class meets no other pair (intersection number 0 with
// every other basis loop, so the later pairs still fit beside it).
std::vector<int> path_across(const Mesh& surface, const Connectivity& c, const std::vector<int>& a,
                             const std::vector<char>& blocked, const topology::IntersectionCocycles& cocycles, int pair,
                             int genus, int& crossing) {
    const topology::Slice s = topology::slice_along_path(surface, a, true);
    const Connectivity sc(s.mesh);
    const std::vector<double> lengths = topology::edge_lengths(s.mesh, sc);
    std::vector<char> sblocked(size_t(s.mesh.vertex_count()), 0);
    for (int v = 0; v < s.mesh.vertex_count(); ++v)
        sblocked[size_t(v)] = blocked[size_t(s.vertex_to_original[size_t(v)])];
    for (const int v : s.left) sblocked[size_t(v)] = 1;
    for (const int v : s.right) sblocked[size_t(v)] = 1;
    std::vector<int> best;
    double best_length = std::numeric_limits<double>::infinity();
    const int n = int(a.size());
    for (int t = 0; t < std::min(n, kAcrossCandidates); ++t) {
        const int k = t * n / std::min(n, kAcrossCandidates);
        const std::vector<int> path =
            topology::shortest_interior_path(sc, lengths, {s.left[size_t(k)]}, {s.right[size_t(k)]}, sblocked);
        if (path.empty()) continue;
        std::vector<int> loop;
        for (size_t i = 0; i + 1 < path.size(); ++i) loop.push_back(s.vertex_to_original[size_t(path[i])]);
        const std::vector<int> numbers = cocycles.numbers(c, with_repeat(loop));
        bool clear = true;
        for (int j = 0; j < genus; ++j)
            if (j != pair && (numbers[size_t(j)] != 0 || numbers[size_t(genus + j)] != 0)) clear = false;
        const double length = handle_loop_length(surface, loop);
        if (clear && length < best_length) {
            best = loop;
            best_length = length;
            crossing = a[size_t(k)];
        }
    }
    return best;
}

// The index of the boundary loop of `c` holding a vertex whose piece index is in `wanted`.
int loop_holding(const std::vector<std::vector<int>>& loops, const std::vector<int>& to_piece,
                 const std::vector<int>& wanted) {
    for (size_t i = 0; i < loops.size(); ++i)
        for (const int v : loops[i])
            if (std::find(wanted.begin(), wanted.end(), to_piece[size_t(v)]) != wanted.end()) return int(i);
    return -1;
}

}  // namespace

// A metric (one weight per edge of c) made up to the tie-break's strength cheaper along its
// reference curve: by the mean of its ends' distances to the curve's nearest point, the discount
// fading out at the radius. An edge both of whose ends are curve points gets all of it, so the
// curve's own edges, where it is a cycle of this mesh, are cheaper than any other's.
std::vector<double> pulled_metric(std::vector<double> metric, const Mesh& mesh, const Connectivity& c,
                                  const TieBreak& tie) {
    if (tie.curve.empty()) return metric;
    std::vector<double> distance(size_t(mesh.vertex_count()));
    for (int v = 0; v < mesh.vertex_count(); ++v) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const Vec3& p : tie.curve) nearest = std::min(nearest, (mesh.positions[size_t(v)] - p).squaredNorm());
        distance[size_t(v)] = std::sqrt(nearest);
    }
    for (int e = 0; e < c.edge_count(); ++e) {
        const int h = c.edge_halfedge(e);
        const double d = 0.5 * (distance[size_t(c.from(h))] + distance[size_t(c.to(h))]);
        metric[size_t(e)] *= 1.0 - tie.strength * std::max(0.0, 1.0 - d / tie.radius);
    }
    return metric;
}

std::vector<HandlePair> disjoint_handle_pairs(const Mesh& surface, const std::vector<char>& forbidden,
                                              const topology::HandleTunnelLoops* given, const std::vector<int>& order,
                                              const std::vector<TieBreak>& handle_ties, const Progress& progress) {
    topology::HandleTunnelLoops loops =
        given ? *given : topology::handle_tunnel_loops(surface, {}, progress.sub(0.0, 0.8));
    if (!order.empty()) {
        std::vector<char> seen(size_t(loops.genus), 0);
        bool permutation = int(order.size()) == loops.genus;
        for (const int i : order) {
            permutation = permutation && i >= 0 && i < loops.genus && !seen[size_t(i)];
            if (permutation) seen[size_t(i)] = 1;
        }
        if (!permutation)
            fail(SMAP_ERROR_INVALID_ARGUMENT, "pants decomposition: the handle order must list each of the " +
                                                  std::to_string(loops.genus) + " handles once");
        topology::reorder_pairs(loops, order);
    }
    const Connectivity c(surface);
    const std::vector<double> lengths = topology::edge_lengths(surface, c);
    std::vector<std::vector<int>> basis = loops.handles;
    basis.insert(basis.end(), loops.tunnels.begin(), loops.tunnels.end());
    const topology::IntersectionCocycles cocycles(c, basis);
    std::vector<char> blocked = forbidden;
    blocked.resize(size_t(surface.vertex_count()), 0);
    std::vector<HandlePair> pairs;
    for (int i = 0; i < loops.genus; ++i) {
        progress.report(0.8 + 0.2 * double(i) / double(loops.genus));
        HandlePair pair;
        const bool guided = size_t(i) < handle_ties.size() && !handle_ties[size_t(i)].curve.empty();
        pair.a = class_representative(c, guided ? pulled_metric(lengths, surface, c, handle_ties[size_t(i)]) : lengths,
                                      cocycles, loops.handles[size_t(i)], loops.tunnels[size_t(i)], blocked,
                                      "handle loop of " + handle_name(i), guided);
        // The tunnel's class through the clear vertices, crossing a once: the tunnel itself, or
        // the shortest walk of its class, or else the shortest path across the sliced a.
        bool found = false;
        const std::vector<int> tunnel = without_repeat(loops.tunnels[size_t(i)]);
        if (stays_clear(tunnel, blocked) && visits_each_once(tunnel) &&
            crosses_once(c, pair.a, tunnel, pair.crossing)) {
            pair.b = tunnel;
            found = true;
        }
        if (!found) {
            try {
                std::vector<int> b = class_representative(c, lengths, cocycles, loops.tunnels[size_t(i)],
                                                          with_repeat(pair.a), blocked, "tunnel loop");
                if (crosses_once(c, pair.a, b, pair.crossing)) {
                    pair.b = std::move(b);
                    found = true;
                }
            } catch (const Error& e) {
                if (e.status() != SMAP_ERROR_BAD_GEOMETRY) throw;
            }
        }
        if (!found) {
            pair.b = path_across(surface, c, pair.a, blocked, cocycles, i, loops.genus, pair.crossing);
            pair.b_in_tunnel_class = false;
            if (pair.b.empty())
                fail(SMAP_ERROR_BAD_GEOMETRY, "pants decomposition: no loop crosses the handle loop of " +
                                                  handle_name(i) +
                                                  " once and stays clear of the other handles and the markers' caps");
        }
        pair.a_length = handle_loop_length(surface, pair.a);
        pair.b_length = handle_loop_length(surface, pair.b);
        for (const std::vector<int>* loop : {&pair.a, &pair.b})
            for (const int v : *loop) blocked[size_t(v)] = 1;
        pairs.push_back(std::move(pair));
    }
    return pairs;
}

std::vector<int> trace_waist(const Mesh& piece, const std::vector<HandlePair>& remaining, const TieBreak& tie) {
    // One cut along every pair's edges: at a crossing the four edges split the fan into four
    // wedges, so each pair opens into one boundary loop, a b a^-1 b^-1.
    const Connectivity pc(piece);
    std::vector<int> edges;
    for (const HandlePair& pair : remaining)
        for (const std::vector<int>* loop : {&pair.a, &pair.b})
            for (size_t k = 0; k < loop->size(); ++k) {
                const int e = find_edge(pc, (*loop)[k], (*loop)[(k + 1) % loop->size()]);
                if (e < 0) fail(SMAP_ERROR_INTERNAL, "pants decomposition: a handle loop is not an edge cycle");
                edges.push_back(e);
            }
    const MeshEdit cut = cut_along_edges(piece, pc, edges);
    const Mesh& sliced = cut.mesh;
    const std::vector<int>& to_piece = cut.vertex_to_original;
    const Connectivity sc(sliced);
    const TopologySummary t = summarize_topology(sliced, sc);
    if (t.component_count != 1 || t.genus != 0)
        fail(SMAP_ERROR_BAD_GEOMETRY, "pants decomposition: slicing the handle pairs left " +
                                          std::to_string(t.component_count) + " pieces of genus " +
                                          std::to_string(t.genus) + ", not one of genus 0");
    const std::vector<std::vector<int>> loops = sc.boundary_vertex_loops();
    const int loop = loop_holding(loops, to_piece, remaining.front().a);
    if (loop < 0) fail(SMAP_ERROR_INTERNAL, "pants decomposition: a sliced handle pair is no boundary");
    const topology::HomotopicCycle found = topology::shortest_cycle_homotopic_to_boundary(
        sliced, loop,
        tie.curve.empty() ? std::vector<double>{} : pulled_metric(topology::edge_lengths(sliced, sc), sliced, sc, tie));
    std::vector<int> cycle;
    for (size_t i = 0; i + 1 < found.cycle.size(); ++i) cycle.push_back(to_piece[size_t(found.cycle[i])]);
    return cycle;
}

std::vector<int> trace_handle_cycle(const Mesh& patch, const std::vector<int>& a, const TieBreak& tie) {
    // Distance from the patch's boundary, for the tie-break below.
    const Connectivity pc(patch);
    std::vector<int> rim;
    for (const std::vector<int>& loop : pc.boundary_vertex_loops()) rim.insert(rim.end(), loop.begin(), loop.end());
    const topology::ShortestPathTree from_rim = topology::dijkstra(pc, topology::edge_lengths(patch, pc), rim);
    double furthest = 0.0;
    for (const double d : from_rim.distance)
        if (d < topology::kUnreachable) furthest = std::max(furthest, d);
    const topology::Slice s = topology::slice_along_path(patch, a, true);
    const Connectivity sc(s.mesh);
    const TopologySummary t = summarize_topology(s.mesh, sc);
    if (t.component_count != 1 || t.genus != 0 || t.boundary_loop_count != 3)
        fail(SMAP_ERROR_BAD_GEOMETRY, "pants decomposition: a handle patch sliced along its handle loop has genus " +
                                          std::to_string(t.genus) + " and " + std::to_string(t.boundary_loop_count) +
                                          " boundaries, not a pair of pants");
    // Edge length, up to kTieBreak less the further from the boundary: cycles of a handle are
    // often near ties (every meridian of a ring), and the one furthest from the rest of the
    // surface is the one two shapes of it agree on.
    std::vector<double> metric = topology::edge_lengths(s.mesh, sc);
    for (int e = 0; e < sc.edge_count(); ++e) {
        const int h = sc.edge_halfedge(e);
        const double d = 0.5 * (from_rim.distance[size_t(s.vertex_to_original[size_t(sc.from(h))])] +
                                from_rim.distance[size_t(s.vertex_to_original[size_t(sc.to(h))])]);
        if (furthest > 0.0 && d < topology::kUnreachable) metric[size_t(e)] *= 1.0 - kTieBreak * d / furthest;
    }
    // A partner's cycle pulls on top: its own shortest stays its own (see TieBreak).
    metric = pulled_metric(std::move(metric), s.mesh, sc, tie);
    const std::vector<std::vector<int>> loops = sc.boundary_vertex_loops();
    std::vector<int> best;
    double best_length = std::numeric_limits<double>::infinity();
    for (const std::vector<int>* side : {&s.left, &s.right}) {
        int loop = -1;
        for (size_t i = 0; i < loops.size(); ++i)
            if (std::find(loops[i].begin(), loops[i].end(), side->front()) != loops[i].end()) loop = int(i);
        if (loop < 0) continue;
        const topology::HomotopicCycle found = topology::shortest_cycle_homotopic_to_boundary(s.mesh, loop, metric);
        if (found.cycle.empty() || found.length >= best_length) continue;
        best_length = found.length;
        best.clear();
        for (size_t i = 0; i + 1 < found.cycle.size(); ++i)
            best.push_back(s.vertex_to_original[size_t(found.cycle[i])]);
    }
    if (best.empty()) fail(SMAP_ERROR_BAD_GEOMETRY, "pants decomposition: no cycle homotopic to a handle loop");
    return best;
}

}  // namespace smap::pants
