// smap conformal: distortion of a piecewise-linear map from a triangle mesh to the plane or to
// space (another surface, the unit sphere), per face and summarized (dissertation 5.6.1).
//
// The map sends vertex i of `source` to image[i]; each face is mapped affinely. Per face:
//  - dilatation D' = Gamma / gamma, the ratio of the Jacobian's singular values (1 = conformal);
//  - angle error, the largest change of a corner angle (radians);
//  - area ratio, (image area / total image area) / (source area / total source area), and the
//    area distortion max(ratio, 1 / ratio).
// Per map: area-weighted means (over the source) and maxima of these over non-degenerate faces,
// the harmonic (Dirichlet) energy 1/2 sum_f area_f |J_f|_F^2, the counts of flipped and of
// degenerate image triangles, boundary injectivity and a bijectivity verdict.
//
// Orientation of 3D images: a face is flipped when its image normal points against a reference
// normal. By default the reference is the radial direction (the image face's centroid), which is
// right for maps onto the unit sphere or any star-shaped target around the origin; maps onto
// other surfaces pass the target's normals per face in DistortionOptions::reference_normals.
//
// Bijectivity: for planar images, no flipped or degenerate face, boundary loops that are simple
// and pairwise disjoint, and an outer boundary turning counter-clockwise; for a closed mesh on
// the unit sphere, no flipped or degenerate face and a covering of degree one (the signed solid
// angles sum to 4 pi). For other 3D images the verdict is local: no flipped or degenerate face
// and no two boundary vertices with the same image.
#pragma once

#include "mesh/connectivity.h"
#include "mesh/mesh.h"

#include <vector>

namespace smap::conformal {

struct FaceDistortion {
    double dilatation = 1.0;   // Gamma / gamma; infinite for degenerate images
    double angle_error = 0.0;  // max over corners of |image angle - source angle|
    double area_ratio = 1.0;   // normalized image area over normalized source area
    bool flipped = false;
    bool degenerate = false;   // image triangle collapsed (gamma <= 1e-12 Gamma)
};

struct DistortionSummary {
    double mean_dilatation = 1.0;
    double max_dilatation = 1.0;
    double mean_angle_error = 0.0;
    double max_angle_error = 0.0;
    double mean_area_distortion = 1.0;
    double max_area_distortion = 1.0;
    double harmonic_energy = 0.0;
    int flipped_count = 0;
    int degenerate_count = 0;
    bool boundary_injective = true;
    bool bijective = true;
};

struct DistortionReport {
    std::vector<FaceDistortion> faces;
    DistortionSummary summary;
};

struct DistortionOptions {
    // For 3D images: one normal per face of the target surface where that face's image lies
    // (need not be unit). Empty: the radial direction.
    std::vector<Vec3> reference_normals;
    bool keep_per_face = true;  // false: only the summary is filled
};

DistortionReport measure_distortion(const Mesh& source, const Connectivity& connectivity,
                                    const std::vector<Vec2>& image, const DistortionOptions& options = {});
DistortionReport measure_distortion(const Mesh& source, const Connectivity& connectivity,
                                    const std::vector<Vec3>& image, const DistortionOptions& options = {});

// Whether the closed polylines (vertex loops into `points`) are simple and pairwise disjoint.
bool loops_are_simple_and_disjoint(const std::vector<std::vector<int>>& loops, const std::vector<Vec2>& points);

}  // namespace smap::conformal
