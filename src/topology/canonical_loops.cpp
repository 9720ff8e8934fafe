// smap topology: the canonical system of loops by cut-and-paste of its polygon schema.
//
// Why the normalization ends after at most 2(g - 1) steps (the classical lemma, in the form
// normalization_steps follows). Write the word cyclically as R K, K the run of handles
// x y x^-1 y^-1 finished so far (possibly empty). Let x be the side right after K and y the loop
// linked with it (one side strictly between x and x^-1, the other after x^-1) whose inner side
// comes last before x^-1. A linked loop exists because the corners are one point: the sides
// strictly between x and x^-1 of a loop linked with nothing would carry their own corner class.
// So the word is x A y B x^-1 C y^-1 D, D ending with K. Step 1, the diagonal from the corner
// before x to the corner after x^-1 pasted along y, gives x A D z C B x^-1 z^-1 (z in y's slot).
// If B and C are empty, z x^-1 z^-1 x now follows K. Otherwise step 2 starts again from the side
// after K, which is z: its last linked inner side is x^-1, right before z^-1, and x comes right
// after z^-1, so the same rule pasted along x gives z C B A D w z^-1 w^-1 z (w in x's slot), a
// handle right after K. K is never cut, so every two steps add a handle, and the last handle is
// there when the others are (four sides of two linked loops). With K empty, step 1 must not be
// a diagonal parallel to a side (it would change nothing): the first side x for which it is not
// is taken, and one exists (see first_side_with_a_real_step).
//
// Why one more step (anchor_corner_zero). cut_to_disk starts the boundary at the polygon's
// lowest-numbered half-edge h0 and numbers corners from the first base-point copy there, so
// corner 0 is the end of the side carrying h0 (its start if h0 leaves the base point). For g >= 2
// the canonical word read from a corner inside a handle is not canonical under any renaming
// (b_1 a_1^-1 b_1^-1 a_2 ... a_1 pairs side 1 with side 7), so the geometry has to move h0: the
// b loop of one handle is re-traced as a diagonal parallel to it (same homotopy class, same
// word) through a free edge of a face numbered below every other loop's half-edges, with that
// face on its right. Then h0 lies on the side b^-1, which ends at the handle's last corner, the
// next handle's first: corner 0 is a handle boundary. Among the candidate faces the one giving
// the shortest loop is taken.
#include "topology/canonical_loops.h"

#include "core/disjoint_sets.h"
#include "mesh/editing.h"
#include "topology/guiding_metric.h"
#include "topology/refinement.h"
#include "topology/shortest_paths.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <string>
#include <tuple>
#include <unordered_set>

namespace smap::topology {

namespace {

int wrapped(int s, int n) { return ((s % n) + n) % n; }

const SchemaSide& side_at(const SchemaWord& word, int s) { return word[size_t(wrapped(s, int(word.size())))]; }

// Throws unless every loop 0 .. n/2 - 1 occurs exactly once with each sign and n is a positive
// multiple of 4.
void require_schema_word(const SchemaWord& word, const char* operation) {
    const int n = int(word.size());
    if (n == 0 || n % 4 != 0)
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             std::string(operation) + ": a word of " + std::to_string(n) + " sides is not a 4g-gon's");
    std::vector<int> forward(size_t(n / 2), 0), backward(size_t(n / 2), 0);
    for (int s = 0; s < n; ++s) {
        const SchemaSide& side = word[size_t(s)];
        if (side.loop < 0 || side.loop >= n / 2 || (side.sign != 1 && side.sign != -1))
            fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(operation) + ": side " + std::to_string(s) + " names loop " +
                                                  std::to_string(side.loop) + " with sign " +
                                                  std::to_string(side.sign));
        ++(side.sign > 0 ? forward : backward)[size_t(side.loop)];
    }
    for (int loop = 0; loop < n / 2; ++loop)
        if (forward[size_t(loop)] != 1 || backward[size_t(loop)] != 1)
            fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(operation) + ": loop " + std::to_string(loop) + " occurs " +
                                                  std::to_string(forward[size_t(loop)]) + " times forward and " +
                                                  std::to_string(backward[size_t(loop)]) + " times backward");
}

// The other side of the loop of side s.
int partner_side(const SchemaWord& word, int s) {
    for (int t = 0; t < int(word.size()); ++t)
        if (t != s && word[size_t(t)].loop == word[size_t(s)].loop) return t;
    return -1;
}

