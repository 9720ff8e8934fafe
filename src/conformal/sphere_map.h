// smap conformal: conformal map of a closed genus-0 mesh onto the unit sphere.
//
// Two methods (dissertation section 3.2.3 and a fast route); both end Moebius-normalized so that
// the area-weighted centre of mass of the image is at the origin, which fixes the map up to a
// rotation. Throws SMAP_ERROR_WRONG_TOPOLOGY (naming the genus, boundary and component counts
// found) for anything that is not one closed genus-0 component.
//
// Heat flow: start from the Gauss map, then repeat: tangential part of the cotangent Laplacian,
// step, area-weighted centring, projection to the sphere. The step is semi-implicit,
// (M + tau L) phi' = M phi + tau (normal part of L phi) + tau M P lambda, with M the lumped mass
// (areas scaled to 4 pi), L factored once, and the centring done inside the step: lambda is the
// one vector for which the new area-weighted centre of mass is exactly the origin (a 3 x 3
// solve, since 1^T M (M + tau L)^-1 = 1^T). Its fixed points are exactly the centred discrete
// harmonic maps, and on a round sphere every non-conformal mode decays by at least
// (1 + 2 tau) / (1 + 6 tau) per step, so some ten steps replace the dissertation's thousands of
// explicit ones. It stops when the residual, the area-weighted RMS of the tangential Laplacian
// density after removing the centring force, is below `tolerance` (default 1e-6).
//
// Fast: remove one face, solve L z = b for the meromorphic function with a simple pole inside it
// (b = the derivative of a delta in the face, Angenent-Haker et al.), centre and scale the plane
// so half the area lies in the unit disk, then redo the half around the pole in the chart
// w = 1 / z, where the map is holomorphic: the harmonic extension of w from the other half
// replaces the dipole's error near the pole, which does not shrink under refinement. Inverse
// stereographic projection and Moebius balancing finish. Two factorizations, four solves.
#pragma once

#include "conformal/certificate.h"
#include "core/progress.h"
#include "mesh/connectivity.h"
#include "mesh/mesh.h"

#include <array>
#include <string>
#include <vector>

namespace smap::conformal {

enum class SphereMethod {
    HeatFlow,  // dissertation: Gauss-map start, tangential Laplacian descent, centring, repeat
    Fast,      // puncture a face, conformal map of the disk to the plane, inverse stereographic
               // projection, Moebius balancing
    Auto,      // the heat flow (at most kAutoHeatFlowIterations steps), and the fast route
               // instead where it does not converge or leaves a flipped triangle. On smooth
               // meshes the heat flow is both faster and more conformal (bench_conformal), but
               // its Gauss-map start can fold on strongly non-convex shapes. Where both
               // leave an intrinsic triangle turned, the punctured route.
    Punctured  // remove one vertex's star, fast disk map of the rest, inverse stereographic
               // projection, balancing by steps that keep every triangle turned the right way:
               // bijective by construction, conformal away from the removed vertex
};

constexpr int kAutoHeatFlowIterations = 100;

// The methods' names, one table for every front end: "auto", "fast", "heat-flow", "punctured".
// sphere_method_named takes "" for the default (Auto) and names the known ones when it refuses
// (SMAP_ERROR_INVALID_ARGUMENT, `what` saying which option was given).
const char* sphere_method_name(SphereMethod method);
SphereMethod sphere_method_named(const std::string& name, const std::string& what = "sphere method");

struct SphereMapOptions {
    SphereMethod method = SphereMethod::Auto;
    double tolerance = 1e-6;    // stop when the tangential Laplacian residual falls below this
    int max_iterations = 1000;  // for iterative stages
    double time_step = 0.0;     // heat flow tau (areas scaled to 4 pi); 0: automatic (10)
    int puncture_face = -1;     // fast: the face removed; -1: the best-shaped face
    // Optional three-point normalization instead of centring: markers[k] goes to targets[k].
    std::array<int, 3> markers = {-1, -1, -1};
    std::array<Vec3, 3> targets = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
};

struct SphereMapResult {
    // Unit vectors, one per vertex of the input in its order, or of `refinement->mesh` (input
    // vertices first) when the map could only be drawn bijectively on the common subdivision
    // (conformal/certificate.h).
    std::vector<Vec3> positions;
    std::shared_ptr<const CommonSubdivision> refinement;
    Certificate certificate;
    int iterations = 0;
    double residual = 0.0;        // final tangential-Laplacian residual (method-specific scale)
    // false: the heat flow's best result after max_iterations, or a direct route whose sparse
    // solves or balancing missed kDirectSolveTolerance or kBalanceTolerance (conformal/solvers.h);
    // the C ABI reports SMAP_ERROR_NOT_CONVERGED
    bool converged = true;
    std::string method;           // "heat-flow" or "fast": the method that produced positions
};

// Image triangles whose orientation on the sphere is reversed or degenerate.
int count_flipped_on_sphere(const Mesh& mesh, const std::vector<Vec3>& positions);

// Solved with the intrinsic Delaunay Laplacian and certified (conformal/certificate.h);
// SMAP_ERROR_NOT_BIJECTIVE when no certified map was found.
SphereMapResult sphere_map(const Mesh& mesh, const Connectivity& connectivity, const SphereMapOptions& options = {},
                           const Progress& progress = {});

// The heat flow from a given start (unit vectors), on any closed mesh (also the double cover
// of a disk) with the given operators: returns the best iterate, its residual and whether it met
// the tolerance. No topology check, no final balancing, no certificate.
SphereMapResult spherical_heat_flow(const Mesh& mesh, const LaplaceOperators& operators, std::vector<Vec3> start,
                                    const SphereMapOptions& options, const Progress& progress = {});

// Tangential-Laplacian residual of a sphere map (the heat flow's stopping measure, with the
// intrinsic Delaunay Laplacian).
double sphere_map_residual(const Mesh& mesh, const std::vector<Vec3>& positions);

}  // namespace smap::conformal
