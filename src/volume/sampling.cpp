#include "volume/sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace smap::volume {

uint64_t Random::next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

double Random::uniform() { return double(next() >> 11) * (1.0 / 9007199254740992.0); }

std::vector<SurfaceSample> sample_by_area(const std::vector<Vec3>& positions, const std::vector<Face>& faces,
                                          int count, Random& random) {
    std::vector<double> cumulative(faces.size());
    double total = 0.0;
    for (size_t f = 0; f < faces.size(); ++f) {
        const Vec3& a = positions[size_t(faces[f][0])];
        total += 0.5 * (positions[size_t(faces[f][1])] - a).cross(positions[size_t(faces[f][2])] - a).norm();
        cumulative[f] = total;
    }
    std::vector<SurfaceSample> samples;
    if (!(total > 0.0) || count <= 0) return samples;
    samples.reserve(size_t(count));
    for (int i = 0; i < count; ++i) {
        const double target = random.uniform() * total;
        size_t f = size_t(std::upper_bound(cumulative.begin(), cumulative.end(), target) - cumulative.begin());
        f = std::min(f, faces.size() - 1);
        // Uniform in the triangle: fold the unit square's upper half back onto the lower one.
        double u = random.uniform(), v = random.uniform();
        if (u + v > 1.0) {
            u = 1.0 - u;
            v = 1.0 - v;
        }
        samples.push_back({int(f), Vec3(1.0 - u - v, u, v)});
    }
    return samples;
}

std::vector<int> farthest_point_subset(const std::vector<Vec3>& candidates, int count, const std::vector<Vec3>& fixed,
                                       const std::vector<double>& weights, double stop_radius) {
    const int n = int(candidates.size());
    count = std::clamp(count, 0, n);
    std::vector<int> chosen;
    if (count == 0) return chosen;
    chosen.reserve(size_t(count));
    std::vector<double> nearest(size_t(n), std::numeric_limits<double>::infinity());
    // nearest holds (weight * distance)^2 to the points kept so far.
    const bool weighted = weights.size() == candidates.size();
    auto absorb = [&](const Vec3& p) {
        for (int i = 0; i < n; ++i) {
            const double w = weighted ? weights[size_t(i)] : 1.0;
            nearest[size_t(i)] = std::min(nearest[size_t(i)], w * w * (candidates[size_t(i)] - p).squaredNorm());
        }
    };
    int next = 0;
    if (fixed.empty()) {
        Vec3 centroid = Vec3::Zero();
        for (const Vec3& p : candidates) centroid += p;
        centroid /= double(n);
        double far = -1.0;
        for (int i = 0; i < n; ++i) {
            const double d = (candidates[size_t(i)] - centroid).squaredNorm();
            if (d > far) {
                far = d;
                next = i;
            }
        }
    } else {
        for (const Vec3& p : fixed) absorb(p);
        next = int(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
    }
    const double stop = stop_radius * stop_radius;
    for (int k = 0; k < count; ++k) {
        if (stop > 0.0 && nearest[size_t(next)] <= stop) break;
        chosen.push_back(next);
        absorb(candidates[size_t(next)]);
        nearest[size_t(next)] = -1.0;  // never again
        next = int(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
    }
    return chosen;
}

std::vector<Vec3> fibonacci_sphere(int count, const Vec3& center, double radius) {
    std::vector<Vec3> points;
    points.reserve(size_t(std::max(count, 0)));
    const double golden_angle = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < count; ++i) {
        const double z = 1.0 - 2.0 * (i + 0.5) / count;
        const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
        const double phi = golden_angle * i;
        points.push_back(center + radius * Vec3(r * std::cos(phi), r * std::sin(phi), z));
    }
    return points;
}

}  // namespace smap::volume
