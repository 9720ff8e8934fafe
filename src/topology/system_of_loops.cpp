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
#include "topology/disjoint_sets.h"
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
    if (options.base_vertex >= 0) {
        if (options.base_vertex >= surface.vertex_count() || input_connectivity.is_isolated(options.base_vertex) ||
            input_connectivity.is_boundary_vertex(options.base_vertex))
            fail(SMAP_ERROR_INVALID_ARGUMENT, "system_of_loops: base vertex " + std::to_string(options.base_vertex) +
                                                  " is out of range, has no face or lies on the boundary");
        result.base_vertex = options.base_vertex;
    } else {
        result.base_vertex = default_base_vertex(input_connectivity);
    }
    auto as_given = [&]() {
        result.mesh = surface;
        result.face_origin.resize(surface.faces.size());
        for (size_t f = 0; f < surface.faces.size(); ++f) result.face_origin[f] = int(f);
    };
    if (result.genus == 0) {
        as_given();
        return result;
    }
    const int base = result.base_vertex;
    const int loop_count = 2 * result.genus;

    // Holes are capped by a cone over each boundary loop, so the greedy construction runs on a
    // closed surface; the cones, the rims and their edges are made unattractive to the tree
    // and the greedy edges (a weight beyond any path in the surface) and are blocked for every
    // traced curve, so the loops stay inside the surface and off its boundary.
    Mesh capped = surface;
    std::vector<char> excluded(size_t(surface.vertex_count()), 0);
    std::unordered_set<uint64_t> rim_edges;
    const std::vector<std::vector<int>> holes = input_connectivity.boundary_vertex_loops();
    for (const std::vector<int>& hole : holes) {
        Vec3 centre = Vec3::Zero();
        for (int v : hole) {
            centre += surface.positions[size_t(v)];
            excluded[size_t(v)] = 1;
        }
        const int cone = capped.vertex_count();
        capped.positions.push_back(centre / double(hole.size()));
        capped.vertex_attributes.append_copy(-1);
        excluded.push_back(1);
        for (size_t k = 0; k < hole.size(); ++k) {
            const int a = hole[k], b = hole[(k + 1) % hole.size()];
            capped.faces.push_back({b, a, cone});
            for (int corner = 0; corner < 3; ++corner) capped.corner_attributes.append_copy(-1);
            rim_edges.insert(edge_key(a, b));
            rim_edges.insert(edge_key(a, cone));
        }
    }
    RefinableMesh refined(capped);
    std::vector<double> greedy_weights = refined.edge_lengths();
    if (!holes.empty()) {
        const double beyond = 1.0 + 2.0 * std::accumulate(greedy_weights.begin(), greedy_weights.end(), 0.0);
        const Connectivity& c = refined.connectivity();
        for (int e = 0; e < c.edge_count(); ++e) {
            const int h = c.edge_halfedge(e);
            if (rim_edges.count(edge_key(c.from(h), c.to(h)))) greedy_weights[size_t(e)] += beyond;
        }
    }
    const Greedy greedy = greedy_edges(refined.connectivity(), greedy_weights, base);
    progress.report(0.2);
    if (int(greedy.edges.size()) != loop_count)
        fail(SMAP_ERROR_INTERNAL, "system_of_loops: found " + std::to_string(greedy.edges.size()) +
                                      " greedy edges for genus " + std::to_string(result.genus));

    if (!options.separate_loops) {
        // Tree paths never pass a cone (cones are leaves of the tree), so these loops index the input.
        for (int e : greedy.edges) {
            const int h = refined.connectivity().edge_halfedge(e);
            std::vector<int> loop = greedy.tree.path_to(refined.connectivity().from(h));
            const std::vector<int> back = greedy.tree.path_to(refined.connectivity().to(h));
            loop.insert(loop.end(), back.rbegin(), back.rend());
            result.lengths.push_back(path_length(surface, loop));
            result.loops.push_back(std::move(loop));
        }
        as_given();
        return result;
    }

    std::vector<int> ends_u, ends_v;
    for (int e : greedy.edges) {
        const int h = refined.connectivity().edge_halfedge(e);
        ends_u.push_back(refined.connectivity().from(h));
        ends_v.push_back(refined.connectivity().to(h));
        if (rim_edges.count(edge_key(ends_u.back(), ends_v.back())))
            fail(SMAP_ERROR_INTERNAL, "system_of_loops: a greedy edge lies on a hole's rim");
    }
    // The greedy cut graph G: the tree T' spanned by x and the ends of the e_i, and the e_i
    // split at their midpoints m_i.
    std::vector<std::pair<int, int>> to_split;
    for (int i = 0; i < loop_count; ++i) to_split.push_back({ends_u[size_t(i)], ends_v[size_t(i)]});
    const std::vector<int> mids = refined.split_edges(to_split);
    std::vector<char> on_g(size_t(refined.vertex_count()), 0);
    std::unordered_set<uint64_t> g_edges;
    on_g[size_t(base)] = 1;
    for (int i = 0; i < loop_count; ++i) {
        for (int end : {ends_u[size_t(i)], ends_v[size_t(i)]}) {
            for (int v = end; v != base && !on_g[size_t(v)]; v = greedy.tree.parent[size_t(v)]) {
                on_g[size_t(v)] = 1;
                g_edges.insert(edge_key(v, greedy.tree.parent[size_t(v)]));
            }
            g_edges.insert(edge_key(end, mids[size_t(i)]));
        }
        on_g[size_t(mids[size_t(i)])] = 1;
    }
    for (size_t v = 0; v < excluded.size(); ++v)
        if (excluded[v]) on_g[v] = 1;
    g_edges.insert(rim_edges.begin(), rim_edges.end());

    // G_c: shortest paths from a root far from G to both sides of every m_i, through vertices
    // off G. Where a side cannot be reached (G's vertices are joined by an edge across the
    // way), the dangerous edges around the search are split and G_c is traced again.
    std::vector<char> on_gc;
    std::unordered_set<uint64_t> gc_edges;
    for (int round = 0;; ++round) {
        const Connectivity& c = refined.connectivity();
        on_g.resize(size_t(refined.vertex_count()), 0);
        const std::vector<double> lengths = refined.edge_lengths();
        std::vector<int> g_vertices;
        for (int v = 0; v < refined.vertex_count(); ++v)
            if (on_g[size_t(v)]) g_vertices.push_back(v);
        const ShortestPathTree from_g = dijkstra(c, lengths, g_vertices);
        int root = -1;
        for (int v = 0; v < refined.vertex_count(); ++v)
            if (!on_g[size_t(v)] && from_g.reached(v) &&
                (root < 0 || from_g.distance[size_t(v)] > from_g.distance[size_t(root)]))
                root = v;
        DijkstraOptions off_g;
        off_g.blocked = on_g;
        const ShortestPathTree from_root =
            root < 0 ? ShortestPathTree{} : dijkstra(c, lengths, {root}, off_g);
        on_gc.assign(size_t(refined.vertex_count()), 0);
        gc_edges.clear();
        bool complete = root >= 0;
        int missing_mid = -1, missing_from = -1, missing_to = -1;
        if (complete) on_gc[size_t(root)] = 1;
        for (int i = 0; i < loop_count && complete; ++i) {
            const int m = mids[size_t(i)];
            on_gc[size_t(m)] = 1;
            for (int side = 0; side < 2 && complete; ++side) {
                const int from = side == 0 ? ends_u[size_t(i)] : ends_v[size_t(i)];
                const int to = side == 0 ? ends_v[size_t(i)] : ends_u[size_t(i)];
                int best = -1;
                for (int w : wedge(c, m, from, to))
                    if (!on_g[size_t(w)] && from_root.reached(w) &&
                        (best < 0 || from_root.distance[size_t(w)] < from_root.distance[size_t(best)]))
                        best = w;
                if (best < 0) {
                    complete = false;
                    missing_mid = m;
                    missing_from = from;
                    missing_to = to;
                    break;
                }
                gc_edges.insert(edge_key(best, m));
                for (int v = best; v != root; v = from_root.parent[size_t(v)]) {
                    on_gc[size_t(v)] = 1;
                    gc_edges.insert(edge_key(v, from_root.parent[size_t(v)]));
                }
            }
        }
        if (complete) break;
        bool found = false;
        std::vector<std::pair<int, int>> edges;
        if (root >= 0) {
            std::vector<int> free_ends;
            std::vector<std::pair<int, int>> edge_ends;
            for (int w : wedge(c, missing_mid, missing_from, missing_to))
                (on_g[size_t(w)] ? edge_ends.push_back({missing_mid, w}) : free_ends.push_back(w));
            edges = edges_to_open(refined, on_g, root, free_ends, edge_ends, g_edges, found);
        }
        if (!found || edges.empty() || round >= 32)
            fail(SMAP_ERROR_BAD_GEOMETRY, "system_of_loops: no room for the second cut graph at the midpoint of greedy edge (" +
                                              std::to_string(missing_from) + ", " + std::to_string(missing_to) + ")");
        refined.split_edges(edges);
        result.split_count += int(edges.size());
    }
    progress.report(0.4);

    // The chords' targets: the corners of G_c at the m_i in the order the boundary of the disk
    // S \ G_c passes them. The boundary walk arrives at b from a and leaves along the next G_c
    // edge counter-clockwise after a; the corner it passes is the wedge between the two.
    struct Target {
        int loop, m, from, to;
        bool u_side;
    };
    std::vector<Target> targets;
    {
        const Connectivity& c = refined.connectivity();
        std::vector<int> loop_of_mid(size_t(refined.vertex_count()), -1);
        for (int i = 0; i < loop_count; ++i) loop_of_mid[size_t(mids[size_t(i)])] = i;
        auto gc_ring = [&](int v) {
            std::vector<int> r;
            for (int u : ring(c, v))
                if (gc_edges.count(edge_key(u, v))) r.push_back(u);
            return r;
        };
        auto next_after = [&](int b, int a) {
            const std::vector<int> r = gc_ring(b);
            const size_t i = size_t(std::find(r.begin(), r.end(), a) - r.begin());
            return r[(i + 1) % r.size()];
        };
        const int start_b = mids[0];
        const int start_a = gc_ring(start_b)[0];
        int a = start_a, b = start_b;
        const size_t max_steps = 2 * gc_edges.size() + 2;
        for (size_t step = 0; step < max_steps; ++step) {
            const int next = next_after(b, a);
            const int i = loop_of_mid[size_t(b)];
            if (i >= 0) {
                const std::vector<int> corner = wedge(c, b, a, next);
                const bool u_side = std::find(corner.begin(), corner.end(), ends_u[size_t(i)]) != corner.end();
                targets.push_back({i, b, a, next, u_side});
            }
            a = b;
            b = next;
            if (a == start_a && b == start_b) break;
        }
        if (int(targets.size()) != 2 * loop_count)
            fail(SMAP_ERROR_INTERNAL, "system_of_loops: the second cut graph has " + std::to_string(targets.size()) +
                                          " corners at the split points instead of " + std::to_string(2 * loop_count));
    }

    // The chords, in boundary order, each a shortest path in what the earlier ones leave.
    std::vector<char> blocked = on_gc;
    for (size_t v = 0; v < excluded.size(); ++v)
        if (excluded[v]) blocked[v] = 1;
    std::unordered_set<uint64_t> protected_edges = gc_edges;
    protected_edges.insert(rim_edges.begin(), rim_edges.end());
    std::vector<std::vector<int>> chord_u(static_cast<size_t>(loop_count)), chord_v(static_cast<size_t>(loop_count));
    const int max_rounds = 64;
    for (size_t t = 0; t < targets.size(); ++t) {
        const Target& target = targets[t];
        std::vector<int> chord;
        for (int round = 0; round < max_rounds && chord.empty(); ++round) {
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
                chord = tree.path_to(best);
                chord.push_back(target.m);
                break;
            }
            // Too narrow: split the dangerous edges on the shortest route through splits.
            std::vector<int> free_ends;
            std::vector<std::pair<int, int>> edge_ends;
            for (int w : wedge(c, target.m, target.from, target.to))
                (blocked[size_t(w)] ? edge_ends.push_back({target.m, w}) : free_ends.push_back(w));
            bool found = false;
            const auto edges = edges_to_open(refined, blocked, base, free_ends, edge_ends, protected_edges, found);
            if (!found || edges.empty()) break;
            refined.split_edges(edges);
            result.split_count += int(edges.size());
        }
        if (chord.empty())
            fail(SMAP_ERROR_BAD_GEOMETRY, "system_of_loops: cannot trace the loop through greedy edge (" +
                                              std::to_string(ends_u[size_t(target.loop)]) + ", " +
                                              std::to_string(ends_v[size_t(target.loop)]) +
                                              ") without touching the other loops");
        for (size_t k = 1; k < chord.size(); ++k) protected_edges.insert(edge_key(chord[k - 1], chord[k]));
        for (size_t k = 1; k + 1 < chord.size(); ++k) blocked[size_t(chord[k])] = 1;
        (target.u_side ? chord_u : chord_v)[size_t(target.loop)] = std::move(chord);
        progress.report(0.4 + 0.6 * double(t + 1) / double(targets.size()));
    }

    result.mesh = refined.to_mesh();
    for (int f = 0; f < result.mesh.face_count(); ++f) result.face_origin.push_back(refined.face_origin(f));
    if (!holes.empty()) {
        // Drop the caps: their faces (never split: all their edges are kept) and cones.
        const int cones_begin = surface.vertex_count(), cone_count = int(holes.size());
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
        for (auto* chords : {&chord_u, &chord_v})
            for (auto& chord : *chords)
                for (int& v : chord) v = renumber(v);
    }
    for (int i = 0; i < loop_count; ++i) {
        std::vector<int> loop = chord_u[size_t(i)];
        const std::vector<int>& back = chord_v[size_t(i)];
        if (loop.empty() || back.empty())
            fail(SMAP_ERROR_INTERNAL, "system_of_loops: loop " + std::to_string(i) + " lacks a side");
        loop.insert(loop.end(), back.rbegin() + 1, back.rend());
        result.lengths.push_back(path_length(result.mesh, loop));
        result.loops.push_back(std::move(loop));
    }
    return result;
}

std::vector<std::vector<int>> greedy_loops(const Connectivity& c, const std::vector<double>& edge_weights, int base) {
    for (int h = 0; h < c.halfedge_count(); ++h)
        if (c.is_boundary_halfedge(h))
            fail(SMAP_ERROR_WRONG_TOPOLOGY, "greedy_loops: the surface has a boundary (edge " +
                                                std::to_string(c.from(h)) + ", " + std::to_string(c.to(h)) + ")");
    const Greedy greedy = greedy_edges(c, edge_weights, base);
    std::vector<std::vector<int>> loops;
    for (int e : greedy.edges) {
        const int h = c.edge_halfedge(e);
        std::vector<int> loop = greedy.tree.path_to(c.from(h));
        const std::vector<int> back = greedy.tree.path_to(c.to(h));
        loop.insert(loop.end(), back.rbegin(), back.rend());
        loops.push_back(std::move(loop));
    }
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
