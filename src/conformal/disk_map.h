// smap conformal: conformal map of a disk-topology mesh onto the unit disk (dissertation
// section 3.2.2), normalized as section 3.2.5 (a marker vertex to the origin, a direction at it
// to the positive x axis).
//
// Two methods:
//  - DoubleCover (the dissertation's route): glue the mesh to a mirrored copy along the
//    boundary, map that closed genus-0 surface to the sphere by the heat flow (sphere_map.h),
//    where the mirror symmetry puts the boundary on a great circle and each copy on a
//    hemisphere, then project the first hemisphere stereographically onto the disk. The flow
//    starts from the fixed-boundary harmonic map lifted to the two hemispheres, because the
//    Gauss map of a double cover is degenerate (the two copies' normals cancel on the boundary).
//  - Fast: the Riemann map f with f(p) = 0 for the marker p sends each boundary arc to an arc
//    of the circle whose length is 2 pi times the arc's harmonic measure seen from p, which is
//    the flux of the Green's function g (L g = delta_p, g = 0 on the boundary) through it. So:
//    one factorization of the Dirichlet Laplacian, one solve for g, the boundary placed on the
//    circle by its cumulative flux, and two solves that extend cos and sin of that angle
//    harmonically (Re f and Im f are harmonic). The singular g is used only through its
//    boundary flux, where it is smooth, so unlike a map built from log|f| = -2 pi g itself the
//    result has no distortion that persists near p under refinement. In bench_conformal and
//    the tests it is both faster and more conformal than the double cover (whose piecewise
//    linear map on the sphere is distorted by the final stereographic projection).
#pragma once

#include "conformal/certificate.h"
#include "conformal/moebius.h"
#include "core/progress.h"
#include "mesh/connectivity.h"
#include "mesh/mesh.h"

#include <string>
#include <vector>

namespace smap::conformal {

enum class DiskMethod { Fast, DoubleCover };

// The methods' names, one table for every front end: "fast", "double-cover". disk_method_named
// takes "" for the default (Fast) and names the known ones when it refuses another.
const char* disk_method_name(DiskMethod method);
DiskMethod disk_method_named(const std::string& name, const std::string& what = "disk method");

struct DiskMapOptions {
    DiskMethod method = DiskMethod::Fast;
    // Marker to the origin (-1: the interior vertex farthest from the boundary) and direction
    // (see DiskNormalization).
    int marker = -1;
    int direction_vertex = -1;
    Vec3 tangent = Vec3::Zero();
    // Heat flow of the double cover.
    double tolerance = 1e-6;
    int max_iterations = 1000;
};

struct DiskMapResult {
    // Per vertex of the input, or of `refinement->mesh` (input vertices first) when the map could
    // only be drawn bijectively on the common subdivision (conformal/certificate.h).
    std::vector<Vec2> uv;
    std::shared_ptr<const CommonSubdivision> refinement;
    Certificate certificate;
    std::string method;     // "fast" or "double-cover"
    int marker = -1;        // the vertex at the origin
    int iterations = 0;     // heat-flow steps (double cover)
    // Heat-flow residual (double cover), or the largest relative residual of the fast route's
    // sparse solves (|A x - b| / |b|); converged: it met the method's tolerance.
    double residual = 0.0;
    bool converged = true;
    // Fast method: boundary vertices whose arc was raised to the crowding floor (see
    // disk_map.cpp); the map is not conformal near them. 0 on shapes without long appendages.
    int crowded_boundary_vertices = 0;
};

// Solved with the intrinsic Delaunay Laplacian and certified (conformal/certificate.h). Throws
// SMAP_ERROR_WRONG_TOPOLOGY unless the mesh is a topological disk, SMAP_ERROR_NOT_BIJECTIVE
// when no certified map was found.
DiskMapResult disk_map(const Mesh& mesh, const Connectivity& connectivity, const DiskMapOptions& options = {},
                       const Progress& progress = {});

// The fast method's Riemann map f (f(pole) = 0) of the disk bounded by `loop` (counter-clockwise
// around the disk) under the Laplacian L: the loop placed on the unit circle by harmonic
// measure seen from the pole (with the crowding floor; `crowded` counts the vertices raised to
// it), then harmonic extension. `fixed` marks the loop and any vertex outside the disk (given
// the value 0).
std::vector<Vec2> riemann_map_onto_disk(const Mesh& mesh, const SparseMatrix& L, const std::vector<char>& fixed,
                                        const std::vector<int>& loop, int pole, int& crowded,
                                        const Progress& progress = {}, double* solve_residual = nullptr);

// The interior vertex farthest (by edge-path length) from the boundary.
int deepest_interior_vertex(const Mesh& mesh, const Connectivity& connectivity);

}  // namespace smap::conformal
