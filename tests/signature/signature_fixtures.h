// Surfaces and curves shared by the signature tests.
#pragma once

#include "mesh/connectivity.h"
#include "mesh/editing.h"
#include "mesh/mesh.h"
#include "mesh/primitives.h"

#include <cmath>
#include <functional>
#include <vector>

namespace smap::test {

// The boundary of the faces whose centroids satisfy `inside`, as a vertex cycle of `mesh` with
// the region on its left (one region, one loop expected).
inline std::vector<int> region_boundary(const Mesh& mesh, const std::function<bool(const Vec3&)>& inside) {
    std::vector<int> faces;
    for (int f = 0; f < mesh.face_count(); ++f) {
        const Face& t = mesh.faces[size_t(f)];
        const Vec3 c =
            (mesh.positions[size_t(t[0])] + mesh.positions[size_t(t[1])] + mesh.positions[size_t(t[2])]) / 3.0;
        if (inside(c)) faces.push_back(f);
    }
    const SubMesh sub = extract_faces(mesh, faces);
    const std::vector<std::vector<int>> loops = Connectivity(sub.mesh).boundary_vertex_loops();
    std::vector<int> cycle;
    for (int v : loops.at(0)) cycle.push_back(sub.vertex_to_parent[size_t(v)]);
    return cycle;
}

// The parallel of make_uv_sphere(radius, resolution) at band `band` (1 is the first below the
// north pole), counter-clockwise seen from above: the north cap is on its left.
inline std::vector<int> uv_sphere_parallel(int resolution, int band) {
    std::vector<int> ring;
    for (int k = 0; k < resolution; ++k) ring.push_back(1 + (band - 1) * resolution + k);
    return ring;
}

// The rectangle [0, width] x [0, 1] rolled isometrically about the y axis onto a cylinder of
// radius width / (1.5 pi): three quarters of a turn.
inline Mesh rolled(Mesh m, double width) {
    const double radius = width / (1.5 * M_PI);
    for (Vec3& p : m.positions) {
        const double a = p.x() / radius;
        p = Vec3(radius * std::sin(a), p.y(), radius * (1.0 - std::cos(a)));
    }
    return m;
}

}  // namespace smap::test