// Sides p .. p + 3 read x y x^-1 y^-1 for two distinct loops x, y (any orientation).
bool handle_at(const SchemaWord& word, int p) {
    const SchemaSide &a = side_at(word, p), &b = side_at(word, p + 1), &c = side_at(word, p + 2),
                     &d = side_at(word, p + 3);
    return a.loop != b.loop && a.loop == c.loop && b.loop == d.loop && a.sign == -c.sign && b.sign == -d.sign;
}

// The rule of the lemma above from side x_side: the diagonal from the corner before x to the
// corner after x^-1, pasted along the linked loop whose inner side comes last.
CutAndPasteStep linked_pair_step(const SchemaWord& word, int x_side) {
    const int n = int(word.size());
    const int inverse = wrapped(partner_side(word, x_side) - x_side, n);  // x^-1, relative to x
    for (int inner = inverse - 1; inner > 0; --inner) {
        const int other = wrapped(partner_side(word, wrapped(x_side + inner, n)) - x_side, n);
        if (other > inverse) {
            CutAndPasteStep step;
            step.from_corner = x_side;
            step.to_corner = wrapped(x_side + inverse + 1, n);
            step.replaced_loop = side_at(word, x_side + inner).loop;
            return step;
        }
    }
    fail(SMAP_ERROR_INVALID_ARGUMENT, "normalization_steps: loop " + std::to_string(side_at(word, x_side).loop) +
                                          " is linked with no other loop (the corners are not one point)");
}

// A diagonal joining the two ends of one side, pasted along that side's loop, gives the same
// word back: no progress.
bool parallel_to_its_loop(const SchemaWord& word, const CutAndPasteStep& step) {
    const int n = int(word.size());
    const int span = wrapped(step.to_corner - step.from_corner, n);
    return (span == 1 && side_at(word, step.from_corner).loop == step.replaced_loop) ||
           (span == n - 1 && side_at(word, step.to_corner).loop == step.replaced_loop);
}

// With nothing finished yet: the first side whose step is a real one. One exists: if x = side 0
// gives x A y B x^-1 y^-1 (the diagonal parallel to y^-1), starting from y gives a real step
// unless A is empty, and then B is closed under pairing and non-empty (g >= 2), and starting
// from its first side the part after the pasted loop contains x^-1 y^-1 x y.
CutAndPasteStep first_side_with_a_real_step(const SchemaWord& word) {
    for (int x = 0; x < int(word.size()); ++x) {
        CutAndPasteStep step = linked_pair_step(word, x);
        if (!parallel_to_its_loop(word, step)) return step;
    }
    fail(SMAP_ERROR_INTERNAL, "normalization_steps: every linked pair's diagonal is parallel to a side");
}

// The finished handles: a contiguous run of handle blocks, recorded by loop.
struct FinishedHandles {
    std::vector<char> loop_done;
    int done_count = 0;

    // Where the run starts in `word` and how many sides it has; throws if it is not contiguous.
    std::pair<int, int> run(const SchemaWord& word) const {
        const int n = int(word.size());
        for (int s = 0; s < n; ++s)
            if (loop_done[size_t(side_at(word, s).loop)] && !loop_done[size_t(side_at(word, s - 1).loop)]) {
                for (int k = 0; k < 2 * done_count; ++k)
                    if (!loop_done[size_t(side_at(word, s + k).loop)])
                        fail(SMAP_ERROR_INTERNAL, "normalization_steps: the finished handles were split apart");
                return {s, 2 * done_count};
            }
        return {0, n};
    }

    void add(const SchemaWord& word, int p) {
        for (int k = 0; k < 2; ++k) loop_done[size_t(side_at(word, p + k).loop)] = 1;
        done_count += 2;
    }

    bool fresh_handle_at(const SchemaWord& word, int p) const {
        if (!handle_at(word, p)) return false;
        return !loop_done[size_t(side_at(word, p).loop)] && !loop_done[size_t(side_at(word, p + 1).loop)];
    }

    // Takes in every handle next to the run (anywhere, when the run is empty); true if any.
    bool absorb(const SchemaWord& word) {
        const int n = int(word.size());
        bool grew = false;
        for (bool again = true; again && done_count < n / 2;) {
            again = false;
            if (done_count == 0) {
                for (int p = 0; p < n && !again; ++p)
                    if (fresh_handle_at(word, p)) {
                        add(word, p);
                        again = true;
                    }
            } else {
                const auto [start, length] = run(word);
                for (int p : {start + length, start - 4})
                    if (!again && fresh_handle_at(word, p)) {
                        add(word, p);
                        again = true;
                    }
            }
            grew = grew || again;
        }
        return grew;
    }
};

std::string corner_name(int s) { return "corner " + std::to_string(s); }

// --- geometry ------------------------------------------------------------------------------------

