// smap mesh: validation of input meshes and the safe repairs a caller may ask for.
//
// Every loader and every C ABI constructor passes its mesh through prepare_mesh, so all entry
// points agree on what a valid mesh is: non-empty, finite coordinates, indices in range, no
// degenerate or duplicate faces, manifold edges and vertices, consistent orientation.
#pragma once

#include "mesh/connectivity.h"
#include "mesh/mesh.h"

#include <string>
#include <vector>

namespace smap {

struct MeshOptions {
    uint32_t repair = 0;          // SMAP_REPAIR_* flags
    double weld_tolerance = 0.0;  // absolute
    double area_epsilon = 1e-14;  // relative to the squared bounding-box diagonal
};

// All problems found (up to max_problems), each with its own status and a message naming the
// element. Empty means valid.
std::vector<Problem> validate(const Mesh& mesh, const MeshOptions& options = {}, size_t max_problems = 64);

// Applies the requested repairs to a copy of `mesh`, validates the result, and returns it;
// throws Error with the first remaining problem. `report` receives one line per repair done.
Mesh prepare_mesh(const Mesh& mesh, const MeshOptions& options, std::string* report = nullptr);

}  // namespace smap
