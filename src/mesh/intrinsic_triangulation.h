// smap mesh: intrinsic triangulations of a mesh's own metric, and their common subdivision with
// the mesh.
//
// The mesh is a flat metric with cone points at its vertices. Any triangulation of that metric
// with the same vertices and straight (geodesic) edges describes the same surface; the intrinsic
// Delaunay one (Bobenko and Springborn 2007; Fisher, Springborn, Schroeder and Bobenko 2007) is
// reached from the mesh by edge flips and has a cotangent Laplacian with non-negative weights.
// That is what makes maps built on it safe: a harmonic map onto a convex domain with
// non-negative weights is an embedding of the intrinsic triangles (Tutte, Floater), where the
// mesh's own cotangent weights, negative on obtuse triangles, fold real meshes.
//
// Edges are located on the mesh by signposts (Sharp, Soliman and Crane 2019): every half-edge
// keeps the angle of its direction at its tail, measured counter-clockwise in the mesh's own
// angle coordinate around that vertex from its first outgoing mesh half-edge. A flip computes the
// new edge's signposts from the quad's angles; tracing an edge walks its straight line across
// the unfolded mesh faces.
//
// The common subdivision (Gillespie, Sharp and Crane 2021) cuts every mesh face by the traced
// intrinsic edges into convex cells, each inside one intrinsic triangle: a map that is linear on
// intrinsic triangles is linear on every cell, so the refined mesh carries it exactly and keeps
// its bijectivity. The refined mesh has the input's vertices first and in order, then one vertex
// per crossing of an intrinsic edge with a mesh edge (and a centroid where a cell cannot be split
// into proper triangles without one); its surface is the input's, face by face.
#pragma once

#include "mesh/connectivity.h"
#include "mesh/geometry.h"
#include "mesh/mesh.h"

#include <array>
#include <vector>

namespace smap {

// Half-edge h = 3 f + k runs from corner k of face f to corner k + 1 (as in Connectivity).
class IntrinsicTriangulation {
public:
    // Starts as the mesh's own triangulation. The mesh must outlive this object.
    IntrinsicTriangulation(const Mesh& mesh, const Connectivity& connectivity);

    // Flips non-Delaunay interior edges (opposite angles summing to more than pi, with a relative
    // slack of 1e-12) until there are none, except flips that would leave a vertex of degree 2
    // (see the .cpp). Returns the number of flips.
    int flip_to_delaunay();

    int vertex_count() const { return int(vertex_angle_sum_.size()); }
    int face_count() const { return int(faces_.size()); }
    const std::vector<Face>& faces() const { return faces_; }
    int twin(int h) const { return twin_[size_t(h)]; }
    double length(int h) const { return length_[size_t(h)]; }
    int from(int h) const { return faces_[size_t(h / 3)][size_t(h % 3)]; }
    int to(int h) const { return faces_[size_t(h / 3)][size_t((h % 3 + 1) % 3)]; }
    // Interior angle at corner from(h) of h's face.
    double corner_angle(int h) const;
    // Half the cotangent of the angle opposite h in h's face: h's face's share of its edge's
    // cotangent weight.
    double cotan_weight(int h) const;
    // The mesh half-edge this edge lies on (-1 when it crosses mesh faces).
    int mesh_halfedge(int h) const { return mesh_halfedge_[size_t(h)]; }
    int flips() const { return flips_; }

    // Cotangent Laplacian (positive semidefinite convention of mesh/geometry.h) and lumped vertex
    // areas of the intrinsic triangles.
    SparseMatrix cotan_laplacian() const;
    std::vector<double> vertex_areas() const;

    // Where intrinsic edge h crosses mesh edges, in order from from(h).
    struct Crossing {
        int mesh_halfedge;  // crossed from its left (the face it bounds) to its right
        double t;           // along mesh_halfedge from its tail, in (0, 1)
        double s;           // along h from its tail, in (0, 1)
    };
    // Throws SMAP_ERROR_NUMERICAL (naming the edge) when the walk does not arrive at to(h).
    std::vector<Crossing> trace(int h) const;

private:
    void flip(int h);
    bool is_delaunay(int h) const;
    void find_mesh_halfedge(int h);