constexpr int kMaxRoomRounds = 32;       // split batches for one diagonal (each opens one route)
constexpr int kMaxAnchorCandidates = 8;  // faces tried per anchoring round
constexpr int kMaxAnchorRounds = 8;      // re-tracings of the loop holding corner 0 before giving up
constexpr double kRepelHops = 3.0, kRepelStrength = 2.0;

// The cut disk with what tracing diagonals needs.
struct DiskView {
    const DiskCut& cut;
    Connectivity connectivity;
    std::vector<char> on_boundary;  // per disk vertex: on the polygon or on a hole
    std::vector<double> lengths;    // per disk edge: what the diagonals minimize (see below)

    // Diagonals are shortest paths for edge lengths scaled up within kRepelHops of the boundary:
    // a plain shortest diagonal hugs the loops it runs along, and every later diagonal through
    // that corridor would need an edge split at each step of it.
    explicit DiskView(const DiskCut& c) : cut(c), connectivity(c.disk) {
        on_boundary.resize(size_t(connectivity.vertex_count()));
        std::vector<int> boundary_vertices;
        for (int v = 0; v < connectivity.vertex_count(); ++v) {
            on_boundary[size_t(v)] = connectivity.is_boundary_vertex(v) ? 1 : 0;
            if (on_boundary[size_t(v)]) boundary_vertices.push_back(v);
        }
        lengths = repelling_metric(cut.disk, connectivity, boundary_vertices, kRepelHops, 1.0, kRepelStrength);
    }
    int corner_vertex(int s) const { return cut.boundary[size_t(cut.corners[size_t(s)])]; }
    int side_count() const { return int(cut.corners.size()); }

    std::unordered_set<uint64_t> boundary_edge_keys() const {
        std::unordered_set<uint64_t> keys;
        for (int e = 0; e < connectivity.edge_count(); ++e)
            if (connectivity.is_boundary_edge(e)) {
                const int h = connectivity.edge_halfedge(e);
                keys.insert(edge_key(connectivity.from(h), connectivity.to(h)));
            }
        return keys;
    }

    // Shortest path from `from` to `to` through interior vertices not in `avoid` (empty if none).
    std::vector<int> path(int from, int to, const std::vector<double>& weights,
                          const std::vector<int>& avoid = {}) const {
        DijkstraOptions options;
        options.blocked = on_boundary;
        for (int v : avoid) options.blocked[size_t(v)] = 1;
        options.targets = {to};
        options.stop_at_first_target = true;
        const ShortestPathTree tree = dijkstra(connectivity, weights, {from}, options);
        return tree.reached(to) ? tree.path_to(to) : std::vector<int>{};
    }

    // Per polygon half-edge (disk half-edge ids are the surface mesh's): its side, in order.
    std::vector<std::pair<int, int>> polygon_halfedges() const {
        std::vector<std::pair<int, int>> halfedges;  // (half-edge, side)
        const int nb = int(cut.boundary.size());
        for (int s = 0; s < side_count(); ++s) {
            const int end = s + 1 < side_count() ? cut.corners[size_t(s + 1)] : nb;
            for (int i = cut.corners[size_t(s)]; i < end; ++i)
                halfedges.push_back(
                    {find_halfedge(connectivity, cut.boundary[size_t(i)], cut.boundary[size_t((i + 1) % nb)]), s});
        }
        return halfedges;
    }
};

// Splits surface edges (loop edges are never among them: they are the disk's boundary edges),
// keeping vertex and face order and composing face_origin.
void split_surface_edges(SystemOfLoops& system, const std::vector<std::pair<int, int>>& edges) {
    RefinableMesh refined(system.mesh);
    refined.split_edges(edges);
    Mesh mesh = refined.to_mesh();
    std::vector<int> origin(size_t(mesh.face_count()));
    for (int f = 0; f < mesh.face_count(); ++f) origin[size_t(f)] = system.face_origin[size_t(refined.face_origin(f))];
    system.split_count += refined.vertex_count() - system.mesh.vertex_count();
    system.mesh = std::move(mesh);
    system.face_origin = std::move(origin);
}

// The dangerous edges on the shortest route from one corner to another through splits (see
// edges_to_open), as surface vertex pairs.
std::vector<std::pair<int, int>> edges_making_room(const DiskView& view, int from_corner, int to_corner) {
    const RefinableMesh disk(view.cut.disk);
    const std::unordered_set<uint64_t> boundary_edges = view.boundary_edge_keys();
    bool found = false;
    const std::vector<std::pair<int, int>> disk_edges =
        edges_to_open(disk, view.on_boundary, view.corner_vertex(from_corner), {view.corner_vertex(to_corner)}, {},
                      boundary_edges, found);
    std::vector<std::pair<int, int>> surface_edges;
    for (const auto& ab : disk_edges)
        surface_edges.push_back(
            {view.cut.disk_to_surface[size_t(ab.first)], view.cut.disk_to_surface[size_t(ab.second)]});
    return surface_edges;
}

