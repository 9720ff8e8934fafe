#include "location/disk_walk.h"

#include "core/error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace smap::location {

namespace {

// Coordinates within this of 0 count as inside: a point on a shared edge lies in both faces,
// and rounding must not send the walk back and forth across it.
constexpr double kInsideTolerance = 1e-12;
// Only the entry edge violated: both faces put the point beyond their shared edge, which only
// rounding does to a point on it.
constexpr double kEdgeRounding = 1e-9;

std::array<double, 3> clamped(std::array<double, 3> w) {
    double sum = 0.0;
    for (double& x : w) sum += (x = std::max(0.0, x));
    if (sum > 0.0)
        for (double& x : w) x /= sum;
    return w;
}

}  // namespace

WalkResult walk_to(const DiskTiling& tiling, Complex point, int face, const Moebius& frame, int max_steps,
                   std::vector<int>* visited) {
    if (face < 0 || face >= tiling.face_count())
        fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, "walk: start face " + std::to_string(face) + " out of range");
    WalkResult best;
    best.violation = std::numeric_limits<double>::infinity();
    Moebius current = frame;
    int came_through = -1;  // corner of the current face's entry edge
    for (int step = 0; step <= max_steps; ++step) {
        const std::array<double, 3> w =
            uniformization::barycentric_coordinates(tiling.geometry(), tiling.corners(face), current.inverse()(point));
        int worst = -1;
        double most_negative = -kInsideTolerance;
        for (int k = 0; k < 3; ++k) {
            if (std::isnan(w[size_t(k)])) fail(SMAP_ERROR_NUMERICAL, "walk: degenerate face " + std::to_string(face));
            // Edge opposite corner k runs from corner k + 1 to k + 2.
            const int edge = (k + 1) % 3;
            if (w[size_t(k)] < most_negative && edge != came_through) most_negative = w[size_t(k)], worst = k;
        }
        const double violation = std::max(0.0, -*std::min_element(w.begin(), w.end()));
        if (violation < best.violation) {
            best.face = face;
            best.barycentric = clamped(w);
            best.frame = current;
            best.violation = violation;
            best.steps = step;
        }
        if (worst < 0) {
            // Inside, or only the entry edge is violated (rounding on the shared edge).
            best.face = face;
            best.barycentric = clamped(w);
            best.frame = current;
            best.found = violation <= kEdgeRounding;
            best.violation = best.found ? 0.0 : violation;
            best.steps = step;
            if (best.found) return best;
            break;
        }
        const int edge = (worst + 1) % 3;
        const TilingCrossing next = tiling.cross(face, edge);
        if (next.face < 0) break;  // the point lies beyond the triangulation's boundary
        // The entry edge in the neighbour: the corner whose edge leads back to this face.
        current = current * next.change;
        const int previous = face;
        face = next.face;
        if (visited) visited->push_back(face);
        came_through = -1;
        for (int k = 0; k < 3; ++k)
            if (tiling.cross(face, k).face == previous) {
                came_through = k;
                break;
            }
    }
    best.found = false;
    return best;
}

}  // namespace smap::location
