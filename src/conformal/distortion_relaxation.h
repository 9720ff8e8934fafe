// smap conformal: lowering the conformal distortion of a fixed-boundary map of a disk into a
// surface laid out in the plane (the relaxation of the pants map's hexagons, dissertation 4.5).
//
// Vertex v goes to u_v in the plane of the target's layout, and through it to the point X(u_v)
// of the target. A source face f then has two images: the map through the layouts, J(c_f) dF_f
// where the face lies in one layout triangle of the target (dF_f its linear map onto its own
// layout triangle, J the target's layout-to-space Jacobian at its centroid c_f; the cells the pants
// map's fold refinement cuts faces into), and the straight triangle of its corners' images, which
// the maps' quality figures measure where a face is not cut (surfacemap/map_quality.h). The energy
// is the MIPS energy of both, averaged:
//   E = sum_f area_f (D'_f + 1 / D'_f) / area = sum_f area_f |J_f|^2 / det J_f / area, per image,
// invariant under scaling either surface, 2 exactly where every face goes by a similarity (so a
// surface relaxed into its own layout stays the identity), and unbounded as a layout triangle
// collapses or a corner triangle turns over against the target's normal, so descent keeps both
// from folding. The dissertation relaxes the harmonic energy in the target's metric instead; that
// energy is not scale-invariant (it trades D' where the map shrinks for energy where it stretches),
// and it raised the mean D' of 9 of the 10 pants maps tested (README).
//
// Descent: the energy's gradient (each face's target metric and normal held where they are),
// preconditioned by the source's cotangent Laplacian with the boundary fixed (factored once; a
// Sobolev gradient, whose steps move neighbourhoods together), then a backtracking line search
// with a quadratic fit that takes a step only where no layout triangle flips and E, with the
// target where the step puts the faces, falls. Stops when a step lowers E by less than `tolerance`
// of itself, or after `max_iterations` steps; the result is never worse than the start and has no
// more flips.
#pragma once

#include "mesh/mesh.h"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace smap::conformal {

// The target at a layout position: its point, the layout-to-space Jacobian there (3 x 2) and its
// unit normal. `query` says which point asks (vertex v, or mesh.vertex_count() + f for face f's
// centroid), so that a caller may start its search where the same query was last answered.
struct LayoutPoint {
    Vec3 position = Vec3::Zero();
    Eigen::Matrix<double, 3, 2> jacobian = Eigen::Matrix<double, 3, 2>::Zero();
    Vec3 normal = Vec3::Zero();
};
using LayoutEmbedding = std::function<LayoutPoint(const Vec2& u, int query)>;

struct DistortionRelaxation {
    std::vector<Vec2> uv;
    std::vector<double> energies;  // E / source area (2 for a conformal map): [0] the start's, then per step taken
    int iterations = 0;            // steps taken
    bool converged = false;        // the last step lowered E by less than the tolerance (or none could)
    std::string stopped_by;        // "tolerance", "iterations" or "no descent"
};

// SMAP_ERROR_SIZE_MISMATCH when `start` or `fixed` has not one entry per vertex.
DistortionRelaxation relax_distortion(const Mesh& mesh, const std::vector<Vec2>& start, const std::vector<char>& fixed,
                                      const LayoutEmbedding& embed, int max_iterations, double tolerance);

}  // namespace smap::conformal
