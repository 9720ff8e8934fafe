#include "volume/applications.h"

#include "core/error.h"
#include "io/image.h"
#include "core/parallel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace smap::volume {

Eigen::MatrixXd vertex_texture_coordinates(const Mesh& mesh) {
    const Channel* uv = mesh.uvs();
    if (!uv || uv->dimension != 2)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "solid texture synthesis needs texture coordinates on the boundary mesh");
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(mesh.vertex_count(), 2);
    Eigen::VectorXd count = Eigen::VectorXd::Zero(mesh.vertex_count());
    for (int f = 0; f < mesh.face_count(); ++f)
        for (int k = 0; k < 3; ++k) {
            const int v = mesh.faces[size_t(f)][size_t(k)];
            const float* c = uv->at(size_t(3 * f + k));
            sum(v, 0) += c[0];
            sum(v, 1) += c[1];
            count(v) += 1.0;
        }
    for (int v = 0; v < mesh.vertex_count(); ++v)
        if (count(v) > 0.0) sum.row(v) /= count(v);
    return sum;
}

std::array<uint8_t, 4> sample_texture(const Image& image, double u, double v) {
    if (image.width <= 0 || image.height <= 0 || image.pixels.empty() || image.channels < 1 || image.channels > 4)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "texture image has no decoded pixels");
    if (!std::isfinite(u) || !std::isfinite(v)) return {0, 0, 0, 255};
    const double x = u * image.width - 0.5, y = v * image.height - 0.5;
    const double fx = std::floor(x), fy = std::floor(y);
    const double tx = x - fx, ty = y - fy;
    auto wrap = [](long long i, int n) { return int(((i % n) + n) % n); };
    auto texel = [&](long long i, long long j) {
        const uint8_t* p = image.pixels.data() +
                           (size_t(wrap(j, image.height)) * size_t(image.width) + size_t(wrap(i, image.width))) *
                               size_t(image.channels);
        Eigen::Vector4d c;
        switch (image.channels) {
            case 1: c << p[0], p[0], p[0], 255; break;
            case 2: c << p[0], p[0], p[0], p[1]; break;
            case 3: c << p[0], p[1], p[2], 255; break;
            default: c << p[0], p[1], p[2], p[3]; break;
        }
        return c;
    };
    const long long i = (long long)fx, j = (long long)fy;
    const Eigen::Vector4d c = (1 - ty) * ((1 - tx) * texel(i, j) + tx * texel(i + 1, j)) +
                              ty * ((1 - tx) * texel(i, j + 1) + tx * texel(i + 1, j + 1));
    std::array<uint8_t, 4> out{};
    for (int k = 0; k < 4; ++k) out[size_t(k)] = uint8_t(std::clamp(std::lround(c[k]), 0L, 255L));
    return out;
}

std::vector<uint8_t> solid_texture_slice_png(const MfsDomain& domain, const Mesh& textured, const SlicePlane& plane) {
    if (textured.vertex_count() != domain.info().boundary_vertex_count)
        fail(SMAP_ERROR_SIZE_MISMATCH, "the textured mesh has " + std::to_string(textured.vertex_count()) +
                                           " vertices, the source boundary " +
                                           std::to_string(domain.info().boundary_vertex_count));
    if (!textured.base_color_texture) fail(SMAP_ERROR_INVALID_ARGUMENT, "the textured mesh has no texture image");
    Image image = *textured.base_color_texture;
    if (image.pixels.empty()) image = io::decode_image(image.encoded);
    const HarmonicField uv = domain.solve(vertex_texture_coordinates(textured));
    const SliceSamples samples = slice_samples(domain.solid(), plane, domain.threads());
    const Eigen::MatrixXd coordinates = uv.evaluate(samples.points, false, domain.threads()).values;
    std::vector<uint8_t> rgba(size_t(samples.width) * size_t(samples.height) * 4, 0);
    for (size_t i = 0; i < samples.pixels.size(); ++i) {
        const auto c = sample_texture(image, coordinates(Eigen::Index(i), 0), coordinates(Eigen::Index(i), 1));
        std::copy(c.begin(), c.end(), rgba.begin() + std::ptrdiff_t(size_t(samples.pixels[i]) * 4));
        rgba[size_t(samples.pixels[i]) * 4 + 3] = 255;
    }
    return io::encode_png(samples.width, samples.height, 4, rgba.data());
}

