#include "pants/pants_decomposition.h"

#include "core/disjoint_sets.h"
#include "core/error.h"
#include "core/timing.h"
#include "mesh/connectivity.h"
#include "mesh/editing.h"
#include "mesh/topology_summary.h"
#include "topology/homotopic_cycles.h"
#include "topology/refinement.h"
#include "topology/shortest_paths.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <set>
#include <string>
#include <unordered_set>

namespace smap::pants {

namespace {

std::string vertex_name(int v) { return "vertex " + std::to_string(v); }

std::string boundary_name(int id, int boundary_count, const std::vector<int>& markers) {
    if (id < boundary_count) return "boundary " + std::to_string(id);
    const int k = id - boundary_count;
    return "marker " + std::to_string(k) + " (" + vertex_name(markers[size_t(k)]) + ")";
}

// The link of an interior vertex: its one-ring neighbours counter-clockwise.
std::vector<int> vertex_link(const Connectivity& c, int v) {
    std::vector<int> ring;
    c.for_each_outgoing(v, [&](int h) { ring.push_back(c.to(h)); });
    return ring;
}

double cycle_length(const Mesh& mesh, std::vector<int> cycle) {
    cycle.push_back(cycle.front());
    return topology::path_length(mesh, cycle);
}

// Faces joined across every edge that is on no cycle: the pieces the cycles cut the surface
// into. `edge_cycle` gets, per edge, the cycle it lies on (or -1).
struct Pieces {
    std::vector<int> of_face;
    int count = 0;
    std::vector<int> edge_cycle;
};

Pieces cut_into_pieces(const Connectivity& c, const std::vector<Cycle>& cycles) {
    Pieces p;
    p.edge_cycle.assign(size_t(c.edge_count()), -1);
    for (size_t k = 0; k < cycles.size(); ++k) {
        const std::vector<int>& cycle = cycles[k].vertices;
        for (size_t i = 0; i < cycle.size(); ++i) {
            const int e = find_edge(c, cycle[i], cycle[(i + 1) % cycle.size()]);
            if (e < 0)
                fail(SMAP_ERROR_BAD_GEOMETRY, "pants decomposition: cycle " + std::to_string(k) + " has no edge (" +
                                                  std::to_string(cycle[i]) + ", " +
                                                  std::to_string(cycle[(i + 1) % cycle.size()]) + ")");
            p.edge_cycle[size_t(e)] = int(k);
        }
    }
    DisjointSets sets(c.face_count());
    for (int h = 0; h < c.halfedge_count(); ++h) {
        const int o = c.opposite(h);
        if (o > h && p.edge_cycle[size_t(c.edge_of(h))] < 0)
            sets.unite(Connectivity::face_of(h), Connectivity::face_of(o));
    }
    p.of_face.assign(size_t(c.face_count()), -1);
    std::vector<int> id(size_t(c.face_count()), -1);
    for (int f = 0; f < c.face_count(); ++f) {
        const int root = sets.find(f);
        if (id[size_t(root)] < 0) id[size_t(root)] = p.count++;
        p.of_face[size_t(f)] = id[size_t(root)];
    }
    return p;
}

// The piece on the left of each cycle (the face of its half-edge v_i -> v_i+1) and on its right.
std::pair<int, int> sides_of(const Connectivity& c, const Pieces& pieces, const std::vector<int>& cycle) {
    const int h = find_halfedge(c, cycle[0], cycle[1]);
    const int back = find_halfedge(c, cycle[1], cycle[0]);
    return {h >= 0 ? pieces.of_face[size_t(Connectivity::face_of(h))] : -1,
            back >= 0 ? pieces.of_face[size_t(Connectivity::face_of(back))] : -1};
}

// The cycles each piece borders.
std::vector<std::set<int>> borders_of(const Connectivity& c, const Pieces& pieces) {
    std::vector<std::set<int>> borders(size_t(pieces.count));
    for (int h = 0; h < c.halfedge_count(); ++h) {
        const int k = pieces.edge_cycle[size_t(c.edge_of(h))];
        if (k >= 0) borders[size_t(pieces.of_face[size_t(Connectivity::face_of(h))])].insert(k);
    }
    return borders;
}

void check_markers(const Mesh& mesh, const Connectivity& c, const std::vector<int>& markers) {
    std::vector<int> owner(size_t(mesh.vertex_count()), -1);  // marker whose closed star holds v
    for (size_t k = 0; k < markers.size(); ++k) {
        const int m = markers[k];
        const std::string name = "marker " + std::to_string(k) + " (" + vertex_name(m) + ")";
        if (m < 0 || m >= mesh.vertex_count())
            fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, "pants decomposition: " + name + " is outside the " +
                                                    std::to_string(mesh.vertex_count()) + " vertices");
        if (c.is_isolated(m)) fail(SMAP_ERROR_INVALID_ARGUMENT, "pants decomposition: " + name + " is in no face");
        if (c.is_boundary_vertex(m))
            fail(SMAP_ERROR_INVALID_ARGUMENT,
                 "pants decomposition: " + name + " is on the boundary; a marker is punched as its one-ring");
        for (size_t j = 0; j < k; ++j)
            if (markers[j] == m)
                fail(SMAP_ERROR_INVALID_ARGUMENT,
                     "pants decomposition: " + name + " repeats marker " + std::to_string(j));
        std::vector<int> star = vertex_link(c, m);
        for (const int u : star)
            if (c.is_boundary_vertex(u))
                fail(SMAP_ERROR_INVALID_ARGUMENT,
                     "pants decomposition: the one-ring of " + name + " touches the boundary at " + vertex_name(u));
        star.push_back(m);
        for (const int u : star) {
            const int other = owner[size_t(u)];
            if (other >= 0)
                fail(SMAP_ERROR_INVALID_ARGUMENT, "pants decomposition: the one-rings of marker " +
                                                      std::to_string(other) + " (" +
                                                      vertex_name(markers[size_t(other)]) + ") and " + name +
                                                      " share " + vertex_name(u) + "; pick markers further apart");
            owner[size_t(u)] = int(k);
        }
    }
}

std::vector<int> checked_order(const std::vector<int>& given, int count, int boundary_count,
                               const std::vector<int>& markers) {
    std::vector<int> order = given;
    if (order.empty())
        for (int i = 0; i < count; ++i) order.push_back(i);
    if (int(order.size()) != count)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "pants decomposition: the order lists " + std::to_string(order.size()) +
                                              " boundaries; the surface has " + std::to_string(count) +
                                              " (its boundaries and punched markers)");
    std::vector<char> seen(size_t(count), 0);
    for (size_t i = 0; i < order.size(); ++i) {
        const int b = order[i];
        if (b < 0 || b >= count)
            fail(SMAP_ERROR_INVALID_ARGUMENT, "pants decomposition: order entry " + std::to_string(i) + " is " +
                                                  std::to_string(b) + ", not a boundary in 0.." +
                                                  std::to_string(count - 1));
        if (seen[size_t(b)])
            fail(SMAP_ERROR_INVALID_ARGUMENT,
                 "pants decomposition: the order lists " + boundary_name(b, boundary_count, markers) + " twice");
        seen[size_t(b)] = 1;
    }
    return order;
}

