// smap uniformization: the uniformization metric drawn exactly, on a common subdivision of the
// mesh and the Delaunay triangulation the metric was solved on.
//
// With flips (ricci_flow.h) the metric is found on an intrinsic Delaunay triangulation T of the
// decorated surface; carried back to the mesh's own triangles M it can leave mesh edges with no
// straight realization (the metric's inexact_edges), and then M cannot be laid out. Both M and T
// are ideal triangulations of one decorated hyperbolic surface (Penner coordinates;
// Gillespie, Springborn and Crane 2021): every edge of either is a hyperbolic geodesic between
// cusps, and every triangle, with its decorated lengths, is the affine triangle spanned by three
// light-like vectors of Minkowski space R^{2,1} (-2 <v_i, v_j> = l_ij^2), its points the rays
// through them. That identification is projective on each triangle, so the geodesics of M are
// straight in the triangles of T and those of T straight in the triangles of M: cutting each
// mesh face along the edges of T gives convex cells that are straight both in the mesh and in
// the new metric, where the metric is exact (angle sums 2 pi at every vertex, also the added
// ones, since each cell is a piece of one triangle of T).
//
// The edges of T are traced over M in those coordinates. Where an edge leaves a cusp, its
// position on the cusp's horocycle (arc length from a reference edge; the arc a triangle ijk
// spans at i is l_jk / (l_ij l_ik)) is the same in every triangulation, and is carried through
// the flips from M to T like a signpost. From there each step into the next mesh triangle
// places its fourth light-like vector in the basis of the current three (closed form, from the
// five Penner lengths of the quad) and intersects the edge's plane through the origin with the
// two far sides. Nothing needs the triangle inequality, which the mesh's own triangles may
// violate in the new metric.
#pragma once

#include "mesh/intrinsic_triangulation.h"
#include "uniformization/ricci_flow.h"

namespace smap::uniformization {

struct MetricSubdivision {
    CommonSubdivision refinement;  // of the mesh: its vertices first, in order, then the crossings
    UniformizationMetric metric;   // the same metric on refinement.mesh, straight on every face
};

// `metric` is uniformization_metric(mesh) on a closed mesh; its flip_sequence (possibly empty)
// leads from the mesh's triangulation to the Delaunay one at metric.u. The result's metric has
// no inexact edges; its residual and degenerate_faces are measured on the refined mesh, and it
// is converged when the solver was (solver_residual <= tolerance) and the residual there is
// within `tolerance` plus rounding. u at an added vertex is interpolated in its triangle of T.
// SMAP_ERROR_NUMERICAL names the edge of T whose trace over the mesh failed.
MetricSubdivision subdivide_for_metric(const Mesh& mesh, const UniformizationMetric& metric, double tolerance);

}  // namespace smap::uniformization
