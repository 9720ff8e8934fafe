// smap location: walking to a point through a triangulation of the plane or the Poincare disk
// that is given face by face, each face in a frame of its own (dissertation 5.5).
//
// The universal cover of a fundamental domain is such a triangulation (a face of the domain in
// the frame of the copy it lies in: location/cover_location.h), and so is the image of a map
// into it (a source face's image laid out from one corner, its neighbours across the transition
// of the shared edge). A frame is a rigid motion M of the model: the face's corners are at
// M(corners(face)). Containment uses barycentric_coordinates, whose edges are geodesics, so a
// point on an edge belongs to both faces and nothing falls between them.
//
// The walk crosses, from each face, the edge facing the most negative coordinate, never straight
// back through the edge it came in by; it is a visibility walk, which reaches the point in every
// Delaunay triangulation and in practice in any (bounded by max_steps, then found = false with
// the face of least violation seen).
#pragma once

#include "uniformization/poincare_disk.h"

#include <array>
#include <vector>

namespace smap::location {

using uniformization::Geometry;
using uniformization::Moebius;

// The neighbour across an edge and its frame relative to the current face's: the neighbour's
// corners are at frame * change (corners(neighbour)). face = -1 where the triangulation ends.
struct TilingCrossing {
    int face = -1;
    Moebius change;
};

class DiskTiling {
public:
    virtual ~DiskTiling() = default;
    virtual Geometry geometry() const = 0;
    virtual int face_count() const = 0;
    virtual std::array<Complex, 3> corners(int face) const = 0;
    // Across the edge from corner `corner` to corner `corner + 1` of `face`.
    virtual TilingCrossing cross(int face, int corner) const = 0;
};

struct WalkResult {
    int face = -1;
    std::array<double, 3> barycentric = {1.0 / 3, 1.0 / 3, 1.0 / 3};  // clamped to >= 0, summing to 1
    Moebius frame;
    bool found = false;
    int steps = 0;
    double violation = 0.0;  // -(most negative coordinate) before clamping; 0 when found
};

// Walks from `face` in `frame` to the face containing `point`. With `visited`, appends every
// face the walk enters after `face` (consecutive ones share an edge): a path through the tiling
// whose projection is a face path on the surface (how a map's image curves are traced).
WalkResult walk_to(const DiskTiling& tiling, Complex point, int face, const Moebius& frame, int max_steps = 100000,
                   std::vector<int>* visited = nullptr);

}  // namespace smap::location
