// smap surfacemap: the overlay cells of two layouts of one plane region whose boundaries run the
// same loops by arc length: the partner patches of the map by feature curves (curve_patch_map.h)
// and the partner hexagons of the pants map (pants_map.h), where the map is linear on each cell.
//
// Inside the layouts every decision is an exact orientation sign (mesh/predicates.h, on the
// layout lifted to z = 1) with a point on a line counted on one fixed side, as on the sphere. On
// the loops it is combinatorial: both layouts run a loop by arc length, so a source corner on a
// loop is in the target triangles whose side along it spans its fraction (or, at the same
// fraction as a target corner, whose angle there overlaps its own), and a target corner on a loop
// is the point of the source's side along it at its fraction, which the map carries onto that
// corner exactly. The sides along the loops bound both layouts alike and cut nothing. Keys and
// barycentric coordinates are fold_refinement.h's (overlay_cells.h).
#pragma once

#include "surfacemap/overlay_cells.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace smap::surfacemap {

// Arc-length fractions this close are one point of a loop.
constexpr double kSameLoopFraction = 1e-12;

// One layout triangle: its corners (vertex indices, positions), per corner its loop (-1 off
// the loops) and fraction there, per side (corner k to k + 1) its loop (-1 unless it runs along
// a loop, in the loop's direction, the patch on its left) and the fractions at its ends (a side
// that ends where a closed loop starts ends at the loop's full fraction).
struct LayoutTriangle {
    std::array<int, 3> vertex{};
    std::array<Eigen::Vector2d, 3> corner;
    std::array<int, 3> loop{}, edge_loop{};
    std::array<double, 3> u{}, edge_from{}, edge_to{};
};

// The cell of source triangle a in target triangle b (a convex polygon, counter-clockwise,
// barycentric in a; empty or under three points where they do not overlap); false for a point
// that falls outside a (the layouts' loops disagreeing beyond rounding).
bool layout_cell(const LayoutTriangle& a, const LayoutTriangle& b, std::vector<OverlayPoint>& cell);

}  // namespace smap::surfacemap
