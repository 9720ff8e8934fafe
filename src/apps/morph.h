// smap apps: morphing S1 into S2 through a map (dissertation section 7.2).
//
// The morph is the linear interpolation between each source vertex and its image,
// x(t) = (1 - t) x + t f(x), on the source's connectivity, texture coordinates and texture, so
// the texture rides along. Exports:
//  - a glTF 2.0 binary whose mesh has the image as one morph target (POSITION and NORMAL
//    displacements) and an animation of the morph weight 0 -> 1 -> 0, so any glTF viewer plays it;
//  - a sequence of OBJ frames at t = i / (N - 1).
#pragma once

#include "surfacemap/surface_map.h"

#include <cstdint>
#include <string>
#include <vector>

namespace smap::apps {

std::vector<Vec3> morph_positions(const surfacemap::SurfaceMap& map, double t);

struct MorphGlbOptions {
    double seconds = 3.0;  // length of one 0 -> 1 -> 0 cycle of the animation
};

std::vector<uint8_t> morph_glb(const surfacemap::SurfaceMap& map, const MorphGlbOptions& options = {});

// Writes `frames` (>= 2) OBJ files path_prefix + "_000.obj" ...; returns their paths.
std::vector<std::string> write_morph_obj_frames(const surfacemap::SurfaceMap& map, int frames,
                                                const std::string& path_prefix);

}  // namespace smap::apps
