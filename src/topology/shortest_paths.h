// smap topology: shortest paths on the edge graph of a mesh (dissertation 4.4.6 and 4.4.8).
//
// Dijkstra with any non-negative edge metric (indexed by Connectivity edge id), several
// sources, optional targets (the search stops once every target is settled) and blocked
// vertices that no path may enter. A blocked source or target is still allowed, as the end of
// a path: that is what tracing between two boundaries that are themselves blocked needs.
// O((V + E) log V) with a binary heap.
#pragma once

#include "core/progress.h"
#include "mesh/connectivity.h"
#include "mesh/mesh.h"

#include <limits>
#include <vector>

namespace smap::topology {

inline constexpr double kUnreachable = std::numeric_limits<double>::infinity();

// Euclidean length of every edge of `connectivity` (edge id order).
std::vector<double> edge_lengths(const Mesh& mesh, const Connectivity& connectivity);

struct DijkstraOptions {
    std::vector<int> targets;       // stop when all are settled; empty: settle everything reachable
    std::vector<char> blocked;      // per vertex, non-zero: may not be entered (empty: none)
    std::vector<double> source_offsets;  // optional start distance per source (empty: all 0)
    bool stop_at_first_target = false;   // stop when any target is settled
};

struct ShortestPathTree {
    std::vector<double> distance;  // per vertex, kUnreachable if not reached
    std::vector<int> parent;       // per vertex, previous vertex on its shortest path; -1 at sources / unreached
    std::vector<int> parent_edge;  // per vertex, edge id to the parent; -1 at sources / unreached
    std::vector<int> source;       // per vertex, index into the sources list it grew from; -1 if unreached
    bool reached(int v) const { return distance[size_t(v)] < kUnreachable; }
    // Vertex path from the vertex's source to v (empty if v was not reached).
    std::vector<int> path_to(int v) const;
};

// Throws SMAP_ERROR_INVALID_ARGUMENT for a source or target out of range, a metric of the
// wrong size, or a negative or non-finite edge weight (naming the edge).
ShortestPathTree dijkstra(const Connectivity& connectivity, const std::vector<double>& edge_weights,
                          const std::vector<int>& sources, const DijkstraOptions& options = {},
                          const Progress& progress = {});

// Shortest vertex path from any of `from` to any of `to` (first vertex in `from`, last in
// `to`), avoiding blocked vertices in between. Empty if there is none.
std::vector<int> shortest_path(const Connectivity& connectivity, const std::vector<double>& edge_weights,
                               const std::vector<int>& from, const std::vector<int>& to,
                               const std::vector<char>& blocked = {});

// Shortest vertex path from a vertex of `from` to one of `to` with at least one vertex between
// them and no blocked vertex in its interior (the ends may be blocked, as boundary vertices
// are): where the two sets touch, a plain shortest path may be the single edge between them.
// An empty `blocked` blocks nothing. Empty if there is none.
std::vector<int> shortest_interior_path(const Connectivity& connectivity, const std::vector<double>& edge_weights,
                                        const std::vector<int>& from, const std::vector<int>& to,
                                        const std::vector<char>& blocked);

// Sum of Euclidean edge lengths along a vertex path.
double path_length(const Mesh& mesh, const std::vector<int>& path);

}  // namespace smap::topology
