#include "apps/attribute_transfer.h"

#include "core/error.h"
#include "mesh/connectivity.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace smap::apps {

using surfacemap::SurfaceMap;

namespace {

// Barycentric coordinates below this put a point on the face's edge or vertex.
constexpr double kOnBoundary = 1e-9;
// A preimage that should lie on a face's closure (a corner of an overlay cell, computed through
// a hyperbolic map's chains of deck elements) is off it by up to 2.4e-6 in barycentric
// coordinates (fertility.off, genus 4); snapping it there moves the value by that fraction of
// the face's.
constexpr double kOnClosure = 1e-5;

int find_root(std::vector<int>& parent, int x) {
    while (parent[size_t(x)] != x) {
        parent[size_t(x)] = parent[size_t(parent[size_t(x)])];
        x = parent[size_t(x)];
    }
    return x;
}

void check_channel(const Channel& channel, size_t elements, const char* what) {
    if (channel.dimension < 1 || channel.values.size() != elements * size_t(channel.dimension))
        fail(SMAP_ERROR_SIZE_MISMATCH, std::string(what) + " channel '" + channel.name + "' has " +
                                           std::to_string(channel.values.size()) + " values, expected " +
                                           std::to_string(elements) + " x " + std::to_string(channel.dimension));
}

class CornerTransfer {
public:
    CornerTransfer(const SurfaceMap& map, const Channel& channel)
        : map_(map), source_(map.source()), channel_(channel), connectivity_(source_) {
        check_channel(channel, 3 * source_.faces.size(), "source corner");
        chart_count_ = corner_channel_charts(source_, connectivity_, channel_, chart_);
        // Per chart the diagonal of its values' bounding box: a chart can meet itself along a
        // seam (the periodic coordinates of a torus, cut open to one chart), where its values
        // jump by about that much.
        std::vector<std::vector<double>> low(size_t(chart_count_),
                                             std::vector<double>(size_t(channel_.dimension), 1e300));
        std::vector<std::vector<double>> high(size_t(chart_count_),
                                              std::vector<double>(size_t(channel_.dimension), -1e300));
        for (int corner = 0; corner < 3 * source_.face_count(); ++corner) {
            const size_t chart = size_t(chart_[size_t(corner / 3)]);
            for (int c = 0; c < channel_.dimension; ++c) {
                low[chart][size_t(c)] = std::min(low[chart][size_t(c)], double(corner_value(corner)[c]));
                high[chart][size_t(c)] = std::max(high[chart][size_t(c)], double(corner_value(corner)[c]));
            }
        }
        chart_extent_.assign(size_t(chart_count_), 0.0);
        for (size_t chart = 0; chart < size_t(chart_count_); ++chart) {
            double squared = 0.0;
            for (int c = 0; c < channel_.dimension; ++c)
                squared += std::pow(high[chart][size_t(c)] - low[chart][size_t(c)], 2);
            chart_extent_[chart] = std::sqrt(squared);
        }
    }

