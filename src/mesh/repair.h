// smap mesh: safe repairs of input meshes (see SMAP_REPAIR_* in smap.h).
//
// Each repair keeps the surface's shape: removing unreferenced vertices, welding duplicates
// within a tolerance, dropping degenerate or duplicate faces, and orienting an orientable mesh
// consistently. Vertex and corner channels follow the elements they belong to.
#pragma once

#include "mesh/validation.h"

namespace smap {

// Returns the repaired copy; appends one human-readable line per repair done to *report.
Mesh repair_mesh(const Mesh& mesh, const MeshOptions& options, std::string* report);

}  // namespace smap
