// smap mesh: half-edge connectivity of a manifold, consistently oriented triangle mesh.
//
// Half-edges are implicit in the face array: half-edge h = 3 * f + k runs from corner k of face
// f to corner k + 1, so face, next and prev are arithmetic and only `opposite` is stored.
// Building it validates the mesh (non-manifold edges and vertices, inconsistent orientation,
// duplicate faces) in linear time; it is rebuilt after every topological edit, which is cheap
// (about 60 ms per million triangles) and keeps edits simple and safe.
#pragma once

#include "mesh/mesh.h"

#include <smap.h>

#include <string>
#include <vector>

namespace smap {

struct Problem {
    smap_status status;
    std::string message;
};

class Connectivity {
public:
    Connectivity() = default;
    // Throws Error (the first problem found) if the faces are not a manifold oriented surface.
    Connectivity(const std::vector<Face>& faces, int vertex_count);
    explicit Connectivity(const Mesh& mesh) : Connectivity(mesh.faces, mesh.vertex_count()) {}

    // Collects up to max_problems problems instead of throwing; the result is usable only if
    // `problems` stays empty.
    static Connectivity build_collecting(const std::vector<Face>& faces, int vertex_count,
                                         std::vector<Problem>& problems, size_t max_problems = 64);

    int vertex_count() const { return vertex_count_; }
    int face_count() const { return int(faces_.size()); }
    int halfedge_count() const { return 3 * face_count(); }
    int edge_count() const { return int(edge_halfedge_.size()); }

    static int face_of(int h) { return h / 3; }
    static int next(int h) { return h - h % 3 + (h % 3 + 1) % 3; }
    static int prev(int h) { return h - h % 3 + (h % 3 + 2) % 3; }
    int from(int h) const { return faces_[size_t(h / 3)][size_t(h % 3)]; }
    int to(int h) const { return faces_[size_t(h / 3)][size_t((h % 3 + 1) % 3)]; }
    // Vertex opposite to half-edge h in its face.
    int apex(int h) const { return faces_[size_t(h / 3)][size_t((h % 3 + 2) % 3)]; }
    int opposite(int h) const { return opposite_[size_t(h)]; }  // -1 on the boundary
    bool is_boundary_halfedge(int h) const { return opposite_[size_t(h)] < 0; }
    int edge_of(int h) const { return halfedge_edge_[size_t(h)]; }
    // A half-edge of edge e; for boundary edges the one that has a face (the only one).
    int edge_halfedge(int e) const { return edge_halfedge_[size_t(e)]; }
    bool is_boundary_edge(int e) const { return opposite_[size_t(edge_halfedge_[size_t(e)])] < 0; }

    // An outgoing half-edge of v: for boundary vertices the boundary one, so that rotating
    // counter-clockwise with rotate_ccw visits the whole fan. -1 for isolated vertices.
    int vertex_halfedge(int v) const { return vertex_halfedge_[size_t(v)]; }
    bool is_boundary_vertex(int v) const {
        const int h = vertex_halfedge_[size_t(v)];
        return h >= 0 && opposite_[size_t(h)] < 0;
    }
    bool is_isolated(int v) const { return vertex_halfedge_[size_t(v)] < 0; }
    // Next outgoing half-edge counter-clockwise around from(h); -1 when the fan ends at a boundary.
    int rotate_ccw(int h) const { return opposite_[size_t(prev(h))]; }

    // Calls fn(h) for every outgoing half-edge of v, counter-clockwise. For a boundary vertex
    // the last target reached through fn is not the far boundary neighbour: use
    // for_each_neighbor for the complete one-ring.
    template <class F>
    void for_each_outgoing(int v, F&& fn) const {
        const int start = vertex_halfedge_[size_t(v)];
        if (start < 0) return;
        int h = start;
        do {
            fn(h);
            h = rotate_ccw(h);
        } while (h >= 0 && h != start);
    }
    // Calls fn(u) for every neighbour u of v, counter-clockwise (boundary vertices included).
    template <class F>
    void for_each_neighbor(int v, F&& fn) const {
        const int start = vertex_halfedge_[size_t(v)];
        if (start < 0) return;
        int h = start;
        for (;;) {
            fn(to(h));
            const int p = prev(h);
            h = opposite_[size_t(p)];
            if (h < 0) {
                fn(from(p));
                return;
            }
            if (h == start) return;
        }
    }
    int valence(int v) const;

    // Boundary loops, each as its boundary half-edges in order (to(h[i]) == from(h[i+1])).
    // Boundary half-edges have the surface on their left, so outer boundaries run
    // counter-clockwise seen from the front.
    std::vector<std::vector<int>> boundary_loops() const;
    // The same loops as vertex sequences.
    std::vector<std::vector<int>> boundary_vertex_loops() const;
    // Next boundary half-edge along the loop after boundary half-edge h.
    int next_boundary(int h) const;

    // Connected components of faces: component id per face; returns the count.
    int face_components(std::vector<int>& component_of_face) const;

    const std::vector<Face>& faces() const { return faces_; }

private:
    void build(std::vector<Problem>* problems, size_t max_problems);

    int vertex_count_ = 0;
    std::vector<Face> faces_;
    std::vector<int> opposite_;
    std::vector<int> halfedge_edge_;
    std::vector<int> edge_halfedge_;
    std::vector<int> vertex_halfedge_;
};

}  // namespace smap
