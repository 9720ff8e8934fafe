// smap surfacemap: the piecewise map between two surfaces through consistent pants
// decompositions (dissertation 4.5), of any genus.
//
// Both surfaces are decomposed with corresponding markers (the landmark pairs: marker i of the
// source is landmark i's source vertex, of the target its target vertex) and the same queue
// order (pants/pants_decomposition.h), so pants k, cycle i and marker i correspond. Then:
//  - Seams (4.5): every pants is sliced into two topological hexagons by three shortest seams
//    between its boundaries, disjoint and off the cycles. The seams' ends on a cycle are shared
//    by the pants on both sides: pants are visited from pants 0 across the cuts (the pants graph
//    of a genus-0 surface is a tree), and a pants whose cycle was reached from a neighbour starts
//    its seams there at that neighbour's ends (the seam towards its lower-numbered other cycle at
//    the end of the neighbour's seam towards its own lower-numbered other cycle). The two ends
//    split each cycle into two arcs.
//  - Hexagons: each hexagon goes onto the regular hexagon, its six sides (three arcs of cycles,
//    three seams) by arc length, the interior by the fixed-boundary harmonic map
//    (conformal/harmonic_map.h; mean-value weights where cotangent ones fold, a bijection onto
//    the convex hexagon). Hexagon 0 of a pants is the one whose boundary, after the arc on the
//    pants's first cycle, follows the seam to its second; the same rule on both surfaces makes
//    the hexagons correspond. A point of a hexagon is carried across by its layout position,
//    located in the partner hexagon's layout (location/periodic_locator.h).
//  - Cycles: a point on a cycle goes to the point of the partner arc at the same fraction of arc
//    length, exactly, so the map is continuous across every cycle and seam.
//  - Caps: a marker's one-ring goes onto its partner's radially: the marker onto the marker
//    exactly, a point of the fan triangle (m, u, w) with weights (b_m, b_u, b_w) onto the partner
//    fan's point at the same b_m along the spoke through the image of its boundary point.
//  - Handles (genus >= 1): each decomposition is sliced along its handle cycles, so that a
//    handle's pants has three distinct boundaries (its waist and the cycle's two sides); the
//    seam between the two sides joins one point's two copies, and the seams from the waist to
//    them end at another point's two copies, so both sides are split at the same two points and
//    a point on the cycle gets one image from either side. Which loop across the cycle (b plus
//    which multiple of the cycle) is chosen by the handle's tunnel-class loop b: the one that b
//    does not cross algebraically, the same on both surfaces. The handles are paired by the
//    caller's pairing or by position (homotopy_class.h), and the target is decomposed after the
//    source with its near ties settled the source's way: its handle loops, waists and handle
//    cycles pulled towards the source's, aligned in space (pants/handle_patches.h's TieBreak),
//    its free seam ends nearest to the source's, and each handle cycle run as its partner under
//    the pairing's sign. The map is then carried between the unsliced meshes, whose faces the
//    slices keep.
// The map is between the two decompositions' meshes: the inputs refined where cycles needed room
// (their first vertices are the inputs'), so that every cycle is an edge cycle on both. Where a
// straight image triangle folds (a source triangle over a crease of the piecewise-linear map, as
// in thin pants), the source is then cut into its overlay cells (fold_refinement.h), its
// vertices still first.
//
// Errors (smap::Error): the decomposition's (too few markers, markers too close) naming the
// surface; SMAP_ERROR_WRONG_TOPOLOGY for surfaces with different
// genus or numbers of boundaries; SMAP_ERROR_BAD_GEOMETRY naming the pants where no seam can be traced.
#pragma once

#include "core/progress.h"
#include "mesh/mesh.h"
#include "pants/pants_decomposition.h"
#include "surfacemap/surface_map.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <utility>
#include <vector>

namespace smap::surfacemap {

// The relaxation's default number of steps: on the generated pairs the mean D' no longer falls
// after about 8 (bench_pants).
constexpr int kPantsRelaxationIterations = 10;

struct PantsMapOptions {
    std::vector<std::pair<int, int>> markers;  // (source vertex, target vertex), punched on both
    std::vector<int> order;                    // the decompositions' queue order (empty: by index)
    // Genus >= 1: per source handle its target handle, signed and 1-based (homotopy_class.h's
    // pairing; the sign is the handle's orientation, which the map takes from the seams); empty:
    // the positional pairing of the two shapes aligned in space.
    std::vector<int> pairing;
    // Surgery points (4.4.4): pairs of source vertices, each standing for a target handle the
    // source lacks (a genus-0 source onto a target of genus = the number of pairs). Both points of
    // a pair are punched and joined first, and their pants goes onto the handle's pants: the map's
    // source is then the source without the points' one-rings, whose two holes go onto the two
    // sides of the handle cycle (bijective away from it). Which handle: `pairing` (1-based, one per
    // pair) or by position.
    std::vector<std::pair<int, int>> surgery;
    // Guiding curves (4.4.6) of each surface's decomposition (pants_decomposition.h's Guide: a
    // cycle of that decomposition by its index, and a sketch), soft constraints on where the
    // corresponding cycles run.
    std::vector<pants::DecompositionOptions::Guide> source_guides, target_guides;
    // Rounds of refine_where_folded (fold_refinement.h) on the source where straight 3D image
    // triangles fold: a hexagon face is cut into its cells with the partner hexagon's layout
    // triangles (cap faces are not cut); 0 keeps the map as laid out.
    int fold_refinement_rounds = 6;
    // 4.5's relaxation: each source hexagon's layout moved, its boundary fixed, to lower the
    // composed map's conformal distortion onto its partner (conformal/distortion_relaxation.h),
    // at most this many steps, until a step lowers the energy by less than
    // `relaxation_tolerance` of itself; 0 keeps the composition of the two hexagons' harmonic
    // maps. The report's "relaxation" gives D' before and after.
    int relaxation_iterations = kPantsRelaxationIterations;
    double relaxation_tolerance = 1e-4;
};

struct PantsMap {
    SurfaceMap map;
    pants::PantsDecomposition source, target;
    // Per pants its three seams on each surface (vertex paths on the decomposition meshes, from the
    // pants's cycles[0] to cycles[1], cycles[1] to cycles[2], cycles[2] to cycles[0]).
    std::vector<std::array<std::vector<int>, 3>> source_seams, target_seams;
    int cotangent_hexagons = 0, mean_value_hexagons = 0;  // weights the hexagon layouts used
    std::string pairing;         // genus >= 1: the handle pairing used ("2,-1", homotopy_class.h)
    std::string pairing_origin;  // "caller" or "positional"
    // {"decompositions", "hexagons", "seams", "fold_refinement", "relaxation", "pairing"}
    nlohmann::ordered_json report;
    // Every cycle of each surface as a closed vertex cycle on the map's source and target (the
    // decomposition meshes, whose vertices the fold refinement keeps first), cycle i of the
    // source corresponding to cycle i of the target. With surgery the source's are renumbered as
    // the target's, a pair's two holes in place of its handle cycle's two sides.
    std::vector<std::vector<int>> source_cycles, target_cycles;
    // Per face of the map's source and of its target, the pants it lies in, in the target's
    // numbering on both (corresponding pants share an index), or -1 - k in marker k's cap.
    std::vector<int> source_face_pants, target_face_pants;
};

PantsMap map_by_pants(const Mesh& source, const Mesh& target, const PantsMapOptions& options,
                      const Progress& progress = {});

}  // namespace smap::surfacemap
