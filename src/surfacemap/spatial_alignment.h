// smap surfacemap: laying one surface over another in space, for maps whose first
// correspondence is by proximity (the initial map of genus >= 2 surfaces, hyperbolic_map.h).
//
// The similarity x -> scale R (x - c_source) + c_target with the centroids and scale of the two
// surfaces' areas (scale = sqrt(target area / source area)) and the rotation R that minimizes
// the symmetric closest-point distance: candidates are the identity (the poses as authored) and
// the 24 rotations taking the source's principal axes onto the target's in any order with any
// signs; the three best are refined by iterated closest points (Kabsch rotation and centroid
// shift, 20 rounds), and the lowest distance wins, the pose-keeping candidate when within 5% of
// the best (shapes the distance cannot tell apart keep their authored poses).
#pragma once

#include "mesh/mesh.h"

#include <Eigen/Core>

#include <string>

namespace smap::surfacemap {

struct SpatialAlignment {
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    double scale = 1.0;
    Vec3 source_centroid = Vec3::Zero(), target_centroid = Vec3::Zero();
    // Root mean square of the closest-point distances both ways, over the target's bounding-box
    // diagonal: 0 for a copy of the target, a few thousandths for a remeshed copy.
    double relative_distance = 0.0;
    std::string candidate;  // "poses kept" or "principal axes 0->+1 1->-0 2->+2"
    Vec3 apply(const Vec3& x) const { return target_centroid + scale * (rotation * (x - source_centroid)); }
};

SpatialAlignment align_in_space(const Mesh& source, const Mesh& target);

}  // namespace smap::surfacemap
