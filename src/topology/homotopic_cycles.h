// smap topology: shortest cycles homotopic to boundary loops (dissertation 4.4.1 and 4.4.2),
// and shortest paths between boundaries.
//
// On a connected genus-0 surface with at least two boundary loops, the shortest cycle
// homotopic to boundary loop c is found by the cylinder construction of 4.4.1: the other
// boundaries are joined by shortest paths into one big boundary c' (sliced open, the surface
// is a cylinder between c and c'); a shortest path gamma from c to c' is sliced too, giving a
// disk in which every interior point p_i of gamma has two copies P_i and P~_i; the cycle is the
// shortest of the shortest paths P_i -> P~_i. Those paths can be taken pairwise non-crossing
// (they join the two sides of a slit in order), so they are found by divide and conquer: the
// path of the middle pair splits the disk, each half holds the pairs on its side. Every level
// of the recursion runs Dijkstra on regions that share only the dividing paths, so the whole
// costs O(n log n log k) for k points on gamma instead of the O(k n log n) of one full
// Dijkstra per point. Cycles never touch a boundary (section 4.4.8): the vertices of every
// boundary loop are blocked.
//
// The product of two boundary loops (4.4.2): join them by a shortest path that avoids the other
// boundaries, slice it (the two loops become one), and take the shortest cycle homotopic to the
// merged loop.
//
// Surfaces of other topology give SMAP_ERROR_WRONG_TOPOLOGY; a surface where the paths cannot be
// traced (boundaries joined by edges with no vertex between: split_dangerous_edges first)
// SMAP_ERROR_BAD_GEOMETRY naming the boundary.
#pragma once

#include "core/progress.h"
#include "mesh/connectivity.h"
#include "mesh/mesh.h"

#include <vector>

namespace smap::topology {

struct HomotopicCycle {
    std::vector<int> cycle;  // closed vertex path on the input mesh, front() == back()
    double length = 0.0;     // in the metric used (Euclidean unless given)
    int slice_points = 0;    // k, the interior points of gamma
    int dijkstra_runs = 0;   // regions searched by the divide and conquer (k of them)
    long settled_vertices = 0;  // vertices settled over all runs (the work, against k * n)
};

// `boundary` indexes Connectivity(mesh).boundary_vertex_loops(). `edge_metric`, if not empty,
// gives a weight per edge of Connectivity(mesh) (e.g. guiding_metric).
HomotopicCycle shortest_cycle_homotopic_to_boundary(const Mesh& mesh, int boundary,
                                                    const std::vector<double>& edge_metric = {},
                                                    const Progress& progress = {});

HomotopicCycle shortest_cycle_homotopic_to_boundary_product(const Mesh& mesh, int boundary_a, int boundary_b,
                                                            const std::vector<double>& edge_metric = {},
                                                            const Progress& progress = {});

// Shortest vertex path from boundary loop a to boundary loop b whose interior avoids every
// boundary vertex and the `blocked` ones (empty if there is none).
std::vector<int> shortest_path_between_boundaries(const Mesh& mesh, const Connectivity& connectivity, int boundary_a,
                                                  int boundary_b, const std::vector<char>& blocked = {},
                                                  const std::vector<double>& edge_metric = {});

// Shortest vertex path from vertex `from` to any vertex of the closed or open vertex path `curve`.
std::vector<int> shortest_path_to_curve(const Mesh& mesh, const Connectivity& connectivity, int from,
                                        const std::vector<int>& curve, const std::vector<char>& blocked = {},
                                        const std::vector<double>& edge_metric = {});

}  // namespace smap::topology
