// smap uniformization: the uniformization metric of a closed surface of genus >= 1
// (dissertation 5.2.1 and 5.4): flat (curvature 0) for genus 1, hyperbolic (curvature -1) for
// genus >= 2, conformal to the mesh's own metric; for surfaces with boundary the same with a
// geodesic boundary (flat annuli, hyperbolic pants and bounded surfaces).
//
// Formulation: discrete conformal vertex scaling (Luo 2004; Springborn, Schroeder and Pinkall
// 2008; Bobenko, Pinkall and Springborn 2015) rather than the dissertation's circle packing.
// Each vertex carries a log scale factor u_i and an edge ij of Euclidean length l_ij becomes
//     l~_ij = e^{(u_i + u_j) / 2} l_ij                   (flat target), or
//     sinh(l~_ij / 2) = e^{(u_i + u_j) / 2} l_ij / 2     (hyperbolic target, metric curvature -1).
// Why not circle packing: a circle packing metric reproduces the mesh only when intersection
// angles Phi_ij in [0, pi/2] exist for it, which fails on obtuse meshes, and its fixed Phi_ij
// are an approximation of the conformal structure that does not improve with refinement; vertex
// scaling starts from the exact mesh lengths, and its conformal class is what converges to the
// smooth one (the torus modulus test checks that). Both are variational: the curvatures
// K_i = 2 pi - (angle sum at i) are the gradient of a convex energy of u whose Hessian is a
// cotangent-type Laplacian (positive semidefinite with the constants as kernel in the flat case,
// positive definite in the hyperbolic case), so Newton's method on it converges quadratically.
//
// Newton step: H du = -K, solved by sparse Cholesky (the flat system pins u at vertex 0 and the
// area is restored by a constant shift afterwards, as the dissertation's area-preserving
// normalization asks). The step is damped by backtracking until the residual |K|_2 decreases
// (the Newton direction is a descent direction of |K|^2, since d|K|^2 = -2 |K|^2 along it).
//
// Triangle inequality: on the mesh's own triangulation a triangle whose scaled lengths violate
// it gets the angles (pi, 0, 0) and no contribution to the Hessian (the convex C^1 extension of
// the energy of Bobenko, Pinkall and Springborn), so Newton with the line search still descends
// through such states. But the conformal metric of a given triangulation need not exist (in the
// tests: jittered tori with angles near 179 degrees), and then the solution keeps degenerate
// faces. Intrinsic Delaunay flips remove that case (Gillespie, Springborn and Crane 2021; for
// the hyperbolic target, Springborn 2020): the lengths are Penner coordinates of a decorated
// surface, a non-Delaunay edge is flipped with the Ptolemy relation l_kl l_ij = l_ik l_jl +
// l_il l_jk (which commutes with vertex scaling), and the Delaunay triangulation at every u has
// only proper triangles. Flips happen where both triangulations give the same metric, so the
// curvature stays continuous and the energy convex; a metric always exists and Newton finds it.
// The result is then carried back to the mesh's triangulation: the flips from the mesh to the
// final Delaunay triangulation are undone in reverse order in the new metric, each restored
// edge getting its geodesic length across its quad, so the mesh's edges are geodesics of the
// same metric (angle sums 2 pi on the mesh) and the layout can be drawn on the mesh. Where a
// quad is not convex in the new metric the mesh edge has no straight realization: it is listed
// in inexact_edges (uniformize() then splits the mesh there and solves again). The two
// triangulations give slightly different discrete conformal structures of the same surface,
// which is why Auto keeps the mesh's own when it works.
//
// The gradient flow du/dt = -K of the dissertation (explicit Euler) is kept for comparison.
#pragma once

#include "core/progress.h"
#include "mesh/mesh.h"
#include "uniformization/poincare_disk.h"

#include <array>
#include <vector>

