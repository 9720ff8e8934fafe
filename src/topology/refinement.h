// smap topology: a mesh that tracing refines by edge splits (dissertation 4.4.8 and 5.3.1).
//
// Tracing curves that must not touch each other needs room: where two blocked curves are
// joined by an edge (a "dangerous edge") no vertex path can pass between them, so the edge is
// split. A RefinableMesh applies batches of midpoint splits to the faces in place: faces keep
// their index (each split face keeps one piece, the other pieces are appended) and new vertices
// are appended, so the input's vertex and face order survive. Connectivity is rebuilt once per
// batch (linear time), which is far cheaper than one rebuild per split. Vertex channels are
// interpolated along the split edge; corner channels through the barycentric coordinates each
// piece keeps in the input face it came from, so texture seams stay exact.
#pragma once

#include "mesh/connectivity.h"
#include "mesh/mesh.h"

#include <array>
#include <cstdint>
#include <unordered_set>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace smap::topology {

// Key of the undirected edge (a, b) for hash sets.
inline uint64_t edge_key(int a, int b) {
    if (a > b) std::swap(a, b);
    return (uint64_t(uint32_t(a)) << 32) | uint64_t(uint32_t(b));
}

class RefinableMesh {
public:
    explicit RefinableMesh(const Mesh& input);

    const std::vector<Vec3>& positions() const { return positions_; }
    const std::vector<Face>& faces() const { return faces_; }
    const Connectivity& connectivity() const { return connectivity_; }
    int vertex_count() const { return int(positions_.size()); }
    int input_vertex_count() const { return input_vertex_count_; }
    // The input face that face f lies in.
    int face_origin(int f) const { return face_origin_[size_t(f)]; }

    // Splits every listed edge (vertex pairs joined by an edge; duplicates allowed) at its
    // midpoint and returns the new vertex of each entry. Throws SMAP_ERROR_INVALID_ARGUMENT for
    // a pair that is not an edge.
    std::vector<int> split_edges(const std::vector<std::pair<int, int>>& edges);

    // Euclidean length of every edge of connectivity(), in edge id order.
    std::vector<double> edge_lengths() const;

    // The refined mesh with the input's channels carried over.
    Mesh to_mesh() const;

private:
    Attributes input_vertex_attributes_;
    Attributes input_corner_attributes_;
    std::shared_ptr<const Image> texture_;
    std::string name_;
    int input_vertex_count_ = 0;
    std::vector<Vec3> positions_;
    std::vector<Face> faces_;
    struct Origin {
        int a = -1, b = -1;  // a new vertex is the midpoint of a and b
    };
    std::vector<Origin> vertex_origin_;      // per vertex created by a split
    std::vector<int> face_origin_;           // input face each face lies in
    std::vector<std::array<Vec3, 3>> face_barycentric_;  // corners in the input face's barycentric coordinates
    Connectivity connectivity_;
};

// Dangerous-edge splitting (section 4.4.8, figure 19), limited to where it is needed: the edges
// to split so that a vertex path from `source` can reach a target without entering blocked
// vertices. An edge is dangerous if it is not in `kept` and both ends are blocked (or one is
// the source: splitting it gives the source a new free neighbour). The search runs on the
// vertices and the midpoints of dangerous edges, a midpoint being adjacent to the apexes of its
// two faces and to the other dangerous midpoints there, so it finds the shortest route through
// existing free vertices and through splits, and only that route's dangerous edges are
// returned. Targets are vertices, or edges whose midpoint counts as arriving (`target_edges`,
// vertex pairs). `found` is false if there is no route at all (the blocked vertices separate
// the source from every target topologically); the result is empty if the route needs no split.
std::vector<std::pair<int, int>> edges_to_open(const RefinableMesh& mesh, const std::vector<char>& blocked, int source,
                                               const std::vector<int>& target_vertices,
                                               const std::vector<std::pair<int, int>>& target_edges,
                                               const std::unordered_set<uint64_t>& kept, bool& found);

// Splits every dangerous edge at once (section 4.4.8 before tracing between close boundaries):
// the edges that are not boundary edges, not on a kept curve, and join two blocked vertices.
// Returns the refined mesh (the input's vertices first, as RefinableMesh) with `blocked`
// extended to it (new vertices free) and the number of edges split.
struct DangerousSplit {
    Mesh mesh;
    std::vector<char> blocked;
    int split_count = 0;
};
DangerousSplit split_dangerous_edges(const Mesh& mesh, const std::vector<char>& blocked,
                                     const std::vector<std::vector<int>>& kept_curves = {});

}  // namespace smap::topology
