// smap surfacemap: the initial map of dissertation 5.3.2, "Initial Mapping via 4g-gon": an
// initial map for the hyperbolic relaxation (hyperbolic_map.h) that needs no spatial alignment of
// the two surfaces, only their topology.
//
// The source is cut along its canonical system of loops (topology/canonical_loops.h) into a
// 4g-gon whose sides read a1 b1 a1^-1 b1^-1 ...; the target's fundamental polygon P in the
// Poincare disk reads the same word when the target was uniformized with
// UniformizeOptions::canonical_loops (polygon_target_options()). Side s of the source polygon is
// sent onto side sigma(s) of P by arc length (source: Euclidean length along the cut on the
// source mesh; target: Euclidean length in the disk coordinates along the polygon's boundary
// vertices), and the interior by the fixed-boundary harmonic map in the disk coordinates
// (clamped cotangent weights: a Tutte-like embedding, which may fold where P is not convex; the
// relaxation removes the folds). Equivariance is exact: the images on the backward sides
// (4i + 2, 4i + 3) and on the corners are the forward sides' images moved by the target's deck
// transformations, and each edge's deck element is read from its image, walked through the cover
// from the tail's copy to the head's (the copies the cut sides give), not from proximity.
//
// The homotopy class: sigma sends source handle i to target handle handle_pairing[i] (a to a, b to
// b). Only cyclic shifts of the handles, handle_pairing[i] = (i + r) mod g, keep the polygon's
// corners in order (any other permutation would tear the boundary map at the corners between
// handles), so those g rotations of the polygon by 4r sides are the classes this map offers; the
// canonical systems of the two surfaces are computed independently, so which of them (if any) is
// the class of a given correspondence, e.g. the identity between two meshes of one shape, is not
// known in advance: relax each and compare (the harmonic map is unique in its class, so the
// relaxed maps of two lifts in one class agree). For two meshes of one shape, growing both systems
// from corresponding base points (the target's UniformizeOptions::loops.base_vertex the vertex
// nearest in space to the source's default base vertex) gives the same greedy loops and the same
// cut-and-paste steps, and then shift 0 is the identity's class (tests/surfacemap/
// test_polygon_initial_map.cpp); with each mesh's own default base vertex neither shift is.
#pragma once

#include "mesh/mesh.h"
#include "surfacemap/hyperbolic_map.h"
#include "uniformization/uniformize.h"

#include <vector>

namespace smap::surfacemap {

// Uniformization options whose fundamental polygon reads the canonical word (what
// polygon_initial_lift needs of its target): `base` with canonical_loops set.
uniformization::UniformizeOptions polygon_target_options(uniformization::UniformizeOptions base = {});

// Figures of one polygon initial map.
struct PolygonInitialMapStats {
    int source_split_vertices = 0;  // vertices the source's canonical loops added (not in the lift)
    int flipped_triangles = 0;      // source faces whose image triangle is negatively oriented
    int unlocated_vertices = 0;     // vertices whose walk in the cover ended off the target (clamped)
    int repaired_edges = 0;         // edges whose walked copy was replaced by the one their faces determine
};

// The initial map above, as a HyperbolicLift on `source` as given (the harmonic map is solved on
// the cut of the loops' refined mesh, whose first vertices are the source's). It is continuous
// unless a walk among the polygon's sliver faces gave edges copies that their faces could not
// mend (stats->repaired_edges counts the mended ones; discontinuous_faces finds the rest, and
// relax_hyperbolic refuses such a lift, naming how many faces). It is written
// in the cover of `lift_on` (another uniformization of the target's input mesh, through
// CoverTransfer: map_hyperbolic relaxes in the greedy loops' domain, whose deck elements are far
// better conditioned than the canonical polygon's for genus >= 3), or of `target` when null.
// Throws SMAP_ERROR_INVALID_ARGUMENT if the target's polygon is not canonical (uniformize it with
// polygon_target_options()) or handle_pairing is not a cyclic shift of 0 .. g - 1 (empty: the
// identity), SMAP_ERROR_WRONG_TOPOLOGY if the genera differ, SMAP_ERROR_NUMERICAL if the harmonic
// solve fails, SMAP_ERROR_NOT_CONVERGED if an edge's image cannot be walked in the cover.
HyperbolicLift polygon_initial_lift(const Mesh& source, const HyperbolicSurface& target,
                                    const std::vector<int>& handle_pairing = {},
                                    PolygonInitialMapStats* stats = nullptr,
                                    const HyperbolicSurface* lift_on = nullptr);

}  // namespace smap::surfacemap