// Splits every edge joining two cycles (or one cycle to itself off it), so that the next cycle
// can pass between them; the cycles' own edges are kept. The handle pairs count as cycles here:
// their slices must not be joined across by an edge either.
int open_dangerous_edges(Mesh& mesh, const std::vector<Cycle>& cycles, const std::vector<HandlePair>& handles) {
    std::vector<char> blocked(size_t(mesh.vertex_count()), 0);
    std::vector<std::vector<int>> kept;
    const auto keep = [&](const std::vector<int>& loop) {
        for (const int v : loop) blocked[size_t(v)] = 1;
        std::vector<int> closed = loop;
        closed.push_back(closed.front());
        kept.push_back(std::move(closed));
    };
    for (const Cycle& cycle : cycles) keep(cycle.vertices);
    for (const HandlePair& pair : handles) {
        keep(pair.a);
        keep(pair.b);
    }
    topology::DangerousSplit split = topology::split_dangerous_edges(mesh, blocked, kept);
    if (split.split_count > 0) mesh = std::move(split.mesh);
    return split.split_count;
}

// Per cycle of the result, the tie-break its guide makes (none where no guide names it), checked.
std::vector<TieBreak> guide_ties(const Mesh& mesh, const std::vector<DecompositionOptions::Guide>& guides,
                                 int fixed_cycles, int cycle_count) {
    std::vector<TieBreak> ties(size_t(cycle_count), TieBreak{});
    double mean_edge = 0.0;
    for (const Face& f : mesh.faces)
        for (int k = 0; k < 3; ++k)
            mean_edge += (mesh.positions[size_t(f[size_t(k)])] - mesh.positions[size_t(f[size_t((k + 1) % 3)])]).norm();
    mean_edge /= std::max<double>(1.0, 3.0 * double(mesh.faces.size()));
    for (size_t g = 0; g < guides.size(); ++g) {
        const DecompositionOptions::Guide& guide = guides[g];
        const std::string name = "pants decomposition: guide " + std::to_string(g);
        if (guide.cycle < fixed_cycles || guide.cycle >= cycle_count)
            fail(SMAP_ERROR_INVALID_ARGUMENT,
                 name + " steers cycle " + std::to_string(guide.cycle) + "; the traced cycles are " +
                     std::to_string(fixed_cycles) + " to " + std::to_string(cycle_count - 1) +
                     " (before them come the boundaries and punches, which are not traced)");
        if (guide.points.empty()) fail(SMAP_ERROR_INVALID_ARGUMENT, name + " has no points");
        for (const Vec3& p : guide.points)
            if (!p.allFinite()) fail(SMAP_ERROR_INVALID_ARGUMENT, name + " has a point that is not finite");
        if (!(guide.strength > 0.0 && guide.strength < 1.0))
            fail(SMAP_ERROR_INVALID_ARGUMENT,
                 name + ": the strength must be in (0, 1), got " + std::to_string(guide.strength));
        if (!(guide.radius >= 0.0) || !std::isfinite(guide.radius))
            fail(SMAP_ERROR_INVALID_ARGUMENT, name + ": the radius must be >= 0 (0: four mean edge lengths)");
        TieBreak& tie = ties[size_t(guide.cycle)];
        tie.curve = guide.points;
        tie.radius = guide.radius > 0.0 ? guide.radius : 4.0 * mean_edge;
        tie.strength = guide.strength;
    }
    return ties;
}

