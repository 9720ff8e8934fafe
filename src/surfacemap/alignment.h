// smap surfacemap: aligning the sphere maps of two genus-0 surfaces.
//
// Conformal sphere maps are unique up to Moebius transformations of the sphere; the conformal
// module already removes all but rotations by centring (area-weighted centre of mass of the
// image at the origin). What is left is chosen here:
//
//  - Landmarks (pairs of source and target vertices): with three or more pairs, the Moebius
//    transformation fitted by least squares (moebius.h; exact for three pairs); with one or two,
//    the default below. Then the source landmarks are carried onto the target landmarks exactly
//    by a warp of the sphere: a composition of compactly supported twists, each one a
//    diffeomorphism (its step is at most half its support radius, where the bump's slope keeps
//    the Jacobian positive) and with pairwise disjoint supports, so the aligned sphere map stays
//    a bijection and every landmark pair lands on the same point.
//  - Default, without landmarks: centring plus principal axes. Each sphere map's rotation is
//    first undone (the orthogonal polar factor of the area-weighted linear fit x ~ c + C s of the
//    surface over its sphere map turns sphere directions into directions of the surface's own
//    frame), then the source frame is turned onto the target frame by the rotation W between
//    the surfaces' principal axes (eigenvectors of the area covariance, matched by rank, each
//    axis's sign given by the sign of the third moment along it; axes along which a surface is
//    symmetric take the sign that keeps W closest to the identity). When either surface has no
//    well-defined principal axes (two eigenvalues within 5% of the largest: a sphere, a surface
//    of revolution), W is the identity: the inputs' own poses are kept, which is what a pair of
//    models authored in the same pose needs.
#pragma once

#include "mesh/mesh.h"
#include "surfacemap/moebius.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace smap::surfacemap {

struct Landmark {
    int source_vertex = -1;
    int target_vertex = -1;
};

struct Alignment {
    std::vector<Vec3> source_sphere;  // the source's sphere map, aligned to the target's
    std::string method;               // "principal-axes", "moebius-landmarks", "landmark-warp"
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // default alignment (else identity)
    bool principal_axes_used = false;  // false: a surface had no distinct axes, poses kept
    Moebius moebius;                   // landmark alignment (else identity)
    double landmark_rms_residual = 0.0;  // chordal, after the Moebius fit, before the warp
    double landmark_max_residual = 0.0;
    int warp_steps = 0;
};

// Rotation R so that R * source_sphere lines up with target_sphere (default alignment above).
// *principal_axes_used tells whether the principal axes decided W.
Eigen::Matrix3d default_alignment_rotation(const Mesh& source, const std::vector<Vec3>& source_sphere,
                                           const Mesh& target, const std::vector<Vec3>& target_sphere,
                                           bool* principal_axes_used = nullptr);

// Moves points[moving[i]] onto targets[i] exactly, warping all points by the diffeomorphism
// described above; returns the number of steps. Throws SMAP_ERROR_NOT_CONVERGED if landmark
// paths collide (a source landmark would have to pass through another).
int warp_to_targets(std::vector<Vec3>& points, const std::vector<int>& moving, const std::vector<Vec3>& targets);

// Validates the landmarks (vertex indices in range, no vertex used twice on either side;
// SMAP_ERROR_INVALID_ARGUMENT naming the pair) and aligns as described above.
Alignment align_sphere_maps(const Mesh& source, std::vector<Vec3> source_sphere, const Mesh& target,
                            const std::vector<Vec3>& target_sphere, const std::vector<Landmark>& landmarks);

}  // namespace smap::surfacemap
