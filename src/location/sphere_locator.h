// smap location: point location on a triangulated unit sphere.
//
// Input: unit vectors (a mesh's sphere map) and the faces over them. A query direction d is
// located in the spherical triangle that contains it, with the barycentric coordinates of the
// central projection: d is proportional to b0 v0 + b1 v1 + b2 v2, so locating a point made by
// normalizing such a combination gives back exactly those coordinates (up to rounding).
//
// Acceleration: a cube-map grid. Each of the six cube faces carries a k x k grid of cells; a
// spherical triangle is listed in the cells its gnomonic projection covers. The gnomonic
// projection maps great-circle arcs to straight segments, so a triangle's projected bounding
// box bounds it exactly. Triangles wider than 15 degrees (too large for the per-face test to be
// conservative) go to a short list checked on every query. With k^2 about F / 12 a cell holds a
// few triangles: construction is O(F) and a query O(1) expected.
//
// Containment is decided by exact orientation predicates (mesh/predicates.h), so it holds on the
// tiny triangles of a sphere map that squeezes a protrusion (edges of 1e-7 and less), and a
// vertex's own direction is found on its own triangles, at barycentric coordinates (1, 0, 0).
// Folded sphere maps (overlapping or inverted triangles) leave some directions covered twice or
// not at all; the query then returns the candidate nearest to containing d, clamped into it,
// and says so (`inside` false), so callers can count such misses instead of failing.
#pragma once

#include "mesh/mesh.h"
#include "mesh/surface_point.h"

#include <vector>

namespace smap::location {

class SphereLocator {
public:
    SphereLocator() = default;
    // `directions` are unit vectors (one per vertex); faces index them.
    SphereLocator(const std::vector<Vec3>& directions, const std::vector<Face>& faces);

    Location locate(const Vec3& direction) const;

    int cells_per_side() const { return k_; }
    size_t large_triangle_count() const { return large_.size(); }

private:
    // Score of face f for direction d: the smallest barycentric coordinate (>= 0 exactly when
    // *contains), with the coordinates in *bary; -infinity if d is on the far hemisphere.
    double score(int f, const Vec3& d, Vec3* bary, bool* contains) const;
    int cell_of(const Vec3& d, int* cube_face, int* i, int* j) const;

    struct Candidate {
        double score;
        int face;
        Vec3 bary;
        bool contains;
    };
    // Replaces `best` by face f if f contains d or scores higher; true when f contains d.
    bool consider(int f, const Vec3& d, Candidate& best) const;
    bool scan_cell(int cell, const Vec3& d, Candidate& best) const;

    std::vector<Vec3> directions_;
    std::vector<Face> faces_;
    int k_ = 1;
    std::vector<int> cell_start_;  // CSR over 6 * k * k cells
    std::vector<int> cell_faces_;
    std::vector<int> large_;  // faces checked on every query
};

}  // namespace smap::location
