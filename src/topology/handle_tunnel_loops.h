// smap topology: handle and tunnel loops of a closed surface in R^3 (dissertation 4.2.2, 4.4.7).
//
// A handle loop bounds a disk inside the solid the surface encloses, a tunnel loop one outside.
// Route (Alexander duality): a reference basis gamma_1..gamma_2g of H1 (raw greedy loops); copies
// pushed inward (gamma^-) and outward (gamma^+) along the vertex normals; the linking matrix
// L_ij = lk(gamma_i^-, gamma_j^+), computed exactly for polygons (Gauss integral as a sum of
// signed solid angles, rounded and checked to be within 0.1 of an integer). A class
// z = sum c_i gamma_i is trivial inside iff it links nothing outside, c^T L = 0 (handles), and
// trivial outside iff L c = 0 (tunnels); each kernel has rank g. Short representatives: the
// greedy loops through a spread of base points, then through points along the best loops found
// (the shortest loop of a class crosses the shortest loops of the others), each with its tree
// tail removed so it is simple; a candidate's class comes from its intersection numbers with
// the reference basis. The g shortest independent candidates of each kernel are kept; handles
// and tunnels are paired by their intersection numbers (h_i . t_i = +1 where the pairing is a
// signed permutation) and the pairs ordered as in 4.4.7: project onto the xy-plane and sort by
// the angle of each pair's centre about the centroid of the centres. Callers may reorder.
//
// Needs a closed, connected, embedded surface of genus >= 1 (a sphere gives no loops, not an
// error); the sign of the enclosed volume decides which side is inside. Boundaries give
// SMAP_ERROR_WRONG_TOPOLOGY; linking numbers that are not near integers (a self-intersecting
// or far too coarse surface) SMAP_ERROR_BAD_GEOMETRY.
#pragma once

#include "core/progress.h"
#include "mesh/mesh.h"

#include <vector>

namespace smap::topology {

struct HandleTunnelOptions {
    int seed_count = 12;       // base points spread by farthest-point sampling
    int refine_seeds = 6;      // base points taken along each best loop in the second round
    double push_fraction = 0.1;  // push-off distance as a fraction of the mean edge length
};

struct HandleTunnelLoops {
    int genus = 0;
    std::vector<std::vector<int>> handles;  // g closed vertex paths (front() == back()) on the input mesh
    std::vector<std::vector<int>> tunnels;  // g, tunnels[i] paired with handles[i]
    std::vector<double> handle_lengths, tunnel_lengths;
    bool paired = false;   // handles[i] . tunnels[j] = delta_ij was achieved
    std::vector<std::vector<int>> linking_matrix;  // L of the reference basis (2g x 2g)
};

HandleTunnelLoops handle_tunnel_loops(const Mesh& surface, const HandleTunnelOptions& options = {},
                                      const Progress& progress = {});

// Linking number of two disjoint closed polygons (vertex positions, front() == back() not
// required: the last point joins the first). Returned as a double; integral up to rounding.
double linking_number(const std::vector<Vec3>& a, const std::vector<Vec3>& b);

// Reorders the pairs of `loops` by `order` (a permutation of 0..g-1): the way a caller
// overrides the default sequence of 4.4.7.
void reorder_pairs(HandleTunnelLoops& loops, const std::vector<int>& order);

}  // namespace smap::topology
