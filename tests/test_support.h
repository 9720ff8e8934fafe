// Shared helpers for the doctest suite (native and under Node).
#pragma once

#include "core/error.h"
#include "mesh/connectivity.h"
#include "mesh/mesh.h"
#include "mesh/topology_summary.h"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

#ifndef SMAP_SOURCE_DIR
#define SMAP_SOURCE_DIR "."
#endif

namespace smap::test {

// Path of a file in the source tree, e.g. source_path("data/checker_sphere.glb").
inline std::string source_path(const std::string& relative) { return std::string(SMAP_SOURCE_DIR) + "/" + relative; }

// A mesh of the shared real-mesh corpus (../shared/meshes beside the checkout), or "" when the
// corpus is absent (the caller skips with a message).
std::string corpus_path(const std::string& name);

// A scratch directory for files a test writes (created on first use; shared by all tests).
std::string scratch_dir();
inline std::string scratch_path(const std::string& name) { return scratch_dir() + "/" + name; }

// Euler characteristic, genus, components and boundaries, from the library's summary.
inline TopologySummary topology_of(const Mesh& mesh) { return summarize_topology(mesh, Connectivity(mesh)); }

// Volume enclosed by a closed mesh (divergence theorem), positive when the faces are oriented
// outward: measured here, not by the library.
inline double signed_volume(const Mesh& mesh) {
    double v = 0.0;
    for (const Face& t : mesh.faces)
        v += mesh.positions[size_t(t[0])].dot(mesh.positions[size_t(t[1])].cross(mesh.positions[size_t(t[2])])) / 6.0;
    return v;
}

// A mesh as the shared, immutable handle the surface maps hold.
inline std::shared_ptr<const Mesh> shared_mesh(Mesh m) { return std::make_shared<const Mesh>(std::move(m)); }

// Runs `body` and returns the status of the smap::Error it threw (SMAP_OK if none), and its message.
template <class F>
smap_status status_of(F&& body, std::string* message = nullptr) {
    try {
        body();
    } catch (const Error& e) {
        if (message) *message = e.what();
        return e.status();
    }
    return SMAP_OK;
}

// A torus of revolution (radii R > r) on a coarse nu x nv parameter grid whose points are moved
// by up to `jitter` grid steps (seeded): many obtuse and sliver triangles, angles up to 179
// degrees at jitter 0.49.
Mesh jittered_torus(double R, double r, int nu, int nv, double jitter, unsigned seed);

// A rotation drawn uniformly (a normalized Gaussian quaternion) from the seed.
Eigen::Matrix3d random_rotation(unsigned seed);
// The mesh moved by x -> scale * rotation * x.
Mesh moved(Mesh mesh, const Eigen::Matrix3d& rotation, double scale);
// Every triangle split into four at its edge midpoints (the same surface, the input's vertices
// first and in order).
Mesh midpoint_subdivision(const Mesh& mesh);

// The mesh with the faces around the vertex nearest each point removed: one hole per point,
// bounded by that vertex's link.
Mesh with_holes_at(const Mesh& mesh, const std::vector<Vec3>& points);

// Whether the point (face, bary) of `mesh` is exactly vertex v: v is a corner of the face and
// carries weight 1.
inline bool exactly_at_vertex(const Mesh& mesh, int face, const Vec3& bary, int v) {
    const Face& f = mesh.faces[size_t(face)];
    for (int k = 0; k < 3; ++k)
        if (f[size_t(k)] == v) return bary[k] == 1.0;
    return false;
}

}  // namespace smap::test
