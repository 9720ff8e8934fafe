// smap apps: reading colours from a texture image with the glTF sampler defaults.
//
// Texture coordinates follow glTF: (0, 0) is the top-left corner of the image, texel centres at
// ((i + 0.5) / width, (j + 0.5) / height); wrapping is the image's sampler's (REPEAT, CLAMP_TO_EDGE
// or MIRRORED_REPEAT), filtering bilinear.
#pragma once

#include "mesh/mesh.h"

#include <array>
#include <memory>

namespace smap::apps {

// Decoded pixels of `image` (decoding the encoded bytes if the pixels are not there yet), with its wrap modes.
std::shared_ptr<const Image> decoded(const std::shared_ptr<const Image>& image);

// RGBA in [0, 1]; images with fewer channels are expanded (grey, grey + alpha, RGB).
std::array<float, 4> sample_bilinear(const Image& image, double u, double v);

}  // namespace smap::apps