    Channel run(CornerTransferStats& stats) {
        const Mesh& target = map_.target();
        const int d = channel_.dimension;
        Channel out{channel_.name, d, std::vector<float>(3 * target.faces.size() * size_t(d), 0.0f)};
        std::vector<double> value(static_cast<size_t>(d));
        for (int t = 0; t < target.face_count(); ++t) {
            const SurfacePoint centre = map_.evaluate_inverse(SurfacePoint{t, Vec3::Constant(1.0 / 3.0)});
            std::array<SurfacePoint, 3> corners;
            for (int k = 0; k < 3; ++k) corners[size_t(k)] = map_.inverse()[size_t(target.faces[size_t(t)][size_t(k)])];
            // Reference chart: the one most corners can be expressed in (inside it or on its
            // seam), the centre's chart on a tie.
            std::array<int, 4> candidates = {chart_[size_t(centre.face)], chart_[size_t(corners[0].face)],
                                             chart_[size_t(corners[1].face)], chart_[size_t(corners[2].face)]};
            int chart = candidates[0], best = -1;
            std::array<SurfacePoint, 3> expressed;
            std::array<bool, 3> found{};
            for (int candidate : candidates) {
                std::array<SurfacePoint, 3> e;
                std::array<bool, 3> ok{};
                int count = 0;
                for (int k = 0; k < 3; ++k)
                    count += (ok[size_t(k)] = express(corners[size_t(k)], candidate, e[size_t(k)])) ? 1 : 0;
                if (count > best) {
                    best = count;
                    chart = candidate;
                    expressed = e;
                    found = ok;
                }
            }
            int reference_face = centre.face;
            if (chart_[size_t(centre.face)] != chart)
                for (int k = 0; k < 3; ++k)
                    if (found[size_t(k)]) {
                        reference_face = expressed[size_t(k)].face;
                        break;
                    }
            // The reference face's affine continuation at the three corners, and the size of the
            // triangle it spans: a corner whose own value is further from its continuation than
            // that lies across a seam of the chart with itself (the continuation's error within a
            // chart is second order in the triangle's size).
            std::array<std::vector<double>, 3> continuation;
            continuation.fill(std::vector<double>(size_t(d)));
            for (int k = 0; k < 3; ++k) extrapolate(corners[size_t(k)], reference_face, continuation[size_t(k)]);
            double span = 0.0;
            for (int k = 0; k < 3; ++k)
                span = std::max(span, distance(continuation[size_t(k)], continuation[size_t((k + 1) % 3)]));
            const double extent = chart_extent_[size_t(chart)];
            const double seam_jump = std::min(0.25 * extent, std::max(2.0 * span, 1e-6 * extent));
            for (int k = 0; k < 3; ++k) {
                const SurfacePoint& p = corners[size_t(k)];
                SurfacePoint on_reference;
                if (chart_[size_t(reference_face)] == chart && on_face(p, reference_face, on_reference)) {
                    // On the reference face's closure (a corner of a cell of the overlay, which lies
                    // in one source face): that face's own value, on whichever side of a seam.
                    interpolate_face(on_reference.face, on_reference.bary, value);
                    ++(p.face == reference_face ? stats.direct_corners : stats.seam_corners);
                } else if (found[size_t(k)]) {
                    interpolate_face(expressed[size_t(k)].face, expressed[size_t(k)].bary, value);
                    // Across a seam of the chart with itself the reference face's continuation is
                    // the value that keeps the target triangle's values together.
                    if (distance(value, continuation[size_t(k)]) > seam_jump) {
                        value = continuation[size_t(k)];
                        ++stats.extrapolated_corners;
                    } else {
                        ++(chart_[size_t(p.face)] == chart ? stats.direct_corners : stats.seam_corners);
                    }
                } else {
                    value = continuation[size_t(k)];
                    ++stats.extrapolated_corners;
                }
                float* dst = out.at(3 * size_t(t) + size_t(k));
                for (int c = 0; c < d; ++c) dst[c] = float(value[size_t(c)]);
            }
        }
        stats.charts += chart_count_;
        stats.split_vertices += count_split_vertices(target, out);
        return out;
    }

private:
    const float* corner_value(int corner) const { return channel_.at(size_t(corner)); }

    static double distance(const std::vector<double>& x, const std::vector<double>& y) {
        double squared = 0.0;
        for (size_t c = 0; c < x.size(); ++c) squared += (x[c] - y[c]) * (x[c] - y[c]);
        return std::sqrt(squared);
    }

    void interpolate_face(int face, const Vec3& bary, std::vector<double>& value) const {
        for (int c = 0; c < channel_.dimension; ++c) {
            value[size_t(c)] = 0.0;
            for (int k = 0; k < 3; ++k) value[size_t(c)] += bary[k] * corner_value(3 * face + k)[c];
        }
    }

    // p as a point of `face`: p itself, or, when p lies on an edge or vertex of its face that
    // `face` shares, the same point in `face`'s coordinates.
    bool on_face(const SurfacePoint& p, int face, SurfacePoint& out) const {
        if (p.face == face) {
            out = p;
            return true;
        }
        const Face& from = source_.faces[size_t(p.face)];
        const Face& to = source_.faces[size_t(face)];
        out = SurfacePoint{face, Vec3::Zero()};
        double covered = 0.0;
        for (int k = 0; k < 3; ++k) {
            if (p.bary[k] < kOnClosure) continue;
            const auto corner = std::find(to.begin(), to.end(), from[size_t(k)]);
            if (corner == to.end()) return false;
            out.bary[corner - to.begin()] = p.bary[k];
            covered += p.bary[k];
        }
        if (!(covered > 0.0)) return false;
        out.bary /= covered;
        return true;
    }

