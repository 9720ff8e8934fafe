// smap mesh: safe repairs of input meshes (see SMAP_REPAIR_* in smap.h).
//
// Each repair keeps the surface's shape: removing unreferenced vertices, welding duplicates
// within a tolerance, dropping degenerate or duplicate faces, and orienting an orientable mesh
// consistently. Vertex and corner channels follow the elements they belong to.
#pragma once

#include "mesh/validation.h"

#include <vector>

namespace smap {

// Returns the repaired copy; appends one human-readable line per repair done to *report.
Mesh repair_mesh(const Mesh& mesh, const MeshOptions& options, std::string* report);

// Welds vertices with bitwise-equal positions wherever the welded surface stays manifold (for
// glTF, which splits vertices at texture seams, and whose distinct vertices may also share a
// position on purpose: two sheets touching at a point or along an edge).
//
// Every position's vertices are welded first; then each welded vertex whose faces do not form
// one fan, or that has an edge with more than two faces or two faces running the same way, is
// split again into the groups of input vertices its consistent two-face edges join (the fans
// of the separate sheets), or into its input vertices when that does not help; this repeats
// until nothing changes. Faces with two corners at one position (zero area) take no part in
// the decision. A vertex the input itself makes non-manifold stays as it is, for validation to
// report. Output vertices are numbered in order of their first input vertex; an unreferenced
// input vertex stays with the part of its position that holds the first referenced one; faces
// and corner channels are kept.
struct CoincidentWeld {
    Mesh mesh;
    std::vector<int> old_to_new;  // per input vertex
    int welded_count = 0;         // input vertices merged into another one
    // Positions whose input vertices stay apart (as output vertices, ascending), in order of
    // their first output vertex.
    std::vector<std::vector<int>> kept_apart;
};
CoincidentWeld weld_coincident_vertices(const Mesh& mesh);

}  // namespace smap
