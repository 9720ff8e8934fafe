// Small meshes built by hand for the mesh-core tests, independent of src/mesh/primitives.cpp so
// that the core is tested without trusting the generators. All are manifold and consistently
// oriented (counter-clockwise seen from outside, or from +z for planar ones).
#pragma once

#include "core/numbers.h"
#include "mesh/connectivity.h"
#include "mesh/editing.h"
#include "mesh/mesh.h"
#include "mesh/topology_summary.h"
#include "test_support.h"

#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace smap::test {


// Deterministic uniform numbers in [-1, 1] (the same on every platform and standard library).
class Jitter {
public:
    explicit Jitter(uint64_t seed) : state_(seed * 2862933555777941757ull + 3037000493ull) {}
    double operator()() {
        state_ = state_ * 6364136223846793005ull + 1442695040888963407ull;
        return double(state_ >> 11) / double(1ull << 53) * 2.0 - 1.0;
    }

private:
    uint64_t state_;
};

// Planar grid of nx by ny unit cells on [0, nx] x [0, ny], z = 0; vertex (i, j) is j (nx + 1) + i.
// Each cell is split along its diagonal from (i, j) to (i + 1, j + 1). Interior vertices move by
// up to `jitter` (< 0.25 keeps every triangle positively oriented) in x and y.
inline Mesh grid(int nx, int ny, double jitter = 0.0, uint64_t seed = 1) {
    Mesh m;
    Jitter random(seed);
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) {
            Vec3 p(i, j, 0.0);
            if (i > 0 && i < nx && j > 0 && j < ny) {
                p.x() += jitter * random();
                p.y() += jitter * random();
            }
            m.positions.push_back(p);
        }
    auto id = [&](int i, int j) { return j * (nx + 1) + i; };
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            m.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            m.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return m;
}

// The same grid with both pairs of opposite sides identified, embedded as a torus of revolution
// (major radius R, minor radius r); vertex (i, j) is j n + i. Outward oriented.
inline Mesh grid_torus(int n, int m, double R = 2.0, double r = 0.7) {
    Mesh mesh;
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < n; ++i) {
            const double u = 2 * kPi * i / n, v = 2 * kPi * j / m;
            mesh.positions.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                                        r * std::sin(v));
        }
    auto id = [&](int i, int j) { return ((j + m) % m) * n + (i + n) % n; };
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < n; ++i) {
            mesh.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            mesh.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return mesh;
}

// Open cylinder: the grid with its left and right sides identified; n around, `rows` rings of
// quads, radius `radius`, height `rows * height_step`. Vertex (i, j) is j n + i. Outward.
inline Mesh grid_cylinder(int n, int rows, double radius = 1.0, double height_step = 0.5) {
    Mesh mesh;
    for (int j = 0; j <= rows; ++j)
        for (int i = 0; i < n; ++i) {
            const double u = 2 * kPi * i / n;
            mesh.positions.emplace_back(radius * std::cos(u), radius * std::sin(u), j * height_step);
        }
    auto id = [&](int i, int j) { return j * n + (i + n) % n; };
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < n; ++i) {
            mesh.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            mesh.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return mesh;
}

// Vertices 0..3: +x, +y, -x, -y; 4: +z; 5: -z. Faces 0..3 around +z, 4..7 around -z.
inline Mesh octahedron() {
    Mesh m;
    m.positions = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)};
    m.faces = {{4, 0, 1}, {4, 1, 2}, {4, 2, 3}, {4, 3, 0}, {5, 1, 0}, {5, 2, 1}, {5, 3, 2}, {5, 0, 3}};
    return m;
}

inline Mesh tetrahedron() {
    Mesh m;
    m.positions = {Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1)};
    m.faces = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
    return m;
}

// The octahedron subdivided `levels` times (each triangle into four) and projected onto the
// sphere of the given radius.
inline Mesh subdivided_sphere(int levels, double radius = 1.0) {
    Mesh m = octahedron();
    for (int level = 0; level < levels; ++level) {
        std::map<std::pair<int, int>, int> midpoint;
        auto mid = [&](int a, int b) {
            const auto key = std::make_pair(std::min(a, b), std::max(a, b));
            auto it = midpoint.find(key);
            if (it != midpoint.end()) return it->second;
            const int v = m.vertex_count();
            m.positions.push_back((0.5 * (m.positions[size_t(a)] + m.positions[size_t(b)])).normalized());
            midpoint.emplace(key, v);
            return v;
        };
        std::vector<Face> faces;
        for (const Face& t : m.faces) {
            const int ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
            faces.push_back({t[0], ab, ca});
            faces.push_back({ab, t[1], bc});
            faces.push_back({ca, bc, t[2]});
            faces.push_back({ab, bc, ca});
        }
        m.faces = std::move(faces);
    }
    for (Vec3& p : m.positions) p = radius * p.normalized();
    return m;
}

