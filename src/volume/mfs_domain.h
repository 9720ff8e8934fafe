// smap volume: the source solid of a harmonic volumetric map by the method of fundamental
// solutions (chapter 6): source and collocation points, and the factorized coefficient matrix.
//
// Given the closed boundary of a solid M1, an MfsDomain
//  1. places source points outside M1 (section 6.3.1): by default uniformly on the offset
//     surface at distance offset_ratio * model size (0.1, section 6.3.7), or on a bounding
//     sphere for comparison (figure 40(a)), or at points the caller gives;
//  2. places collocation points on the boundary: a farthest-point subset of its vertices,
//     up to three times denser where the mean curvature radius is below the point spacing
//     (and, if more points than vertices are asked, all vertices and area samples);
//  3. factorizes the coefficient matrix A(u, v) = K(P_u, Q_v) once (least_squares.h), by
//     default Tikhonov-regularized (RegularizedQr): the MFS matrix is ill-conditioned by
//     nature (condition numbers of 1e13 to 1e17 on real meshes), and the plain least-squares
//     solution fits the collocation points with weights so large that they cancel badly in
//     between (an affine map missed by 1e-2 of the model size inside, measured on spot.obj);
//  4. checks the factorization on a known answer: the identity map is solved and compared
//     with the boundary at held-out points (face centroids); above held_out_tolerance the
//     neighbouring regularization parameters are tried, and if none fits, construction
//     refuses with the error in the message (SMAP_ERROR_NUMERICAL).
// A boundary condition is a value per boundary vertex, linear over each triangle (target
// positions for a map, texture coordinates for solid textures, any data); solve() turns one into
// a HarmonicField with one multiplication by the stored factorization, which is what makes
// sequences of boundary conditions on one solid cheap (section 6.3.6). Every boundary condition
// is treated the same way: nothing is special-cased.
//
// The offset distance is one global constant on purpose. Moving each source over a part thinner
// than the offset (a leg, an ear) to twice the part's half-thickness, no nearer than a quarter
// of the offset, was measured on the 15 closed meshes of ../shared/meshes: every one then missed
// the identity at the held-out points by 1.6e-3 to 0.13 of its size (against 1e-9 to 7e-6 with
// the global offset), because 3000 sources are spaced farther apart than that distance. Two
// later attempts also adapted the spacing. Both took the inner medial radius h of every vertex
// from shrinking balls (Ma, Bae and Choi 2012, with points within two edge lengths of the
// vertex counted as the vertex), put candidate sources at clamp(4 h, offset / 4, offset) along
// the normal, and thinned them by farthest-point sampling weighted by offset / distance, so
// that spacing follows distance. The test field was 1 / |x - p| with p three inner radii
// outside a thin part, compared at interior points under the thin parts:
//  - Those candidates alone miss the identity at held-out points by ~1e-5 of the size
//    (screwdriver 1.6e-5, against 1.6e-7), even with every distance at the offset: normals
//    leave gaps in front of convex tips.
//  - Joined to the offset surface's candidates, the identity stays at 1.2e-7 to 5.6e-6. The
//    field near randomly chosen thin vertices is fitted better on screwdriver (1.9e-4 vs
//    1.2e-3), fertility (1.9e-2 vs 0.11), bunny (1.2e-2 vs 1.8e-2) and spot (5.0e-2 vs
//    6.6e-2), worse on the horse (2.9e-2 vs 2.5e-2). Under the screwdriver's thinnest
//    vertices it is worse (3.2e-3 vs 1.8e-3), and under evenly spread thin vertices about the
//    same (2.7e-4 vs 3.7e-4).
// Not robust enough to replace the default. Collocation density matters as much: with twice
// the collocation points, the near candidates alone took the arm's fingers from 9.3e-3 (offset
// surface, same points) to 1.1e-5, at two and a half times the factorization's cost.
// Sources on the offset surface are allotted to its components in proportion to the boundary
// vertices nearest to each (so a hollow solid's cavity gets its share), capped at four times a
// component's area share (a small cavity offset would otherwise crowd them into rank
// deficiency); they are sampled by area, pushed onto the exact level set dist = offset along
// the distance gradient, and thinned by farthest-point sampling. Any source that lands inside M1 or on its boundary (possible with a
// too-small bounding sphere or given points) is refused with SMAP_ERROR_BAD_GEOMETRY.
#pragma once

#include "core/progress.h"
#include "mesh/mesh.h"
#include "volume/harmonic_field.h"
#include "volume/least_squares.h"
#include "volume/offset_surface.h"
#include "volume/sampling.h"
#include "volume/solid.h"

#include <Eigen/SparseCore>

#include <memory>
#include <vector>

