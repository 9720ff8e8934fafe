// smap surfacemap: the cells of the overlay of two meshes under a map, as the fold refinement
// (fold_refinement.h) cuts faces into them.
//
// A map that is linear (or projective) on each source face's part of each target face's
// preimage is, on those cells, free of folds once the face is cut into them. A construction
// that knows its cells offers them through its link (MapLink::overlay_cells, surface_map.h).
#pragma once

#include "mesh/mesh.h"

#include <array>
#include <functional>
#include <vector>

namespace smap::surfacemap {

// A vertex of the overlay, named by what it is, so that every cell that has it finds the same
// one: {0, v}: vertex v of the source (an input vertex when v is below the input's vertex count;
// else one of the refinement the map's chain starts with: the genus-0 sphere map's, or, for the
// inverse of a hyperbolic map, the target's uniformization refinement); {1, w}: target
// vertex w; {2, a, b, c, d}: where the source edge (a, b) crosses the target edge (c, d), both
// smaller index first. Other first entries are the caller's.
using OverlayKey = std::array<int, 5>;

struct OverlayPoint {
    OverlayKey key;
    Vec3 bary;  // in the source face the cell lies in
};

// The overlay cells of source face f (each a convex polygon, counter-clockwise, of points named by
// their keys, so that neighbouring faces' cells share their vertices); false when they do not
// tile the face, which is then left whole.
using OverlayCells = std::function<bool(int face, std::vector<std::vector<OverlayPoint>>& cells)>;

// Puts a convex cell's points in counter-clockwise order, by angle about their mean in the face's
// (b1, b2) barycentric plane, which keeps the face's orientation.
void order_counter_clockwise(std::vector<OverlayPoint>& cell);

// A cell's area in the face's (b1, b2) barycentric plane, where the whole face has 1/2: the
// cells of a face tile it when theirs add up to that.
double cell_area(const std::vector<OverlayPoint>& cell);

}  // namespace smap::surfacemap
