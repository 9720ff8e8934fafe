// smap io: decoding and encoding texture images (PNG and JPEG, in and out) with stb.
#pragma once

#include "mesh/mesh.h"

#include <cstdint>
#include <vector>

namespace smap::io {

// Decodes `encoded` (PNG or JPEG) into an Image with pixels filled (channels as stored, 1-4).
// Throws SMAP_ERROR_PARSE if the bytes are not a decodable image.
Image decode_image(const std::vector<uint8_t>& encoded);
// Encodes RGBA or RGB pixels as PNG.
std::vector<uint8_t> encode_png(int width, int height, int channels, const uint8_t* pixels);
// Encodes grey, RGB or RGBA pixels as baseline JPEG of `quality` 1-100 (alpha is dropped).
std::vector<uint8_t> encode_jpeg(int width, int height, int channels, const uint8_t* pixels, int quality = 90);
// An Image with both encoded PNG bytes and decoded pixels.
Image make_png_image(int width, int height, int channels, std::vector<uint8_t> pixels);

}  // namespace smap::io
