// smap apps: a small software rasterizer for PNG previews of (textured) meshes.
//
// Each mesh is drawn in its own panel, side by side, seen from the same direction: perspective
// camera framing the mesh's bounding sphere, z-buffer, back-face culling, perspective-correct
// texture coordinates sampled bilinearly (glTF conventions, texture_sampling.h), smooth vertex
// normals lit by a light near the camera, and supersampling for antialiasing. Enough to check a
// texture transfer by eye and to put a picture in a report; not a general renderer.
#pragma once

#include "mesh/mesh.h"

#include <array>
#include <vector>

namespace smap::apps {

struct PreviewOptions {
    int width = 960;                        // of the whole image; panels share it equally
    int height = 480;
    int supersample = 2;                    // samples per pixel along each axis (1-4)
    Vec3 view_direction = Vec3(0.8, 0.55, 1.2);  // from the mesh towards the camera
    std::array<uint8_t, 3> background = {245, 245, 245};
    std::array<uint8_t, 3> untextured = {200, 200, 205};
};

// An RGB image (pixels and PNG bytes). Throws SMAP_ERROR_INVALID_ARGUMENT for bad options or
// no meshes.
Image render_preview(const std::vector<const Mesh*>& meshes, const PreviewOptions& options = {});

}  // namespace smap::apps
