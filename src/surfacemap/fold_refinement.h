// smap surfacemap: refining a map's source where the straight image triangles fold.
//
// A map's vertex tables are exact samples of a bijection, but the straight triangle spanned by
// the images of a source triangle's corners can fold: where the triangle is large against the
// map's variation (its image spans many target faces over a curved region), and where it
// straddles a crease between two strongly different linear pieces of the map, at any size. The
// genus-0 map is linear exactly on the cells of the overlay of the two meshes on the sphere (each
// cell is one source triangle's part of one target triangle's preimage), so a source cut into
// those cells has straight image triangles that cannot fold: each lies in one target face,
// oriented as its cell (a central projection between the two triangles' planes keeps
// orientation).
//
// refine_where_folded cuts every folded source face into its overlay cells, computed on the
// sphere: the source triangle's corners inside the target triangle, the target's corners inside
// the source triangle, and the crossings of their edges, each decided by exact orientation signs
// (mesh/predicates.h), with a direction on a great circle counted on one fixed side so that
// neighbouring cells agree. A neighbouring face that then has vertices on an edge is cut so that
// none hangs (a fan, or a star about its centre); if one of those folds, it is overlaid in the
// next round, for at most `max_rounds` rounds. The map is rebuilt from the refined source through
// a refinement link (refinement_link.h): the refined source keeps the input's vertices first and
// in order, carries its channels (texture coordinates, seams), and is the returned map's
// source(). A map without folds, or not built on a spherical link (the genus-0 construction),
// is returned as it is; so is one whose refinement would not be a closed surface of the input's
// topology.
#pragma once

#include "surfacemap/surface_map.h"

#include <functional>
#include <vector>

namespace smap::surfacemap {

struct FoldRefinement {
    int folded_before = 0;   // folded (flipped or degenerate) image triangles of the input map
    int folded_after = 0;    // of the returned map (0 unless the rounds ran out)
    int rounds = 0;          // overlay rounds run
    int cut_faces = 0;       // source faces cut into their overlay cells
    int added_vertices = 0;  // to the source
};

// Which source faces of a map count as folded: by default those whose straight image triangles
// fold on the target (folded_image_faces, map_quality.h); a caller can judge by what it draws
// with the map instead (texture transfer: the faces whose transferred UV triangles flip).
using FoldedFaces = std::function<std::vector<int>(const SurfaceMap&)>;

SurfaceMap refine_where_folded(const SurfaceMap& map, int max_rounds, FoldRefinement* summary = nullptr,
                               const FoldedFaces& folded_faces = {});

}  // namespace smap::surfacemap
