// smap pants: the handle patches of a genus >= 1 surface (dissertation 4.4.1 and 4.4.3).
//
// A handle is given by a pair of loops (a_i, b_i) crossing once: the topology module's handle
// and tunnel loops (topology/handle_tunnel_loops.h), which pair as h_i . t_j = delta_ij but
// may cross each other anywhere. For the slicing of 4.4.1 the pairs must be disjoint, so each
// pair is re-traced away from the pairs before it (and from the markers' caps) within its own
// integer homology class (topology/homologous_cycles.h): disjoint representatives exist
// because handles and tunnels of different pairs have intersection number 0. Where the shortest
// walk of the tunnel's class crosses the handle loop more than once, b_i is the shortest path
// across the sliced a_i between the two copies of one of its vertices, kept only if it meets
// no other pair's classes (so the later pairs still fit beside it).
//
// The waist w_i (4.4.1): slicing a piece of the surface along every pair still in it leaves a
// genus-0 surface on which a_i b_i a_i^-1 b_i^-1 is the boundary loop c_i; w_i is the shortest
// cycle homotopic to c_i there (topology/homotopic_cycles.h), which cuts the genus-1 handle
// patch off. The handle cycle (4.4.3): slicing the handle patch along a_i leaves a pair of
// pants (w_i and the two sides of a_i); the shortest cycle homotopic to either side, which
// never touches a_i, cuts the patch into a pair of pants whose two legs are that one cycle.
//
// Errors (smap::Error): SMAP_ERROR_BAD_GEOMETRY where no disjoint representative can be traced
// (handles too close for the mesh's resolution) or a slice does not give the topology it must.
#pragma once

#include "core/progress.h"
#include "mesh/connectivity.h"
#include "mesh/mesh.h"
#include "topology/handle_tunnel_loops.h"

#include <vector>

namespace smap::pants {

struct HandlePair {
    std::vector<int> a, b;  // closed vertex cycles, first vertex not repeated, meeting only at `crossing`
    int crossing = -1;      // the one vertex a and b share; b crosses a there
    double a_length = 0.0, b_length = 0.0;
    bool b_in_tunnel_class = true;  // false where b is the path across the sliced a (other class)
};

// Where near ties between cycles are settled. With a reference curve (the pants map gives the
// target the source's cycles, aligned in space), edges are up to `strength` cheaper at it, the
// discount fading out at `radius` from its nearest point: a cycle that is the shortest without
// it and lies on it stays the shortest (a surface mapped onto itself gets its own cycles back),
// and of near ties the one along it wins. Without one, a handle cycle is drawn away from its
// patch's boundary (edges up to 10% cheaper at the far end) and a waist is the plain shortest.
struct TieBreak {
    std::vector<Vec3> curve;  // points along the reference curve; empty: none
    double radius = 1.0;
    double strength = 0.3;
};

// `metric` (one weight per edge of c) made up to the tie-break's strength cheaper along its curve:
// by the mean of each edge's ends' distances to the curve's nearest point, the discount fading
// out at the radius. Unchanged where the tie-break has no curve.
std::vector<double> pulled_metric(std::vector<double> metric, const Mesh& mesh, const Connectivity& c,
                                  const TieBreak& tie);

// Disjoint handle pairs of a closed genus >= 1 surface, in the order of its handle and tunnel
// loops (4.4.7: `loops` if given, else computed), or pair order[i] of them as handle i where
// `order` is not empty, avoiding the `forbidden` vertices (per vertex, nonzero: the caps) and
// the pairs before it. Edges joining two pairs are the caller's to split (4.4.8).
// SMAP_ERROR_INVALID_ARGUMENT for an order that is not a permutation of the pairs.
// `handle_ties` (per handle, or empty) settles where along its ring a handle loop lies: with a
// curve, that handle loop is traced again in its class under the pulled metric.
std::vector<HandlePair> disjoint_handle_pairs(const Mesh& surface, const std::vector<char>& forbidden,
                                              const topology::HandleTunnelLoops* loops = nullptr,
                                              const std::vector<int>& order = {},
                                              const std::vector<TieBreak>& handle_ties = {},
                                              const Progress& progress = {});

// The waist of remaining[0] on `piece`, a connected surface holding every pair of `remaining`
// (their indices are the piece's): a closed vertex cycle of the piece, first not repeated.
std::vector<int> trace_waist(const Mesh& piece, const std::vector<HandlePair>& remaining, const TieBreak& tie = {});

// The handle cycle of a genus-1 handle patch with one boundary, homotopic to its loop `a` (a
// closed cycle of the patch, first not repeated): a closed vertex cycle of the patch that
// touches neither `a` nor the boundary.
std::vector<int> trace_handle_cycle(const Mesh& patch, const std::vector<int>& a, const TieBreak& tie = {});

}  // namespace smap::pants
