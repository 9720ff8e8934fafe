// smap surfacemap: aligning the sphere maps of two genus-0 surfaces.
//
// Conformal sphere maps are unique up to Moebius transformations of the sphere; the conformal
// module already removes all but rotations by centring (area-weighted centre of mass of the
// image at the origin). What is left is chosen here:
//
//  - Landmarks (pairs of source and target vertices): with three or more pairs, the Moebius
//    transformation fitted by least squares (moebius.h; exact for three pairs); with two, the
//    rotation fitted to the two pairs by least squares; with one, the default below restricted
//    to rotations that carry the pair's source onto its target (each candidate turned the
//    shortest way onto it, the refinement turning about it only). Then the source landmarks are
//    carried onto the target landmarks exactly by a warp of the sphere: a composition of
//    compactly supported twists, each one a diffeomorphism (its step is at most half its support
//    radius, where the bump's slope keeps the Jacobian positive) and with pairwise disjoint
//    supports, so the aligned sphere map stays a bijection and every landmark pair lands on the
//    same point. Landmarks decide: the shape distance below only chooses the turn about a single
//    pair.
//
//  - Default, without landmarks: the rotation R of the sphere that minimizes a shape distance,
//    searched among candidates built from the surfaces' principal axes and then refined.
//
//    Shape distance d(R): the map sends source point x to the target point y(x) whose sphere
//    position is R times x's. Over an area-weighted sample of source vertices, both point sets
//    are centred and scaled to unit RMS radius, and the best similarity (rotation and scale,
//    Procrustes) is fitted from the source points to their images; the residual is the share of
//    the images' spread that no similarity explains. The same is done from a sample of target
//    vertices through the inverse, and d is the root of the mean of the two residuals: 0 for a
//    map between congruent surfaces that is the congruence (a mesh onto a rotated, scaled,
//    re-triangulated copy of itself), about the relative RMS misfit otherwise. It ignores the
//    surfaces' poses (a model and its rotated copy score alike), so it picks the correspondence,
//    not the pose.
//
//    Candidates, as rotations W between the surfaces' frames turned into sphere rotations
//    R = Q2^T W Q1 (Q: the orthogonal polar factor of the area-weighted linear fit x ~ c + C s of
//    a surface over its sphere map, which turns sphere directions into the surface's frame):
//      * "poses kept": W = I (the surfaces as they are authored);
//      * the 24 rotations taking the source's principal axes (eigenvectors of the area
//        covariance) onto the target's in any order and with any signs: which axis goes where
//        is decided by the distance, not by the eigenvalues' order, so near-equal moments and
//        near-symmetric shapes (whose third moments do not fix the signs) cost nothing;
//      * where a surface's axes are degenerate (two eigenvalues within 5% of the largest: an
//        axis of near-revolution), those 24 turned about the surface's distinct axis in steps of
//        15 degrees (the 24 already hold the quarter turns);
//      * where all three of a surface's eigenvalues are within 5% (a sphere, a cube, a bumpy
//        ball), or both surfaces have a degenerate pair, 1000 rotations spread evenly over all of
//        SO(3) (a super-Fibonacci sample, spacing about 15 degrees) as well.
//    All candidates are scored on 192 sample vertices per surface; the two best that are at
//    least 30 degrees apart and the pose-keeping one, each if its distance is within 0.05 of the
//    best, are refined by a pattern search over small rotations (from 8 degrees down to 0.25 on
//    the coarse sample, then down to 0.01 on 512 samples per surface). The lowest refined
//    distance wins, except that the pose-keeping rotation itself (unrefined) is kept when its
//    distance is within 5% of the best (shapes that the distance cannot tell apart, such as a
//    sphere onto any surface, keep their poses, as a pair of models authored in the same pose
//    needs).
//    The runner-up is the best other candidate at least 30 degrees from the choice: when its
//    distance is close to the winner's, the surfaces are (near-)symmetric and the choice was
//    close; both are reported (AlignmentChoice). Cost: about 0.1 s of CPU for distinct axes,
//    up to 0.9 s for two 50k-vertex surfaces that take the SO(3) sample (bench_transfer).
//
//    Measured (tests/surfacemap/test_genus0_alignment.cpp): onto rotated, scaled copies at
//    another resolution, near-symmetric shapes (spheroid, bumpy ball, rounded cube) err at most
//    0.1% of the diagonal; real meshes onto rotated, scaled, subdivided copies as little as the
//    rotation fitted to the known correspondence allows (spot 0.49% largest, 0.07% mean); the
//    rest is the difference between the two sphere maps, not the alignment.
//
//    A surface mapped onto itself (equal vertices, faces and sphere maps) is aligned by the
//    identity without a search (candidate "same surface", distance 0).
//
//    The search is symmetric: the pair is always searched in one canonical order (by vertex
//    count, face count, then coordinates) and the other order gets the inverse rotation, so the
//    map built from target to source is exactly the inverse of the map from source to target,
//    and a mesh mapped onto itself keeps the identity (up to rounding).
#pragma once

