// smap mesh: topological edits (cut, split, lay a path in, punch, extract, glue, weld, subdivide).
//
// Every edit takes a mesh and returns a new one together with maps from the new elements back
// to the elements they came from, so that results computed on the edited mesh can be carried
// back to the input. The input is never modified. Vertex and corner channels follow their
// elements; where an edit creates a point inside an edge or face, channels are interpolated
// linearly. Conventions shared by all edits:
//  - Faces keep their order; faces created by an edit are appended after the kept ones.
//  - Vertices keep their order; vertices created by an edit are appended at the end.
//  - A map entry of -1 marks an element that did not exist in the input.
//  - Results are manifold and consistently oriented whenever the input is, so a Connectivity
//    can always be built on them (edits that could break this check and throw instead).
// Misuse (an index out of range, a path that is not a chain of edges, loops that cannot be
// glued) throws smap::Error with SMAP_ERROR_INVALID_ARGUMENT or a more specific status, and a
// message naming the offending element.
#pragma once

#include "mesh/connectivity.h"
#include "mesh/mesh.h"

#include <string>
#include <vector>

namespace smap {

// The edited mesh and where its elements came from (indices into the input mesh).
struct MeshEdit {
    Mesh mesh;
    std::vector<int> vertex_to_original;  // per result vertex
    std::vector<int> face_to_original;    // per result face
};

// Checks shared by the edits and the repairs. Both throw smap::Error naming `operation` and
// the element: SMAP_ERROR_INDEX_OUT_OF_RANGE for a face index outside the vertices, and
// SMAP_ERROR_SIZE_MISMATCH for a channel whose size disagrees with its element count.
void require_face_indices(const Mesh& mesh, const char* operation);
void require_channel_sizes(const Mesh& mesh, const char* operation);

// Half-edge running from a to b, or -1 if there is none in that direction.
int find_halfedge(const Connectivity& connectivity, int a, int b);
// Edge joining a and b, or -1.
int find_edge(const Connectivity& connectivity, int a, int b);

// Cuts the surface open along a set of edges (edge ids of `connectivity`, built from `mesh`).
// Around every vertex the cut edges split the fan of faces into wedges; each wedge gets its own
// copy of the vertex, so every cut edge becomes two boundary edges. Original vertex i stays i
// (it keeps the first wedge of its fan) and the copies are appended. Consequences: an interior
// vertex on one cut edge only (the end of a slit) is not duplicated; a vertex on k cut edges
// gets k wedges if interior and k + 1 if on the boundary. Edges already on the boundary are
// left as they are. A cut edge whose endpoints are both interior and on no other cut edge
// cannot be opened in an indexed mesh (it would need two edges between the same two vertices)
// and gives SMAP_ERROR_INVALID_ARGUMENT. Faces and corners are unchanged; face_to_original is
// the identity.
MeshEdit cut_along_edges(const Mesh& mesh, const Connectivity& connectivity, const std::vector<int>& edges);

// Cuts along a vertex path: consecutive vertices must be joined by an edge; `closed` adds the
// edge from the last vertex back to the first (do not repeat the first vertex). A vertex may
// appear only once. The faces to the left of the path (the side of the half-edges running
// along it) keep the original vertex indices; the right side gets the copies. After cutting an
// interior closed cycle, the path is one new boundary loop and the copies, listed in path
// order, are the other (running the opposite way): glue_boundary_loops(path, copies) undoes it.
MeshEdit cut_along_path(const Mesh& mesh, const Connectivity& connectivity, const std::vector<int>& path, bool closed);

// The result of inserting one vertex: the mesh, the new vertex's index (the last) and the maps.
struct SplitResult {
    Mesh mesh;
    int new_vertex = -1;
    std::vector<int> vertex_to_original;  // identity, then -1 for the new vertex
    std::vector<int> face_to_original;    // identity, then the face each new face was cut from
};

// Inserts a vertex at (1 - t) a + t b on edge (a, b), 0 < t < 1, and splits the one or two
// faces on that edge in two. A split face (x, y, c), with x -> y along the edge in its own
// winding, becomes (x, new, c) under its old index and (new, y, c) is appended.
SplitResult split_edge(const Mesh& mesh, int a, int b, double t);

// Inserts a vertex inside face f at the given barycentric coordinates (all > 0, summing to 1)
// and splits f into three: f keeps its first edge, the other two faces are appended.
SplitResult split_face(const Mesh& mesh, int face, const Vec3& barycentric);

// A point of a path drawn on the surface: vertex `a` (b = -1), or the point (1 - t) a + t b of
// the edge joining a and b, 0 < t < 1.
struct PathPoint {
    int a = -1;
    int b = -1;
    double t = 0.0;
};

// "point 3 (vertex 7)" or "point 3 (edge (4, 9) at t = 0.25)", as the errors below name them.
std::string describe_path_point(size_t index, const PathPoint& point);

// The mesh a path was laid into: one vertex per path point, one edge per segment.
struct PathSplit {
    Mesh mesh;
    std::vector<int> vertex_to_original;  // identity on the input's vertices, then -1 per added vertex
    std::vector<int> face_to_original;    // per result face, the input face it lies in
    std::vector<int> path_vertices;       // per path point, its vertex in `mesh`
    int added_vertices = 0;               // one per point on an edge, appended in path order
};

// Lays a path of surface points into the mesh (`connectivity` built from it): every point on an
// edge becomes a vertex there (an edge may hold several), and every face a segment crosses or
// whose edges gained points is re-triangulated so that each segment between consecutive points
// (and, when `closed`, from the last point to the first) is an edge. The path is straight inside
// each face, so consecutive points must lie in a common face: two vertices joined by an edge, a
// vertex and a point on an edge of one of its faces, or two points on edges of one face. Inside a
// face the segments cut the triangle into convex pieces; each piece is triangulated by ears,
// the widest first, never cutting a triangle of zero area off a side holding several points.
// Vertex and corner channels are interpolated; faces and vertices keep their order (the first
// triangle of a re-triangulated face keeps its index, the others are appended).
// Errors, each naming the point (describe_path_point) and the elements: SMAP_ERROR_INDEX_OUT_OF_RANGE
// for a vertex outside the mesh; SMAP_ERROR_INVALID_ARGUMENT for a point on no edge (a and b not
// joined), t outside (0, 1) or not finite, consecutive points that share no face, and a path
// that is not simple: a point repeated, two segments crossing inside a face, a segment along an
// edge passing over another point of the path; fewer than 2 points (3 when closed).
PathSplit split_along_path(const Mesh& mesh, const Connectivity& connectivity, const std::vector<PathPoint>& path,
                           bool closed);

// Several disjoint closed paths laid into the mesh one after another (split_along_path), each
// path's points given on the input: a point on an input edge that an earlier path has already
// cut is found on its piece of the edge. The result's cycles are the paths' vertex cycles in the
// result (input vertices keep their indices). Errors as split_along_path's, prefixed by
// "curve k: "; two paths through one point are SMAP_ERROR_INVALID_ARGUMENT ("curves 0 and 2 share
// ..."), and so are two paths through one face whose second segment no longer lies in one
// triangle of the first's re-triangulation (add a point where it crosses).
struct PathsSplit {
    Mesh mesh;
    std::vector<int> face_to_original;
    std::vector<std::vector<int>> cycles;
    int added_vertices = 0;
};
PathsSplit split_along_closed_paths(const Mesh& mesh, const std::vector<std::vector<PathPoint>>& paths);

// Removes faces (punches holes). Vertices left without faces are dropped; vertices that had no
// face before are kept. Where the remaining faces around a vertex no longer form one fan (two
// holes touching at a vertex), the vertex is split into one copy per fan, appended, so the
// result stays manifold.
MeshEdit remove_faces(const Mesh& mesh, const Connectivity& connectivity, const std::vector<int>& faces);
MeshEdit remove_faces(const Mesh& mesh, const std::vector<int>& faces);

// The sub-mesh made of a set of faces, in parent order, with the vertices they use (in parent
// order; a vertex where the chosen faces touch in more than one fan gets one copy per fan,
// appended, as in remove_faces).
struct SubMesh {
    Mesh mesh;
    std::vector<int> vertex_to_parent;
    std::vector<int> face_to_parent;
};
SubMesh extract_faces(const Mesh& mesh, const Connectivity& connectivity, const std::vector<int>& faces);
SubMesh extract_faces(const Mesh& mesh, const std::vector<int>& faces);

// Glues two boundary loops of one mesh: loop2[i] is identified with loop1[i]. Each loop is the
// vertex sequence of a whole boundary loop (the edge from the last vertex back to the first
// included), of equal length, and they must run in opposite directions with respect to their
// boundaries so that the result is consistently oriented (else
// SMAP_ERROR_INCONSISTENT_ORIENTATION; reverse one loop). The vertices of loop2 disappear, the
// others keep their order; glued vertices keep loop1's position and channels. Corner channels
// are unchanged, so texture seams survive the glue. Throws the validation status if the glued
// mesh would not be manifold (for example a strip one face wide glued to itself).
struct GlueResult {
    Mesh mesh;
    std::vector<int> vertex_to_original;  // per result vertex (glued vertices: loop1's)
    std::vector<int> original_to_vertex;  // per input vertex
};
GlueResult glue_boundary_loops(const Mesh& mesh, const std::vector<int>& loop1, const std::vector<int>& loop2);

// Glues mesh b to mesh a along a boundary loop of each (same rules as glue_boundary_loops:
// loop_b[i] is identified with loop_a[i]). The result holds a's vertices in order, then b's
// unglued vertices in order; a's faces, then b's.
struct GlueTwoResult {
    Mesh mesh;
    std::vector<int> vertex_to_a;  // per result vertex, -1 if it comes from b only
    std::vector<int> vertex_to_b;  // per result vertex, -1 if it comes from a only
    std::vector<int> face_to_a;    // per result face, -1 for b's faces
    std::vector<int> face_to_b;    // per result face, -1 for a's faces
};
GlueTwoResult glue_along_boundaries(const Mesh& a, const std::vector<int>& loop_a, const Mesh& b,
                                    const std::vector<int>& loop_b);

// Merges vertices within `tolerance` (Euclidean distance <= tolerance; 0 merges only equal
// positions). Each vertex joins the lowest-indexed earlier representative within tolerance, so
// the result does not depend on hashing order; representatives keep their order and channels.
// Faces keep their order and corners (texture seams stay intact); faces that collapse are kept
// (drop them with SMAP_REPAIR_DROP_DEGENERATE). Expected linear time (spatial hashing).
struct WeldResult {
    Mesh mesh;
    std::vector<int> old_to_new;  // per input vertex
    int welded_count = 0;         // input vertices merged into another one
};
WeldResult weld_vertices(const Mesh& mesh, double tolerance);

// Each boundary loop closed by a cone: a new vertex at the loop's centroid joined to every
// edge of the loop, so the result is closed, of the same genus. The input's vertices and faces
// come first and in order; the apex of loop b (Connectivity::boundary_vertex_loops' order) is
// vertex input.vertex_count() + b, its faces follow the input's, loop by loop. A topological
// closure for what needs a closed surface (handle and tunnel loops): the cones may cut through
// the surface where a loop is far from flat. Channels are extended by copying the loop's first
// vertex and corner.
struct ConedMesh {
    Mesh mesh;
    std::vector<int> apexes;  // per boundary loop, its cone's apex
};
ConedMesh cone_boundaries(const Mesh& mesh, const Connectivity& connectivity);

// Every triangle split into four at its edge midpoints: the same surface at four times the
// faces, the input's vertices first and in order, then one vertex per edge (in the order the
// faces first meet them); face f's four are faces 4f .. 4f + 3, the last the middle one.
// Vertex and corner channels are blended at the midpoints (a seam stays a seam).
Mesh subdivide_midpoints(const Mesh& mesh, const Connectivity& connectivity);

}  // namespace smap
