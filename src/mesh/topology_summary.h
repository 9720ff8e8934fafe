// smap mesh: topological invariants of a validated mesh.
#pragma once

#include "mesh/connectivity.h"
#include "mesh/mesh.h"

#include <optional>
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

// Topology as far as it is defined for faces that validation refused (indices must be in range;
// a face that repeats a vertex counts as a face but adds no edge from a vertex to itself), for
// reports on inputs that cannot become a Connectivity. Boundary loops and genus are undefined
// there; orientability is defined once every edge has at most two faces.
struct RawTopology {
    int referenced_vertices = 0;
    int edges = 0;
    int components = 0;
    long euler_characteristic = 0;
    std::optional<bool> orientable;
};

RawTopology summarize_raw_topology(const Mesh& mesh);

}  // namespace smap
