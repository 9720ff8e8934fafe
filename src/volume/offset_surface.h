// smap volume: the outer offset surface of a solid, {p outside M : dist(p, boundary) = d}.
//
// Section 6.3.1 places the MFS source points on this surface. It is the zero set of
// g(p) = sdist(p) - d, contoured by marching tetrahedra (mesh/implicit_surface.h) on a grid of
// cell size d / 2. Two facts make that cheap and safe:
//  - Only the sign of g matters away from the surface, and g < 0 wherever the unsigned
//    distance is below d, inside or outside; so the inside test (a winding number) is needed
//    only where the distance is at least d, and the distance query can stop at d + 2 cells.
//  - A grid tetrahedron has diameter sqrt(3) d / 2 < d, so a tetrahedron with a positive corner
//    (distance > d there) lies entirely outside the solid: every point of the polygonized
//    surface is outside M, at distance at least (1 - sqrt(3) / 2) d from its boundary.
// Surfaces of a hollow solid's cavities come out as further components, facing the cavity.
#pragma once

#include "core/progress.h"
#include "volume/solid.h"

#include <vector>

namespace smap::volume {

struct OffsetSurface {
    Mesh mesh;                        // oriented away from the solid; may have several components
    double distance = 0.0;
    double cell_size = 0.0;
    int component_count = 0;
    std::vector<int> face_component;  // per face of mesh
};

// Throws SMAP_ERROR_INVALID_ARGUMENT if distance is not positive or the grid would need more
// than max_cells cells along an axis (an offset far smaller than the model).
OffsetSurface offset_surface(const Solid& solid, double distance, const Progress& progress = {},
                             int max_cells = 256);

}  // namespace smap::volume
