// smap topology: greedy system of loops with disjoint re-tracing.
//
// How the loops are made to meet only at the base point (our robust form of the refinement of
// 5.3.1). The greedy loops sigma(e_i) are a tree path from x to u_i, the edge e_i = (u_i, v_i)
// and a tree path back; they overlap along the tree near x. We split every e_i at its midpoint
// m_i and build a second cut graph G_c that crosses each e_i at m_i and avoids the tree T' and
// the other halves of the e_i: a tree in S \ (T' u E') joining the two sides of every m_i. The
// complement of G_c is one disk containing x and all of T', so the greedy loop sigma(e_i) is,
// up to homotopy, the union of two chords of that disk from x to the two copies of m_i. Any
// 4g chords from x to the 4g copies that are pairwise disjoint except at x therefore give
// loops in the greedy homotopy classes that meet only at x; chords from an interior point to
// boundary points taken in their cyclic order along the boundary can always be drawn disjoint,
// each one as a shortest path in the part of the disk the earlier ones leave over. Where the
// part left over is too narrow for a vertex path (an edge joins two blocked vertices, figure
// 19's dangerous edge; or the base point's valence is too low, figure 27), that edge is split
// and the chord traced again. The chords are shortest paths, so the loops stay close to the
// greedy loops in length.
#include "topology/system_of_loops.h"

#include "mesh/editing.h"
#include "mesh/topology_summary.h"
#include "core/disjoint_sets.h"
#include "topology/refinement.h"
#include "topology/shortest_paths.h"

#include <algorithm>
#include <numeric>
#include <string>
#include <unordered_set>