namespace smap::uniformization {

enum class MetricSolver { Newton = 0, GradientFlow = 1 };

// Which triangulation the metric is solved on (see above): Never, the mesh's own (classical
// vertex scaling, which has no solution on some meshes with angles near 180 degrees); Always,
// the intrinsic Delaunay triangulation kept by Ptolemy flips; Auto, the mesh's, and if that does
// not converge, again with flips.
enum class FlipPolicy { Auto = 0, Never = 1, Always = 2 };

struct MetricOptions {
    MetricSolver solver = MetricSolver::Newton;
    double tolerance = 1e-10;     // stop when max_i |K_i| <= tolerance (radians)
    int max_iterations = 100;     // Newton iterations, or gradient steps (then often 10^5 or more)
    double gradient_step = 0.1;   // time step of the gradient flow
    double max_seconds = 0.0;     // > 0: also stop when this much time has passed (benchmarks)
    // Newton steps taken after the tolerance is met, each kept only if it lowers the residual:
    // the next step usually lands at rounding level (1e-14), which the hyperbolic layout needs
    // near the rim of the Poincare disk (holonomy errors grow like the enclosed curvature).
    int polish_steps = 0;
    FlipPolicy flips = FlipPolicy::Auto;
};

struct UniformizationMetric {
    Geometry geometry = Geometry::Euclidean;
    int genus = 0;
    int boundary_loops = 0;
    int euler_characteristic = 0;
    std::vector<double> u;                // per vertex log scale factor
    std::vector<double> halfedge_length;  // per half-edge h = 3 f + k (corner k to k + 1), new metric
    double residual = 0.0;                // max_i |K_i| at the end on the mesh's triangulation (radians)
    double solver_residual = 0.0;         // max_i |K_i| on the Delaunay triangulation the solver used
    int flips = 0;                        // flips from the mesh's triangulation to the final Delaunay one (0: none used)
    std::vector<int> flip_sequence;       // those flips: the half-edge given to ptolemy_flip (penner_flips.h), in order
    std::vector<std::array<int, 2>> inexact_edges;  // mesh edges (vertex pairs) with no straight realization in the new metric
    int iterations = 0;
    int classical_iterations = 0;         // Auto: iterations of the first solve, when it failed and flips were used
    bool converged = false;
    int degenerate_faces = 0;             // mesh faces violating the triangle inequality at the end
    double total_area = 0.0;              // of the new metric
    double seconds = 0.0;
    std::vector<double> residual_history; // max |K| before each iteration and at the end
};

// Computes the uniformization metric of a connected, oriented manifold mesh with Euler
// characteristic chi <= 0: closed of genus >= 1, or with boundary, where the boundary becomes
// geodesic (target angle sum pi at boundary vertices, i.e. geodesic curvature 0; for pants and
// bounded surfaces): flat if chi = 0 (torus, annulus), hyperbolic with area -2 pi chi if chi < 0.
// Genus 0 closed gives SMAP_ERROR_WRONG_TOPOLOGY pointing to the sphere map, a disk the same
// pointing to the disk map; invalid meshes the validation error. Non-convergence does not throw:
// the best metric is returned with converged = false.
UniformizationMetric uniformization_metric(const Mesh& mesh, const MetricOptions& options = {},
                                           const Progress& progress = {});

struct SurfaceTopology {
    int euler_characteristic = 0;
    int boundary_loops = 0;
    int genus = 0;
    std::vector<char> on_boundary;  // per vertex
};
// Topology of a connected manifold mesh (SMAP_ERROR_WRONG_TOPOLOGY if disconnected or with
// isolated vertices; the validation error if not manifold and oriented).
SurfaceTopology surface_topology(const Mesh& mesh);

// Genus of a closed, connected, oriented manifold mesh; genus 0 and surfaces with boundary give
// SMAP_ERROR_WRONG_TOPOLOGY.
int closed_surface_genus(const Mesh& mesh);

// Corner angles of the triangle with edge lengths l[k] (edge from corner k to corner k + 1) in
// the model geometry: result[k] is the angle at corner k. Degenerate triangles give (pi, 0, 0)
// with pi at the corner opposite the too-long edge; returns false for them.
bool triangle_angles(Geometry geometry, const std::array<double, 3>& l, std::array<double, 3>& angle);

// Angle sums at the vertices of `mesh` under per-half-edge lengths (a check of any metric).
std::vector<double> vertex_angle_sums(const Mesh& mesh, Geometry geometry, const std::vector<double>& halfedge_length);

// Area of the metric: Heron in the plane, pi minus the angle sum per hyperbolic triangle.
double metric_area(const Mesh& mesh, Geometry geometry, const std::vector<double>& halfedge_length);

// Per-triangle Jacobian d angle_k / d u_m (corners k, m) of the vertex scaling above, at
// lengths `original` scaled by u of the three corners. Exposed for the finite-difference test.
std::array<std::array<double, 3>, 3> angle_jacobian(Geometry geometry, const std::array<double, 3>& original,
                                                    const std::array<double, 3>& u_corner);

// Scaled lengths of one triangle (edge k from corner k to k + 1).
std::array<double, 3> scaled_lengths(Geometry geometry, const std::array<double, 3>& original,
                                     const std::array<double, 3>& u_corner);

}  // namespace smap::uniformization
