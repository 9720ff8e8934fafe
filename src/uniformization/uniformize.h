// smap uniformization: the whole pipeline for one closed surface of genus >= 1: the system of
// loops (topology module), the uniformization metric on the surface the loops live on (drawn on
// a common subdivision where the mesh's own triangles cannot carry it), the cut into a 4g-gon
// and its isometric layout with deck transformations.
#pragma once

#include "core/progress.h"
#include "mesh/mesh.h"
#include "topology/system_of_loops.h"
#include "uniformization/layout.h"
#include "uniformization/ricci_flow.h"

namespace smap::uniformization {

struct UniformizeOptions {
    UniformizeOptions() { metric.polish_steps = 1; }  // see MetricOptions::polish_steps
    MetricOptions metric;
    topology::LoopOptions loops;
    // Normalize the system of loops into the canonical one (topology/canonical_loops.h), so that
    // the fundamental polygon reads a1 b1 a1^-1 b1^-1 ...: side 4i is a_i forward, 4i + 1 b_i
    // forward, 4i + 2 a_i backward, 4i + 3 b_i backward. Needed by maps that send one canonical
    // polygon onto another (surfacemap/polygon_initial_map.h); off by default (the greedy loops
    // are shorter, and every other consumer reads the side pairing whatever its order).
    bool canonical_loops = false;
    // Mesh edges that have no straight realization in the new metric (the metric's
    // inexact_edges: the mesh's quad around them is not convex there) can be split at their
    // midpoints, which leaves the surface's shape unchanged, and everything solved again, at
    // most this many times (the splits give the new vertices scale factors of their own, a
    // finer conformal structure). Whatever remains inexact, with none by default, is drawn on
    // the common subdivision of the mesh and the Delaunay triangulation (metric_subdivision.h),
    // where the metric is exact.
    int max_refinements = 0;
    // Not converged: with false (the default) the pipeline throws SMAP_ERROR_NOT_CONVERGED naming
    // the residual; with true it lays out the best metric anyway (if it has no degenerate face).
    bool accept_unconverged = false;
};

struct Uniformization {
    topology::SystemOfLoops loops;  // loops.mesh is the surface everything below refers to; its
                                    // face_origin names the faces of the surface given to uniformize
    int refined_edges = 0;          // input edges split because the metric could not straighten them
    int subdivision_vertices = 0;   // vertices added by the common subdivision (crossings of the two triangulations)
    UniformizationMetric metric;    // on loops.mesh
    FundamentalDomain domain;       // its cut and layout
    double seconds = 0.0;
};

// Genus 0: SMAP_ERROR_WRONG_TOPOLOGY pointing to the sphere map; boundary: WRONG_TOPOLOGY;
// invalid meshes: the validation error.
Uniformization uniformize(const Mesh& surface, const UniformizeOptions& options = {}, const Progress& progress = {});

}  // namespace smap::uniformization