double ScalarGrid::sample(const Vec3& p) const {
    double t[3];
    int i[3];
    for (int a = 0; a < 3; ++a) {
        if (dims[a] < 1 || !(spacing[a] > 0.0)) return std::numeric_limits<double>::quiet_NaN();
        const double x = (p[a] - origin[a]) / spacing[a];
        if (!(x >= 0.0 && x <= dims[a] - 1)) return std::numeric_limits<double>::quiet_NaN();
        i[a] = std::min(int(std::floor(x)), std::max(0, dims[a] - 2));
        t[a] = dims[a] == 1 ? 0.0 : x - i[a];
    }
    auto at = [&](int x, int y, int z) {
        x = std::min(x, dims[0] - 1);
        y = std::min(y, dims[1] - 1);
        z = std::min(z, dims[2] - 1);
        return values[size_t(x) + size_t(dims[0]) * (size_t(y) + size_t(dims[1]) * size_t(z))];
    };
    double result = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
        const int dx = corner & 1, dy = (corner >> 1) & 1, dz = (corner >> 2) & 1;
        const double w = (dx ? t[0] : 1 - t[0]) * (dy ? t[1] : 1 - t[1]) * (dz ? t[2] : 1 - t[2]);
        if (w != 0.0) result += w * at(i[0] + dx, i[1] + dy, i[2] + dz);
    }
    return result;
}

std::vector<double> transfer_grid(const HarmonicField& map, const PointMatrix& points, const ScalarGrid& grid, int threads) {
    const size_t expected = size_t(std::max(0, grid.dims[0])) * size_t(std::max(0, grid.dims[1])) * size_t(std::max(0, grid.dims[2]));
    if (expected == 0 || grid.values.size() != expected)
        fail(SMAP_ERROR_SIZE_MISMATCH, "scalar grid: " + std::to_string(grid.values.size()) + " values for " +
                                           std::to_string(expected) + " grid points");
    const PointMatrix images = map.map_points(points, threads);
    std::vector<double> out(static_cast<size_t>(images.rows()));
    for (Eigen::Index i = 0; i < images.rows(); ++i) out[size_t(i)] = grid.sample(images.row(i).transpose());
    return out;
}

std::vector<double> transfer_distance(const HarmonicField& map, const PointMatrix& points, const Solid& target, int threads) {
    const PointMatrix images = map.map_points(points, threads);
    std::vector<double> out(static_cast<size_t>(images.rows()));
    parallel_for(images.rows(), resolve_threads(threads), 64, [&](std::ptrdiff_t b, std::ptrdiff_t e) {
        for (std::ptrdiff_t i = b; i < e; ++i) out[size_t(i)] = target.signed_distance(images.row(i).transpose());
    });
    return out;
}

std::vector<FrameEnergy> sequence_energies(const MfsDomain& domain, const std::vector<Eigen::MatrixXd>& frames,
                                           const GridOptions& options, const Progress& progress) {
    const int vertex_count = domain.info().boundary_vertex_count;
    for (size_t f = 0; f < frames.size(); ++f)
        if (frames[f].rows() != vertex_count || frames[f].cols() != 3)
            fail(SMAP_ERROR_SIZE_MISMATCH, "frame " + std::to_string(f) + " has " + std::to_string(frames[f].rows()) +
                                               " x " + std::to_string(frames[f].cols()) + " values, expected " +
                                               std::to_string(vertex_count) + " x 3");
    const SolidGrid grid = solid_grid(domain.solid(), options.resolution, domain.threads());
    constexpr int kBatch = 16;  // frames per multiplication; bounds the evaluation's memory
    std::vector<FrameEnergy> out(frames.size());
    progress.report(0.0);
    for (size_t first = 0; first < frames.size(); first += kBatch) {
        const int count = int(std::min(frames.size() - first, size_t(kBatch)));
        Eigen::MatrixXd values(vertex_count, 3 * count);
        for (int f = 0; f < count; ++f) values.middleCols(3 * f, 3) = frames[first + size_t(f)];
        const HarmonicField field = domain.solve(values);
        const FieldEvaluation on_grid = field.evaluate(grid.points, true, domain.threads());
        const Eigen::MatrixXd at_collocation = field.evaluate(domain.collocation_points(), false, domain.threads()).values;
        const Eigen::MatrixXd expected = domain.collocation_values(values);
        for (int f = 0; f < count; ++f) {
            const Eigen::MatrixXd& frame = frames[first + size_t(f)];
            const double target_volume = enclosed_volume(
                [&] {
                    std::vector<Vec3> p(static_cast<size_t>(vertex_count));
                    for (int v = 0; v < vertex_count; ++v) p[size_t(v)] = frame.row(v).transpose();
                    return p;
                }(),
                domain.solid().boundary().faces);
            FrameEnergy& e = out[first + size_t(f)];
            e.energy = grid_energies(grid, on_grid, 3 * f, domain.solid().volume(), target_volume, options.material);
            e.collocation = fit_error(expected.middleCols(3 * f, 3), at_collocation.middleCols(3 * f, 3));
        }
        progress.report(double(first + size_t(count)) / double(frames.size()));
    }
    return out;
}

}  // namespace smap::volume