    // p as a point of a face of `chart`: its own face, or, when p lies on an edge or vertex of
    // its face, the neighbouring face of that chart sharing it.
    bool express(const SurfacePoint& p, int chart, SurfacePoint& out) const {
        if (chart_[size_t(p.face)] == chart) {
            out = p;
            return true;
        }
        int zeros = 0, nonzero = -1, zero = -1;
        for (int k = 0; k < 3; ++k) {
            if (p.bary[k] < kOnBoundary) {
                ++zeros;
                zero = k;
            } else {
                nonzero = k;
            }
        }
        if (zeros == 2) {
            const int v = source_.faces[size_t(p.face)][size_t(nonzero)];
            bool found = false;
            connectivity_.for_each_outgoing(v, [&](int h) {
                if (found || chart_[size_t(h / 3)] != chart) return;
                out.face = h / 3;  // half-edge h starts at corner h % 3 of face h / 3
                out.bary = Vec3::Zero();
                out.bary[h % 3] = 1.0;
                found = true;
            });
            return found;
        }
        if (zeros == 1) {
            // Edge opposite corner `zero`, from corner zero + 1 (a) to corner zero + 2 (b).
            const int h = 3 * p.face + (zero + 1) % 3;
            const int o = connectivity_.opposite(h);
            if (o < 0 || chart_[size_t(o / 3)] != chart) return false;
            const double wa = p.bary[(zero + 1) % 3], wb = p.bary[(zero + 2) % 3];
            out.face = o / 3;
            out.bary = Vec3::Zero();
            out.bary[o % 3] = wb / (wa + wb);  // o runs from b to a
            out.bary[(o % 3 + 1) % 3] = wa / (wa + wb);
            return true;
        }
        return false;
    }

    // The affine continuation of the reference face's values, at p's position projected onto
    // the reference face's plane.
    void extrapolate(const SurfacePoint& p, int reference_face, std::vector<double>& value) const {
        const Face& f = source_.faces[size_t(reference_face)];
        const Vec3 x0 = source_.positions[size_t(f[0])];
        const Vec3 e1 = source_.positions[size_t(f[1])] - x0, e2 = source_.positions[size_t(f[2])] - x0;
        const Vec3 r = position_of(source_, p) - x0;
        Eigen::Matrix2d G;
        G << e1.dot(e1), e1.dot(e2), e1.dot(e2), e2.dot(e2);
        const Eigen::Vector2d beta = G.ldlt().solve(Eigen::Vector2d(e1.dot(r), e2.dot(r)));
        interpolate_face(reference_face, Vec3(1.0 - beta[0] - beta[1], beta[0], beta[1]), value);
    }

    static int count_split_vertices(const Mesh& target, const Channel& out) {
        std::vector<int> first_corner(target.positions.size(), -1);  // -2 once counted as split
        int split = 0;
        for (int c = 0; c < 3 * target.face_count(); ++c) {
            int& first = first_corner[size_t(target.faces[size_t(c / 3)][size_t(c % 3)])];
            if (first == -1) {
                first = c;
            } else if (first >= 0 &&
                       !std::equal(out.at(size_t(c)), out.at(size_t(c)) + out.dimension, out.at(size_t(first)))) {
                first = -2;
                ++split;
            }
        }
        return split;
    }

    const SurfaceMap& map_;
    const Mesh& source_;
    const Channel& channel_;
    Connectivity connectivity_;
    std::vector<int> chart_;
    int chart_count_ = 0;
    std::vector<double> chart_extent_;
};

}  // namespace

int corner_channel_charts(const Mesh& mesh, const Connectivity& connectivity, const Channel& channel,
                          std::vector<int>& chart_of_face) {
    check_channel(channel, 3 * mesh.faces.size(), "corner");
    const int d = channel.dimension;
    float scale = 1.0f;
    for (float x : channel.values) scale = std::max(scale, std::abs(x));
    const float tolerance = 1e-6f * scale;
    auto same = [&](int c0, int c1) {
        for (int k = 0; k < d; ++k)
            if (std::abs(channel.at(size_t(c0))[k] - channel.at(size_t(c1))[k]) > tolerance) return false;
        return true;
    };
    std::vector<int> parent(mesh.faces.size());
    std::iota(parent.begin(), parent.end(), 0);
    for (int h = 0; h < connectivity.halfedge_count(); ++h) {
        const int o = connectivity.opposite(h);
        if (o < h) continue;  // each interior edge once; boundary edges (o = -1) join nothing
        const int f = h / 3, g = o / 3;
        const int f_from = h, f_to = 3 * f + (h % 3 + 1) % 3;
        const int g_from = o, g_to = 3 * g + (o % 3 + 1) % 3;  // o runs the other way
        if (same(f_from, g_to) && same(f_to, g_from)) parent[size_t(find_root(parent, f))] = find_root(parent, g);
    }
    chart_of_face.assign(mesh.faces.size(), -1);
    std::vector<int> id_of_root(mesh.faces.size(), -1);
    int charts = 0;
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        const int r = find_root(parent, int(f));
        if (id_of_root[size_t(r)] < 0) id_of_root[size_t(r)] = charts++;
        chart_of_face[f] = id_of_root[size_t(r)];
    }
    return charts;
}

