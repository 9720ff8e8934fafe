// smap surfacemap: connectivity refinement of a map's image (dissertation 5.6.5).
//
// A map f: S1 -> S2 gives an approximation of S2 with the connectivity of S1: each source vertex
// at its image (the mapped mesh S2', what a morph ends on). Where S1 is coarse against the detail
// of S2 (sharp features, high curvature), S2' cuts corners. The refinement splits source edges
// whose image chord strays from the target: an edge's deviation is the distance between the
// image of its midpoint, f(m) (the new vertex "placed through the chart": evaluated by the map,
// not interpolated), and the chord's midpoint (f(a) + f(b)) / 2, over the target's bounding-box
// diagonal. Every round splits each edge whose deviation exceeds the tolerance (faces with one,
// two or three split edges cut into two, three or four), in the order of the dissertation's error
// E_length + E_norm (image edge length over the mean image edge, plus (1 - N(a) . N(b)) / 2 of
// the target's normals at the images) where the growth cap stops a round early. It stops when no
// edge strays, after max_rounds, or when the vertex count would pass (1 + max_growth) times the
// source's; `reached` says whether the tolerance was met.
//
// New vertices lie on S1 (each refined edge lies in one source face, so its midpoint does too);
// their source points are kept, so the refined mesh carries the map exactly where it was split.
#pragma once

#include "mesh/mesh.h"
#include "mesh/surface_point.h"
#include "surfacemap/surface_map.h"

#include <vector>

namespace smap::surfacemap {

struct ConnectivityRefinementOptions {
    double tolerance = 1e-3;  // largest edge deviation, over the target's bounding-box diagonal
    int max_rounds = 10;
    double max_growth = 1.0;  // vertices added, as a fraction of the source's
};

struct RefinedImage {
    Mesh mesh;                                // the refined connectivity at the images (S2'); source vertices first
    std::vector<SurfacePoint> source_points;  // per vertex of `mesh`: where it lies on the source
    std::vector<SurfacePoint> target_points;  // and its image on the target
    int added_vertices = 0;
    int rounds = 0;
    double initial_deviation = 0.0, final_deviation = 0.0;  // largest edge deviation before and after
    bool reached = false;
};

// Throws SMAP_ERROR_INVALID_ARGUMENT for a tolerance that is not positive, max_rounds < 0 or
// max_growth < 0.
RefinedImage refine_connectivity(const SurfaceMap& map, const ConnectivityRefinementOptions& options = {});

}  // namespace smap::surfacemap
