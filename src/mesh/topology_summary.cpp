#include "mesh/topology_summary.h"

#include "core/disjoint_sets.h"
#include "core/error.h"
#include "mesh/repair.h"

#include <algorithm>
#include <utility>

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

RawTopology summarize_raw_topology(const Mesh& mesh) {
    RawTopology t;
    const int nv = mesh.vertex_count(), nf = mesh.face_count();
    DisjointSets vertices(nv);
    std::vector<char> referenced(size_t(nv), 0);
    std::vector<std::pair<int, int>> sides;  // (lower, upper) endpoint of each face side
    sides.reserve(3 * size_t(nf));
    for (const Face& face : mesh.faces)
        for (int k = 0; k < 3; ++k) {
            const int a = face[size_t(k)], b = face[size_t((k + 1) % 3)];
            referenced[size_t(a)] = 1;
            vertices.unite(a, b);
            if (a != b) sides.emplace_back(std::min(a, b), std::max(a, b));
        }
    std::sort(sides.begin(), sides.end());
    bool every_edge_has_at_most_two_faces = true;
    for (size_t i = 0; i < sides.size();) {
        size_t j = i + 1;
        while (j < sides.size() && sides[j] == sides[i]) ++j;
        ++t.edges;
        if (j - i > 2) every_edge_has_at_most_two_faces = false;
        i = j;
    }
    for (int v = 0; v < nv; ++v) {
        if (!referenced[size_t(v)]) continue;
        ++t.referenced_vertices;
        if (vertices.find(v) == v) ++t.components;
    }
    t.euler_characteristic = long(t.referenced_vertices) - long(t.edges) + long(nf);
    if (every_edge_has_at_most_two_faces) {
        // With at most two faces per edge, orientability is exactly whether the orientation
        // repair finds a consistent choice of face orientations.
        MeshOptions orient_only;
        orient_only.repair = SMAP_REPAIR_ORIENT;
        try {
            repair_mesh(mesh, orient_only, nullptr);
            t.orientable = true;
        } catch (const Error& e) {
            if (e.status() == SMAP_ERROR_NON_ORIENTABLE) t.orientable = false;
        }
    }
    return t;
}

}  // namespace smap
