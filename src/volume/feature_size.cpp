#include "volume/feature_size.h"

#include "core/parallel.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace smap::volume {

namespace {

// The bracket of the first maximum is refined until the maximum is known to this fraction of an
// edge (far below the discretization's error), in at most kMaxRefinements distance queries.
constexpr double kRadiusTolerance = 1e-3;
constexpr int kMaxRefinements = 40;
constexpr int kMaxMarchSteps = 200;

struct RaySample {
    double t, d;
};

// The largest value of the upper envelope min_i (d_i + |t - t_i|) between neighbouring samples,
// and where it lies: a 1-Lipschitz function stays below it.
struct EnvelopePeak {
    double t, bound;
    size_t after;  // the peak lies between samples after and after + 1
};

EnvelopePeak envelope_peak(const std::vector<RaySample>& samples) {
    EnvelopePeak best{samples[0].t, samples[0].d, 0};
    for (size_t i = 0; i + 1 < samples.size(); ++i) {
        const RaySample& a = samples[i];
        const RaySample& b = samples[i + 1];
        const double bound = 0.5 * (a.d + b.d + (b.t - a.t));
        if (bound > best.bound) best = {std::clamp(0.5 * (a.t + b.t + b.d - a.d), a.t, b.t), bound, i};
    }
    return best;
}

// The distance to the boundary along the ray is 1-Lipschitz in t, so its maximum over a bracket
// is found by Piyavskii's method: sample where the envelope of the samples peaks until that
// peak exceeds the best sample by at most the tolerance. Near the medial axis the distance is a
// kink with slopes near 1 and -1, which the envelope meets in one or two samples, where golden
// sections took twenty; those queries are the expensive ones (there much of the boundary is
// nearly as close as the nearest point, and the tree must look at all of it).
double radius_along_ray(const Solid& solid, const Vec3& v, const Vec3& inward, double cap, double edge) {
    const auto distance = [&](double t) { return std::min(cap, solid.tree().closest(v + t * inward, cap).distance); };
    double lo = 0.0, mid = 0.0, mid_distance = 0.0, lo_distance = 0.0;
    for (int step = 0; step < kMaxMarchSteps; ++step) {
        const double t = mid + std::max(0.25 * mid_distance, 0.5 * edge);
        const double d = distance(t);
        if (d >= cap) return cap;
        if (d < mid_distance) {
            // The first maximum lies in [lo, t].
            std::vector<RaySample> samples{{lo, lo_distance}, {mid, mid_distance}, {t, d}};
            double best = mid_distance;
            for (int k = 0; k < kMaxRefinements; ++k) {
                const EnvelopePeak peak = envelope_peak(samples);
                if (peak.bound - best <= kRadiusTolerance * edge) break;
                const double value = distance(peak.t);
                best = std::max(best, value);
                samples.insert(samples.begin() + std::ptrdiff_t(peak.after) + 1, RaySample{peak.t, value});
            }
            return best;
        }
        lo = mid, lo_distance = mid_distance, mid = t, mid_distance = d;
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