// The shortest cycle homotopic to boundaries a and b on what is left of the surface (the piece
// bordering a, b and every boundary still queued), as a vertex cycle of d.mesh.
std::vector<int> trace_cut(const PantsDecomposition& d, int a, int b, const std::deque<int>& queue, int step,
                           const TieBreak& guide) {
    const Connectivity c(d.mesh);
    const Pieces pieces = cut_into_pieces(c, d.cycles);
    const std::vector<std::set<int>> borders = borders_of(c, pieces);
    // What is left of the surface: the piece that borders every boundary still queued.
    int rest = -1;
    for (int p = 0; p < pieces.count; ++p) {
        const std::set<int>& s = borders[size_t(p)];
        bool all = s.count(a) && s.count(b);
        for (const int q : queue) all = all && s.count(q);
        if (all) rest = p;
    }
    if (rest < 0)
        fail(SMAP_ERROR_BAD_GEOMETRY,
             "pants decomposition: no piece of the surface borders every queued boundary at step " +
                 std::to_string(step));
    std::vector<int> faces;
    for (int f = 0; f < c.face_count(); ++f)
        if (pieces.of_face[size_t(f)] == rest) faces.push_back(f);
    const SubMesh part = extract_faces(d.mesh, c, faces);
    const Connectivity pc(part.mesh);
    const std::vector<std::vector<int>> loops = pc.boundary_vertex_loops();
    std::vector<int> cycle_of_vertex(size_t(d.mesh.vertex_count()), -1);
    for (size_t k = 0; k < d.cycles.size(); ++k)
        for (const int v : d.cycles[k].vertices) cycle_of_vertex[size_t(v)] = int(k);
    int loop_a = -1, loop_b = -1;
    for (size_t i = 0; i < loops.size(); ++i) {
        const int k = cycle_of_vertex[size_t(part.vertex_to_parent[size_t(loops[i][0])])];
        if (k == a) loop_a = int(i);
        if (k == b) loop_b = int(i);
    }
    if (loop_a < 0 || loop_b < 0)
        fail(SMAP_ERROR_BAD_GEOMETRY,
             "pants decomposition: " + boundary_name(loop_a < 0 ? a : b, d.boundary_count, d.markers) +
                 " is not a boundary of what is left of the surface");
    const topology::HomotopicCycle found = topology::shortest_cycle_homotopic_to_boundary_product(
        part.mesh, loop_a, loop_b,
        guide.curve.empty() ? std::vector<double>{}
                            : pulled_metric(topology::edge_lengths(part.mesh, pc), part.mesh, pc, guide));
    std::vector<int> cycle;
    for (size_t i = 0; i + 1 < found.cycle.size(); ++i) cycle.push_back(part.vertex_to_parent[size_t(found.cycle[i])]);
    return cycle;
}

