// smap topology: a homology basis by the tree-cotree decomposition (Eppstein 2003).
//
// A shortest-path tree T from the root vertex, a spanning tree C of the dual graph over the
// edges not in T (with one extra dual node standing for the outside, joined to every face with
// a boundary edge, so the holes are not counted as handles), and the edges in neither: there
// are 2g + b - 1 of them for a connected surface of genus g with b boundary loops (2g when
// closed). Each gives the cycle tree path root -> u, edge (u, v), tree path v -> root; the
// first 2g are independent in the homology of the closed-up surface and the last b - 1 are
// homologous to boundary loops (they are the cycles whose intersection with every other one
// vanishes). The cycles are closed walks (front() == back() == root) and in general not simple:
// the two tree paths share a prefix. A sphere or a disk gives no cycles.
#pragma once

#include "core/progress.h"
#include "mesh/mesh.h"

#include <vector>

namespace smap::topology {

struct HomologyOptions {
    int root_vertex = -1;  // -1: the first corner of face 0
};

struct HomologyBasis {
    int root_vertex = -1;
    int genus = 0;
    int boundary_count = 0;
    // 2g + b - 1 cycles; with several boundary loops, handle generators come first when the
    // intersection form separates them (the boundary generators meet nothing algebraically).
    std::vector<std::vector<int>> cycles;
    std::vector<double> lengths;           // Euclidean
    int handle_cycle_count = 0;            // 2g
};

// Throws the validation error for non-manifold or non-orientable input and
// SMAP_ERROR_WRONG_TOPOLOGY for more than one component.
HomologyBasis homology_basis(const Mesh& surface, const HomologyOptions& options = {}, const Progress& progress = {});

}  // namespace smap::topology
