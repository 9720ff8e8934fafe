#include "apps/texture_transfer.h"

#include "apps/texture_sampling.h"
#include "core/error.h"
#include "io/image.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace smap::apps {

using surfacemap::SurfaceMap;

namespace {

double uv_signed_area(const Channel& uv, int face) {
    const float* a = uv.at(3 * size_t(face));
    const float* b = uv.at(3 * size_t(face) + 1);
    const float* c = uv.at(3 * size_t(face) + 2);
    return 0.5 * ((double(b[0]) - a[0]) * (double(c[1]) - a[1]) - (double(c[0]) - a[0]) * (double(b[1]) - a[1]));
}

const Channel& require_uvs(const Mesh& mesh, const char* which) {
    const Channel* uv = mesh.uvs();
    if (!uv || uv->dimension != 2)
        fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(which) + " has no texture coordinates (TEXCOORD_0)");
    return *uv;
}

}  // namespace

UvOrientation uv_orientation(const Mesh& mesh, int reference_sign) {
    const Channel& uv = require_uvs(mesh, "mesh");
    UvOrientation o;
    int positive = 0, negative = 0;
    std::vector<double> areas(mesh.faces.size());
    for (int f = 0; f < mesh.face_count(); ++f) {
        areas[size_t(f)] = uv_signed_area(uv, f);
        if (areas[size_t(f)] > 0.0) ++positive;
        if (areas[size_t(f)] < 0.0) ++negative;
    }
    o.sign = reference_sign != 0 ? (reference_sign > 0 ? 1 : -1) : (negative > positive ? -1 : 1);
    for (double a : areas) {
        // Zero in float texture coordinates: below a float's resolution for unit-sized charts.
        if (std::abs(a) < 1e-14)
            ++o.degenerate;
        else if ((a > 0.0) != (o.sign > 0))
            ++o.flipped;
    }
    return o;
}

namespace {

// Each round cuts the faces still flipped with their neighbours; the needles of the corpus's
// needle-genus2 take 9 (78 flips, +2360 vertices). A map that flips all over stops at the fold
// refinement's cap on added vertices first.
constexpr int kUvRefinementRounds = 12;

// Target faces whose UV triangle (uv, over the target's corners) is oriented against the source's
// UV triangle under the face's centre; zero-area ones are counted in *degenerate instead.
std::vector<int> flipped_against_source(const SurfaceMap& map, const Channel& uv, const Channel& source_uv, int sign,
                                        int* degenerate = nullptr) {
    std::vector<int> out;
    if (degenerate) *degenerate = 0;
    for (int f = 0; f < map.target().face_count(); ++f) {
        const double a = uv_signed_area(uv, f);
        if (std::abs(a) < 1e-14) {
            if (degenerate) ++*degenerate;
            continue;
        }
        const SurfacePoint preimage = map.evaluate_inverse(SurfacePoint{f, Vec3::Constant(1.0 / 3.0)});
        const double own = uv_signed_area(source_uv, preimage.face);
        const bool positive = own != 0.0 ? own > 0.0 : sign > 0;
        if ((a > 0.0) != positive) out.push_back(f);
    }
    return out;
}

}  // namespace