// The piece of the surface cut along d's cycles that holds vertex v, extracted, and the map
// from d.mesh's vertices into it (-1 outside).
struct ExtractedPiece {
    SubMesh part;
    std::vector<int> from_parent;
};

ExtractedPiece piece_holding(const PantsDecomposition& d, int v) {
    const Connectivity c(d.mesh);
    const Pieces pieces = cut_into_pieces(c, d.cycles);
    const int piece = pieces.of_face[size_t(Connectivity::face_of(c.vertex_halfedge(v)))];
    std::vector<int> faces;
    for (int f = 0; f < c.face_count(); ++f)
        if (pieces.of_face[size_t(f)] == piece) faces.push_back(f);
    ExtractedPiece e{extract_faces(d.mesh, c, faces), std::vector<int>(size_t(d.mesh.vertex_count()), -1)};
    for (size_t i = 0; i < e.part.vertex_to_parent.size(); ++i)
        e.from_parent[size_t(e.part.vertex_to_parent[i])] = int(i);
    return e;
}

std::vector<int> into_piece(const ExtractedPiece& e, const std::vector<int>& loop, const std::string& what) {
    std::vector<int> mapped;
    for (const int v : loop) {
        const int u = e.from_parent[size_t(v)];
        if (u < 0)
            fail(SMAP_ERROR_BAD_GEOMETRY, "pants decomposition: " + what + " leaves the piece of the surface it is in");
        mapped.push_back(u);
    }
    return mapped;
}

std::vector<int> out_of_piece(const ExtractedPiece& e, const std::vector<int>& cycle) {
    std::vector<int> mapped;
    for (const int v : cycle) mapped.push_back(e.part.vertex_to_parent[size_t(v)]);
    return mapped;
}

// Appends a cycle to d and splits the edges that now join cycles; returns its index.
int add_cycle(PantsDecomposition& d, CycleKind kind, int origin, std::vector<int> vertices) {
    Cycle cycle;
    cycle.kind = kind;
    cycle.origin = origin;
    cycle.vertices = std::move(vertices);
    d.cycles.push_back(std::move(cycle));
    d.dangerous_splits += open_dangerous_edges(d.mesh, d.cycles, d.handles);
    return int(d.cycles.size()) - 1;
}

// Splits every edge with one end on a cycle (but not a cycle's own edges, nor the edges inside a
// marker's cap, which would change its one-ring): a ring of new vertices along every cycle.
int open_around_cycles(Mesh& mesh, const std::vector<Cycle>& cycles, const std::vector<int>& markers) {
    std::vector<char> on_cycle(size_t(mesh.vertex_count()), 0), marker(size_t(mesh.vertex_count()), 0);
    std::unordered_set<uint64_t> kept;
    for (const Cycle& cycle : cycles)
        for (size_t i = 0; i < cycle.vertices.size(); ++i) {
            on_cycle[size_t(cycle.vertices[i])] = 1;
            kept.insert(topology::edge_key(cycle.vertices[i], cycle.vertices[(i + 1) % cycle.vertices.size()]));
        }
    for (const int m : markers) marker[size_t(m)] = 1;
    const Connectivity c(mesh);
    std::vector<std::pair<int, int>> edges;
    for (int e = 0; e < c.edge_count(); ++e) {
        const int h = c.edge_halfedge(e), u = c.from(h), v = c.to(h);
        if ((on_cycle[size_t(u)] || on_cycle[size_t(v)]) && !marker[size_t(u)] && !marker[size_t(v)] &&
            !kept.count(topology::edge_key(u, v)))
            edges.push_back({u, v});
    }
    if (edges.empty()) return 0;
    topology::RefinableMesh refinable(mesh);
    refinable.split_edges(edges);
    mesh = refinable.to_mesh();
    return int(edges.size());
}

}  // namespace

const char* cycle_kind_name(CycleKind kind) {
    switch (kind) {
        case CycleKind::Boundary:
            return "boundary";
        case CycleKind::Punch:
            return "punch";
        case CycleKind::Cut:
            return "cut";
        case CycleKind::Waist:
            return "waist";
        case CycleKind::Handle:
            return "handle";
    }
    return "cut";
}