void set_loop(SystemOfLoops& system, int loop, const DiskCut& cut, const std::vector<int>& disk_path) {
    std::vector<int> path;
    for (int v : disk_path) path.push_back(cut.disk_to_surface[size_t(v)]);
    system.lengths[size_t(loop)] = path_length(system.mesh, path);
    system.loops[size_t(loop)] = std::move(path);
}

// The corner of `actual` that is corner c of `expected` (the cut may read the planned word
// rotated: its corner 0 follows the lowest boundary half-edge, which steps and splits move).
int actual_corner(const SchemaWord& expected, const SchemaWord& actual, int c, const std::string& what) {
    const int r = word_rotation(expected, actual);
    if (r < 0) fail(SMAP_ERROR_INTERNAL, what + ": the cut does not read the word the plan predicts");
    return wrapped(c - r, int(expected.size()));
}

void require_pasted_word(const SchemaWord& before, int from, int to, int replaced, const DiskCut& after,
                         const std::string& what) {
    if (word_rotation(cut_and_paste(before, from, to, replaced), schema_word(after)) < 0)
        fail(SMAP_ERROR_INTERNAL, what + ": the new cut does not read the cut-and-paste word");
}

// Edge weights that make a path avoid the edges of faces numbered below `face` (each such edge
// costs more than any path without them).
std::vector<double> avoiding_faces_below(const DiskView& view, int face) {
    std::vector<double> weights = view.lengths;
    if (face <= 0) return weights;
    const double beyond = 1.0 + 2.0 * std::accumulate(weights.begin(), weights.end(), 0.0);
    for (int e = 0; e < view.connectivity.edge_count(); ++e) {
        const int h = view.connectivity.edge_halfedge(e), o = view.connectivity.opposite(h);
        if (Connectivity::face_of(h) < face || (o >= 0 && Connectivity::face_of(o) < face))
            weights[size_t(e)] += beyond;
    }
    return weights;
}

// One step on the geometry: loop `replaced` becomes the shortest diagonal from corner `from` to
// corner `to` of the planned word `expected` (keeping off the faces below `avoid_below` where it
// can); edges are split where the disk leaves no room. Returns the new cut.
DiskCut apply_step(SystemOfLoops& system, DiskCut cut, const SchemaWord& expected, int from, int to, int replaced,
                   const std::string& what, int avoid_below = 0) {
    for (int round = 0;; ++round) {
        const SchemaWord actual = schema_word(cut);
        const int a = actual_corner(expected, actual, from, what), b = actual_corner(expected, actual, to, what);
        const DiskView view(cut);
        const std::vector<int> path =
            view.path(view.corner_vertex(a), view.corner_vertex(b), avoiding_faces_below(view, avoid_below));
        if (!path.empty()) {
            set_loop(system, replaced, cut, path);
            break;
        }
        const std::vector<std::pair<int, int>> edges =
            round < kMaxRoomRounds ? edges_making_room(view, a, b) : std::vector<std::pair<int, int>>{};
        if (edges.empty())
            fail(SMAP_ERROR_INTERNAL, what + ": no room for the diagonal from " + corner_name(from) + " to " +
                                          corner_name(to) + " after " + std::to_string(round) + " rounds of splits");
        split_surface_edges(system, edges);
        cut = cut_to_disk(system);
    }
    DiskCut next = cut_to_disk(system);
    require_pasted_word(expected, from, to, replaced, next, what);
    return next;
}

// A diagonal from `from` to `to` that runs along the interior half-edge u -> v (two legs that do
// not meet), or empty.
std::vector<int> diagonal_through(const DiskView& view, int from, int to, int u, int v,
                                  const std::vector<double>& weights) {
    for (int order = 0; order < 2; ++order) {
        std::vector<int> first, second;
        if (order == 0) {
            first = view.path(from, u, weights, {v});
            if (first.empty()) continue;
            second = view.path(v, to, weights, first);
        } else {
            second = view.path(v, to, weights, {u});
            if (second.empty()) continue;
            first = view.path(from, u, weights, second);
        }
        if (first.empty() || second.empty()) continue;
        first.insert(first.end(), second.begin(), second.end());
        return first;
    }
    return {};
}

