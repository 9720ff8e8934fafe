// smap topology: cut along a system of loops into one 4g-gon.
#include "topology/cut_to_disk.h"

#include "mesh/editing.h"
#include "mesh/topology_summary.h"

#include <string>
#include <unordered_map>

namespace smap::topology {

namespace {

uint64_t directed_key(int a, int b) { return (uint64_t(uint32_t(a)) << 32) | uint64_t(uint32_t(b)); }

}  // namespace

DiskCut cut_to_disk(const SystemOfLoops& loops, const Progress& progress) {
    const std::string problem = check_system_of_loops(loops);
    if (!problem.empty()) fail(SMAP_ERROR_INVALID_ARGUMENT, "cut_to_disk: not a system of loops: " + problem);
    if (loops.loops.empty())
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "cut_to_disk: no loops (a genus-0 surface is cut by nothing)");
    const Mesh& mesh = loops.mesh;
    const Connectivity connectivity(mesh);
    // Directed loop edge -> (loop index, +1); the reverse direction -> (loop index, -1).
    std::unordered_map<uint64_t, std::pair<int, int>> along;
    std::vector<int> cut_edges;
    for (size_t i = 0; i < loops.loops.size(); ++i) {
        const std::vector<int>& loop = loops.loops[i];
        for (size_t k = 1; k < loop.size(); ++k) {
            along[directed_key(loop[k - 1], loop[k])] = {int(i), +1};
            along[directed_key(loop[k], loop[k - 1])] = {int(i), -1};
            cut_edges.push_back(find_edge(connectivity, loop[k - 1], loop[k]));
        }
    }
    progress.report(0.2);
    MeshEdit cut = cut_along_edges(mesh, connectivity, cut_edges);
    progress.report(0.6);

    DiskCut result;
    result.disk = std::move(cut.mesh);
    result.disk_to_surface = std::move(cut.vertex_to_original);
    const Connectivity disk_connectivity(result.disk);
    const TopologySummary summary = summarize_topology(result.disk, disk_connectivity);
    // The surface's own holes survive the cut: one polygon plus them.
    const int holes = summarize_topology(mesh, connectivity).boundary_loop_count;
    if (summary.component_count != 1 || summary.boundary_loop_count != 1 + holes ||
        summary.euler_characteristic != 1 - holes)
        fail(SMAP_ERROR_WRONG_TOPOLOGY,
             "cut_to_disk: cutting along the loops gives " + std::to_string(summary.component_count) +
                 " components, " + std::to_string(summary.boundary_loop_count) +
                 " boundary loops and Euler characteristic " + std::to_string(summary.euler_characteristic) +
                 " instead of one disk" + (holes ? " with " + std::to_string(holes) + " holes" : std::string()) +
                 " (the loops are not independent in homology)");
    // The polygon is the boundary loop through the copies of the base point.
    std::vector<int> boundary;
    for (const std::vector<int>& loop : disk_connectivity.boundary_vertex_loops())
        for (int v : loop)
            if (result.disk_to_surface[size_t(v)] == loops.base_vertex) boundary = loop;
    size_t first = 0;
    while (first < boundary.size() && result.disk_to_surface[size_t(boundary[first])] != loops.base_vertex) ++first;
    result.boundary.assign(boundary.begin() + long(first), boundary.end());
    result.boundary.insert(result.boundary.end(), boundary.begin(), boundary.begin() + long(first));
    const size_t n = result.boundary.size();
    for (size_t k = 0; k < n; ++k)
        if (result.disk_to_surface[size_t(result.boundary[k])] == loops.base_vertex) result.corners.push_back(int(k));
    const size_t sides = result.corners.size();
    if (sides != 2 * loops.loops.size())
        fail(SMAP_ERROR_INTERNAL, "cut_to_disk: the boundary passes the base point " + std::to_string(sides) +
                                      " times instead of " + std::to_string(2 * loops.loops.size()));
    for (size_t s = 0; s < sides; ++s) {
        const size_t begin = size_t(result.corners[s]);
        const size_t end = s + 1 < sides ? size_t(result.corners[s + 1]) : n;
        int loop = -1, sign = 0;
        for (size_t k = begin; k < end; ++k) {
            const int a = result.disk_to_surface[size_t(result.boundary[k])];
            const int b = result.disk_to_surface[size_t(result.boundary[(k + 1) % n])];
            auto it = along.find(directed_key(a, b));
            if (it == along.end() || (loop >= 0 && it->second != std::make_pair(loop, sign)))
                fail(SMAP_ERROR_INTERNAL, "cut_to_disk: side " + std::to_string(s) + " does not follow one loop");
            loop = it->second.first;
            sign = it->second.second;
        }
        result.side_loop.push_back(loop);
        result.side_sign.push_back(sign);
    }
    result.side_partner.assign(sides, -1);
    for (size_t s = 0; s < sides; ++s)
        for (size_t t = 0; t < sides; ++t)
            if (t != s && result.side_loop[t] == result.side_loop[s] && result.side_sign[t] == -result.side_sign[s])
                result.side_partner[s] = int(t);
    for (size_t s = 0; s < sides; ++s)
        if (result.side_partner[s] < 0)
            fail(SMAP_ERROR_INTERNAL, "cut_to_disk: side " + std::to_string(s) + " has no partner");
    progress.report(1.0);
    return result;
}

}  // namespace smap::topology
