#include "volume/export.h"

#include "core/error.h"
#include "io/image.h"
#include "core/parallel.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>

namespace smap::volume {

std::array<uint8_t, 3> colour_map(double t) {
    if (!std::isfinite(t)) return {0, 0, 0};
    static const double stops[5][3] = {{0, 0, 255}, {0, 255, 255}, {0, 255, 0}, {255, 255, 0}, {255, 0, 0}};
    t = std::clamp(t, 0.0, 1.0) * 4.0;
    const int i = std::min(3, int(std::floor(t)));
    const double f = t - i;
    std::array<uint8_t, 3> rgb{};
    for (int c = 0; c < 3; ++c)
        rgb[size_t(c)] = uint8_t(std::lround((1.0 - f) * stops[i][c] + f * stops[i + 1][c]));
    return rgb;
}

namespace {

void append_float_le(std::vector<uint8_t>& out, double value) {
    const float f = float(value);
    uint32_t bits = 0;
    std::memcpy(&bits, &f, sizeof bits);
    for (int b = 0; b < 4; ++b) out.push_back(uint8_t(bits >> (8 * b)));
}

bool valid_property_name(const std::string& name) {
    if (name.empty()) return false;
    for (char c : name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
    return true;
}

}  // namespace

std::vector<uint8_t> point_cloud_ply(const PointMatrix& points, const std::vector<ScalarProperty>& properties) {
    for (const ScalarProperty& p : properties) {
        if (!valid_property_name(p.name))
            fail(SMAP_ERROR_INVALID_ARGUMENT, "PLY property name '" + p.name + "' must be letters, digits or '_'");
        if (Eigen::Index(p.values.size()) != points.rows())
            fail(SMAP_ERROR_SIZE_MISMATCH, "PLY property '" + p.name + "' has " + std::to_string(p.values.size()) +
                                               " values for " + std::to_string(points.rows()) + " points");
    }
    std::string header = "ply\nformat binary_little_endian 1.0\ncomment smap volumetric map samples\nelement vertex " +
                         std::to_string(points.rows()) + "\nproperty float x\nproperty float y\nproperty float z\n";
    for (const ScalarProperty& p : properties) header += "property float " + p.name + "\n";
    header += "end_header\n";
    std::vector<uint8_t> out(header.begin(), header.end());
    out.reserve(out.size() + size_t(points.rows()) * 4 * (3 + properties.size()));
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
        for (int c = 0; c < 3; ++c) append_float_le(out, points(i, c));
        for (const ScalarProperty& p : properties) append_float_le(out, p.values[size_t(i)]);
    }
    return out;
}

SlicePlane central_slice(const Solid& solid, int axis, int width) {
    if (axis < 0 || axis > 2) fail(SMAP_ERROR_INVALID_ARGUMENT, "slice axis must be 0, 1 or 2");
    return SlicePlane{axis, solid.box().center()[axis], width};
}

SliceSamples slice_samples(const Solid& solid, const SlicePlane& plane, int threads) {
    if (plane.axis < 0 || plane.axis > 2) fail(SMAP_ERROR_INVALID_ARGUMENT, "slice axis must be 0, 1 or 2");
    if (plane.width < 1 || plane.width > 8192)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "slice width must be in [1, 8192], got " + std::to_string(plane.width));
    if (!std::isfinite(plane.coordinate)) fail(SMAP_ERROR_INVALID_ARGUMENT, "slice coordinate must be finite");
    const int u = (plane.axis + 1) % 3, v = (plane.axis + 2) % 3;
    const Vec3 margin = 0.02 * (solid.box().max - solid.box().min) + Vec3::Constant(1e-12);
    const Vec3 lo = solid.box().min - margin, hi = solid.box().max + margin;
    const double pixel = std::max(hi[u] - lo[u], hi[v] - lo[v]) / plane.width;
    SliceSamples s;
    s.width = std::max(1, int(std::ceil((hi[u] - lo[u]) / pixel - 1e-9)));
    s.height = std::max(1, int(std::ceil((hi[v] - lo[v]) / pixel - 1e-9)));
    const int total = s.width * s.height;
    auto centre = [&](int index) {
        Vec3 p;
        p[plane.axis] = plane.coordinate;
        p[u] = lo[u] + (index % s.width + 0.5) * pixel;
        p[v] = hi[v] - (index / s.width + 0.5) * pixel;
        return p;
    };
    std::vector<char> inside(size_t(total), 0);
    parallel_for(total, resolve_threads(threads), 256, [&](std::ptrdiff_t b, std::ptrdiff_t e) {
        for (std::ptrdiff_t i = b; i < e; ++i) inside[size_t(i)] = solid.contains(centre(int(i))) ? 1 : 0;
    });
    for (int i = 0; i < total; ++i)
        if (inside[size_t(i)]) s.pixels.push_back(i);
    s.points.resize(Eigen::Index(s.pixels.size()), 3);
    for (size_t i = 0; i < s.pixels.size(); ++i) s.points.row(Eigen::Index(i)) = centre(s.pixels[i]).transpose();
    return s;
}