Channel transfer_corner_channel(const SurfaceMap& map, const Channel& source_channel, CornerTransferStats* stats) {
    CornerTransferStats local;
    CornerTransfer transfer(map, source_channel);
    return transfer.run(stats ? *stats : local);
}

std::vector<double> transfer_vertex_values(const SurfaceMap& map, const std::vector<double>& values, int dimension) {
    const Mesh& source = map.source();
    if (dimension < 1 || values.size() != source.positions.size() * size_t(dimension))
        fail(SMAP_ERROR_SIZE_MISMATCH, "vertex values: " + std::to_string(values.size()) + " values for " +
                                           std::to_string(source.positions.size()) + " source vertices of dimension " +
                                           std::to_string(dimension));
    const size_t d = size_t(dimension);
    std::vector<double> out(map.inverse().size() * d, 0.0);
    for (size_t w = 0; w < map.inverse().size(); ++w) {
        const SurfacePoint& p = map.inverse()[w];
        const Face& f = source.faces[size_t(p.face)];
        for (size_t c = 0; c < d; ++c)
            for (int k = 0; k < 3; ++k) out[w * d + c] += p.bary[k] * values[size_t(f[size_t(k)]) * d + c];
    }
    return out;
}

Channel transfer_vertex_channel(const SurfaceMap& map, const Channel& source_channel) {
    check_channel(source_channel, map.source().positions.size(), "source vertex");
    const std::vector<double> out = transfer_vertex_values(
        map, std::vector<double>(source_channel.values.begin(), source_channel.values.end()), source_channel.dimension);
    return Channel{source_channel.name, source_channel.dimension, std::vector<float>(out.begin(), out.end())};
}

std::vector<int> transfer_vertex_labels(const SurfaceMap& map, const std::vector<int>& source_labels) {
    const Mesh& source = map.source();
    if (source_labels.size() != source.positions.size())
        fail(SMAP_ERROR_SIZE_MISMATCH, "vertex labels: " + std::to_string(source_labels.size()) + " labels for " +
                                           std::to_string(source.positions.size()) + " source vertices");
    std::vector<int> out(map.inverse().size());
    for (size_t w = 0; w < out.size(); ++w) {
        const SurfacePoint& p = map.inverse()[w];
        int k = 0;
        p.bary.maxCoeff(&k);
        out[w] = source_labels[size_t(source.faces[size_t(p.face)][size_t(k)])];
    }
    return out;
}

std::vector<int> transfer_face_labels(const SurfaceMap& map, const std::vector<int>& source_labels) {
    if (source_labels.size() != map.source().faces.size())
        fail(SMAP_ERROR_SIZE_MISMATCH, "face labels: " + std::to_string(source_labels.size()) + " labels for " +
                                           std::to_string(map.source().faces.size()) + " source faces");
    std::vector<int> out(map.target().faces.size());
    for (int t = 0; t < int(out.size()); ++t)
        out[size_t(t)] = source_labels[size_t(map.evaluate_inverse(SurfacePoint{t, Vec3::Constant(1.0 / 3.0)}).face)];
    return out;
}

Mesh transfer_attributes(const SurfaceMap& map, CornerTransferStats* stats) {
    Mesh out = map.target();
    for (const Channel& c : map.source().vertex_attributes.channels()) {
        Channel t = transfer_vertex_channel(map, c);
        out.vertex_attributes.add(t.name, t.dimension, 0).values = std::move(t.values);
    }
    for (const Channel& c : map.source().corner_attributes.channels()) {
        Channel t = transfer_corner_channel(map, c, stats);
        out.corner_attributes.add(t.name, t.dimension, 0).values = std::move(t.values);
    }
    return out;
}

}  // namespace smap::apps