namespace smap::topology {

namespace {

// Neighbours of an interior vertex in counter-clockwise order.
std::vector<int> ring(const Connectivity& c, int v) {
    std::vector<int> neighbors;
    c.for_each_neighbor(v, [&](int u) { neighbors.push_back(u); });
    return neighbors;
}

// The neighbours of v strictly between `from` and `to`, counter-clockwise.
std::vector<int> wedge(const Connectivity& c, int v, int from, int to) {
    const std::vector<int> neighbors = ring(c, v);
    const size_t n = neighbors.size();
    const size_t i = size_t(std::find(neighbors.begin(), neighbors.end(), from) - neighbors.begin());
    std::vector<int> result;
    if (i == n) return result;
    for (size_t k = 1; k < n; ++k) {
        const int u = neighbors[(i + k) % n];
        if (u == to) break;
        result.push_back(u);
    }
    return result;
}

int default_base_vertex(const Connectivity& c) {
    int best = -1, best_valence = -1;
    for (int v = 0; v < c.vertex_count(); ++v) {
        if (c.is_isolated(v) || c.is_boundary_vertex(v)) continue;
        const int valence = c.valence(v);
        if (valence > best_valence) {
            best = v;
            best_valence = valence;
        }
    }
    return best;
}

// The greedy edges of Erickson and Whittlesey: not in the shortest-path tree, not crossed by
// the maximum spanning tree of the dual weighted by loop length. Sorted by loop length.
struct Greedy {
    ShortestPathTree tree;
    std::vector<int> edges;          // 2g edge ids
    std::vector<double> loop_length;  // per greedy edge
};

Greedy greedy_edges(const Connectivity& c, const std::vector<double>& lengths, int base) {
    Greedy g;
    g.tree = dijkstra(c, lengths, {base});
    std::vector<char> in_tree(size_t(c.edge_count()), 0);
    for (int v = 0; v < c.vertex_count(); ++v) {
        if (!c.is_isolated(v) && !g.tree.reached(v))
            fail(SMAP_ERROR_WRONG_TOPOLOGY, "system_of_loops: vertex " + std::to_string(v) +
                                                " is not connected to the base vertex " + std::to_string(base));
        if (g.tree.parent_edge[size_t(v)] >= 0) in_tree[size_t(g.tree.parent_edge[size_t(v)])] = 1;
    }
    std::vector<int> cotree;
    std::vector<double> sigma(size_t(c.edge_count()), 0.0);
    for (int e = 0; e < c.edge_count(); ++e) {
        if (in_tree[size_t(e)]) continue;
        const int h = c.edge_halfedge(e);
        sigma[size_t(e)] = g.tree.distance[size_t(c.from(h))] + g.tree.distance[size_t(c.to(h))] + lengths[size_t(e)];
        cotree.push_back(e);
    }
    // Maximum spanning tree first by decreasing loop length; ties broken by edge id so the
    // result is deterministic.
    std::stable_sort(cotree.begin(), cotree.end(), [&](int a, int b) { return sigma[size_t(a)] > sigma[size_t(b)]; });
    DisjointSets faces(c.face_count());
    for (int e : cotree) {
        const int h = c.edge_halfedge(e);
        if (!faces.unite(Connectivity::face_of(h), Connectivity::face_of(c.opposite(h)))) g.edges.push_back(e);
    }
    std::reverse(g.edges.begin(), g.edges.end());
    for (int e : g.edges) g.loop_length.push_back(sigma[size_t(e)]);
    return g;
}

// The loop sigma(e) of an edge e = (u, v) off the tree: the tree path to u, e, the tree path
// back from v.
std::vector<int> greedy_loop(const Connectivity& c, const ShortestPathTree& tree, int e) {
    const int h = c.edge_halfedge(e);
    std::vector<int> loop = tree.path_to(c.from(h));
    const std::vector<int> back = tree.path_to(c.to(h));
    loop.insert(loop.end(), back.rbegin(), back.rend());
    return loop;
}

int chosen_base_vertex(const Connectivity& c, const LoopOptions& options) {
    if (options.base_vertex < 0) return default_base_vertex(c);
    if (options.base_vertex >= c.vertex_count() || c.is_isolated(options.base_vertex) ||
        c.is_boundary_vertex(options.base_vertex))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "system_of_loops: base vertex " + std::to_string(options.base_vertex) +
                                              " is out of range, has no face or lies on the boundary");
    return options.base_vertex;
}

// Loops that need no refinement live on the input mesh itself.
void keep_input_mesh(SystemOfLoops& result, const Mesh& surface) {
    result.mesh = surface;
    result.face_origin.resize(surface.faces.size());
    for (size_t f = 0; f < surface.faces.size(); ++f) result.face_origin[f] = int(f);
}

// Holes are capped by a cone over each boundary loop, so the greedy construction runs on a
// closed surface; the cones, the rims and their edges are made unattractive to the tree
// and the greedy edges (a weight beyond any path in the surface) and are blocked for every
// traced curve, so the loops stay inside the surface and off its boundary.
struct CappedSurface {
    Mesh mesh;  // the input's vertices, then one cone per hole; the input's faces, then the caps'
    int hole_count = 0;
    std::vector<char> excluded;              // per vertex of `mesh`: on a rim or a cone
    std::unordered_set<uint64_t> rim_edges;  // the rims' and the cones' edges
};

CappedSurface capped_surface(const Mesh& surface, const Connectivity& c) {
    CappedSurface capped;
    capped.mesh = surface;
    capped.excluded.assign(size_t(surface.vertex_count()), 0);
    const std::vector<std::vector<int>> holes = c.boundary_vertex_loops();
    capped.hole_count = int(holes.size());
    for (const std::vector<int>& hole : holes) {
        Vec3 centre = Vec3::Zero();
        for (int v : hole) {
            centre += surface.positions[size_t(v)];
            capped.excluded[size_t(v)] = 1;
        }
        const int cone = capped.mesh.vertex_count();
        capped.mesh.positions.push_back(centre / double(hole.size()));
        capped.mesh.vertex_attributes.append_copy(-1);
        capped.excluded.push_back(1);
        for (size_t k = 0; k < hole.size(); ++k) {
            const int a = hole[k], b = hole[(k + 1) % hole.size()];
            capped.mesh.faces.push_back({b, a, cone});
            for (int corner = 0; corner < 3; ++corner) capped.mesh.corner_attributes.append_copy(-1);
            capped.rim_edges.insert(edge_key(a, b));
            capped.rim_edges.insert(edge_key(a, cone));
        }
    }
    return capped;
}

// The tree-cotree metric: edge lengths, with the caps' edges made too long for any tree path
// or greedy edge.
std::vector<double> greedy_weights(const RefinableMesh& refined, const CappedSurface& capped) {
    std::vector<double> weights = refined.edge_lengths();
    if (capped.hole_count == 0) return weights;
    const double beyond = 1.0 + 2.0 * std::accumulate(weights.begin(), weights.end(), 0.0);
    const Connectivity& c = refined.connectivity();
    for (int e = 0; e < c.edge_count(); ++e) {
        const int h = c.edge_halfedge(e);
        if (capped.rim_edges.count(edge_key(c.from(h), c.to(h)))) weights[size_t(e)] += beyond;
    }
    return weights;
}

// The greedy edges e_i = (u_i, v_i), split at their midpoints m_i.
struct SplitGreedyEdges {
    std::vector<int> ends_u, ends_v, mids;
    int count() const { return int(mids.size()); }
};

SplitGreedyEdges split_greedy_edges(RefinableMesh& refined, const Greedy& greedy, const CappedSurface& capped) {
    SplitGreedyEdges split;
    for (int e : greedy.edges) {
        const int h = refined.connectivity().edge_halfedge(e);
        split.ends_u.push_back(refined.connectivity().from(h));
        split.ends_v.push_back(refined.connectivity().to(h));
        if (capped.rim_edges.count(edge_key(split.ends_u.back(), split.ends_v.back())))
            fail(SMAP_ERROR_INTERNAL, "system_of_loops: a greedy edge lies on a hole's rim");
    }
    std::vector<std::pair<int, int>> to_split;
    for (size_t i = 0; i < split.ends_u.size(); ++i) to_split.push_back({split.ends_u[i], split.ends_v[i]});
    split.mids = refined.split_edges(to_split);
    return split;
}

// A cut graph on the refined mesh: its vertices (per vertex, to be extended to vertices that
// later splits add) and its edges.
struct CutGraph {
    std::vector<char> on;
    std::unordered_set<uint64_t> edges;
};

// The greedy cut graph G: the tree T' spanned by x and the ends of the e_i, and the e_i
// split at their midpoints m_i; the caps belong to it, so that nothing is traced across them.
CutGraph greedy_cut_graph(const RefinableMesh& refined, const ShortestPathTree& tree, const SplitGreedyEdges& split,
                          const CappedSurface& capped, int base) {
    CutGraph g;
    g.on.assign(size_t(refined.vertex_count()), 0);
    g.on[size_t(base)] = 1;
    for (int i = 0; i < split.count(); ++i) {
        for (int end : {split.ends_u[size_t(i)], split.ends_v[size_t(i)]}) {
            for (int v = end; v != base && !g.on[size_t(v)]; v = tree.parent[size_t(v)]) {
                g.on[size_t(v)] = 1;
                g.edges.insert(edge_key(v, tree.parent[size_t(v)]));
            }
            g.edges.insert(edge_key(end, split.mids[size_t(i)]));
        }
        g.on[size_t(split.mids[size_t(i)])] = 1;
    }
    for (size_t v = 0; v < capped.excluded.size(); ++v)
        if (capped.excluded[v]) g.on[v] = 1;
    g.edges.insert(capped.rim_edges.begin(), capped.rim_edges.end());
    return g;
}

// The edges to split so that a path from `source` through unblocked vertices can reach the
// corner of m between `from` and `to` (see edges_to_open).
std::vector<std::pair<int, int>> edges_opening_corner(const RefinableMesh& refined, const std::vector<char>& blocked,
                                                      int source, int m, int from, int to,
                                                      const std::unordered_set<uint64_t>& kept, bool& found) {
    std::vector<int> free_ends;
    std::vector<std::pair<int, int>> edge_ends;
    for (int w : wedge(refined.connectivity(), m, from, to))
        (blocked[size_t(w)] ? edge_ends.push_back({m, w}) : free_ends.push_back(w));
    return edges_to_open(refined, blocked, source, free_ends, edge_ends, kept, found);
}

// G_c's root: the vertex off G farthest from it (-1 if there is none).
int farthest_from(const Connectivity& c, const std::vector<double>& lengths, const std::vector<char>& on_g) {
    std::vector<int> g_vertices;
    for (int v = 0; v < c.vertex_count(); ++v)
        if (on_g[size_t(v)]) g_vertices.push_back(v);
    const ShortestPathTree from_g = dijkstra(c, lengths, g_vertices);
    int root = -1;
    for (int v = 0; v < c.vertex_count(); ++v)
        if (!on_g[size_t(v)] && from_g.reached(v) &&
            (root < 0 || from_g.distance[size_t(v)] > from_g.distance[size_t(root)]))
            root = v;
    return root;
}

// The corner of a midpoint that G_c could not reach: m's neighbours strictly between from and to.
struct Corner {
    int m = -1, from = -1, to = -1;
};

// One attempt at G_c on the current mesh: shortest paths from root, off G, to both sides of
// every m_i. False, with the corner it missed, where a side cannot be reached.
bool trace_second_cut_graph(const RefinableMesh& refined, const std::vector<double>& lengths,
                            const std::vector<char>& on_g, const SplitGreedyEdges& split, int root, CutGraph& gc,
                            Corner& missing) {
    const Connectivity& c = refined.connectivity();
    gc.on.assign(size_t(refined.vertex_count()), 0);
    gc.edges.clear();
    if (root < 0) return false;
    DijkstraOptions off_g;
    off_g.blocked = on_g;
    const ShortestPathTree from_root = dijkstra(c, lengths, {root}, off_g);
    gc.on[size_t(root)] = 1;
    for (int i = 0; i < split.count(); ++i) {
        const int m = split.mids[size_t(i)];
        gc.on[size_t(m)] = 1;
        for (int side = 0; side < 2; ++side) {
            const int from = side == 0 ? split.ends_u[size_t(i)] : split.ends_v[size_t(i)];
            const int to = side == 0 ? split.ends_v[size_t(i)] : split.ends_u[size_t(i)];
            int best = -1;
            for (int w : wedge(c, m, from, to))
                if (!on_g[size_t(w)] && from_root.reached(w) &&
                    (best < 0 || from_root.distance[size_t(w)] < from_root.distance[size_t(best)]))
                    best = w;
            if (best < 0) {
                missing = {m, from, to};
                return false;
            }
            gc.edges.insert(edge_key(best, m));
            for (int v = best; v != root; v = from_root.parent[size_t(v)]) {
                gc.on[size_t(v)] = 1;
                gc.edges.insert(edge_key(v, from_root.parent[size_t(v)]));
            }
        }
    }
    return true;
}

// G_c: shortest paths from a root far from G to both sides of every m_i, through vertices
// off G. Where a side cannot be reached (G's vertices are joined by an edge across the
// way), the dangerous edges around the search are split and G_c is traced again.
CutGraph second_cut_graph(RefinableMesh& refined, CutGraph& g, const SplitGreedyEdges& split, int& split_count) {
    CutGraph gc;
    for (int round = 0;; ++round) {
        g.on.resize(size_t(refined.vertex_count()), 0);
        const std::vector<double> lengths = refined.edge_lengths();
        const int root = farthest_from(refined.connectivity(), lengths, g.on);
        Corner missing;
        if (trace_second_cut_graph(refined, lengths, g.on, split, root, gc, missing)) return gc;
        bool found = false;
        std::vector<std::pair<int, int>> edges;
        if (root >= 0)
            edges = edges_opening_corner(refined, g.on, root, missing.m, missing.from, missing.to, g.edges, found);
        if (!found || edges.empty() || round >= 32)
            fail(SMAP_ERROR_BAD_GEOMETRY,
                 "system_of_loops: no room for the second cut graph at the midpoint of greedy edge (" +
                     std::to_string(missing.from) + ", " + std::to_string(missing.to) + ")");
        refined.split_edges(edges);
        split_count += int(edges.size());
    }
}

// A chord's target: the corner of G_c at m between from and to, on the u or the v side of
// its loop.
struct Target {
    int loop, m, from, to;
    bool u_side;
};

// The chords' targets: the corners of G_c at the m_i in the order the boundary of the disk
// S \ G_c passes them. The boundary walk arrives at b from a and leaves along the next G_c
// edge counter-clockwise after a; the corner it passes is the wedge between the two.
std::vector<Target> chord_targets(const RefinableMesh& refined, const CutGraph& gc, const SplitGreedyEdges& split) {
    const Connectivity& c = refined.connectivity();
    std::vector<int> loop_of_mid(size_t(refined.vertex_count()), -1);
    for (int i = 0; i < split.count(); ++i) loop_of_mid[size_t(split.mids[size_t(i)])] = i;
    auto gc_ring = [&](int v) {
        std::vector<int> r;
        for (int u : ring(c, v))
            if (gc.edges.count(edge_key(u, v))) r.push_back(u);
        return r;
    };
    auto next_after = [&](int b, int a) {
        const std::vector<int> r = gc_ring(b);
        const size_t i = size_t(std::find(r.begin(), r.end(), a) - r.begin());
        return r[(i + 1) % r.size()];
    };
    std::vector<Target> targets;
    const int start_b = split.mids[0];
    const int start_a = gc_ring(start_b)[0];
    int a = start_a, b = start_b;
    const size_t max_steps = 2 * gc.edges.size() + 2;
    for (size_t step = 0; step < max_steps; ++step) {
        const int next = next_after(b, a);
        const int i = loop_of_mid[size_t(b)];
        if (i >= 0) {
            const std::vector<int> corner = wedge(c, b, a, next);
            const bool u_side = std::find(corner.begin(), corner.end(), split.ends_u[size_t(i)]) != corner.end();
            targets.push_back({i, b, a, next, u_side});
        }
        a = b;
        b = next;
        if (a == start_a && b == start_b) break;
    }
    if (int(targets.size()) != 2 * split.count())
        fail(SMAP_ERROR_INTERNAL, "system_of_loops: the second cut graph has " + std::to_string(targets.size()) +
                                      " corners at the split points instead of " + std::to_string(2 * split.count()));
    return targets;
}

// The chord from x to one target: a shortest path through unblocked vertices, where there is
// no room after splitting the dangerous edges on the shortest route through splits. Empty
// when splits do not make room.
std::vector<int> trace_chord(RefinableMesh& refined, const Target& target, int base, std::vector<char>& blocked,
                             const std::unordered_set<uint64_t>& kept, int& split_count) {
    const int max_rounds = 64;
    for (int round = 0; round < max_rounds; ++round) {
        const Connectivity& c = refined.connectivity();
        blocked.resize(size_t(refined.vertex_count()), 0);
        std::vector<int> ends;
        for (int w : wedge(c, target.m, target.from, target.to))
            if (!blocked[size_t(w)] || w == base) ends.push_back(w);
        DijkstraOptions chord_options;
        chord_options.blocked = blocked;
        chord_options.targets = ends;
        chord_options.stop_at_first_target = true;
        const ShortestPathTree tree = dijkstra(c, refined.edge_lengths(), {base}, chord_options);
        int best = -1;
        for (int w : ends)
            if (tree.reached(w) && (best < 0 || tree.distance[size_t(w)] < tree.distance[size_t(best)])) best = w;
        if (best >= 0) {
            std::vector<int> chord = tree.path_to(best);
            chord.push_back(target.m);
            return chord;
        }
        bool found = false;
        const auto edges = edges_opening_corner(refined, blocked, base, target.m, target.from, target.to, kept, found);
        if (!found || edges.empty()) break;
        refined.split_edges(edges);
        split_count += int(edges.size());
    }
    return {};
}

// Per loop, its chords to the u and the v side of its midpoint.
struct Chords {
    std::vector<std::vector<int>> u, v;
};

// The chords, in boundary order, each a shortest path in what the earlier ones leave.
Chords trace_chords(RefinableMesh& refined, const std::vector<Target>& targets, const CutGraph& gc,
                    const CappedSurface& capped, const SplitGreedyEdges& split, int base, int& split_count,
                    const Progress& progress) {
    std::vector<char> blocked = gc.on;
    for (size_t v = 0; v < capped.excluded.size(); ++v)
        if (capped.excluded[v]) blocked[v] = 1;
    std::unordered_set<uint64_t> protected_edges = gc.edges;
    protected_edges.insert(capped.rim_edges.begin(), capped.rim_edges.end());
    Chords chords;
    chords.u.resize(static_cast<size_t>(split.count()));
    chords.v.resize(static_cast<size_t>(split.count()));
    for (size_t t = 0; t < targets.size(); ++t) {
        const Target& target = targets[t];
        std::vector<int> chord = trace_chord(refined, target, base, blocked, protected_edges, split_count);
        if (chord.empty())
            fail(SMAP_ERROR_BAD_GEOMETRY, "system_of_loops: cannot trace the loop through greedy edge (" +
                                              std::to_string(split.ends_u[size_t(target.loop)]) + ", " +
                                              std::to_string(split.ends_v[size_t(target.loop)]) +
                                              ") without touching the other loops");
        for (size_t k = 1; k < chord.size(); ++k) protected_edges.insert(edge_key(chord[k - 1], chord[k]));
        for (size_t k = 1; k + 1 < chord.size(); ++k) blocked[size_t(chord[k])] = 1;
        (target.u_side ? chords.u : chords.v)[size_t(target.loop)] = std::move(chord);
        progress.report(0.4 + 0.6 * double(t + 1) / double(targets.size()));
    }
    return chords;
}

// Drops the caps from result.mesh: their faces (never split: all their edges are kept) and
// cones, renumbering the chords to the vertices that remain.
void strip_caps(SystemOfLoops& result, const RefinableMesh& refined, const Mesh& surface, int hole_count,
                Chords& chords) {
    const int cones_begin = surface.vertex_count(), cone_count = hole_count;
    std::vector<int> face_source, corner_source, vertex_source;
    for (int f = 0; f < result.mesh.face_count(); ++f)
        if (refined.face_origin(f) < surface.face_count()) {
            face_source.push_back(f);
            for (int k = 0; k < 3; ++k) corner_source.push_back(3 * f + k);
        }
    for (int v = 0; v < result.mesh.vertex_count(); ++v)
        if (v < cones_begin || v >= cones_begin + cone_count) vertex_source.push_back(v);
    auto renumber = [&](int v) { return v < cones_begin ? v : v - cone_count; };
    Mesh stripped;
    stripped.name = result.mesh.name;
    stripped.base_color_texture = result.mesh.base_color_texture;
    for (int v : vertex_source) stripped.positions.push_back(result.mesh.positions[size_t(v)]);
    for (int f : face_source) {
        const Face& face = result.mesh.faces[size_t(f)];
        stripped.faces.push_back({renumber(face[0]), renumber(face[1]), renumber(face[2])});
    }
    stripped.vertex_attributes = result.mesh.vertex_attributes.gathered(vertex_source);
    stripped.corner_attributes = result.mesh.corner_attributes.gathered(corner_source);
    result.mesh = std::move(stripped);
    std::vector<int> origin;
    for (int f : face_source) origin.push_back(result.face_origin[size_t(f)]);
    result.face_origin = std::move(origin);
    for (auto* side : {&chords.u, &chords.v})
        for (auto& chord : *side)
            for (int& v : chord) v = renumber(v);
}

// Loop i: its chord to the u side of m_i, then its chord to the v side backwards.
void join_chords(SystemOfLoops& result, const Chords& chords) {
    for (size_t i = 0; i < chords.u.size(); ++i) {
        std::vector<int> loop = chords.u[i];
        const std::vector<int>& back = chords.v[i];
        if (loop.empty() || back.empty())
            fail(SMAP_ERROR_INTERNAL, "system_of_loops: loop " + std::to_string(i) + " lacks a side");
        loop.insert(loop.end(), back.rbegin() + 1, back.rend());
        result.lengths.push_back(path_length(result.mesh, loop));
        result.loops.push_back(std::move(loop));
    }
}

}  // namespace

