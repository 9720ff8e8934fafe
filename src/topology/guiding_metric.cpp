// smap topology: guiding and repelling edge metrics.
#include "topology/guiding_metric.h"

#include "core/error.h"

#include <cmath>
#include <deque>
#include <functional>
#include <string>

namespace smap::topology {

std::vector<int> hop_distance(const Connectivity& c, const std::vector<int>& sources) {
    std::vector<int> hops(size_t(c.vertex_count()), -1);
    std::deque<int> queue;
    for (int s : sources) {
        if (s < 0 || s >= c.vertex_count())
            fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, "hop_distance: curve vertex " + std::to_string(s) + " is out of range");
        if (hops[size_t(s)] < 0) {
            hops[size_t(s)] = 0;
            queue.push_back(s);
        }
    }
    while (!queue.empty()) {
        const int v = queue.front();
        queue.pop_front();
        c.for_each_neighbor(v, [&](int u) {
            if (hops[size_t(u)] < 0) {
                hops[size_t(u)] = hops[size_t(v)] + 1;
                queue.push_back(u);
            }
        });
    }
    return hops;
}

namespace {

std::vector<double> scaled_metric(const Mesh& mesh, const Connectivity& c, const std::vector<int>& hops,
                                  const std::function<double(int)>& weight) {
    std::vector<double> w(size_t(c.vertex_count()), 1.0);
    for (int v = 0; v < c.vertex_count(); ++v)
        if (hops[size_t(v)] >= 0) w[size_t(v)] = weight(hops[size_t(v)]);
    std::vector<double> metric(size_t(c.edge_count()));
    for (int e = 0; e < c.edge_count(); ++e) {
        const int h = c.edge_halfedge(e);
        const int a = c.from(h), b = c.to(h);
        metric[size_t(e)] = 0.5 * (w[size_t(a)] + w[size_t(b)]) * (mesh.positions[size_t(a)] - mesh.positions[size_t(b)]).norm();
    }
    return metric;
}

void require_parameters(double threshold_hops, double alpha, const char* what) {
    if (!(threshold_hops >= 1.0) || !std::isfinite(threshold_hops))
        fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(what) + ": threshold D must be at least 1 hop");
    if (!(alpha > 0.0) || !std::isfinite(alpha))
        fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(what) + ": alpha must be positive");
}

}  // namespace

std::vector<double> guiding_metric(const Mesh& mesh, const Connectivity& c, const std::vector<int>& guide_vertices,
                                   double threshold_hops, double alpha) {
    require_parameters(threshold_hops, alpha, "guiding_metric");
    const std::vector<int> hops = hop_distance(c, guide_vertices);
    return scaled_metric(mesh, c, hops, [&](int d) {
        return double(d) > threshold_hops ? 1.0 : std::pow(double(d) / threshold_hops, alpha);
    });
}

std::vector<double> repelling_metric(const Mesh& mesh, const Connectivity& c, const std::vector<int>& curve_vertices,
                                     double threshold_hops, double alpha, double strength) {
    require_parameters(threshold_hops, alpha, "repelling_metric");
    if (!(strength >= 0.0) || !std::isfinite(strength))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "repelling_metric: strength must be finite and >= 0");
    const std::vector<int> hops = hop_distance(c, curve_vertices);
    return scaled_metric(mesh, c, hops, [&](int d) {
        return double(d) >= threshold_hops ? 1.0 : 1.0 + strength * std::pow(1.0 - double(d) / threshold_hops, alpha);
    });
}

}  // namespace smap::topology
