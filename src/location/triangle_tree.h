// smap location: a bounding-volume hierarchy over a triangle soup, for closest points and the
// generalized winding number.
//
// The winding number w(q) is the signed solid angle of the surface seen from q over 4 pi: 1
// inside a closed outward-oriented surface, 0 outside, and a smooth value in between near holes
// or gaps, which is why thresholding it at 1/2 classifies points robustly even for meshes that
// are not perfectly watertight (Jacobson, Kavan and Sorkine-Hornung 2013). The fast evaluation
// treats a far cluster of triangles as one dipole: its area-weighted normal sum at its
// area-weighted centroid (the first term of the far-field expansion of Barill et al. 2018),
// used when the query is more than `beta` cluster radii away; nearer clusters are opened, and
// leaves are summed exactly with the Van Oosterom-Strackee solid-angle formula.
#pragma once

#include "mesh/mesh.h"

#include <limits>
#include <vector>

namespace smap::location {

struct ClosestPoint {
    double distance = std::numeric_limits<double>::infinity();
    int face = -1;  // -1 if no face lies within the query radius
    Vec3 point = Vec3::Zero();
};

class TriangleTree {
public:
    TriangleTree() = default;
    // Copies what it needs; faces index into positions. Degenerate faces are allowed (they have
    // no area and no solid angle).
    TriangleTree(const std::vector<Vec3>& positions, const std::vector<Face>& faces);

    // The closest point of the surface to q among points within max_distance (face -1 if none).
    ClosestPoint closest(const Vec3& q, double max_distance = std::numeric_limits<double>::infinity()) const;

    // Generalized winding number, hierarchical: with beta = 2 the first-order far field is off by
    // at most a few hundredths (measured on closed meshes), far from the 1/2 that separates
    // inside from outside.
    double winding_number(const Vec3& q, double beta = 2.0) const;
    // The same, summed exactly over every triangle (O(F) per query).
    double winding_number_exact(const Vec3& q) const;

    int face_count() const { return int(faces_.size()); }
    bool empty() const { return faces_.empty(); }

private:
    struct Node {
        Vec3 lo, hi;               // box of the node's triangles
        Vec3 dipole_center;        // area-weighted centroid
        Vec3 dipole_normal;        // sum of vector areas (half cross products)
        double radius = 0;         // of the ball around dipole_center containing the triangles
        int first = 0, count = 0;  // range in order_ (leaves)
        int left = -1, right = -1;
    };

    int build(int first, int count, std::vector<Vec3>& centroids);
    double leaf_solid_angle(const Node& node, const Vec3& q) const;

    std::vector<Vec3> positions_;
    std::vector<Face> faces_;
    std::vector<int> order_;  // triangles in leaf order
    std::vector<Node> nodes_;
};

// Signed solid angle of triangle (a, b, c) seen from q; positive when q is behind the triangle
// (on the side opposite to (b - a) x (c - a)).
double triangle_solid_angle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& q);

// Closest point to q on triangle (a, b, c).
Vec3 closest_point_on_triangle(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace smap::location
