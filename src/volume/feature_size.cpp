#include "volume/feature_size.h"

#include "core/parallel.h"

#include <algorithm>
#include <cmath>

namespace smap::volume {

namespace {

// Golden sections shrink the bracket (a quarter of the distance wide) to 0.618^20 of its width:
// far below the discretization's error.
constexpr int kGoldenSteps = 20;
constexpr int kMaxMarchSteps = 200;

double radius_along_ray(const Solid& solid, const Vec3& v, const Vec3& inward, double cap, double edge) {
    const auto distance = [&](double t) { return std::min(cap, solid.tree().closest(v + t * inward, cap).distance); };
    double lo = 0.0, mid = 0.0, mid_distance = 0.0;
    for (int step = 0; step < kMaxMarchSteps; ++step) {
        const double t = mid + std::max(0.25 * mid_distance, 0.5 * edge);
        const double d = distance(t);
        if (d >= cap) return cap;
        if (d < mid_distance) {
            // The first maximum lies in [lo, t]: golden-section search for it.
            double a = lo, b = t;
            const double g = 0.5 * (std::sqrt(5.0) - 1.0);
            double x1 = b - g * (b - a), x2 = a + g * (b - a);
            double f1 = distance(x1), f2 = distance(x2);
            for (int k = 0; k < kGoldenSteps; ++k) {
                if (f1 < f2) {
                    a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = distance(x2);
                } else {
                    b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = distance(x1);
                }
            }
            return std::max({mid_distance, f1, f2});
        }
        lo = mid, mid = t, mid_distance = d;
    }
    return mid_distance;
}

}  // namespace

std::vector<double> inner_medial_radii(const Solid& solid, const std::vector<Vec3>& normals, double cap,
                                       double edge_length, int threads) {
    const std::vector<Vec3>& positions = solid.boundary().positions;
    std::vector<double> radii(positions.size(), cap);
    parallel_for(std::ptrdiff_t(positions.size()), threads, 256, [&](std::ptrdiff_t b, std::ptrdiff_t e) {
        for (std::ptrdiff_t v = b; v < e; ++v)
            if (normals[size_t(v)].squaredNorm() > 0.5)
                radii[size_t(v)] = radius_along_ray(solid, positions[size_t(v)], -normals[size_t(v)], cap, edge_length);
    });
    return radii;
}

}  // namespace smap::volume