    const Mesh* mesh_;
    const Connectivity* mesh_connectivity_;
    std::vector<double> mesh_signpost_;  // per mesh half-edge
    std::vector<double> vertex_angle_sum_;
    std::vector<Face> faces_;
    std::vector<int> twin_;
    std::vector<double> length_;
    std::vector<double> signpost_;
    std::vector<int> mesh_halfedge_;
    int flips_ = 0;
};

// The refined mesh of a common subdivision and how to carry values onto it.
struct CommonSubdivision {
    Mesh mesh;                     // input vertices first, in order; positions and faces
    std::vector<int> parent_face;  // per refined face: the input face it lies in
    std::vector<int> intrinsic_face;  // per refined face: the intrinsic triangle it lies in (by common_subdivision)
    // Per input half-edge h = 3 f + k: the refined vertices inside it, from its tail to its head.
    std::vector<std::vector<int>> halfedge_points;
    // Per refined vertex: the intrinsic triangle's vertices and barycentric weights that locate
    // it (a value linear on intrinsic triangles is the weighted sum of its vertex values).
    std::vector<std::array<int, 3>> intrinsic_vertices;
    std::vector<std::array<double, 3>> intrinsic_weights;
    int added_vertices() const { return mesh.vertex_count() - input_vertices; }
    int input_vertices = 0;

    // Values per input vertex carried to every refined vertex, linearly in the intrinsic triangles.
    template <class Value>
    std::vector<Value> interpolate(const std::vector<Value>& per_input_vertex) const {
        std::vector<Value> out(intrinsic_vertices.size());
        for (size_t v = 0; v < out.size(); ++v) {
            const std::array<int, 3>& i = intrinsic_vertices[v];
            const std::array<double, 3>& w = intrinsic_weights[v];
            out[v] = w[0] * per_input_vertex[size_t(i[0])] + w[1] * per_input_vertex[size_t(i[1])] +
                     w[2] * per_input_vertex[size_t(i[2])];
        }
        return out;
    }
};

// Cuts each input face by the traced edges of `intrinsic` (a triangulation of `input`'s metric).
// Vertex and corner channels of the input are carried over linearly within each input face.
CommonSubdivision common_subdivision(const Mesh& input, const IntrinsicTriangulation& intrinsic);

// The same for any triangulation of the input's surface with the input's vertices whose edges
// are traced across the input's faces by the caller (metric_subdivision.h traces those of a
// conformally equivalent metric): each edge once, with its crossings of input edges in order
// from `from` (t along the crossed input half-edge in the input's own geometry, s along the
// edge in its own triangle's), none for an edge that is an input edge. uncut_face_in[f] names
// the intrinsic face that input face f is when no edge crosses it.
struct TracedEdge {
    int from = -1, to = -1;
    std::vector<IntrinsicTriangulation::Crossing> crossings;
    int left_face = -1, right_face = -1;  // the edge's intrinsic faces, seen from `from` (-1: none)
};
CommonSubdivision common_subdivision(const Mesh& input, const std::vector<TracedEdge>& edges,
                                     const std::vector<int>& uncut_face_in);

// Refinements of the input's own triangles, where the "intrinsic" triangles are the input faces
// (so intrinsic_vertices and intrinsic_weights locate each vertex in its input face):
//  - identity_refinement: the input itself;
//  - split_faces: every edge of the listed faces of `refinement` split at its midpoint, those
//    faces cut into four and their neighbours into two or three (no vertex hangs on an edge);
//    vertices appended, channels carried as above.
CommonSubdivision identity_refinement(const Mesh& input);
// A refinement given by its parts: the vertices it adds (each a point of an input face, by
// barycentric weights; they follow the input's vertices) and its faces (over the input's vertices
// and then the added ones, each with the input face it lies in). Positions, locations and
// channels are filled in as for split_faces; SMAP_ERROR_INDEX_OUT_OF_RANGE for a bad index.
struct FacePoint {
    int face = -1;
    std::array<double, 3> weight = {1.0, 0.0, 0.0};
};
CommonSubdivision refinement_of_faces(const Mesh& input, const std::vector<FacePoint>& added, std::vector<Face> faces,
                                      std::vector<int> parent_faces);
CommonSubdivision split_faces(const Mesh& input, const CommonSubdivision& refinement, const std::vector<int>& faces);

}  // namespace smap
