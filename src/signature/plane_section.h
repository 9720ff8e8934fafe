// smap signature: a ready-made curve for the signatures, where a plane through the surface's
// centroid cuts it.
//
// The plane passes through the area centroid, normal to one of the principal axes of the area
// moments (surfacemap/alignment.h's principal_axes, the ones the genus-0 alignment uses: axis 0
// of the largest moment, the surface's longest direction, to 2 of the smallest). The section is
// snapped to a vertex cycle: the boundary of the faces whose three corners are on the positive
// side (signed distance >= 0). Where that boundary would pass a vertex twice (two wedges of
// negative faces around it) the vertex is moved to the negative side, and again until no vertex
// is passed twice, so every cycle is simple; vertices on the surface's boundary count as negative,
// so no cycle touches it. Of several cycles (several sections, or islands) the longest is
// returned: a closed vertex cycle with the faces of the positive side on its left, consecutive
// vertices joined by an edge, the first one not repeated, as curve_signature takes it.
#pragma once

#include "mesh/mesh.h"

#include <vector>

namespace smap::signature {

// SMAP_ERROR_INVALID_ARGUMENT for an axis outside 0..2 or a plane that leaves no cycle (the
// message names the axis); SMAP_ERROR_BAD_GEOMETRY for a surface of zero area.
std::vector<int> plane_section_cycle(const Mesh& mesh, int axis);

}  // namespace smap::signature