// A face to anchor corner 0 on: the b loop of the handle at `side` re-traced through the interior
// half-edge `halfedge` against its direction (so that its face lies on the loop's right).
struct AnchorCandidate {
    double length = 0.0;
    int side = -1;  // the b side (block position 1) from corner side to corner side + 1
    int halfedge = -1;
};

std::vector<AnchorCandidate> anchor_candidates(const DiskView& view, const SchemaWord& word, int offset) {
    const int n = int(word.size());
    const int loop_count = n / 2;
    std::vector<int> lowest(size_t(loop_count), std::numeric_limits<int>::max());
    for (const auto& [h, s] : view.polygon_halfedges())
        lowest[size_t(word[size_t(s)].loop)] = std::min(lowest[size_t(word[size_t(s)].loop)], h);
    std::vector<AnchorCandidate> candidates;
    const Connectivity& c = view.connectivity;
    for (int p = offset; p < n + offset; p += 4) {
        const int side = wrapped(p + 1, n), loop = word[size_t(side)].loop;
        int below = std::numeric_limits<int>::max();  // the other loops' lowest half-edge
        for (int other = 0; other < loop_count; ++other)
            if (other != loop) below = std::min(below, lowest[size_t(other)]);
        DijkstraOptions options;
        options.blocked = view.on_boundary;
        const ShortestPathTree from_start = dijkstra(c, view.lengths, {view.corner_vertex(side)}, options);
        const ShortestPathTree from_end =
            dijkstra(c, view.lengths, {view.corner_vertex(wrapped(side + 1, n))}, options);
        for (int h = 0; h < std::min(below, c.halfedge_count()); ++h) {
            // The loop runs u -> v, against h: the face of h on its right, the other face on its
            // left, which must not come lower.
            if (c.is_boundary_halfedge(h) || c.opposite(h) < h) continue;
            const int u = c.to(h), v = c.from(h);
            if (view.on_boundary[size_t(u)] || view.on_boundary[size_t(v)] || !from_start.reached(u) ||
                !from_end.reached(v))
                continue;
            const double length =
                from_start.distance[size_t(u)] + view.lengths[size_t(c.edge_of(h))] + from_end.distance[size_t(v)];
            candidates.push_back({length, side, h});
        }
    }
    std::sort(candidates.begin(), candidates.end(), [](const AnchorCandidate& a, const AnchorCandidate& b) {
        return std::tie(a.length, a.halfedge, a.side) < std::tie(b.length, b.halfedge, b.side);
    });
    return candidates;
}

// Re-traces the loop holding the polygon's lowest half-edge as a diagonal parallel to it that
// keeps off the faces up to that half-edge's, so that the lowest loop half-edge moves up (when
// no face below the loops is free to anchor on).
DiskCut lift_lowest_loop(SystemOfLoops& system, DiskCut cut) {
    const SchemaWord word = schema_word(cut);
    int lowest = std::numeric_limits<int>::max(), lowest_side = -1;
    for (const auto& [h, s] : DiskView(cut).polygon_halfedges())
        if (h < lowest) {
            lowest = h;
            lowest_side = s;
        }
    const int loop = word[size_t(lowest_side)].loop;
    return apply_step(
        system, std::move(cut), word, lowest_side, wrapped(lowest_side + 1, int(word.size())), loop,
        "canonical_system_of_loops: re-tracing loop " + std::to_string(loop) + " off the lowest-numbered faces",
        Connectivity::face_of(lowest) + 1);
}

// Gives the corners at the ends of the handles' b sides a way into the disk where the loops
// leaving them run side by side (no vertex path between them): the dangerous edges on the
// shortest route, through splits, from each such corner to a vertex with no boundary neighbour
// (see edges_to_open) are split, so that the anchoring diagonals can reach the faces they
// are traced through. Returns the number of edges split.
int open_b_side_corners(SystemOfLoops& system, const DiskCut& cut, int offset) {
    const DiskView view(cut);
    const Connectivity& c = view.connectivity;
    std::vector<int> deep;
    for (int v = 0; v < c.vertex_count(); ++v) {
        bool near = view.on_boundary[size_t(v)] != 0;
        c.for_each_neighbor(v, [&](int u) { near = near || view.on_boundary[size_t(u)]; });
        if (!near) deep.push_back(v);
    }
    if (deep.empty()) return 0;
    const RefinableMesh disk(cut.disk);
    const std::unordered_set<uint64_t> boundary_edges = view.boundary_edge_keys();
    const int n = view.side_count();
    std::vector<std::pair<int, int>> edges;
    for (int p = offset; p < n + offset; p += 4)
        for (int corner : {wrapped(p + 1, n), wrapped(p + 2, n)}) {
            bool found = false;
            for (const auto& ab :
                 edges_to_open(disk, view.on_boundary, view.corner_vertex(corner), deep, {}, boundary_edges, found))
                edges.push_back({cut.disk_to_surface[size_t(ab.first)], cut.disk_to_surface[size_t(ab.second)]});
        }
    if (!edges.empty()) split_surface_edges(system, edges);
    return int(edges.size());
}

