// smap signature: the conformal representation of a closed genus-0 shape on the unit sphere
// (dissertation sections 3.3.2 and 7.4), resampled on a fixed grid so that any two shapes can
// be compared without mapping one onto the other.
//
// Input: one closed genus-0 component. The shape is scaled about its area centroid to total
// area 4 pi (so the representation ignores position and uniform scale, and a round sphere has
// lambda = H = 1), and mapped conformally onto the unit sphere (conformal/sphere_map.h), whose
// result is centred (the area-weighted centre of mass of the image at the origin): that fixes
// the map up to a rotation, which the comparison (shape_distance.h) minimizes over. Per vertex:
//  - the conformal factor lambda = A(v) / A_S(v), the one-ring area on the surface over the
//    one-ring area of its image (flat image triangles, scaled to total 4 pi), so that lambda is
//    the surface's area density over the sphere and averages to 1;
//  - the mean curvature H (mesh/geometry.h, mixed Voronoi areas, signed by the outward normal).
// Both are interpolated (barycentrically on the sphere map's triangles, location/sphere_locator.h)
// at the centres of a latitude-longitude grid of `latitudes` x 2 `latitudes` cells, and of grids
// of a half and a quarter of that for the rotation search. Also kept: the sphere frame and the
// principal axes of the surface (surfacemap/alignment.h), which give the search its candidates.
//
// The conformal-factor term: lambda itself is the dissertation's, but since the integral over the
// sphere of lambda^2 is the integral over the surface of lambda, it weighs each protrusion by how
// much the sphere map squeezes it (lambda reaches 6,000 on spot.obj's horns), on sphere areas no
// fixed grid resolves: a turned copy of spot was at E = 28 at the exact rotation. log lambda
// (twice the log-scale u of the metric e^{2u} |dz|^2) is bounded where lambda is not and treats
// stretching and squeezing alike; it is the default.
//
// Genus >= 1, a boundary, or several components: SMAP_ERROR_WRONG_TOPOLOGY naming the genus,
// boundaries and components found (the comparison on higher-genus canonical domains is not
// available). A sphere map that misses its tolerance is reported (converged false), not fatal.
#pragma once

#include "conformal/sphere_map.h"
#include "core/progress.h"
#include "mesh/mesh.h"
#include "surfacemap/alignment.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace smap::signature {

struct RepresentationOptions {
    int latitudes = 64;  // fine grid rows (>= 8, a multiple of 4); columns are twice as many
    // The grids hold log lambda (true) or lambda itself (false, the dissertation's term); see above.
    bool log_conformal_factor = true;
    conformal::SphereMapOptions sphere;
};

// Values on a latitude-longitude grid of cell centres: row i at polar angle pi (i + 1/2) / rows
// from the north pole (0, 0, 1), column j at longitude 2 pi (j + 1/2) / columns.
struct SphereGrid {
    int rows = 0, columns = 0;
    std::vector<double> lambda, mean_curvature;  // row-major; lambda or log lambda (options)
    std::vector<double> weights;                 // cell areas, summing to 4 pi
    std::vector<Vec3> centres;

    // Bilinear interpolation at a unit direction (longitude periodic, latitude clamped at the
    // outermost rows' centres).
    void sample(const Vec3& direction, double& lambda_value, double& h_value) const;
};

struct ConformalRepresentation {
    std::string name;
    SphereGrid fine, medium, coarse;                      // latitudes, latitudes / 2, latitudes / 4 rows
    Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();  // sphere_frame of the normalized shape
    surfacemap::PrincipalAxes axes;                       // of the normalized shape
    int vertices = 0, faces = 0;
    double input_area = 0.0;
    std::string sphere_method;
    bool sphere_converged = true;
    int outside_samples = 0;  // grid centres the sphere locator found in no triangle (folds)
    // Per vertex of the input (and the sphere map's refinement, if any, after it).
    std::vector<double> vertex_lambda, vertex_mean_curvature;
    std::vector<Vec3> vertex_sphere;  // each vertex's point on the (centred) sphere map, the grids' frame
};

ConformalRepresentation conformal_representation(const Mesh& mesh, const RepresentationOptions& options = {},
                                                 const Progress& progress = {});

// SMAP_ERROR_WRONG_TOPOLOGY with the message above unless one closed genus-0 component.
void require_genus0_shape(const Mesh& mesh, const char* what);

}  // namespace smap::signature