namespace {

// Genus >= 1 with boundaries: the handle and tunnel loops need a closed surface, so each
// boundary is closed by a cone whose apex is punched as a marker (its cap is the cone, its punch
// cycle the boundary loop), and the cones are taken off the result again. The coned surface's
// queue numbers its apexes' punches as the boundaries' and the markers after them, so the order
// means the same on both.
PantsDecomposition decompose_coned(const Mesh& input, const DecompositionOptions& options, const Progress& progress) {
    const ConedMesh coned = cone_boundaries(input, Connectivity(input));
    const int n = input.vertex_count(), boundaries = int(coned.apexes.size());
    DecompositionOptions closed = options;
    closed.markers = coned.apexes;
    closed.markers.insert(closed.markers.end(), options.markers.begin(), options.markers.end());
    PantsDecomposition d = decompose_into_pants(coned.mesh, closed, progress);

    const auto is_apex = [&](int v) { return v >= n && v < n + boundaries; };
    std::vector<int> kept;
    for (int f = 0; f < d.mesh.face_count(); ++f) {
        const Face& t = d.mesh.faces[size_t(f)];
        if (!is_apex(t[0]) && !is_apex(t[1]) && !is_apex(t[2])) kept.push_back(f);
    }
    SubMesh surface = extract_faces(d.mesh, kept);
    std::vector<int> to_surface(size_t(d.mesh.vertex_count()), -1);
    for (size_t v = 0; v < surface.vertex_to_parent.size(); ++v) {
        const int parent = surface.vertex_to_parent[v];
        // The input's vertices, then the splits, each in order: only the apexes are gone.
        if (parent != int(v) + (parent >= n ? boundaries : 0))
            fail(SMAP_ERROR_INTERNAL,
                 "pants decomposition: taking the cones off renumbered vertex " + std::to_string(parent));
        to_surface[size_t(parent)] = int(v);
    }
    const auto remap = [&](std::vector<int>& cycle) {
        for (int& v : cycle) v = to_surface[size_t(v)];
    };
    std::vector<int> face_pants;
    for (const int f : surface.face_to_parent) face_pants.push_back(d.face_pants[size_t(f)]);
    for (Cycle& cycle : d.cycles) {
        remap(cycle.vertices);
        if (cycle.kind != CycleKind::Punch) continue;
        if (cycle.origin < boundaries) {
            cycle.kind = CycleKind::Boundary;
            cycle.right = -1;
        } else {
            cycle.origin -= boundaries;
            cycle.right = -1 - cycle.origin;
        }
    }
    for (HandlePair& pair : d.handles) {
        remap(pair.a);
        remap(pair.b);
        pair.crossing = to_surface[size_t(pair.crossing)];
    }
    for (int& label : face_pants)
        if (label < 0) label += boundaries;
    d.mesh = std::move(surface.mesh);
    d.face_pants = std::move(face_pants);
    d.input_vertex_count = n;
    d.boundary_count = boundaries;
    d.markers = options.markers;
    return d;
}

}  // namespace

