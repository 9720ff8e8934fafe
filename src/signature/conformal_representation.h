// smap signature: the conformal representation of a closed shape on the canonical domain of its
// genus (dissertation sections 3.3.2 and 7.4), resampled on a fixed grid so that any two shapes
// of one genus can be compared without mapping one onto the other.
//
// Every shape is first scaled about its area centroid to total area 4 pi (so the representation
// ignores position and uniform scale, and a round sphere has lambda = H = 1). Per vertex:
//  - the conformal factor lambda = A(v) / A_D(v), the one-ring area on the surface over the
//    one-ring area of its image in the domain (flat image triangles, the domain scaled to total
//    area 4 pi), so that lambda is the surface's area density over the domain and averages to 1;
//  - the mean curvature H (mesh/geometry.h, mixed Voronoi areas, signed by the outward normal).
// Both are interpolated barycentrically from the domain map's triangles at the points of a
// fixed grid.
//
// Genus 0, the sphere: the shape is mapped conformally onto the unit sphere
// (conformal/sphere_map.h), whose result is centred (the area-weighted centre of mass of the
// image at the origin): that fixes the map up to a rotation, which the comparison
// (shape_distance.h) minimizes over. The grid is the centres of a latitude-longitude grid of
// `latitudes` x 2 `latitudes` cells, with grids of a half and a quarter of that for the rotation
// search. Also kept: the sphere frame and the principal axes of the surface
// (surfacemap/alignment.h), which give the search its candidates.
//
// Genus 1, the flat torus: the shape is uniformized to C / Lambda (surfacemap/torus_map.h's
// FlatTorus) and described in the lattice coordinates (s, t) of the reduced basis (w1, w2) of
// Lambda, so every genus-1 shape lives on one domain, the unit square R^2 / Z^2 (area scaled to
// 4 pi). The map onto it is the conformal map followed by the affine map taking (w1, w2) to the
// unit vectors; an affine map has a constant Jacobian, so lambda is still the conformal factor of
// the flat metric, normalized to mean 1. What is left free is a translation of the torus and the
// choice of reduced basis, a unimodular change of (s, t): the comparison minimizes over both.
// The grid is the 2 `latitudes` x 2 `latitudes` nodes (j, i) / (2 `latitudes`), which every
// integer basis change permutes exactly.
//
// Genus g >= 2, the canonical surface: every shape of genus g is compared on one surface of that
// genus, C = make_genus_surface(g, canonical_resolution) (a rounded slab with g round holes in a
// row; the dissertation uses such a two-hole torus for its genus-2 shapes, figure 52), reached by
// the globally optimal map C -> S, the harmonic map under the shape's hyperbolic metric in the
// class that surfacemap::map_surfaces chooses by itself (the positional pairing of the handles
// after a rigid alignment; the report's `pairing`). That map is not conformal, and lambda is its
// area density: the shape's area around the image of each vertex of C (straight image triangles)
// over C's own, both scaled to 4 pi. The grid is C's vertices, weighted by their areas; H is the
// shape's, interpolated at each image point. The map in that class is unique, so what is left
// free is which of C's symmetries (the identity and the half turns about its three axes) the
// two shapes' maps differ by: the comparison minimizes over those four.
//
// The conformal-factor term: lambda itself is the dissertation's, but since the integral over the
// domain of lambda^2 is the integral over the surface of lambda, it weighs each protrusion by how
// much the domain map squeezes it (lambda reaches 6,000 on spot.obj's horns), on domain areas no
// fixed grid resolves: a turned copy of spot was at E = 28 at the exact rotation. log lambda
// (twice the log-scale u of the metric e^{2u} |dz|^2) is bounded where lambda is not and treats
// stretching and squeezing alike; it is the default.
//
// A boundary or several components: SMAP_ERROR_WRONG_TOPOLOGY naming the genus, boundaries and
// components found. A domain map that misses its tolerance is reported
// (converged false), not fatal.
#pragma once

