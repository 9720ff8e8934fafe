// smap uniformization: triangulations of a decorated surface in Penner coordinates and their
// Ptolemy flips (Penner 1987; Gillespie, Springborn and Crane 2021). The uniformization metric
// is solved on the Delaunay triangulation these flips keep (ricci_flow.h), and the common
// subdivision with the mesh replays the same flips (metric_subdivision.h): one home for both.
//
// A Penner length is a decorated Euclidean length: the mesh's edge length, times
// e^{(u_i + u_j) / 2} under vertex scaling, and, for a flipped edge, what the Ptolemy relation
// l_kl l_ij = l_ik l_jl + l_il l_jk gives. Ptolemy flips commute with vertex scaling, so a flip
// sequence found at one u is valid at every u.
#pragma once

#include "mesh/mesh.h"

#include <array>
#include <vector>

namespace smap::uniformization {

// Half-edge h = 3 f + k runs from corner k of face f to corner k + 1; `length` is the same on
// both halves of an edge.
struct PennerTriangulation {
    std::vector<Face> faces;
    std::vector<int> twin;  // -1 on the boundary
    std::vector<double> length;
    int from(int h) const { return faces[size_t(h / 3)][size_t(h % 3)]; }
    int to(int h) const { return faces[size_t(h / 3)][size_t((h % 3 + 1) % 3)]; }
};

// The mesh's own triangulation with its Euclidean edge lengths; SMAP_ERROR_DEGENERATE_FACE
// names a face with an edge of zero length.
PennerTriangulation penner_triangulation(const Mesh& mesh);

// One flip of the diagonal of the quad made of faces f and g, as it was before the flip: the
// diagonal was corner c of f (i -> j, apex k) and corner m of g (j -> i, apex l). After the flip
// f = (l, j, k) and g = (k, i, l) with the new diagonal k -> l at corner 2 of f.
struct FlipRecord {
    int f = 0, c = 0, g = 0, m = 0;
};

// Ptolemy flip of the edge of half-edge h. Returns false, changing nothing, for a boundary edge
// or a quad glued to itself (a vertex of degree 1 or 2 inside it).
bool ptolemy_flip(PennerTriangulation& t, int h, FlipRecord& record);

// Exact inverse of ptolemy_flip on the labels (faces, corners and twins come back as they
// were), with the restored diagonal given the length `diagonal`.
void undo_flip(PennerTriangulation& t, const FlipRecord& record, double diagonal);

}  // namespace smap::uniformization
