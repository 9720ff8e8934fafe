// smap volume: the source solid of a harmonic volumetric map by the method of fundamental
// solutions (chapter 6): source and collocation points, and the factorized coefficient matrix.
//
// Given the closed boundary of a solid M1, an MfsDomain
//  1. places source points outside M1 (section 6.3.1): by default on the offset surface at
//     distance offset_ratio * model size (0.1, section 6.3.7) and nearer to thin parts (below),
//     or only on the offset surface, or on a bounding sphere for comparison (figure 40(a)), or
//     at points the caller gives;
//  2. places collocation points on the boundary: a farthest-point subset of its vertices,
//     up to three times denser where the mean curvature radius is below the point spacing, up
//     to four times in front of near sources (and, if more points than vertices are asked, all
//     vertices and area samples);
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
// Sources (section 6.3.7, with the distance adapted to the shape). By default
// (FeatureAdaptive) the offset surface is joined by sources in front of thin parts: the inner
// medial radius h of every boundary vertex (feature_size.h) marks a part thinner than a third of
// the offset (a leg, an ear, a finger), whose boundary data varies on the scale of h and whose
// harmonic continuation reaches only about that far out. Such a vertex offers a candidate at
// 3 h along its normal (no nearer than a tenth of the offset); candidates are chosen by
// farthest points weighted by offset / distance, so that they are spaced in proportion to their
// distance as the offset surface's sources are to the offset (a source nearer than its
// neighbours are apart makes a bump between them), as many as that spacing needs up to a
// quarter of the sources; the offset surface keeps the rest. Collocation points there are up to
// four times closer (offset / distance). Measured by bench_volume_placement on the 14 closed
// meshes of ../shared/meshes up to 12k vertices, against the offset surface alone with the same
// counts, for 1 / |x - p| with p 2 h and 5 h outside eight thin vertices (largest error at the
// held-out points over the eight, relative to the field's largest value): better on 21 of 24
// (arm 4.1e-2 -> 8.9e-4, elephant 9.2e-2 -> 5.0e-3, screwdriver 0.94 -> 0.20), worse on spot at
// 2 h (0.36 -> 0.53) and bunny at 5 h (1.2e-3 -> 2.8e-3). Smooth data loses a little: the
// affine map comes back to at most 3.7e-6 of the size (1.8e-6 before), the harmonic polynomial
// map to 9.5e-5 of its displacement, within the 1e-5 and 1e-3 of reproduction.h. Meshes whose
// identity fit then misses 1e-5 at the default counts are refined (twice the points), which
// took bunny from 1.4 to 6.2 s and the horse from 0.5 to 5.8 s.
// Earlier attempts moved sources over thin parts to twice the part's half-thickness without
// denser spacing, and every mesh then missed the identity by 1.6e-3 to 0.13 of its size; tangent
// shrinking balls gave radii 8% short on an icosphere (feature_size.h).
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

enum class SourcePlacement { OffsetSurface = 0, BoundingSphere = 1, FeatureAdaptive = 2 };

const char* placement_name(SourcePlacement placement);

struct MfsOptions {
    SourcePlacement placement = SourcePlacement::FeatureAdaptive;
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
    SourcePlacement placement = SourcePlacement::FeatureAdaptive;
    bool custom_sources = false;
    double model_size = 0.0;        // bounding-box diagonal of the boundary
    double offset_distance = 0.0;   // offset placement
    double sphere_radius = 0.0;     // sphere placement
    int offset_component_count = 0;
    int offset_face_count = 0;
    int near_source_count = 0;         // feature-adaptive: sources in front of thin parts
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
