// smap surfacemap: refining a map's source where the straight image triangles fold.
//
// A map's vertex tables are exact samples of a bijection, but the straight triangle spanned by
// the images of a source triangle's corners can fold where that triangle is large against the
// map's variation (a coarse source triangle whose image spans many target faces over a curved
// region). Morphs and any other use of the piecewise-linear image then show the fold. Splitting
// the source there and sampling the map at the new vertices removes such folds. It does not
// remove all: the map is piecewise linear on the overlay of the two meshes' sphere maps, and a
// straight triangle that straddles a crease between two strongly different pieces can fold at
// any size (only source vertices on the crease, the overlay itself, avoid that).
//
// refine_where_folded splits every edge of each folded face (mesh/intrinsic_triangulation.h,
// split_faces: folded faces into four, neighbours into two or three), rebuilds the map from the
// refined source through a refinement link (refinement_link.h), and repeats for at most
// `max_rounds` rounds while each round reduces the folds (a round that does not is dropped). The
// refined source keeps the input's vertices first and in order, carries its channels (texture
// coordinates, seams), and is the returned map's source(); a map without folds is returned as
// it is.
#pragma once

#include "surfacemap/surface_map.h"

namespace smap::surfacemap {

struct FoldRefinement {
    int folded_before = 0;   // folded (flipped or degenerate) image triangles of the input map
    int folded_after = 0;    // of the returned map (0 unless max_rounds ran out)
    int rounds = 0;          // rounds tried (the last one dropped if it did not reduce the folds)
    int added_vertices = 0;  // to the source
};

SurfaceMap refine_where_folded(const SurfaceMap& map, int max_rounds, FoldRefinement* summary = nullptr);

}  // namespace smap::surfacemap