// Makes cut_to_disk's corner 0 a handle boundary (see the top of the file). `cut` reads a
// cyclically canonical word.
DiskCut anchor_corner_zero(SystemOfLoops& system, DiskCut cut) {
    for (int round = 0; round < kMaxAnchorRounds; ++round) {
        SchemaWord word = schema_word(cut);
        int offset = canonical_block_offset(word);
        if (offset < 0) fail(SMAP_ERROR_INTERNAL, "canonical_system_of_loops: the word stopped being canonical");
        if (offset == 0) return cut;
        // Splits renumber faces, and so may move corner 0 themselves: read the cut again.
        if (open_b_side_corners(system, cut, offset) > 0) {
            cut = cut_to_disk(system);
            word = schema_word(cut);
            offset = canonical_block_offset(word);
            if (offset == 0) return cut;
        }
        const DiskView view(cut);
        const std::vector<AnchorCandidate> candidates = anchor_candidates(view, word, offset);
        const int n = view.side_count();
        for (size_t k = 0; k < candidates.size() && k < size_t(kMaxAnchorCandidates); ++k) {
            const AnchorCandidate& candidate = candidates[k];
            const Connectivity& c = view.connectivity;
            const std::vector<int> path = diagonal_through(
                view, view.corner_vertex(candidate.side), view.corner_vertex(wrapped(candidate.side + 1, n)),
                c.to(candidate.halfedge), c.from(candidate.halfedge),
                avoiding_faces_below(view, Connectivity::face_of(candidate.halfedge)));
            if (path.empty()) continue;
            SystemOfLoops trial = system;
            const int loop = word[size_t(candidate.side)].loop;
            set_loop(trial, loop, cut, path);
            DiskCut next = cut_to_disk(trial);
            require_pasted_word(word, candidate.side, wrapped(candidate.side + 1, n), loop, next,
                                "canonical_system_of_loops: anchoring corner 0 on loop " + std::to_string(loop));
            if (canonical_block_offset(schema_word(next)) == 0) {
                system = std::move(trial);
                return next;
            }
        }
        cut = lift_lowest_loop(system, std::move(cut));
    }
    fail(SMAP_ERROR_INTERNAL, "canonical_system_of_loops: corner 0 of the cut is not a handle boundary after " +
                                  std::to_string(kMaxAnchorRounds) + " anchoring rounds");
}

// The loops renamed and oriented so that the word read from corner 0 is a_1 b_1 a_1^-1 b_1^-1 ...
void relabel_canonically(SystemOfLoops& system, const SchemaWord& word) {
    const int n = int(word.size());
    std::vector<std::vector<int>> loops;
    std::vector<double> lengths;
    for (int s = 0; s < n; s += 4) {
        if (!handle_at(word, s))
            fail(SMAP_ERROR_INTERNAL, "canonical_system_of_loops: sides " + std::to_string(s) + " to " +
                                          std::to_string(s + 3) + " are not a handle");
        for (int k = 0; k < 2; ++k) {
            const SchemaSide& side = word[size_t(s + k)];
            std::vector<int> loop = system.loops[size_t(side.loop)];
            if (side.sign < 0) std::reverse(loop.begin(), loop.end());
            loops.push_back(std::move(loop));
            lengths.push_back(system.lengths[size_t(side.loop)]);
        }
    }
    system.loops = std::move(loops);
    system.lengths = std::move(lengths);
}

void require_canonical_cut(const DiskCut& cut) {
    const int n = int(cut.corners.size());
    for (int s = 0; s < n; ++s) {
        const int handle = s / 4, k = s % 4;
        const int loop = 2 * handle + k % 2, sign = k < 2 ? 1 : -1, partner = k < 2 ? s + 2 : s - 2;
        if (cut.side_loop[size_t(s)] != loop || cut.side_sign[size_t(s)] != sign ||
            cut.side_partner[size_t(s)] != partner)
            fail(SMAP_ERROR_INTERNAL, "canonical_system_of_loops: side " + std::to_string(s) +
                                          " of the final cut is not the canonical word's");
    }
}

}  // namespace