#include "mesh/mesh.h"
#include "surfacemap/moebius.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <cmath>
#include <string>
#include <vector>

namespace smap::surfacemap {

// Both alignments (on the sphere, and in space for surfaces of higher genus) keep the authored
// pose when its distance exceeds the best by less than this fraction: where the distance cannot
// tell the candidates apart, as for a sphere, they differ by the discretization's noise, a
// fraction of a percent.
inline constexpr double kPoseTie = 0.05;

struct Landmark {
    int source_vertex = -1;
    int target_vertex = -1;
};

// Area moments of a surface: its centroid and the eigenvectors of its area covariance.
enum class AxesKind { Distinct, OneDegeneratePair, AllEqual };
struct PrincipalAxes {
    Eigen::Matrix3d axes;  // columns, by decreasing eigenvalue, a rotation (determinant +1)
    Vec3 eigenvalues;
    // Two eigenvalues within 5% of the largest leave their axes undetermined.
    AxesKind kind = AxesKind::Distinct;
    int distinct_axis = -1;  // for OneDegeneratePair: the column that is well defined
    Vec3 centroid = Vec3::Zero();
    double area = 0.0;
};
// SMAP_ERROR_BAD_GEOMETRY for a surface of zero area.
PrincipalAxes principal_axes(const Mesh& mesh);

// How the default alignment chose its rotation: the report's evidence.
struct AlignmentChoice {
    std::string candidate;           // e.g. "principal axes 0->+1 1->-0 2->+2, turned 30 deg"
    double score = 0.0;              // shape distance d of the chosen rotation (after refinement)
    std::string runner_up;           // best candidate at least 30 degrees from the choice
    double runner_up_score = NAN;    // its distance (refined when it was among the refined)
    double refinement_degrees = 0.0; // how far the refinement turned the chosen candidate
    bool pose_kept = false;          // the pose-keeping candidate won (or tied within 5%)
    int candidates = 0;              // how many were scored
    std::string source_axes;         // "distinct", "one degenerate pair", "all equal" (or "not computed")
    std::string target_axes;
};

struct Alignment {
    std::vector<Vec3> source_sphere;  // the source's sphere map, aligned to the target's
    std::string method;               // "principal-axes", "moebius-landmarks", "landmark-warp"
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // default alignment (else identity)
    bool principal_axes_used = false;  // both surfaces had distinct principal axes
    AlignmentChoice choice;            // default alignment (else empty)
    Moebius moebius;                   // landmark alignment (else identity)
    double landmark_rms_residual = 0.0;  // chordal, after the Moebius fit, before the warp
    double landmark_max_residual = 0.0;
    int warp_steps = 0;
};

// Shape distance d(R) described above, on `samples` vertices per surface (all when fewer).
double shape_distance(const Mesh& source, const std::vector<Vec3>& source_sphere, const Mesh& target,
                      const std::vector<Vec3>& target_sphere, const Eigen::Matrix3d& rotation, int samples = 1024);

// Rotation R so that R * source_sphere lines up with target_sphere (default alignment above),
// with at most two landmark pairs pinned as described (SMAP_ERROR_INVALID_ARGUMENT for more, or
// for a vertex out of range); *choice (optional) says how it was chosen.
Eigen::Matrix3d default_alignment_rotation(const Mesh& source, const std::vector<Vec3>& source_sphere,
                                           const Mesh& target, const std::vector<Vec3>& target_sphere,
                                           const std::vector<Landmark>& landmarks = {},
                                           AlignmentChoice* choice = nullptr, bool* principal_axes_used = nullptr);

// Moves points[moving[i]] onto targets[i] exactly, warping all points by the diffeomorphism
// described above; returns the number of steps. Throws SMAP_ERROR_NOT_CONVERGED if landmark
// paths collide (a source landmark would have to pass through another).
int warp_to_targets(std::vector<Vec3>& points, const std::vector<int>& moving, const std::vector<Vec3>& targets);

// Vertex indices in range, no vertex used twice on either side; else SMAP_ERROR_INVALID_ARGUMENT
// naming the pair.
void check_landmarks(const std::vector<Landmark>& landmarks, int source_vertices, int target_vertices);

// Rotation-search primitives of the default alignment, shared with the shape comparison
// (signature/shape_distance.h).
// Orthogonal polar factor Q of the area-weighted least-squares fit x ~ c + C s of a surface over
// its sphere map: it turns sphere directions into the surface's frame.
Eigen::Matrix3d sphere_frame(const Mesh& mesh, const std::vector<Vec3>& sphere);
// The 24 proper signed permutation matrices: G(i, k) = +-1 takes axis k to axis i.
std::vector<Eigen::Matrix3d> signed_permutations();
// `count` rotations spread evenly over SO(3): the super-Fibonacci spiral of unit quaternions
// (Alexa, CVPR 2022).
std::vector<Eigen::Matrix3d> spread_rotations(int count);

struct RotationSearch {
    Eigen::Matrix3d rotation;
    double score = 0.0;
    int evaluations = 0;
};
// Pattern search over small rotations about `axes` (applied on the left), from first_step,
// halving the step when no move lowers objective(R), until it is below last_step or
// max_evaluations were spent; the result is re-orthonormalized.
template <class Objective>
RotationSearch pattern_search_rotation(const Objective& objective, const Eigen::Matrix3d& start,
                                       const std::vector<Vec3>& axes, double first_step, double last_step,
                                       int max_evaluations) {
    RotationSearch r{start, objective(start), 1};
    double step = first_step;
    while (!axes.empty() && step >= last_step && r.evaluations < max_evaluations) {
        bool moved = false;
        for (const Vec3& axis : axes)
            for (double sign : {1.0, -1.0}) {
                const Eigen::Matrix3d trial = Eigen::AngleAxisd(sign * step, axis).toRotationMatrix() * r.rotation;
                const double score = objective(trial);
                ++r.evaluations;
                if (score < r.score) {
                    r.rotation = trial;
                    r.score = score;
                    moved = true;
                }
            }
        if (!moved) step *= 0.5;
    }
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(r.rotation, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d U = svd.matrixU();
    if ((U * svd.matrixV().transpose()).determinant() < 0.0) U.col(2) *= -1.0;
    r.rotation = U * svd.matrixV().transpose();
    return r;
}

// Checks the landmarks (check_landmarks) and aligns as described above.
Alignment align_sphere_maps(const Mesh& source, std::vector<Vec3> source_sphere, const Mesh& target,
                            const std::vector<Vec3>& target_sphere, const std::vector<Landmark>& landmarks);

}  // namespace smap::surfacemap
