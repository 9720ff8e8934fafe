// smap topology: tree-cotree homology basis.
#include "topology/tree_cotree.h"

#include "mesh/connectivity.h"
#include "mesh/topology_summary.h"
#include "core/disjoint_sets.h"
#include "topology/intersection_number.h"
#include "topology/shortest_paths.h"

#include <numeric>
#include <string>

namespace smap::topology {

HomologyBasis homology_basis(const Mesh& surface, const HomologyOptions& options, const Progress& progress) {
    if (surface.face_count() == 0) fail(SMAP_ERROR_EMPTY_MESH, "homology_basis: the mesh has no faces");
    const Connectivity c(surface);
    const TopologySummary topology = summarize_topology(surface, c);
    if (topology.component_count != 1)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "homology_basis: the surface has " + std::to_string(topology.component_count) +
                                            " components; pass one at a time");
    HomologyBasis basis;
    basis.genus = int(topology.genus);
    basis.boundary_count = topology.boundary_loop_count;
    int root = options.root_vertex;
    if (root >= 0) {
        if (root >= surface.vertex_count() || c.is_isolated(root))
            fail(SMAP_ERROR_INVALID_ARGUMENT, "homology_basis: root vertex " + std::to_string(root) +
                                                  " is out of range or has no face");
    } else {
        root = surface.faces[0][0];
    }
    basis.root_vertex = root;
    const std::vector<double> lengths = edge_lengths(surface, c);
    const ShortestPathTree tree = dijkstra(c, lengths, {root});
    progress.report(0.5);
    std::vector<char> in_tree(size_t(c.edge_count()), 0);
    for (int v = 0; v < c.vertex_count(); ++v)
        if (tree.parent_edge[size_t(v)] >= 0) in_tree[size_t(tree.parent_edge[size_t(v)])] = 1;
    // Dual spanning tree over the faces plus one node (index F) for the outside.
    const int outside = c.face_count();
    DisjointSets dual(c.face_count() + 1);
    std::vector<int> leftover;
    for (int e = 0; e < c.edge_count(); ++e) {
        if (in_tree[size_t(e)]) continue;
        const int h = c.edge_halfedge(e);
        const int o = c.opposite(h);
        const int f1 = Connectivity::face_of(h);
        const int f2 = o < 0 ? outside : Connectivity::face_of(o);
        if (!dual.unite(f1, f2)) leftover.push_back(e);
    }
    for (int e : leftover) {
        const int h = c.edge_halfedge(e);
        std::vector<int> cycle = tree.path_to(c.from(h));
        const std::vector<int> back = tree.path_to(c.to(h));
        cycle.insert(cycle.end(), back.rbegin(), back.rend());
        basis.cycles.push_back(std::move(cycle));
    }
    const int expected = 2 * basis.genus + std::max(0, basis.boundary_count - 1);
    if (int(basis.cycles.size()) != expected)
        fail(SMAP_ERROR_INTERNAL, "homology_basis: " + std::to_string(basis.cycles.size()) + " cycles for genus " +
                                      std::to_string(basis.genus) + " with " + std::to_string(basis.boundary_count) +
                                      " boundary loops");
    // Boundary generators last when the intersection form tells them apart (a cycle meeting
    // every other one zero times algebraically is homologous to boundary loops).
    if (basis.boundary_count > 1) {
        const auto m = intersection_matrix(c, basis.cycles);
        std::vector<int> handles, boundaries;
        for (size_t i = 0; i < basis.cycles.size(); ++i) {
            bool isotropic = true;
            for (size_t j = 0; j < basis.cycles.size(); ++j) isotropic = isotropic && m[i][j] == 0;
            (isotropic ? boundaries : handles).push_back(int(i));
        }
        if (int(handles.size()) == 2 * basis.genus) {
            std::vector<std::vector<int>> ordered;
            for (int i : handles) ordered.push_back(std::move(basis.cycles[size_t(i)]));
            for (int i : boundaries) ordered.push_back(std::move(basis.cycles[size_t(i)]));
            basis.cycles = std::move(ordered);
        }
    }
    basis.handle_cycle_count = 2 * basis.genus;
    for (const auto& cycle : basis.cycles) basis.lengths.push_back(path_length(surface, cycle));
    progress.report(1.0);
    return basis;
}

}  // namespace smap::topology