Mesh transfer_texture(const SurfaceMap& given, TextureTransferReport* report) {
    const Channel& source_uv = require_uvs(given.source(), "source");
    const int sign = uv_orientation(given.source()).sign;
    CornerTransferStats stats;
    Channel uv = transfer_corner_channel(given, source_uv, &stats);
    // Where transferred UV triangles flip (a target face over a crease of the source's piecewise-
    // linear texture coordinates), the target is cut into overlay cells there: the inverse map's
    // source refined, judged by the UVs themselves. Each cell lies in one source face, so its
    // UVs are that face's own.
    surfacemap::FoldRefinement target_refinement;
    SurfaceMap refined = given;
    if (!flipped_against_source(given, uv, source_uv, sign).empty()) {
        const SurfaceMap inverse = surfacemap::refine_where_folded(
            given.inverted(), kUvRefinementRounds, &target_refinement, [&](const SurfaceMap& candidate) {
                const SurfaceMap forward = candidate.inverted();
                return flipped_against_source(forward, transfer_corner_channel(forward, source_uv), source_uv, sign);
            });
        if (target_refinement.added_vertices > 0) {
            refined = inverse.inverted();
            stats = CornerTransferStats{};
            uv = transfer_corner_channel(refined, source_uv, &stats);
        }
    }
    const SurfaceMap& map = refined;
    TextureTransferReport local;
    TextureTransferReport& r = report ? *report : local;
    r = TextureTransferReport{};
    r.uv = stats;
    r.target_refinement = target_refinement;
    r.orientation.sign = sign;
    r.orientation.flipped = int(flipped_against_source(map, uv, source_uv, sign, &r.orientation.degenerate).size());
    Mesh out = map.target();
    out.corner_attributes.add(kChannelUV, 2, 0).values = std::move(uv.values);
    out.base_color_texture = map.source().base_color_texture;
    return out;
}

namespace {

// The baked texture while it is painted: one colour per texel, and which texels a target
// triangle covers.
struct BakeCanvas {
    int size = 0;
    std::vector<std::array<float, 4>> colour;
    std::vector<char> covered;

    explicit BakeCanvas(int texture_size)
        : size(texture_size),
          colour(size_t(texture_size) * size_t(texture_size), {0.0f, 0.0f, 0.0f, 0.0f}),
          covered(size_t(texture_size) * size_t(texture_size), 0) {}
};

// The source's texture coordinates under the target point (t, bary).
Vec2 source_uv_under(const SurfaceMap& map, const Channel& source_uv, int t, const Vec3& bary) {
    const SurfacePoint q = map.evaluate_inverse(SurfacePoint{t, bary / bary.sum()});
    double u = 0.0, v = 0.0;
    for (int k = 0; k < 3; ++k) {
        const float* uv = source_uv.at(3 * size_t(q.face) + size_t(k));
        u += q.bary[k] * uv[0];
        v += q.bary[k] * uv[1];
    }
    return Vec2(u, v);
}

// Paints the texels whose centres lie in target face t's UV triangle with the source texture
// under them.
void paint_target_face(const SurfaceMap& map, const Channel& source_uv, const Channel& target_uv, const Image& texture,
                       int t, BakeCanvas& canvas) {
    const int size = canvas.size;
    std::array<Vec2, 3> p;
    for (int k = 0; k < 3; ++k) {
        const float* uv = target_uv.at(3 * size_t(t) + size_t(k));
        p[size_t(k)] = Vec2(double(uv[0]) * size, double(uv[1]) * size);
    }
    const double area = (p[1] - p[0]).x() * (p[2] - p[0]).y() - (p[2] - p[0]).x() * (p[1] - p[0]).y();
    if (!(std::abs(area) > 1e-12)) return;
    const Vec2 lo = p[0].cwiseMin(p[1]).cwiseMin(p[2]), hi = p[0].cwiseMax(p[1]).cwiseMax(p[2]);
    // A texture larger than the layout's range wraps (REPEAT), so cap the box at one period.
    const int x0 = int(std::floor(lo.x() - 0.5)), x1 = std::min(int(std::ceil(hi.x() - 0.5)), x0 + size);
    const int y0 = int(std::floor(lo.y() - 0.5)), y1 = std::min(int(std::ceil(hi.y() - 0.5)), y0 + size);
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const Vec2 c(x + 0.5, y + 0.5);
            auto edge = [&](const Vec2& a, const Vec2& b) {
                return ((b - a).x() * (c - a).y() - (c - a).x() * (b - a).y()) / area;
            };
            const Vec3 bary(edge(p[1], p[2]), edge(p[2], p[0]), edge(p[0], p[1]));
            if (bary.minCoeff() < -1e-9) continue;
            const Vec2 uv = source_uv_under(map, source_uv, t, bary);
            const int wx = ((x % size) + size) % size, wy = ((y % size) + size) % size;
            const size_t index = size_t(wy) * size_t(size) + size_t(wx);
            canvas.colour[index] = sample_bilinear(texture, uv.x(), uv.y());
            canvas.covered[index] = 1;
        }
}

