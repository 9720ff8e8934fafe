#include "mesh/topology_summary.h"

namespace smap {

TopologySummary summarize_topology(const Mesh& mesh, const Connectivity& c) {
    TopologySummary s;
    for (int v = 0; v < c.vertex_count(); ++v)
        if (c.is_isolated(v)) ++s.isolated_vertex_count;
    s.vertex_count = c.vertex_count() - s.isolated_vertex_count;
    s.edge_count = c.edge_count();
    s.face_count = c.face_count();
    std::vector<int> component;
    s.component_count = c.face_components(component);
    s.boundary_loop_count = int(c.boundary_loops().size());
    s.euler_characteristic = long(s.vertex_count) - long(s.edge_count) + long(s.face_count);
    s.genus = s.component_count == 1 ? (2 - s.euler_characteristic - s.boundary_loop_count) / 2 : -1;
    s.orientable = true;
    (void)mesh;
    return s;
}

}  // namespace smap
