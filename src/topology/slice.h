// smap topology: slicing a surface along a vertex path or cycle, with the maps back.
//
// A thin layer over smap::cut_along_path (mesh/editing.h) that also returns where each path
// vertex went: the faces left of the path keep the original vertices, the faces right of it
// get copies, appended. For a closed interior cycle the two sides are the two new boundary
// loops (glue_boundary_loops(left, right) undoes the slice); for an open path between two
// boundary points both ends are split too; an open path with an interior end leaves that end
// whole (right[i] == left[i] there).
#pragma once

#include "mesh/mesh.h"

#include <vector>

namespace smap::topology {

struct Slice {
    Mesh mesh;
    std::vector<int> vertex_to_original;  // per sliced vertex
    std::vector<int> left;                // path vertices on the left side, in path order (original indices)
    std::vector<int> right;               // their copies on the right side, in path order
};

// Throws what cut_along_path throws (a path that is not a chain of edges, a repeated vertex).
Slice slice_along_path(const Mesh& mesh, const std::vector<int>& path, bool closed);

}  // namespace smap::topology
