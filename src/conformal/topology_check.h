// smap conformal: checks that a mesh has the topology a map needs, with messages naming what
// was found ("sphere map needs a closed genus-0 surface; got genus 1, 0 boundary loops,
// 1 component").
#pragma once

#include "mesh/connectivity.h"
#include "mesh/mesh.h"

#include <string>

namespace smap::conformal {

// Throws SMAP_ERROR_WRONG_TOPOLOGY unless the mesh is one connected component of the given
// genus with the given number of boundary loops and no unused vertex. `what` names the map
// and the surface it needs, e.g. "sphere map needs a closed genus-0 surface".
void require_topology(const Mesh& mesh, const Connectivity& connectivity, int genus, int boundary_loops,
                      const std::string& what);

}  // namespace smap::conformal