SystemOfLoops system_of_loops(const Mesh& surface, const LoopOptions& options, const Progress& progress) {
    if (surface.face_count() == 0) fail(SMAP_ERROR_EMPTY_MESH, "system_of_loops: the mesh has no faces");
    const Connectivity input_connectivity(surface);
    const TopologySummary topology = summarize_topology(surface, input_connectivity);
    if (topology.component_count != 1)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "system_of_loops: the surface has " + std::to_string(topology.component_count) +
                                            " components; a system of loops needs one");
    SystemOfLoops result;
    result.genus = int(topology.genus);
    result.base_vertex = chosen_base_vertex(input_connectivity, options);
    if (result.genus == 0) {
        keep_input_mesh(result, surface);
        return result;
    }
    const int base = result.base_vertex;

    // Tree-cotree generators, on the surface with its holes capped.
    const CappedSurface capped = capped_surface(surface, input_connectivity);
    RefinableMesh refined(capped.mesh);
    const Greedy greedy = greedy_edges(refined.connectivity(), greedy_weights(refined, capped), base);
    progress.report(0.2);
    if (int(greedy.edges.size()) != 2 * result.genus)
        fail(SMAP_ERROR_INTERNAL, "system_of_loops: found " + std::to_string(greedy.edges.size()) +
                                      " greedy edges for genus " + std::to_string(result.genus));
    if (!options.separate_loops) {
        // Tree paths never pass a cone (cones are leaves of the tree), so these loops index the input.
        for (int e : greedy.edges) {
            std::vector<int> loop = greedy_loop(refined.connectivity(), greedy.tree, e);
            result.lengths.push_back(path_length(surface, loop));
            result.loops.push_back(std::move(loop));
        }
        keep_input_mesh(result, surface);
        return result;
    }

    // The loops through the base point: the two cut graphs, the sides of the disk they leave in
    // boundary order, a chord from x to each side.
    const SplitGreedyEdges split = split_greedy_edges(refined, greedy, capped);
    CutGraph g = greedy_cut_graph(refined, greedy.tree, split, capped, base);
    const CutGraph gc = second_cut_graph(refined, g, split, result.split_count);
    progress.report(0.4);
    const std::vector<Target> targets = chord_targets(refined, gc, split);
    Chords chords = trace_chords(refined, targets, gc, capped, split, base, result.split_count, progress);

    result.mesh = refined.to_mesh();
    for (int f = 0; f < result.mesh.face_count(); ++f) result.face_origin.push_back(refined.face_origin(f));
    if (capped.hole_count > 0) strip_caps(result, refined, surface, capped.hole_count, chords);
    join_chords(result, chords);
    return result;
}

