#include "apps/texture_sampling.h"

#include "core/error.h"
#include "io/image.h"

#include <algorithm>
#include <cmath>

namespace smap::apps {

namespace {

// Texel index i of a row or column of n texels under the sampler's wrap mode.
int wrapped(int i, int n, int wrap) {
    if (wrap == Image::kWrapClampToEdge) return i < 0 ? 0 : i >= n ? n - 1 : i;
    if (wrap == Image::kWrapMirroredRepeat) {
        int m = i % (2 * n);
        if (m < 0) m += 2 * n;
        return m < n ? m : 2 * n - 1 - m;
    }
    i %= n;
    return i < 0 ? i + n : i;
}

std::array<float, 4> texel(const Image& image, int x, int y) {
    x = wrapped(x, image.width, image.wrap_s);
    y = wrapped(y, image.height, image.wrap_t);
    const uint8_t* p = &image.pixels[(size_t(y) * size_t(image.width) + size_t(x)) * size_t(image.channels)];
    const float s = 1.0f / 255.0f;
    switch (image.channels) {
        case 1: return {p[0] * s, p[0] * s, p[0] * s, 1.0f};
        case 2: return {p[0] * s, p[0] * s, p[0] * s, p[1] * s};
        case 3: return {p[0] * s, p[1] * s, p[2] * s, 1.0f};
        default: return {p[0] * s, p[1] * s, p[2] * s, p[3] * s};
    }
}

}  // namespace

std::shared_ptr<const Image> decoded(const std::shared_ptr<const Image>& image) {
    if (!image) return image;
    if (!image->pixels.empty() && image->width > 0 && image->height > 0) return image;
    auto pixels = std::make_shared<Image>(io::decode_image(image->encoded));
    pixels->wrap_s = image->wrap_s;
    pixels->wrap_t = image->wrap_t;
    return pixels;
}

std::array<float, 4> sample_bilinear(const Image& image, double u, double v) {
    if (image.pixels.empty() || image.width <= 0 || image.height <= 0)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "texture sampling: the image has no decoded pixels");
    if (!std::isfinite(u) || !std::isfinite(v)) return texel(image, 0, 0);
    const double x = u * image.width - 0.5, y = v * image.height - 0.5;
    const double fx = std::floor(x), fy = std::floor(y);
    const float ax = float(x - fx), ay = float(y - fy);
    // Reduce far-away coordinates first so the int conversion cannot overflow (by a whole number of
    // mirrored periods, so every wrap mode reads the same texel; clamping only needs the sign).
    const auto reduced = [](double f, int n) {
        const double period = 2.0 * n;
        return std::abs(f) < period ? int(f) : int(std::fmod(f, period));
    };
    const int x0 = image.wrap_s == Image::kWrapClampToEdge ? int(std::clamp(fx, -1.0, double(image.width)))
                                                           : reduced(fx, image.width);
    const int y0 = image.wrap_t == Image::kWrapClampToEdge ? int(std::clamp(fy, -1.0, double(image.height)))
                                                           : reduced(fy, image.height);
    const std::array<float, 4> c00 = texel(image, x0, y0), c10 = texel(image, x0 + 1, y0);
    const std::array<float, 4> c01 = texel(image, x0, y0 + 1), c11 = texel(image, x0 + 1, y0 + 1);
    std::array<float, 4> out;
    for (int k = 0; k < 4; ++k)
        out[size_t(k)] = (1 - ay) * ((1 - ax) * c00[size_t(k)] + ax * c10[size_t(k)]) +
                         ay * ((1 - ax) * c01[size_t(k)] + ax * c11[size_t(k)]);
    return out;
}

}  // namespace smap::apps
