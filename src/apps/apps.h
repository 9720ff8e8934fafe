// smap apps: what surface maps are for (dissertation chapter 7), working from any SurfaceMap.
//
//   attribute_transfer.h  vertex and corner channels (seam-aware) and labels, pulled back
//   texture_transfer.h    texture transfer (TEXCOORD_0 + the source's image) and baking
//   morph.h               linear morphs: glTF morph target with animation, OBJ frames
//   preview.h             a software rasterizer for PNG previews of textured meshes
//   texture_sampling.h    bilinear, REPEAT-wrapped texture lookups (glTF conventions)
//   sample_models.h       the bundled demo models (cube spheres with a labelled checker atlas)
#pragma once

#include "apps/attribute_transfer.h"
#include "apps/morph.h"
#include "apps/preview.h"
#include "apps/sample_models.h"
#include "apps/texture_sampling.h"
#include "apps/texture_transfer.h"