#include "conformal/sphere_map.h"
#include "core/progress.h"
#include "mesh/mesh.h"
#include "mesh/surface_point.h"
#include "surfacemap/alignment.h"
#include "uniformization/uniformize.h"

#include <Eigen/Core>

#include <complex>
#include <string>
#include <vector>

namespace smap::signature {

struct RepresentationOptions {
    int latitudes = 64;  // fine grid rows (>= 8, a multiple of 4); columns are twice as many
    // The grids hold log lambda (true) or lambda itself (false, the dissertation's term); see above.
    bool log_conformal_factor = true;
    conformal::SphereMapOptions sphere;            // genus 0
    uniformization::UniformizeOptions uniformize;  // genus 1
    int canonical_resolution = 40;                 // genus >= 2: edges around each hole of C (>= 16)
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

// Values at the nodes of a square grid of the unit torus R^2 / Z^2 of lattice coordinates: row i,
// column j at (s, t) = (j / size, i / size).
struct TorusGrid {
    int size = 0;
    std::vector<double> lambda, mean_curvature;  // row-major; lambda or log lambda (options)
    // Their 2D Fourier coefficients (core/fourier.h), for the comparison's cross-correlations.
    std::vector<std::complex<double>> lambda_spectrum, mean_curvature_spectrum;
    // Bilinear interpolation at lattice coordinates c, periodic in both.
    void sample(const Eigen::Vector2d& c, double& lambda_value, double& h_value) const;
};

// Values at the vertices of the canonical surface of a genus >= 2 (see above).
struct CanonicalSurfaceValues {
    int resolution = 0, vertex_count = 0;
    std::vector<double> lambda, mean_curvature;  // per vertex of C; lambda or log lambda (options)
    std::vector<double> weights;                 // C's vertex areas, summing to 4 pi
    std::vector<Face> faces;                     // C's triangles
    // Per symmetry of C (the identity first, then the half turns about x, y and z): where each
    // vertex of C goes, as a point of C.
    std::vector<std::vector<SurfacePoint>> symmetries;
    std::string pairing;  // the class of the map C -> shape (surfacemap/homotopy_class.h's text)
};

struct ConformalRepresentation {
    std::string name;
    int genus = 0;
    std::string domain;                // "sphere", "flat torus" or "canonical genus-g surface"
    bool log_conformal_factor = true;  // the grids hold log lambda (options)
    // Genus 0:
    SphereGrid fine, medium, coarse;                      // latitudes, latitudes / 2, latitudes / 4 rows
    Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();  // sphere_frame of the normalized shape
    surfacemap::PrincipalAxes axes;                       // of the normalized shape
    // Genus 1: the grid (2 latitudes nodes a side) and the modulus |w1| / |w2| of the reduced basis.
    TorusGrid torus;
    double modulus = 0.0;
    // Genus >= 2:
    CanonicalSurfaceValues canonical;
    int vertices = 0, faces = 0;
    double input_area = 0.0;
    std::string sphere_method;     // genus 0: the sphere map's route; genus 1: "uniformization"
    bool sphere_converged = true;  // the domain map met its tolerance
    int outside_samples = 0;       // grid points the locator found in no triangle (folds)
    // Per vertex of the input (and the sphere map's refinement, if any, after it).
    std::vector<double> vertex_lambda, vertex_mean_curvature;
    std::vector<Vec3> vertex_sphere;             // genus 0: each vertex's point on the (centred) sphere map
    std::vector<Eigen::Vector2d> vertex_torus;   // genus 1: each vertex's lattice coordinates
    std::vector<SurfacePoint> vertex_canonical;  // genus >= 2: each vertex's point on C
};

ConformalRepresentation conformal_representation(const Mesh& mesh, const RepresentationOptions& options = {},
                                                 const Progress& progress = {});

// The genus of a shape the comparison takes: SMAP_ERROR_WRONG_TOPOLOGY with the message above
// unless one closed component.
int comparable_shape_genus(const Mesh& mesh, const char* what);

}  // namespace smap::signature
