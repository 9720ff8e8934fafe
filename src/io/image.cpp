// The library's only stb_image and stb_image_write implementations (tinygltf is built without
// its own copies and hands encoded image bytes to us).
#include "io/image.h"

#include "core/error.h"
#include "io/formats.h"

#include <cstring>
#include <string>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-function"
#endif
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#define STBI_NO_STDIO
#define STBI_NO_HDR
#define STBI_NO_LINEAR
// A texture larger than 32768 x 32768 is not a texture we can hold; rejecting it up front keeps
// a hostile header from asking for gigabytes.
#define STBI_MAX_DIMENSIONS 32768
#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>
#define STBI_WRITE_NO_STDIO
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace smap::io {

namespace {

// Decoded images are capped at 2^28 bytes of pixels (a 8192 x 8192 RGBA texture is 2^28).
constexpr uint64_t kMaxPixelBytes = uint64_t(1) << 28;

}  // namespace

Image decode_image(const std::vector<uint8_t>& encoded) {
    if (encoded.empty()) fail(SMAP_ERROR_PARSE, "image is empty (0 bytes)");
    if (encoded.size() > size_t(INT32_MAX)) fail(SMAP_ERROR_UNSUPPORTED_FORMAT, "image is larger than 2 GiB");
    const std::string mime = detail::sniff_image_mime_type(encoded.data(), encoded.size());
    if (mime.empty()) fail(SMAP_ERROR_UNSUPPORTED_FORMAT, "image is neither PNG nor JPEG");
    int width = 0, height = 0, channels = 0;
    if (!stbi_info_from_memory(encoded.data(), int(encoded.size()), &width, &height, &channels))
        fail(SMAP_ERROR_PARSE, std::string("cannot read the ") + (mime == "image/png" ? "PNG" : "JPEG") +
                                   " header: " + stbi_failure_reason());
    if (uint64_t(width) * uint64_t(height) * uint64_t(channels) > kMaxPixelBytes)
        fail(SMAP_ERROR_UNSUPPORTED_FORMAT, "image of " + std::to_string(width) + " x " + std::to_string(height) +
                                                " pixels is too large (limit 2^28 bytes of pixels)");
    int w = 0, h = 0, c = 0;
    stbi_uc* pixels = stbi_load_from_memory(encoded.data(), int(encoded.size()), &w, &h, &c, 0);
    if (!pixels)
        fail(SMAP_ERROR_PARSE, std::string("cannot decode the ") + (mime == "image/png" ? "PNG" : "JPEG") +
                                   " image: " + stbi_failure_reason());
    Image image;
    image.encoded = encoded;
    image.mime_type = mime;
    image.width = w;
    image.height = h;
    image.channels = c;
    image.pixels.assign(pixels, pixels + size_t(w) * size_t(h) * size_t(c));
    stbi_image_free(pixels);
    return image;
}

namespace {

void check_pixels_to_encode(int width, int height, int channels, const uint8_t* pixels, const char* format) {
    if (width <= 0 || height <= 0 || channels < 1 || channels > 4)
        fail(SMAP_ERROR_INVALID_ARGUMENT, std::string("cannot encode a ") + format + " of " + std::to_string(width) +
                                              " x " + std::to_string(height) + " pixels with " +
                                              std::to_string(channels) + " channels");
    if (!pixels) fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(format) + " pixels are NULL");
    if (uint64_t(width) * uint64_t(height) * uint64_t(channels) > kMaxPixelBytes)
        fail(SMAP_ERROR_INVALID_ARGUMENT, std::string("image too large to encode as ") + format);
}

void append_bytes(void* context, void* data, int size) {
    auto* bytes = static_cast<std::vector<uint8_t>*>(context);
    const auto* begin = static_cast<const uint8_t*>(data);
    bytes->insert(bytes->end(), begin, begin + size);
}

}  // namespace

std::vector<uint8_t> encode_png(int width, int height, int channels, const uint8_t* pixels) {
    check_pixels_to_encode(width, height, channels, pixels, "PNG");
    std::vector<uint8_t> out;
    if (!stbi_write_png_to_func(append_bytes, &out, width, height, channels, pixels, width * channels))
        fail(SMAP_ERROR_INTERNAL, "PNG encoding failed");
    return out;
}

std::vector<uint8_t> encode_jpeg(int width, int height, int channels, const uint8_t* pixels, int quality) {
    check_pixels_to_encode(width, height, channels, pixels, "JPEG");
    if (quality < 1 || quality > 100)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "JPEG quality " + std::to_string(quality) + " is outside 1-100");
    std::vector<uint8_t> out;
    if (!stbi_write_jpg_to_func(append_bytes, &out, width, height, channels, pixels, quality))
        fail(SMAP_ERROR_INTERNAL, "JPEG encoding failed");
    return out;
}

Image make_png_image(int width, int height, int channels, std::vector<uint8_t> pixels) {
    if (pixels.size() != size_t(width) * size_t(height) * size_t(channels))
        fail(SMAP_ERROR_SIZE_MISMATCH, "image of " + std::to_string(width) + " x " + std::to_string(height) + " x " +
                                           std::to_string(channels) + " needs " +
                                           std::to_string(size_t(width) * size_t(height) * size_t(channels)) +
                                           " bytes, got " + std::to_string(pixels.size()));
    Image image;
    image.encoded = encode_png(width, height, channels, pixels.data());
    image.mime_type = "image/png";
    image.width = width;
    image.height = height;
    image.channels = channels;
    image.pixels = std::move(pixels);
    return image;
}

}  // namespace smap::io
