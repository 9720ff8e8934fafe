// smap topology: cutting a closed surface along a system of loops into one topological 4g-gon
// (dissertation 5.3.2).
//
// The loops meet only at the base point, so cutting splits the base point into 4g copies (the
// corners of the polygon) and every other loop vertex into two. Faces are not touched: disk
// face f is SystemOfLoops::mesh face f with the same corner order, so per-face data carries
// over unchanged. The boundary is read with the interior on its left (counter-clockwise seen
// from the outside); each loop appears as two sides traversed in opposite directions, and for
// the greedy system the sides need not be in canonical order a1 b1 a1^-1 b1^-1: side_partner
// states the gluing whatever the order is.
//
// A surface with holes (b boundary loops) gives a disk with the same b holes: the polygon is the
// boundary loop through the base copies, and `boundary` lists that loop only.
//
// Throws SMAP_ERROR_INVALID_ARGUMENT when the loops are not a system of loops
// (check_system_of_loops fails) and SMAP_ERROR_WRONG_TOPOLOGY if the cut is not one disk (the
// loops are not independent in homology).
#pragma once

#include "core/progress.h"
#include "mesh/mesh.h"
#include "topology/system_of_loops.h"

#include <vector>

namespace smap::topology {

struct DiskCut {
    Mesh disk;                         // topological disk (with the surface's holes, if any); disk face f is SystemOfLoops::mesh face f (same order, same corner order)
    std::vector<int> disk_to_surface;  // disk vertex -> vertex of SystemOfLoops::mesh
    std::vector<int> boundary;         // disk boundary vertices in order, interior on the left, boundary[0] a base-point copy
    std::vector<int> corners;          // the 4g indices into `boundary` that are copies of the base point, increasing
    // Side s runs from boundary[corners[s]] to boundary[corners[s+1]] (cyclically). It is glued to side side_partner[s],
    // traversed in the opposite direction. side_loop[s] is the loop index; side_sign[s] = +1 if the side runs along the
    // loop's vertex order, -1 against.
    std::vector<int> side_partner, side_loop, side_sign;
};

DiskCut cut_to_disk(const SystemOfLoops& loops, const Progress& progress = {});

}  // namespace smap::topology
