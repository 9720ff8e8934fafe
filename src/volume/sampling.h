// smap volume: uniform point sets on surfaces and spheres.
//
// Source and collocation points of the method of fundamental solutions should cover their
// surfaces evenly (section 6.3.1). We draw many area-weighted random candidates and keep a
// farthest-point subset: each new point is the candidate farthest from all points kept so far,
// which spaces the points nearly evenly (a greedy 2-approximation of the best covering) without
// the parameter tuning a Poisson-disk radius needs. Everything is deterministic for a seed, and
// the same on every platform (the generator and its conversion to doubles are our own).
#pragma once

#include "mesh/mesh.h"

#include <cstdint>
#include <vector>

namespace smap::volume {

// SplitMix64: small, fast, identical everywhere; enough for sampling.
class Random {
public:
    explicit Random(uint64_t seed) : state_(seed) {}
    uint64_t next();
    double uniform();  // in [0, 1), 53 random bits

private:
    uint64_t state_;
};

// A point on a triangle mesh: face and barycentric coordinates (summing to 1).
struct SurfaceSample {
    int face = -1;
    Vec3 barycentric = Vec3::Zero();
};

inline Vec3 sample_position(const std::vector<Vec3>& positions, const std::vector<Face>& faces, const SurfaceSample& s) {
    const Face& f = faces[size_t(s.face)];
    return s.barycentric[0] * positions[size_t(f[0])] + s.barycentric[1] * positions[size_t(f[1])] +
           s.barycentric[2] * positions[size_t(f[2])];
}

// `count` independent points, uniform with respect to area. Faces with zero area get none; if
// the total area is zero the result is empty.
std::vector<SurfaceSample> sample_by_area(const std::vector<Vec3>& positions, const std::vector<Face>& faces,
                                          int count, Random& random);

// Indices of `count` candidates chosen by farthest-point sampling. Distances start from the
// points in `fixed` (kept already, not candidates); if `fixed` is empty the first choice is
// the candidate farthest from the candidates' centroid. count is clamped to the candidates.
// With weights (one per candidate, >= 1), the next choice maximizes weight * distance instead,
// so a candidate of weight w is taken where its neighbourhood is w times denser. With a
// stop_radius > 0 the choice ends early, once every candidate lies within stop_radius (weighted)
// of a point kept.
std::vector<int> farthest_point_subset(const std::vector<Vec3>& candidates, int count,
                                       const std::vector<Vec3>& fixed = {}, const std::vector<double>& weights = {},
                                       double stop_radius = 0.0);

// `count` nearly uniform points on a sphere (the Fibonacci lattice: equal-area latitude bands,
// golden-angle longitudes).
std::vector<Vec3> fibonacci_sphere(int count, const Vec3& center, double radius);

}  // namespace smap::volume
