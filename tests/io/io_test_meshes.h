// Small meshes built by hand for the io tests, and the checks they share. Coordinates are exact in binary
// (multiples of 1/8), so every format, float or double, text or binary, can store them exactly.
#pragma once

#include "test_support.h"

#include "core/error.h"
#include "io/image.h"
#include "mesh/mesh.h"

#include <doctest.h>

#include <memory>
#include <string>
#include <vector>

namespace smap::test {

// An n x n grid of quads on [0, 1]^2 (z = x y / 8 so it is not planar), two triangles each, with
// corner UVs in two islands: columns left of x = 1/2 map to u in [0, 1/4], the others to
// u in [1/2, 3/4]. The vertices on the column x = 1/2 therefore carry two UVs: a seam.
inline Mesh make_textured_grid(int n = 4) {
    Mesh mesh;
    mesh.name = "grid";
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const double x = double(i) / n, y = double(j) / n;
            mesh.positions.emplace_back(x, y, x * y / 8.0);
        }
    auto id = [n](int i, int j) { return j * (n + 1) + i; };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            mesh.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            mesh.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    Channel& uv = mesh.corner_attributes.add(kChannelUV, 2, 3 * mesh.faces.size());
    for (size_t c = 0; c < 3 * mesh.faces.size(); ++c) {
        const size_t f = c / 3;
        const int v = mesh.faces[f][c % 3];
        const int i = v % (n + 1), j = v / (n + 1);
        const int quad_column = int(f / 2) % n;
        const bool left_island = 2 * quad_column < n;
        const float u = float(i) / float(n) / 2.0f;  // in [0, 1/2]
        uv.at(c)[0] = left_island ? u : u + 0.25f;
        uv.at(c)[1] = float(j) / float(n);
    }
    return mesh;
}

// The unit cube as 8 vertices and 12 outward-facing triangles.
inline Mesh make_cube() {
    Mesh mesh;
    for (int k = 0; k < 8; ++k) mesh.positions.emplace_back(k & 1, (k >> 1) & 1, (k >> 2) & 1);
    mesh.faces = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                  {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
    return mesh;
}

// A 4 x 4 RGBA checker texture with both encoded PNG bytes and pixels.
inline std::shared_ptr<const Image> make_test_texture() {
    std::vector<uint8_t> pixels(4 * 4 * 4);
    for (int p = 0; p < 16; ++p) {
        const bool dark = ((p % 4) + (p / 4)) % 2 == 0;
        pixels[size_t(4 * p)] = dark ? 20 : 230;
        pixels[size_t(4 * p + 1)] = uint8_t(16 * p);
        pixels[size_t(4 * p + 2)] = dark ? 200 : 10;
        pixels[size_t(4 * p + 3)] = 255;
    }
    return std::make_shared<const Image>(io::make_png_image(4, 4, 4, std::move(pixels)));
}


inline void check_same_positions(const Mesh& a, const Mesh& b) {
    REQUIRE(a.positions.size() == b.positions.size());
    int differing = 0;
    for (size_t v = 0; v < a.positions.size(); ++v) differing += a.positions[v] != b.positions[v];
    CHECK(differing == 0);
}

inline void check_same_faces(const Mesh& a, const Mesh& b) {
    REQUIRE(a.faces.size() == b.faces.size());
    int differing = 0;
    for (size_t f = 0; f < a.faces.size(); ++f) differing += a.faces[f] != b.faces[f];
    CHECK(differing == 0);
}

// Corner UVs must agree bit for bit.
inline void check_same_uvs(const Mesh& a, const Mesh& b) {
    const Channel* ua = a.uvs();
    const Channel* ub = b.uvs();
    REQUIRE(ua != nullptr);
    REQUIRE(ub != nullptr);
    REQUIRE(ua->values.size() == ub->values.size());
    int differing = 0;
    for (size_t i = 0; i < ua->values.size(); ++i) differing += ua->values[i] != ub->values[i];
    CHECK(differing == 0);
}

}  // namespace smap::test
