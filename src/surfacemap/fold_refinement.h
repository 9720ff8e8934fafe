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
// refine_where_folded cuts every folded source face into its overlay cells, which the map's link
// computes (MapLink::overlay_cells): the sphere map's on the sphere (sphere_overlay.cpp), the
// hyperbolic map's in the Klein model of a chart of the cover (hyperbolic_map.cpp), either way
// round, so the inverse of either map cuts its target. Both take the source triangle's corners
// inside the target triangle, the target's corners inside the source triangle, and the crossings
// of their edges, each decided by exact orientation signs (mesh/predicates.h), with a point on a
// line counted on one fixed side so that neighbouring cells agree. A neighbouring face that then
// has vertices on an edge is cut so that none hangs (a fan, or a star about its centre); if one
// of those folds, it is overlaid in the next round, for at most `max_rounds` rounds. The map is
// rebuilt from the refined source through a refinement link (refinement_link.h): the refined
// source keeps the input's vertices first and in order, carries its channels (texture
// coordinates, seams), and is the returned map's source(). Where the chain starts with the
// refinement its source needed (the genus-0 sphere map's, the target's uniformization refinement
// at the start of a hyperbolic map's inverse), the cells of that refinement's faces make up the
// input's. A map without folds, or whose link offers no cells, is returned as it is; so is one
// whose refinement would not be a closed surface of the input's topology, or one that would add
// more than twice the input's vertices (a map folding all over, not along a few creases). Other
// constructions that are linear on known cells give them to the second overload (the map by
// feature curves: each source face's layout triangle against its partner patch's layout
// triangles, curve_patch_map.h); the rounds, the cuts around edge vertices and the judge are the
// same.
#pragma once

#include "surfacemap/overlay_cells.h"
#include "surfacemap/surface_map.h"

#include <array>
#include <functional>
#include <vector>

namespace smap::surfacemap {

struct FoldRefinement {
    int folded_before = 0;   // folded (flipped or degenerate) image triangles of the input map
    int folded_after = 0;    // of the returned map (0 unless the rounds ran out)
    int rounds = 0;          // overlay rounds run
    int cut_faces = 0;       // source faces cut into their overlay cells
    int added_vertices = 0;  // to the source
    // Per face of the returned map's source, the input's face it lies in; empty when the source
    // is the input's.
    std::vector<int> parent_face;
};

// Which source faces of a map count as folded: by default those whose straight image triangles
// fold on the target (folded_image_faces, map_quality.h); a caller can judge by what it draws
// with the map instead (texture transfer: the faces whose transferred UV triangles flip).
using FoldedFaces = std::function<std::vector<int>(const SurfaceMap&)>;

// A map whose first link knows its cells (above).
SurfaceMap refine_where_folded(const SurfaceMap& map, int max_rounds, FoldRefinement* summary = nullptr,
                               const FoldedFaces& folded_faces = {});

// Whether a face that is not among those cut into cells, but has overlay vertices on its edges,
// is cut into its cells too (and then so on for its neighbours) rather than around those
// vertices: the map by curves spreads the cells along a curve over the faces whose side along it
// the partner curve bends, where a fan or a star would keep a straight image across the bend.
using OverlaySpreads = std::function<bool(int face)>;

// Any map, with the cells its construction knows (the map by curves: its patch layouts,
// curve_patch_map.h): the same rounds, refinement and judge as above.
SurfaceMap refine_where_folded(const SurfaceMap& map, const OverlayCells& cells, int max_rounds,
                               FoldRefinement* summary = nullptr, const FoldedFaces& folded_faces = {},
                               const OverlaySpreads& spreads = {});

}  // namespace smap::surfacemap