// Gutter: grows the painted region by a few texels, each new texel the mean of its painted
// neighbours, so that filtering at the target's seams does not reach unpainted texels.
// Returns which texels are painted now.
std::vector<char> grow_gutter(BakeCanvas& canvas) {
    const int size = canvas.size;
    std::vector<char> filled = canvas.covered;
    for (int round = 0; round < 8; ++round) {
        std::vector<char> next = filled;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const size_t i = size_t(y) * size_t(size) + size_t(x);
                if (filled[i]) continue;
                std::array<float, 4> sum{0, 0, 0, 0};
                int n = 0;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int nx = x + dx, ny = y + dy;
                        if (nx < 0 || ny < 0 || nx >= size || ny >= size) continue;
                        const size_t j = size_t(ny) * size_t(size) + size_t(nx);
                        if (!filled[j]) continue;
                        for (int k = 0; k < 4; ++k) sum[size_t(k)] += canvas.colour[j][size_t(k)];
                        ++n;
                    }
                if (n == 0) continue;
                for (int k = 0; k < 4; ++k) canvas.colour[i][size_t(k)] = sum[size_t(k)] / float(n);
                next[i] = 1;
            }
        filled.swap(next);
    }
    return filled;
}

// RGBA8 texels: the painted colours, and the mean covered colour (mid-grey if none) where the
// gutter did not reach.
std::vector<uint8_t> baked_pixels(const BakeCanvas& canvas, const std::vector<char>& filled, int covered_count) {
    const size_t texels = canvas.colour.size();
    std::array<double, 4> mean{0, 0, 0, 0};
    for (size_t i = 0; i < texels; ++i)
        if (canvas.covered[i])
            for (int k = 0; k < 4; ++k) mean[size_t(k)] += canvas.colour[i][size_t(k)];
    for (double& m : mean) m = covered_count > 0 ? m / covered_count : 0.5;
    std::vector<uint8_t> pixels(texels * 4);
    for (size_t i = 0; i < texels; ++i)
        for (int k = 0; k < 4; ++k) {
            const double value = filled[i] ? canvas.colour[i][size_t(k)] : mean[size_t(k)];
            pixels[4 * i + size_t(k)] = uint8_t(std::lround(std::clamp(value, 0.0, 1.0) * 255.0));
        }
    return pixels;
}

}  // namespace

Mesh bake_texture(const SurfaceMap& map, int size, const Progress& progress, BakeReport* report) {
    const Mesh& source = map.source();
    const Mesh& target = map.target();
    const Channel& source_uv = require_uvs(source, "source");
    const Channel& target_uv = require_uvs(target, "target");
    if (!source.base_color_texture) fail(SMAP_ERROR_INVALID_ARGUMENT, "source has no base-color texture to bake from");
    if (size < 8 || size > 8192)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "bake size must be in [8, 8192], got " + std::to_string(size));
    const std::shared_ptr<const Image> texture = decoded(source.base_color_texture);

    BakeCanvas canvas(size);
    for (int t = 0; t < target.face_count(); ++t) {
        if (t % 256 == 0) progress.report(0.9 * t / std::max(1, target.face_count()));
        paint_target_face(map, source_uv, target_uv, *texture, t, canvas);
    }
    const int covered_count = int(std::count(canvas.covered.begin(), canvas.covered.end(), 1));
    const std::vector<char> filled = grow_gutter(canvas);
    std::vector<uint8_t> pixels = baked_pixels(canvas, filled, covered_count);
    progress.report(0.95);

    Mesh out = target;
    out.base_color_texture = std::make_shared<Image>(io::make_png_image(size, size, 4, std::move(pixels)));
    if (report) *report = BakeReport{size, covered_count};
    progress.report(1.0);
    return out;
}

}  // namespace smap::apps