namespace smap::volume {

enum class SourcePlacement { OffsetSurface = 0, BoundingSphere = 1 };

const char* placement_name(SourcePlacement placement);

struct MfsOptions {
    SourcePlacement placement = SourcePlacement::OffsetSurface;
    double offset_ratio = 0.1;         // offset distance / model size (bounding-box diagonal)
    double sphere_radius_ratio = 0.0;  // sphere radius / model size; 0: bounding radius + offset
    double source_ratio = 0.6;         // sRatio: sources per boundary vertex
    double collocation_ratio = 0.8;    // cRatio: collocation points per boundary vertex
    // Ratio-derived counts stop at max_sources sources (and collocation points in proportion):
    // the dense system costs sources^2 * collocation points, and 3000 sources already fit the
    // maps of the corpus's meshes up to 50k vertices (0: no limit).
    int max_sources = 3000;
    // Ratio-derived counts double (up to max_sources) while the identity map misses the
    // held-out points by more than 1e-5 of the model size: coarse meshes (a few hundred
    // vertices) have too few vertices for the ratios to resolve their shape.
    bool refine = true;
    int source_count = 0;              // > 0 overrides source_ratio
    int collocation_count = 0;         // > 0 overrides collocation_ratio
    std::vector<Vec3> sources;         // non-empty: use these source points (placement ignored)
    LeastSquaresMethod method = LeastSquaresMethod::RegularizedQr;
    double regularization = kDefaultRegularization;  // RegularizedQr: lambda / sigma_max
    double rank_tolerance = 0.0;       // 0: max(rows, cols) * machine epsilon
    bool allow_rank_deficient = false;
    // Construction solves the identity map and refuses (SMAP_ERROR_NUMERICAL, the figure in the
    // message) when it misses the held-out boundary points by more than this fraction of the
    // model size (0: never refuse).
    double held_out_tolerance = 1e-3;
    uint64_t seed = 1;
    int threads = 0;                   // 0: all cores (1 in wasm)
};

// How well the factorized system reproduces the identity map on the boundary, relative to the
// model size: max error at the collocation points (the residual) and at the held-out points.
struct ProbeFit {
    double collocation_max = 0.0;
    double held_out_max = 0.0;
};

struct MfsInfo {
    int boundary_vertex_count = 0;
    int boundary_face_count = 0;
    int boundary_component_count = 0;
    int source_count = 0;
    int collocation_count = 0;
    int held_out_count = 0;
    SourcePlacement placement = SourcePlacement::OffsetSurface;
    bool custom_sources = false;
    double model_size = 0.0;        // bounding-box diagonal of the boundary
    double offset_distance = 0.0;   // offset placement
    double sphere_radius = 0.0;     // sphere placement
    int offset_component_count = 0;
    int offset_face_count = 0;
    double min_source_distance = 0.0;  // closest source to the boundary
    double placement_seconds = 0.0;
    double matrix_seconds = 0.0;
    LeastSquaresInfo factorization;
    ProbeFit probe;
    double held_out_tolerance = 0.0;
};

class MfsDomain {
public:
    MfsDomain(const Mesh& boundary, const MfsOptions& options = {}, const Progress& progress = {});

    // Per-vertex boundary values (vertex_count x k) -> the harmonic field fitting them.
    HarmonicField solve(const Eigen::MatrixXd& vertex_values) const;
    // Target positions of the boundary vertices -> the volumetric map.
    HarmonicField solve_positions(const std::vector<Vec3>& targets) const;

    // Values at the collocation points themselves (collocation_count x k), for boundary data
    // known in closed form: nothing is interpolated from the vertices.
    HarmonicField solve_collocation_values(const Eigen::MatrixXd& values) const;

    // Boundary values interpolated at the collocation (or held-out) points.
    Eigen::MatrixXd collocation_values(const Eigen::MatrixXd& vertex_values) const;
    Eigen::MatrixXd held_out_values(const Eigen::MatrixXd& vertex_values) const;

    const Solid& solid() const { return solid_; }
    const PointMatrix& sources() const { return *sources_; }
    const PointMatrix& collocation_points() const { return collocation_points_; }
    const PointMatrix& held_out_points() const { return held_out_points_; }
    const std::vector<SurfaceSample>& collocation_samples() const { return collocation_samples_; }
    // Offset surface the sources were drawn from (empty mesh for other placements).
    const Mesh& offset_mesh() const { return offset_mesh_; }
    const MfsInfo& info() const { return info_; }
    int threads() const { return threads_; }

private:
    void check_values(const Eigen::MatrixXd& vertex_values) const;
    void build(const MfsOptions& options, int source_count, int collocation_count, const Progress& progress);
    void probe_identity();

    Solid solid_;
    std::shared_ptr<const PointMatrix> sources_;
    std::vector<SurfaceSample> collocation_samples_;
    PointMatrix collocation_points_, held_out_points_;
    Eigen::SparseMatrix<double> collocation_interpolation_, held_out_interpolation_;  // rows x vertices
    Mesh offset_mesh_;
    std::unique_ptr<LeastSquares> factorization_;
    MfsInfo info_;
    int threads_ = 1;
};

}  // namespace smap::volume
