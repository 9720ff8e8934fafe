#include "surfacemap/fold_refinement.h"

#include "mesh/intrinsic_triangulation.h"
#include "surfacemap/map_quality.h"
#include "surfacemap/refinement_link.h"

#include <memory>

namespace smap::surfacemap {

SurfaceMap refine_where_folded(const SurfaceMap& map, int max_rounds, FoldRefinement* summary) {
    FoldRefinement s;
    std::vector<int> folded = folded_image_faces(map);
    s.folded_before = s.folded_after = int(folded.size());
    if (folded.empty() || max_rounds <= 0) {
        if (summary) *summary = s;
        return map;
    }
    const std::shared_ptr<const Mesh>& input = map.source_ptr();
    CommonSubdivision refinement = identity_refinement(*input);
    SurfaceMap best = map;
    int best_added = 0;
    while (!folded.empty() && s.rounds < max_rounds) {
        refinement = split_faces(*input, refinement, folded);
        auto link = std::make_shared<const RefinementLink>(input, std::make_shared<const CommonSubdivision>(refinement));
        std::vector<SurfaceMap::Step> steps{{link, true}};
        steps.insert(steps.end(), map.steps().begin(), map.steps().end());
        SurfaceMap refined = SurfaceMap::chain(std::move(steps));
        folded = folded_image_faces(refined);
        ++s.rounds;
        // Triangles that straddle a crease of the piecewise-linear map can fold at any size; a
        // round that does not reduce the folds is not kept, and ends the refinement.
        if (int(folded.size()) >= s.folded_after) break;
        s.folded_after = int(folded.size());
        best = std::move(refined);
        best_added = refinement.added_vertices();
    }
    s.added_vertices = best_added;
    if (summary) *summary = s;
    return best;
}

}  // namespace smap::surfacemap
