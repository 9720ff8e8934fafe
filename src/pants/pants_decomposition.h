// smap pants: a surface cut into pairs of pants (dissertation 4.3, 4.4.1 to 4.4.3).
//
// Low topology (4.3): the Euler characteristic chi = 2 - 2G - B must be negative; feature
// points (markers) are punched, each as the closed one-ring of its vertex (a small disk, its
// cap), whose link becomes a boundary: 3 markers for a closed sphere, 2 for a disk, 1 for an
// annulus or a closed torus. Markers are also how a caller pins points exactly (4.4.5): a
// marker's cap corresponds to its partner's on the other surface.
//
// Handles (4.4.1, 4.4.3; pants/handle_patches.h): on a closed genus-G surface, each handle's
// pair of loops (disjoint from the other pairs and the caps) is cut around by its waist, the
// shortest cycle homotopic to a_i b_i a_i^-1 b_i^-1 on what the earlier waists left, and the
// handle patch is cut into a pair of pants by the shortest cycle homotopic to a_i in it. The
// waists then join the base patch's queue (after the surface's boundaries and the punches).
// Where the whole surface has only two boundaries or handles (G + B + K = 2: a closed genus-2
// surface, a torus with one marker) there is no base patch: the genus-2 surface has one waist
// shared by its two handle patches, and the torus's patch is bounded by the punch.
//
// Base patch (4.4.2): the boundaries (the surface's, in the order of
// Connectivity::boundary_vertex_loops, then the punches in marker order) form a queue; the first
// two, w_i and w_j, are taken off it and the shortest cycle homotopic to w_i w_j on what is
// left of the surface (topology/homotopic_cycles.h) cuts off one pants bounded by w_i, w_j and
// the new cycle, which joins the end of the queue. When three boundaries are left, what is left
// is the last pants. The caller may give the queue's order (4.4.7, figure 24: the order chooses
// the homotopy type of the decomposition); the same markers and order on two surfaces give the
// same indexed structure on both: pants k bounded by the same numbered cycles, adjacent to the
// same neighbours.
//
// Robustness (4.4.8): cycles never touch a boundary or each other (the homotopic-cycle search
// blocks boundary vertices), and where two of them are joined by an edge no path could pass
// between, that edge is split at its midpoint first (topology/refinement.h), so the result
// lives on a refinement of the input whose first vertices are the input's.
//
// Genus >= 1 with boundaries: the handle and tunnel loops need a closed surface, so the
// decomposition is traced on the surface with each boundary closed by a cone
// (mesh/editing.h's cone_boundaries), each apex punched as a marker whose cap is its cone; the
// cones are then taken off, their punch cycles become the boundary cycles, and the result is as
// for any other surface (the cones' faces and apexes appear nowhere in it). `loops`, when given
// for such a surface, are the loops of that coned closure.
//
// Limits: the metric is Euclidean edge length but where a guide steers a cycle (no push-away
// metric). Surgery points (4.4.4) are the pants map's (surfacemap/pants_map.h): they are markers
// here.
//
// Errors (smap::Error): SMAP_ERROR_WRONG_TOPOLOGY for a surface that is not one connected
// component, or whose chi stays >= 0 after the punches (saying how many markers more it needs); SMAP_ERROR_INDEX_OUT_OF_RANGE for a marker outside the vertices;
// SMAP_ERROR_INVALID_ARGUMENT for a marker repeated, on the boundary, with a one-ring touching
// the boundary or another marker's (naming both), and for an order that is not a permutation of
// the boundaries, and for a guide that names a boundary, a punch or no cycle, has no points, or a
// strength outside (0, 1) or a negative radius (naming the guide); SMAP_ERROR_BAD_GEOMETRY where
// no cycle can be traced.
#pragma once

#include "core/progress.h"
#include "mesh/mesh.h"
#include "pants/handle_patches.h"

#include <nlohmann/json.hpp>

#include <array>
#include <memory>
#include <vector>