SchemaWord schema_word(const DiskCut& cut) {
    SchemaWord word(cut.side_loop.size());
    for (size_t s = 0; s < word.size(); ++s) word[s] = {cut.side_loop[s], cut.side_sign[s]};
    return word;
}

int schema_vertex_count(const SchemaWord& word) {
    require_schema_word(word, "schema_vertex_count");
    const int n = int(word.size());
    // Side s runs from corner s to corner s + 1; its loop's tail is the first for sign +1.
    auto tail = [&](int s) { return word[size_t(s)].sign > 0 ? s : (s + 1) % n; };
    auto head = [&](int s) { return word[size_t(s)].sign > 0 ? (s + 1) % n : s; };
    DisjointSets corners(n);
    int classes = n;
    for (int s = 0; s < n; ++s) {
        const int t = partner_side(word, s);
        if (t < s) continue;
        classes -= corners.unite(tail(s), tail(t)) ? 1 : 0;
        classes -= corners.unite(head(s), head(t)) ? 1 : 0;
    }
    return classes;
}

SchemaWord cut_and_paste(const SchemaWord& word, int from_corner, int to_corner, int replaced_loop) {
    require_schema_word(word, "cut_and_paste");
    const int n = int(word.size());
    if (from_corner < 0 || from_corner >= n || to_corner < 0 || to_corner >= n || from_corner == to_corner)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "cut_and_paste: no diagonal from " + corner_name(from_corner) + " to " +
                                              corner_name(to_corner) + " of a " + std::to_string(n) + "-gon");
    // The two pieces: sides from_corner .. to_corner - 1 closed by z^-1, the rest closed by z.
    constexpr int kDiagonal = -1;
    const int span = wrapped(to_corner - from_corner, n);
    SchemaWord first, second;
    for (int k = 0; k < n; ++k) (k < span ? first : second).push_back(side_at(word, from_corner + k));
    first.push_back({kDiagonal, -1});
    second.push_back({kDiagonal, +1});
    auto only_side_of_replaced = [&](const SchemaWord& piece) {
        int found = -1, count = 0;
        for (int k = 0; k < int(piece.size()); ++k)
            if (piece[size_t(k)].loop == replaced_loop) {
                found = k;
                ++count;
            }
        return count == 1 ? found : -1;
    };
    const int in_first = only_side_of_replaced(first), in_second = only_side_of_replaced(second);
    if (in_first < 0 || in_second < 0)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "cut_and_paste: the diagonal from " + corner_name(from_corner) + " to " +
                                              corner_name(to_corner) + " does not separate the sides of loop " +
                                              std::to_string(replaced_loop));
    // Gluing: the side of replaced_loop in the second piece is the first piece's boundary
    // from after its own side around to before it.
    SchemaWord result(second.begin(), second.begin() + in_second);
    for (int k = 1; k < int(first.size()); ++k) result.push_back(first[size_t((in_first + k) % int(first.size()))]);
    result.insert(result.end(), second.begin() + in_second + 1, second.end());
    for (SchemaSide& side : result)
        if (side.loop == kDiagonal) side.loop = replaced_loop;
    return result;
}

int word_rotation(const SchemaWord& a, const SchemaWord& b) {
    const int n = int(a.size());
    if (n == 0 || int(b.size()) != n) return -1;
    for (int r = 0; r < n; ++r) {
        bool same = true;
        for (int s = 0; s < n && same; ++s) same = b[size_t(s)] == a[size_t((s + r) % n)];
        if (same) return r;
    }
    return -1;
}

int canonical_block_offset(const SchemaWord& word) {
    const int n = int(word.size());
    if (n == 0 || n % 4 != 0) return -1;
    for (int k = 0; k < 4; ++k) {
        bool all = true;
        for (int p = k; p < n + k && all; p += 4) all = handle_at(word, p);
        if (all) return k;
    }
    return -1;
}

