// smap apps: texture transfer through a map (dissertation sections 5.7 and 7.1).
//
// transfer_texture gives the target the source's texture coordinates (TEXCOORD_0, through the
// seam-aware corner transfer of attribute_transfer.h) and the source's base-color image, so it
// renders with the source's texture. bake_texture instead keeps the target's own texture
// coordinates and paints a new N x N image for them: each texel inside a target UV triangle is
// taken to its point on the target, pulled back to the source through the inverse map, and
// coloured by the source texture there (bilinear); texels outside every triangle are filled from
// their neighbours (a gutter, so filtering at the target's seams does not bleed background).
#pragma once

#include "apps/attribute_transfer.h"
#include "core/progress.h"
#include "surfacemap/fold_refinement.h"
#include "surfacemap/surface_map.h"

namespace smap::apps {

struct UvOrientation {
    int flipped = 0;     // UV triangles oriented against the mesh's majority orientation
    int degenerate = 0;  // UV triangles of zero area
    int sign = 1;        // the majority orientation (+1 counter-clockwise in (u, v))
};

// Orientation of each face's UV triangle against `reference_sign` (0: the mesh's own majority).
UvOrientation uv_orientation(const Mesh& mesh, int reference_sign = 0);

struct TextureTransferReport {
    CornerTransferStats uv;
    // Of the target's new UVs, each face against the source face its centre's preimage lies in:
    // a source atlas may hold mirrored charts (UV triangles of both orientations), and a face
    // drawn from one is not flipped; `sign` is the source's majority orientation.
    UvOrientation orientation;
    // Of the target, where its transferred UV triangles flipped: those faces are cut into the
    // cells of the two meshes' overlay (surfacemap/fold_refinement.h), so the returned mesh is
    // that refinement of the target, its input vertices first and in order.
    surfacemap::FoldRefinement target_refinement;
};

// Throws SMAP_ERROR_INVALID_ARGUMENT if the source has no texture coordinates. The result is the
// target with the new texture coordinates, refined where they would flip (see above).
Mesh transfer_texture(const surfacemap::SurfaceMap& map, TextureTransferReport* report = nullptr);

struct BakeReport {
    int size = 0;
    int covered_texels = 0;  // inside some target UV triangle
};

// Throws SMAP_ERROR_INVALID_ARGUMENT if the source has no texture coordinates or texture, or
// the target has no texture coordinates; size must be in [8, 8192].
Mesh bake_texture(const surfacemap::SurfaceMap& map, int size, const Progress& progress = {},
                  BakeReport* report = nullptr);

}  // namespace smap::apps