PantsDecomposition decompose_into_pants(const Mesh& input, const DecompositionOptions& options,
                                        const Progress& progress) {
    const Clock::time_point start = Clock::now();
    PantsDecomposition d;
    d.mesh = input;
    d.input_vertex_count = input.vertex_count();
    d.markers = options.markers;
    {
        const Connectivity c(input);
        const TopologySummary t = summarize_topology(input, c);
        if (t.component_count != 1)
            fail(SMAP_ERROR_WRONG_TOPOLOGY, "pants decomposition needs one connected surface; got " +
                                                std::to_string(t.component_count) + " components");
        d.genus = int(t.genus);
        d.boundary_count = t.boundary_loop_count;
        check_markers(input, c, options.markers);
        const int punched = d.boundary_count + int(options.markers.size());
        const int chi = 2 - 2 * d.genus - punched;
        if (chi >= 0)
            fail(SMAP_ERROR_WRONG_TOPOLOGY, "pants decomposition needs a negative Euler characteristic: genus " +
                                                std::to_string(d.genus) + " with " + std::to_string(d.boundary_count) +
                                                " boundaries and " + std::to_string(options.markers.size()) +
                                                " markers has chi = " + std::to_string(chi) + "; give " +
                                                std::to_string(chi + 1) + " more marker" + (chi + 1 == 1 ? "" : "s") +
                                                " (feature points to punch)");
        const std::vector<std::vector<int>> loops = c.boundary_vertex_loops();
        for (size_t b = 0; b < loops.size(); ++b) {
            Cycle cycle;
            cycle.kind = CycleKind::Boundary;
            cycle.origin = int(b);
            cycle.vertices = loops[b];
            d.cycles.push_back(std::move(cycle));
        }
        for (size_t k = 0; k < options.markers.size(); ++k) {
            Cycle cycle;
            cycle.kind = CycleKind::Punch;
            cycle.origin = int(k);
            cycle.vertices = vertex_link(c, options.markers[k]);
            d.cycles.push_back(std::move(cycle));
        }
    }
    // Where the whole surface has two boundaries or handles, the last handle's patch is bounded
    // by the other one (the first waist, or the one punch) and there is no base patch.
    const int punched = d.boundary_count + int(options.markers.size());
    const int waist_count = d.genus + punched >= 3 ? d.genus : (d.genus == 2 ? 1 : 0);
    {
        std::vector<int> order = options.order;
        if (!order.empty() && int(order.size()) == punched)
            for (int i = 0; i < waist_count; ++i) order.push_back(punched + i);
        d.order = checked_order(order, punched + waist_count, d.boundary_count, d.markers);
    }
    if (d.genus > 0 && d.boundary_count > 0) return decompose_coned(input, options, progress);
    const int cut_count = std::max(punched + waist_count - 3, 0);
    const std::vector<TieBreak> guided =
        guide_ties(input, options.guides, punched, punched + waist_count + cut_count + d.genus);
    const auto guide_or = [&](int cycle, const std::vector<TieBreak>& ties, int i) {
        if (!guided[size_t(cycle)].curve.empty()) return guided[size_t(cycle)];
        return size_t(i) < ties.size() ? ties[size_t(i)] : TieBreak{};
    };
    const auto with_room = [&](auto&& trace) {
        for (int attempt = 0;; ++attempt) {
            try {
                return trace();
            } catch (const Error& e) {
                // The search blocks the paths it joins the other boundaries by, and one of them
                // may take the only lane between two boundaries: give every cycle a ring of room
                // and try again.
                if (e.status() != SMAP_ERROR_BAD_GEOMETRY || attempt == 3) throw;
                const int added = open_around_cycles(d.mesh, d.cycles, d.markers);
                d.room_splits += added;
                d.dangerous_splits += open_dangerous_edges(d.mesh, d.cycles, d.handles);
                if (added == 0) throw;
            }
        }
    };

    // Handles (4.4.1): disjoint pairs of loops clear of the caps, then each one's waist on what
    // the earlier waists left.
    if (d.genus > 0) {
        const Connectivity c(d.mesh);
        // The pairs stay off the caps; edges between a pair and a punch are split below, which
        // gives the cuts room without closing a coarse mesh's only lane with a wider margin.
        std::vector<char> forbidden(size_t(d.mesh.vertex_count()), 0);
        for (const int m : d.markers) {
            forbidden[size_t(m)] = 1;
            c.for_each_outgoing(m, [&](int h) { forbidden[size_t(c.to(h))] = 1; });
        }
        Clock::time_point stage = Clock::now();
        d.handles = disjoint_handle_pairs(d.mesh, forbidden, options.loops.get(), options.handle_order,
                                          options.handle_loop_ties, progress.sub(0.0, 0.4));
        d.handle_pair_seconds = seconds_since(stage);
        stage = Clock::now();
        d.dangerous_splits += open_dangerous_edges(d.mesh, d.cycles, d.handles);
        for (int i = 0; i < d.genus; ++i) {
            progress.report(0.4 + 0.1 * double(i) / double(d.genus));
            if (i >= waist_count) {
                d.handle_boundary.push_back(waist_count > 0 ? punched : 0);
                continue;
            }
            std::vector<int> traced = with_room([&] {
                const ExtractedPiece piece = piece_holding(d, d.handles[size_t(i)].a.front());
                std::vector<HandlePair> remaining;
                for (int j = i; j < d.genus; ++j) {
                    HandlePair pair = d.handles[size_t(j)];
                    const std::string what = "the loops of handle " + std::to_string(j);
                    pair.a = into_piece(piece, pair.a, what);
                    pair.b = into_piece(piece, pair.b, what);
                    pair.crossing = piece.from_parent[size_t(pair.crossing)];
                    remaining.push_back(std::move(pair));
                }
                return out_of_piece(
                    piece, trace_waist(piece.part.mesh, remaining, guide_or(punched + i, options.waist_ties, i)));
            });
            // From its lowest vertex: where the search happened to start it must not matter to the
            // seams chosen along it (a surface mapped onto itself gets the same ones on both sides).
            std::rotate(traced.begin(), std::min_element(traced.begin(), traced.end()), traced.end());
            d.handle_boundary.push_back(add_cycle(d, CycleKind::Waist, i, std::move(traced)));
        }
        d.waist_seconds = seconds_since(stage);
    }

    const int boundaries = int(d.cycles.size());
    struct Joined {
        int a, b, cycle;
    };
    std::vector<Joined> joined;
    std::deque<int> queue(d.order.begin(), d.order.end());
    const int steps = std::max(boundaries - 3, 0);
    Clock::time_point stage = Clock::now();
    d.dangerous_splits += open_dangerous_edges(d.mesh, d.cycles, d.handles);
    // The handles took the first half of the progress; the base patch has the rest but the
    // handle cycles' tenth.
    const double base_start = d.genus > 0 ? 0.5 : 0.0, base_span = d.genus > 0 ? 0.4 : 1.0;
    for (int step = 0; step < steps; ++step) {
        progress.report(base_start + base_span * double(step) / double(steps + 1));
        const int a = queue.front();
        queue.pop_front();
        const int b = queue.front();
        queue.pop_front();
        std::vector<int> traced =
            with_room([&] { return trace_cut(d, a, b, queue, step, guide_or(punched + waist_count + step, {}, 0)); });
        const int cut = add_cycle(d, CycleKind::Cut, step, std::move(traced));
        joined.push_back({a, b, cut});
        queue.push_back(cut);
    }
    std::vector<int> last(queue.begin(), queue.end());
    d.base_patch_seconds = seconds_since(stage);
    stage = Clock::now();

    // Handle patches (4.4.3): each cut into a pair of pants by its handle cycle.
    std::vector<int> handle_cycle;
    for (int i = 0; i < d.genus; ++i) {
        progress.report(0.9 + 0.1 * double(i) / double(d.genus));
        std::vector<int> traced = with_room([&] {
            const ExtractedPiece piece = piece_holding(d, d.handles[size_t(i)].a.front());
            const std::vector<int> a =
                into_piece(piece, d.handles[size_t(i)].a, "the handle loop of handle " + std::to_string(i));
            const TieBreak tie = guide_or(punched + waist_count + cut_count + i, options.handle_cycle_ties, i);
            return out_of_piece(piece, trace_handle_cycle(piece.part.mesh, a, tie));
        });
        std::rotate(traced.begin(), std::min_element(traced.begin(), traced.end()), traced.end());  // as a waist
        handle_cycle.push_back(add_cycle(d, CycleKind::Handle, i, std::move(traced)));
    }
    d.handle_cycle_seconds = seconds_since(stage);

    // Label the pieces: caps by their marker, pants by the cycles they border.
    const Connectivity c(d.mesh);
    const Pieces pieces = cut_into_pieces(c, d.cycles);
    const std::vector<std::set<int>> borders = borders_of(c, pieces);
    std::vector<int> label(size_t(pieces.count), -1000000);
    for (size_t k = 0; k < d.markers.size(); ++k) {
        const int h = c.vertex_halfedge(d.markers[k]);
        label[size_t(pieces.of_face[size_t(Connectivity::face_of(h))])] = -1 - int(k);
    }
    std::vector<std::array<int, 3>> wanted;
    for (const Joined& j : joined) wanted.push_back({j.a, j.b, j.cycle});
    if (last.size() == 3) wanted.push_back({last[0], last[1], last[2]});
    const int base_pants = int(wanted.size());
    for (int i = 0; i < d.genus; ++i)
        wanted.push_back({d.handle_boundary[size_t(i)], handle_cycle[size_t(i)], handle_cycle[size_t(i)]});
    for (size_t k = 0; k < wanted.size(); ++k) {
        const std::set<int> expected(wanted[k].begin(), wanted[k].end());
        int found = -1;
        for (int p = 0; p < pieces.count; ++p)
            if (label[size_t(p)] == -1000000 && borders[size_t(p)] == expected) found = p;
        if (found < 0)
            fail(SMAP_ERROR_BAD_GEOMETRY,
                 "pants decomposition: pants " + std::to_string(k) + " is not bounded by its three cycles");
        label[size_t(found)] = int(k);
        Pants pants;
        pants.cycles = wanted[k];
        d.pants.push_back(pants);
    }
    for (int p = 0; p < pieces.count; ++p)
        if (label[size_t(p)] == -1000000)
            fail(SMAP_ERROR_BAD_GEOMETRY, "pants decomposition: a piece of the surface belongs to no pants");
    d.face_pants.resize(size_t(c.face_count()));
    for (int f = 0; f < c.face_count(); ++f) {
        const int l = label[size_t(pieces.of_face[size_t(f)])];
        d.face_pants[size_t(f)] = l;
        if (l >= 0) {
            Pants& pants = d.pants[size_t(l)];
            ++pants.face_count;
            const Face& t = d.mesh.faces[size_t(f)];
            pants.area += 0.5 * (d.mesh.positions[size_t(t[1])] - d.mesh.positions[size_t(t[0])])
                                    .cross(d.mesh.positions[size_t(t[2])] - d.mesh.positions[size_t(t[0])])
                                    .norm();
        }
    }
    // Orient every cycle: boundaries as the surface's loops (the surface on their left), punches
    // with the cap on their right, cuts with the pants they cut off on their left, waists with
    // their handle's pants on their left (handle cycles have it on both sides).
    for (size_t k = 0; k < d.cycles.size(); ++k) {
        Cycle& cycle = d.cycles[k];
        auto [left, right] = sides_of(c, pieces, cycle.vertices);
        const int l = left >= 0 ? label[size_t(left)] : -1, r = right >= 0 ? label[size_t(right)] : -1;
        bool reverse = false;
        if (cycle.kind == CycleKind::Boundary) reverse = left < 0;
        if (cycle.kind == CycleKind::Punch) reverse = l < 0;
        if (cycle.kind == CycleKind::Cut) reverse = l != cycle.origin;
        if (cycle.kind == CycleKind::Waist) reverse = l != base_pants + cycle.origin;
        if (reverse) std::reverse(cycle.vertices.begin() + 1, cycle.vertices.end());
        cycle.left = reverse ? r : l;
        cycle.right = reverse ? l : r;
        if (cycle.kind == CycleKind::Boundary) cycle.right = -1;
        cycle.length = cycle_length(d.mesh, cycle.vertices);
    }
    d.seconds = seconds_since(start);
    progress.report(1.0);
    return d;
}