std::vector<CutAndPasteStep> normalization_steps(const SchemaWord& word) {
    require_schema_word(word, "normalization_steps");
    if (schema_vertex_count(word) != 1)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "normalization_steps: the corners of the word glue to " +
                                              std::to_string(schema_vertex_count(word)) +
                                              " points, not one (not a system of loops)");
    const int n = int(word.size()), genus = n / 4;
    std::vector<CutAndPasteStep> steps;
    FinishedHandles finished{std::vector<char>(size_t(n / 2), 0)};
    SchemaWord current = word;
    auto take = [&](CutAndPasteStep step) {
        if (parallel_to_its_loop(current, step))
            fail(SMAP_ERROR_INTERNAL, "normalization_steps: a planned diagonal is parallel to the loop it replaces");
        step.word = cut_and_paste(current, step.from_corner, step.to_corner, step.replaced_loop);
        current = step.word;
        steps.push_back(step);
        return step.replaced_loop;
    };
    finished.absorb(current);
    for (int handle = 0; handle < genus && finished.done_count < n / 2; ++handle) {
        CutAndPasteStep first;
        if (finished.done_count == 0) {
            first = first_side_with_a_real_step(current);
        } else {
            const auto [start, length] = finished.run(current);
            first = linked_pair_step(current, wrapped(start + length, n));
        }
        const int z = take(first);
        if (finished.absorb(current)) continue;
        int z_side = 0;
        while (current[size_t(z_side)] != SchemaSide{z, +1}) ++z_side;
        take(linked_pair_step(current, z_side));
        if (!finished.absorb(current))
            fail(SMAP_ERROR_INTERNAL, "normalization_steps: two steps did not finish handle " + std::to_string(handle));
    }
    if (finished.done_count < n / 2 || canonical_block_offset(current) < 0)
        fail(SMAP_ERROR_INTERNAL,
             "normalization_steps: the word is not canonical after " + std::to_string(steps.size()) + " steps");
    return steps;
}

SystemOfLoops replace_loop_by_diagonal(const SystemOfLoops& system, int from_corner, int to_corner, int replaced_loop,
                                       const Progress& progress) {
    SystemOfLoops result = system;
    if (result.face_origin.size() != result.mesh.faces.size()) {
        result.face_origin.resize(result.mesh.faces.size());
        std::iota(result.face_origin.begin(), result.face_origin.end(), 0);
    }
    result.lengths.resize(result.loops.size());
    DiskCut cut = cut_to_disk(result);
    const SchemaWord word = schema_word(cut);
    // Validates the corners and the loop before any geometry.
    cut_and_paste(word, from_corner, to_corner, replaced_loop);
    progress.report(0.1);
    apply_step(result, std::move(cut), word, from_corner, to_corner, replaced_loop,
               "replace_loop_by_diagonal: loop " + std::to_string(replaced_loop));
    progress.report(1.0);
    return result;
}

SystemOfLoops canonical_system_of_loops(const SystemOfLoops& system, const Progress& progress) {
    const int loop_count = int(system.loops.size());
    if (loop_count == 0 || loop_count % 2 != 0 || loop_count != 2 * system.genus)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "canonical_system_of_loops: " + std::to_string(loop_count) +
                                              " loops for genus " + std::to_string(system.genus) +
                                              " (a canonical system needs genus >= 1 and 2g loops)");
    const std::string problem = check_system_of_loops(system);
    if (!problem.empty())
        fail(SMAP_ERROR_INVALID_ARGUMENT, "canonical_system_of_loops: not a system of loops: " + problem);

    SystemOfLoops result = system;
    if (result.face_origin.size() != result.mesh.faces.size()) {
        result.face_origin.resize(result.mesh.faces.size());
        std::iota(result.face_origin.begin(), result.face_origin.end(), 0);
    }
    result.lengths.assign(size_t(loop_count), 0.0);
    for (int i = 0; i < loop_count; ++i) result.lengths[size_t(i)] = path_length(result.mesh, result.loops[size_t(i)]);

    DiskCut cut = cut_to_disk(result);
    SchemaWord planned = schema_word(cut);
    const std::vector<CutAndPasteStep> steps = normalization_steps(planned);
    // Steps, the anchoring, the relabelling: fractions of the work by count.
    const double total = double(steps.size()) + 2.0;
    for (size_t k = 0; k < steps.size(); ++k) {
        progress.report(double(k) / total);
        const CutAndPasteStep& step = steps[k];
        cut = apply_step(result, std::move(cut), planned, step.from_corner, step.to_corner, step.replaced_loop,
                         "canonical_system_of_loops: step " + std::to_string(k + 1) + " of " +
                             std::to_string(steps.size()) + " (loop " + std::to_string(step.replaced_loop) + ")");
        planned = step.word;
    }
    progress.report(double(steps.size()) / total);
    cut = anchor_corner_zero(result, std::move(cut));
    progress.report((double(steps.size()) + 1.0) / total);
    relabel_canonically(result, schema_word(cut));
    const std::string final_problem = check_system_of_loops(result);
    if (!final_problem.empty())
        fail(SMAP_ERROR_INTERNAL, "canonical_system_of_loops: the result is not a system of loops: " + final_problem);
    require_canonical_cut(cut_to_disk(result));
    progress.report(1.0);
    return result;
}

}  // namespace smap::topology