std::vector<uint8_t> colour_slice(const SliceSamples& samples, const std::vector<double>& values, ColourRange& range) {
    if (values.size() != samples.pixels.size())
        fail(SMAP_ERROR_SIZE_MISMATCH, "slice colouring: " + std::to_string(values.size()) + " values for " +
                                           std::to_string(samples.pixels.size()) + " pixels");
    if (!(range.min < range.max)) {
        range.min = std::numeric_limits<double>::infinity();
        range.max = -range.min;
        for (double x : values)
            if (std::isfinite(x)) {
                range.min = std::min(range.min, x);
                range.max = std::max(range.max, x);
            }
        if (!(range.min <= range.max)) range.min = range.max = 0.0;
    }
    std::vector<uint8_t> rgba(size_t(samples.width) * size_t(samples.height) * 4, 0);
    const double span = range.max - range.min;
    for (size_t i = 0; i < values.size(); ++i) {
        const double t = span > 0.0 ? (values[i] - range.min) / span : 0.0;
        const auto rgb = colour_map(std::isfinite(values[i]) ? t : std::numeric_limits<double>::quiet_NaN());
        uint8_t* px = rgba.data() + size_t(samples.pixels[i]) * 4;
        px[0] = rgb[0];
        px[1] = rgb[1];
        px[2] = rgb[2];
        px[3] = 255;
    }
    return rgba;
}

const char* quantity_name(SliceQuantity quantity) {
    switch (quantity) {
        case SliceQuantity::HarmonicDensity: return "harmonic";
        case SliceQuantity::ElasticDensity: return "deformation";
        case SliceQuantity::JacobianDeterminant: return "jacobian";
        case SliceQuantity::StrainNorm: return "strain";
        case SliceQuantity::Displacement: return "displacement";
    }
    return "unknown";
}

std::vector<uint8_t> map_slice_png(const Solid& solid, const HarmonicField& field, const SlicePlane& plane,
                                   SliceQuantity quantity, const ElasticMaterial& material, ColourRange& range,
                                   int threads) {
    if (field.dimension() != 3)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "map slices need a 3-component field");
    const SliceSamples samples = slice_samples(solid, plane, threads);
    const bool jacobians = quantity != SliceQuantity::Displacement;
    const FieldEvaluation e = field.evaluate(samples.points, jacobians, threads);
    std::vector<double> values(samples.pixels.size());
    for (size_t i = 0; i < values.size(); ++i) {
        const Eigen::Index r = Eigen::Index(i);
        if (!jacobians) {
            values[i] = (e.values.row(r) - samples.points.row(r)).norm();
            continue;
        }
        const PointMeasures m = point_measures(e.jacobian(r), material);
        switch (quantity) {
            case SliceQuantity::HarmonicDensity: values[i] = m.harmonic_density; break;
            case SliceQuantity::ElasticDensity: values[i] = m.elastic_density; break;
            case SliceQuantity::JacobianDeterminant: values[i] = m.jacobian_determinant; break;
            case SliceQuantity::StrainNorm: values[i] = m.strain_norm; break;
            case SliceQuantity::Displacement: break;
        }
    }
    const std::vector<uint8_t> rgba = colour_slice(samples, values, range);
    return io::encode_png(samples.width, samples.height, 4, rgba.data());
}

}  // namespace smap::volume