std::vector<std::vector<int>> greedy_loops(const Connectivity& c, const std::vector<double>& edge_weights, int base) {
    for (int h = 0; h < c.halfedge_count(); ++h)
        if (c.is_boundary_halfedge(h))
            fail(SMAP_ERROR_WRONG_TOPOLOGY, "greedy_loops: the surface has a boundary (edge " +
                                                std::to_string(c.from(h)) + ", " + std::to_string(c.to(h)) + ")");
    const Greedy greedy = greedy_edges(c, edge_weights, base);
    std::vector<std::vector<int>> loops;
    for (int e : greedy.edges) loops.push_back(greedy_loop(c, greedy.tree, e));
    return loops;
}

std::string check_system_of_loops(const SystemOfLoops& system) {
    const Mesh& mesh = system.mesh;
    Connectivity c(mesh);
    const int base = system.base_vertex;
    std::vector<int> owner(size_t(mesh.vertex_count()), -1);
    for (size_t i = 0; i < system.loops.size(); ++i) {
        const std::vector<int>& loop = system.loops[i];
        const std::string name = "loop " + std::to_string(i);
        if (loop.size() < 4) return name + " has fewer than 3 edges";
        if (loop.front() != base || loop.back() != base) return name + " does not start and end at the base vertex";
        for (size_t k = 0; k < loop.size(); ++k) {
            const int v = loop[k];
            if (v < 0 || v >= mesh.vertex_count()) return name + ": vertex " + std::to_string(v) + " out of range";
            if (k > 0 && find_edge(c, loop[k - 1], v) < 0)
                return name + ": no edge between " + std::to_string(loop[k - 1]) + " and " + std::to_string(v);
            if (v == base) {
                if (k != 0 && k + 1 != loop.size()) return name + " passes the base vertex in its middle";
                continue;
            }
            if (owner[size_t(v)] == int(i)) return name + " passes vertex " + std::to_string(v) + " twice";
            if (owner[size_t(v)] >= 0)
                return name + " meets loop " + std::to_string(owner[size_t(v)]) + " at vertex " + std::to_string(v);
            owner[size_t(v)] = int(i);
        }
    }
    return {};
}

}  // namespace smap::topology