nlohmann::json decomposition_json(const PantsDecomposition& d, bool face_labels) {
    nlohmann::json cycles = nlohmann::json::array();
    for (const Cycle& c : d.cycles)
        cycles.push_back({{"kind", cycle_kind_name(c.kind)},
                          {"origin", c.origin},
                          {"length", c.length},
                          {"vertices", c.vertices.size()},
                          {"path", c.vertices},
                          {"left", c.left},
                          {"right", c.right}});
    nlohmann::json pants = nlohmann::json::array();
    for (const Pants& p : d.pants)
        pants.push_back(
            {{"cycles", {p.cycles[0], p.cycles[1], p.cycles[2]}}, {"faces", p.face_count}, {"area", p.area}});
    // Every cycle inside the surface (cuts, waists, handle cycles) joins two pants, or one pants
    // to itself across a handle cycle.
    int cuts = 0;
    nlohmann::json adjacency = nlohmann::json::array();
    for (size_t i = 0; i < d.cycles.size(); ++i) {
        const Cycle& c = d.cycles[i];
        if (c.kind == CycleKind::Boundary || c.kind == CycleKind::Punch) continue;
        ++cuts;
        adjacency.push_back({{"cycle", i}, {"pants", {c.left, c.right}}});
    }
    nlohmann::json handles = nlohmann::json::array();
    for (size_t i = 0; i < d.handles.size(); ++i) {
        const HandlePair& h = d.handles[i];
        handles.push_back({{"boundary", d.handle_boundary[i]},
                           {"a_length", h.a_length},
                           {"b_length", h.b_length},
                           {"b_in_tunnel_class", h.b_in_tunnel_class},
                           {"a", h.a},
                           {"b", h.b}});
    }
    nlohmann::json report = {{"genus", d.genus},
                             {"boundaries", d.boundary_count},
                             {"markers", d.markers},
                             {"order", d.order},
                             {"pants_count", d.pants.size()},
                             {"cut_count", cuts},
                             {"cycles", cycles},
                             {"pants", pants},
                             {"adjacency", adjacency},
                             {"handles", handles},
                             {"vertices", d.mesh.vertex_count()},
                             {"faces", d.mesh.face_count()},
                             {"input_vertices", d.input_vertex_count},
                             {"dangerous_splits", d.dangerous_splits},
                             {"room_splits", d.room_splits},
                             {"seconds", d.seconds},
                             {"stage_seconds",
                              {{"handle_pairs", d.handle_pair_seconds},
                               {"waists", d.waist_seconds},
                               {"base_patch", d.base_patch_seconds},
                               {"handle_cycles", d.handle_cycle_seconds}}}};
    if (face_labels) report["face_pants"] = d.face_pants;
    return report;
}

}  // namespace smap::pants
