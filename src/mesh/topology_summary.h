// smap mesh: topological invariants of a validated mesh.
#pragma once

#include "mesh/connectivity.h"
#include "mesh/mesh.h"

#include <vector>

namespace smap {

struct TopologySummary {
    int vertex_count = 0;       // referenced vertices only
    int edge_count = 0;
    int face_count = 0;
    int component_count = 0;
    int boundary_loop_count = 0;
    long euler_characteristic = 0;  // V - E + F
    long genus = 0;                 // (2 - chi - b) / 2 for one component; -1 for several
    bool orientable = true;         // a built Connectivity implies an oriented mesh
    int isolated_vertex_count = 0;
};

TopologySummary summarize_topology(const Mesh& mesh, const Connectivity& connectivity);

}  // namespace smap