// A disk made of k triangles around vertex 0 at the origin; ring vertex i (1..k) at angle
// 2 pi (i - 1) / k, counter-clockwise.
inline Mesh fan(int k) {
    Mesh m;
    m.positions.emplace_back(0, 0, 0);
    for (int i = 0; i < k; ++i) m.positions.emplace_back(std::cos(2 * kPi * i / k), std::sin(2 * kPi * i / k), 0);
    for (int i = 0; i < k; ++i) m.faces.push_back({0, 1 + i, 1 + (i + 1) % k});
    return m;
}

// Moebius strip of n quads: column i has vertices 2i (one edge of the strip) and 2i + 1 (the
// other); the last column of quads joins column n - 1 to column 0 with the two edges swapped.
inline Mesh moebius_strip(int n) {
    Mesh m;
    for (int i = 0; i < n; ++i) {
        const double u = 2 * kPi * i / n;
        const Vec3 radial(std::cos(u), std::sin(u), 0.0);
        const Vec3 across = std::cos(u / 2) * radial + std::sin(u / 2) * Vec3(0, 0, 1);
        m.positions.push_back(2.0 * radial - 0.5 * across);
        m.positions.push_back(2.0 * radial + 0.5 * across);
    }
    for (int i = 0; i < n; ++i) {
        const int a = 2 * i, b = 2 * i + 1;
        int c = 2 * (i + 1), d = 2 * (i + 1) + 1;
        if (i == n - 1) {
            c = 1;
            d = 0;
        }
        m.faces.push_back({a, c, d});
        m.faces.push_back({a, d, b});
    }
    return m;
}

inline bool same_geometry(const Mesh& a, const Mesh& b) {
    if (a.positions.size() != b.positions.size() || a.faces != b.faces) return false;
    for (size_t v = 0; v < a.positions.size(); ++v)
        for (int k = 0; k < 3; ++k) {
            const double x = a.positions[v][k], y = b.positions[v][k];
            if (!(x == y) && !(std::isnan(x) && std::isnan(y))) return false;
        }
    return true;
}

inline bool same_channels(const Attributes& a, const Attributes& b) {
    if (a.channels().size() != b.channels().size()) return false;
    for (size_t i = 0; i < a.channels().size(); ++i) {
        const Channel& x = a.channels()[i];
        const Channel& y = b.channels()[i];
        if (x.name != y.name || x.dimension != y.dimension || x.values != y.values) return false;
    }
    return true;
}

// Bit-for-bit equality of positions, faces and channels (NaN equals NaN in the same place).
inline bool identical(const Mesh& a, const Mesh& b) {
    return same_geometry(a, b) && same_channels(a.vertex_attributes, b.vertex_attributes) &&
           same_channels(a.corner_attributes, b.corner_attributes);
}

// The zero set of the piecewise-linear interpolant of per-vertex `values`, as a closed path of
// surface points (mesh/editing.h): vertices where the value is exactly 0, and the crossing of
// every edge whose ends have strictly opposite signs (t = v_a / (v_a - v_b)). Each face whose
// closure meets the zero set in exactly two points gives a segment. Meant for one closed curve
// without faces that are zero throughout; the result is empty if the segments do not chain into
// one cycle through every point.
inline std::vector<PathPoint> level_set_path(const Mesh& mesh, const std::vector<double>& values) {
    std::map<std::pair<int, int>, int> index;  // (a, -1) a vertex, (a, b) a < b an edge
    std::vector<PathPoint> points;
    const auto point = [&](int a, int b) {
        std::pair<int, int> key = b < 0 ? std::pair{a, -1} : std::pair{std::min(a, b), std::max(a, b)};
        auto it = index.find(key);
        if (it != index.end()) return it->second;
        PathPoint p;
        p.a = key.first;
        p.b = key.second;
        if (b >= 0) p.t = values[size_t(p.a)] / (values[size_t(p.a)] - values[size_t(p.b)]);
        points.push_back(p);
        return index[key] = int(points.size()) - 1;
    };
    std::map<std::pair<int, int>, int> segments;
    for (const Face& f : mesh.faces) {
        std::vector<int> on;
        for (int k = 0; k < 3; ++k) {
            const int a = f[size_t(k)], b = f[size_t((k + 1) % 3)];
            const double va = values[size_t(a)], vb = values[size_t(b)];
            if (va == 0.0) on.push_back(point(a, -1));
            if ((va < 0.0 && vb > 0.0) || (va > 0.0 && vb < 0.0)) on.push_back(point(a, b));
        }
        if (on.size() == 2) segments[{std::min(on[0], on[1]), std::max(on[0], on[1])}] = 1;
    }
    std::vector<std::vector<int>> next(points.size());
    for (const auto& s : segments) {
        next[size_t(s.first.first)].push_back(s.first.second);
        next[size_t(s.first.second)].push_back(s.first.first);
    }
    for (const auto& n : next)
        if (n.size() != 2) return {};
    std::vector<PathPoint> path = {points[0]};
    for (int previous = 0, at = next[0][0]; at != 0;) {
        path.push_back(points[size_t(at)]);
        const int step = next[size_t(at)][0] == previous ? next[size_t(at)][1] : next[size_t(at)][0];
        previous = at;
        at = step;
    }
    if (path.size() != points.size()) return {};
    return path;
}

}  // namespace smap::test