namespace smap::pants {

struct DecompositionOptions {
    std::vector<int> markers;  // vertices to punch, in the order they are numbered
    // The queue of boundaries: boundary b of the surface is b, marker k is B + k, the waist of
    // handle i is B + K + i. Empty: that order (0, 1, ...). An order of the B + K boundaries and
    // markers alone is followed by the waists in handle order.
    std::vector<int> order;
    // Genus >= 1: handle i is pair handle_order[i] of the handle and tunnel loops (4.4.7: the
    // order chooses which handle corresponds to which); empty: their order. `loops`, if set, are
    // the surface's handle and tunnel loops, computed already.
    std::vector<int> handle_order;
    std::shared_ptr<const topology::HandleTunnelLoops> loops;
    // Genus >= 1, per handle (empty: none): points that near ties between its waist's, its
    // handle cycle's or its handle loop's candidates are settled towards (pants/handle_patches.h's TieBreak). The
    // pants map gives the target the source's cycles so, aligned in space.
    std::vector<TieBreak> waist_ties, handle_cycle_ties, handle_loop_ties;
    // Guiding curves (4.4.6), soft constraints: per guide the cycle it steers, by its index in the
    // result (boundaries, punches, waists, cuts, handle cycles: counts the topology fixes, so
    // known beforehand), and points along the sketch (vertex positions, or any points in space).
    // That cycle is traced with its edges up to `strength` cheaper near the sketch, the discount
    // fading out at `radius` (0: four mean edge lengths): it follows the sketch where that costs
    // little, and stays the shortest of its homotopy class under that metric. A guide overrides
    // the tie-breaks above for its cycle.
    struct Guide {
        int cycle = -1;
        std::vector<Vec3> points;
        double radius = 0.0;
        double strength = 0.8;
    };
    std::vector<Guide> guides;
};

// A waist bounds a handle patch (4.4.1); a handle cycle cuts a handle patch into a pair of pants
// whose two legs it is (4.4.3).
enum class CycleKind { Boundary = 0, Punch = 1, Cut = 2, Waist = 3, Handle = 4 };

struct Cycle {
    CycleKind kind = CycleKind::Cut;
    int origin = 0;             // the boundary loop's index, the marker's number, the cut's, or the handle's
    std::vector<int> vertices;  // closed vertex cycle on the decomposition's mesh, first not repeated
    double length = 0.0;        // Euclidean
    // Pants on the left and on the right of the cycle as listed (the side of the half-edges that
    // run along it). A boundary has the surface on its left and -1 on its right; a punch has
    // its marker's cap on its right, as -1 - marker; a cut has the pants it cut off on its left;
    // a waist its handle's pants; a handle cycle has its handle's pants on both sides.
    int left = -1, right = -1;
};

struct Pants {
    // Its three boundary cycles, in the order they were joined; a handle's pants lists its waist
    // (or the one boundary of its patch) and then its handle cycle twice, once per leg.
    std::array<int, 3> cycles{};
    int face_count = 0;
    double area = 0.0;
};

struct PantsDecomposition {
    Mesh mesh;  // the input refined by dangerous-edge splits: its first vertices are the input's
    int input_vertex_count = 0;
    int genus = 0;
    int boundary_count = 0;  // B, the surface's own boundary loops
    std::vector<int> markers;
    std::vector<int> order;  // the queue order used (cycle indices)
    // Boundaries, then punches, then waists (handle order), then cuts in the order they were
    // made, then handle cycles (handle order).
    std::vector<Cycle> cycles;
    // 2G + B + K - 2 of them: the base patch's (pants k cut off by cut k, then the last), then
    // one per handle.
    std::vector<Pants> pants;
    // Per handle (genus >= 1): the disjoint pair of loops (a_i, b_i) its patch was cut around, on
    // `mesh`, and the cycle that bounds its patch (its waist, or the surface's one other
    // boundary where there is no base patch).
    std::vector<HandlePair> handles;
    std::vector<int> handle_boundary;
    // Per face of `mesh`: its pants, or -1 - k inside marker k's cap.
    std::vector<int> face_pants;
    int dangerous_splits = 0;  // edges joining two cycles, split so that a cycle can pass between
    int room_splits = 0;       // edges split around cycles where a search found no room (4.4.8)
    double seconds = 0.0;
    // Where the time went: the disjoint handle pairs (the handle and tunnel loops and their
    // re-tracing), the waists, the base patch's cuts, and the handle cycles.
    double handle_pair_seconds = 0.0, waist_seconds = 0.0, base_patch_seconds = 0.0, handle_cycle_seconds = 0.0;
};

PantsDecomposition decompose_into_pants(const Mesh& mesh, const DecompositionOptions& options = {},
                                        const Progress& progress = {});

// The report: counts, every cycle (kind, origin, length, vertex count, its vertices as "path",
// sides), every pants (its cycles, face count, area), and "adjacency", the pants graph: per cut
// cycle the two pants it joins. With face_labels also "face_pants", per face of the
// decomposition's mesh its pants (-1 - k on marker k's cap), which files for tools want and map
// reports need not repeat.
nlohmann::json decomposition_json(const PantsDecomposition& decomposition, bool face_labels = false);

const char* cycle_kind_name(CycleKind kind);

}  // namespace smap::pants
