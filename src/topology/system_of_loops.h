// smap topology: the greedy optimal system of loops (dissertation 5.3.1; Erickson and
// Whittlesey 2005) with the refinement that makes the loops meet only at the base point.
//
// On a closed orientable genus-g surface: a shortest-path tree T from the base vertex x; for
// every edge e not in T its loop sigma(e) (tree path to one end, e, tree path back); a maximum
// spanning tree T* of the dual of S \ T weighted by |sigma(e)|; the 2g edges neither in T nor
// crossed by T* give the loops. On a mesh the tree paths of different loops share segments
// (always near x, where all loops run together), and a loop's two tree paths share a tail. The
// refinement (see system_of_loops.cpp for the argument) keeps every loop in its greedy homotopy
// class and re-traces it as two chords of a disk from x, pairwise disjoint, splitting an edge
// only where two traced curves would otherwise leave no room between them (the adaptive
// bypassing of figures 27 and 28, also when x has low valence). The returned loops are simple
// and pairwise disjoint except at x, and cutting along them gives one topological 4g-gon
// (cut_to_disk.h). Splits only add vertices: the input's vertices come first, in order, and
// the faces are the input's (a split face keeps its index for one piece) with the other pieces
// appended.
//
// Surfaces with holes: the 2g loops are a system of loops of the surface with its holes capped
// (the greedy construction runs on cones over the boundary loops, made too long for any tree
// path or greedy edge), traced inside the surface and off its boundary; cutting along them
// leaves one 4g-gon with the b holes inside. The base vertex must be interior.
//
// A sphere or a disk (genus 0, with or without holes) has no loops: the result is the input
// mesh, base_vertex chosen as usual and no loops. Non-manifold or non-orientable input gets the
// validation error of Connectivity.
#pragma once

#include "core/progress.h"
#include "mesh/connectivity.h"
#include "mesh/mesh.h"

#include <string>
#include <vector>

namespace smap::topology {

struct LoopOptions {
    // The base point x (an interior vertex). -1 picks the interior vertex of highest valence
    // (lowest index among ties), since
    // all 2g loops pass through it and a low valence forces more splits.
    int base_vertex = -1;
    // Run the refinement of 5.3.1 (on by default). Without it the loops are the raw greedy
    // loops, which may share vertices and edges, and cut_to_disk refuses them.
    bool separate_loops = true;
};

struct SystemOfLoops {
    Mesh mesh;      // the surface the loops live on: the input's vertices first, in order,
                    // vertices created by edge splits appended; faces: the input's in order, the
                    // halves created by splits appended
    int base_vertex = -1;
    std::vector<std::vector<int>> loops;  // 2g closed vertex paths on `mesh`, front() == back() == base_vertex,
                                          // pairwise meeting only at base_vertex
    std::vector<double> lengths;          // Euclidean lengths on `mesh`
    int genus = 0;
    int split_count = 0;  // vertices added by the refinement
    std::vector<int> face_origin;  // per face of `mesh`: the input face it lies in
};

SystemOfLoops system_of_loops(const Mesh& surface, const LoopOptions& options = {}, const Progress& progress = {});

// Steps 1-5 without the refinement, on a closed connected surface given by its connectivity and
// an edge metric: the 2g raw greedy loops at `base` (closed vertex paths from and to base that
// may share tree segments with each other and with themselves), shortest first. Cheap enough to
// call from many base points (one Dijkstra, one sort of the edges).
std::vector<std::vector<int>> greedy_loops(const Connectivity& connectivity, const std::vector<double>& edge_weights,
                                           int base);

// Checks the invariants above (closed, consecutive vertices joined by edges, simple, pairwise
// disjoint except at the base) and returns a message naming the first violation, empty if none.
std::string check_system_of_loops(const SystemOfLoops& system);

}  // namespace smap::topology
