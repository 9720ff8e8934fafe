// smap mesh: a point on a triangle mesh, given as a face and barycentric coordinates, and the
// answer of a point query (location/).
//
// Barycentric coordinates (b0, b1, b2) weight corners 0, 1, 2 of the face; they are >= 0 and sum
// to 1 for a point of the face. A vertex is a SurfacePoint too: any face around it with the
// coordinate of its corner set to 1.
#pragma once

#include "mesh/mesh.h"

#include <vector>

namespace smap {

struct SurfacePoint {
    int face = -1;
    Vec3 bary = Vec3(1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0);
};

// Where a query landed: a point, and whether a face contained the query. A locator that finds
// no containing face (a folded domain leaves gaps) returns the face nearest to containing it,
// clamped into it, so callers can count such misses instead of failing.
struct Location {
    SurfacePoint point;
    bool inside = true;
};

inline Vec3 position_of(const Mesh& mesh, const SurfacePoint& p) {
    const Face& f = mesh.faces[size_t(p.face)];
    return p.bary[0] * mesh.positions[size_t(f[0])] + p.bary[1] * mesh.positions[size_t(f[1])] +
           p.bary[2] * mesh.positions[size_t(f[2])];
}

// Interpolates per-vertex values `values` (one per vertex) at p.
inline Vec3 interpolate(const std::vector<Vec3>& values, const Face& f, const Vec3& bary) {
    return bary[0] * values[size_t(f[0])] + bary[1] * values[size_t(f[1])] + bary[2] * values[size_t(f[2])];
}

// Barycentric coordinates of x in the plane of triangle (p0, p1, p2), for a point that lies in
// it (the projection of x otherwise); the centroid's for a degenerate triangle.
Vec3 barycentric_in_plane(const Vec3& x, const Vec3& p0, const Vec3& p1, const Vec3& p2);

// For each vertex, a SurfacePoint at that vertex (the first face that has it as a corner).
// Vertices no face uses get face -1.
std::vector<SurfacePoint> vertex_points(const Mesh& mesh);

}  // namespace smap
