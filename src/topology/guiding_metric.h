// smap topology: edge metrics that steer shortest paths (dissertation 4.4.6 and 4.4.8).
//
// Both metrics start from the hop distance d(v) (edges, not length) of every vertex to a set
// of curve vertices and scale each edge's Euclidean length by the mean of a per-vertex weight
// at its ends, m(e_ij) = (w(v_i) + w(v_j)) / 2 * |e_ij|:
//  - guiding (attracts paths to user sketches): w = (d / D)^alpha for d <= D, 1 beyond, so edges
//    on the guide cost nothing and the pull fades out at hop distance D;
//  - repelling (keeps paths off boundaries and given curves, so pants do not get skinny):
//    w = 1 + strength * (1 - d / D)^alpha for d < D, 1 beyond.
// Vertices not connected to the curves get weight 1. Throws SMAP_ERROR_INVALID_ARGUMENT for
// D < 1, alpha <= 0, a negative strength, or a curve vertex out of range.
#pragma once

#include "mesh/connectivity.h"
#include "mesh/mesh.h"

#include <vector>

namespace smap::topology {

// Hop distance (number of edges) from every vertex to the nearest of `sources`; -1 if unreachable.
std::vector<int> hop_distance(const Connectivity& connectivity, const std::vector<int>& sources);

std::vector<double> guiding_metric(const Mesh& mesh, const Connectivity& connectivity,
                                   const std::vector<int>& guide_vertices, double threshold_hops, double alpha);

std::vector<double> repelling_metric(const Mesh& mesh, const Connectivity& connectivity,
                                     const std::vector<int>& curve_vertices, double threshold_hops, double alpha,
                                     double strength = 4.0);

}  // namespace smap::topology
