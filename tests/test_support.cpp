#include "test_support.h"
#include "core/numbers.h"
#include "mesh/editing.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <sys/stat.h>
#include <unistd.h>

namespace smap::test {

std::string corpus_path(const std::string& name) {
    const std::string path = std::string(SMAP_SOURCE_DIR) + "/../shared/meshes/" + name;
    struct stat info;
    return stat(path.c_str(), &info) == 0 ? path : std::string();
}

std::string scratch_dir() {
    static const std::string dir = [] {
        const char* base = std::getenv("SMAP_TEST_SCRATCH");
        std::string d = base && *base ? std::string(base) : std::string("/tmp/smap-tests-") + std::to_string(getpid());
        mkdir(d.c_str(), 0755);
        return d;
    }();
    return dir;
}

Mesh jittered_torus(double R, double r, int nu, int nv, double jitter, unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> offset(-jitter, jitter);
    Mesh mesh;
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            const double u = 2.0 * kPi * (i + offset(random)) / nu, v = 2.0 * kPi * (j + offset(random)) / nv;
            const double rho = R + r * std::cos(v);
            mesh.positions.emplace_back(rho * std::cos(u), rho * std::sin(u), r * std::sin(v));
        }
    auto id = [&](int i, int j) { return ((j + nv) % nv) * nu + (i + nu) % nu; };
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            mesh.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            mesh.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return mesh;
}

Eigen::Matrix3d random_rotation(unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal;
    const Eigen::Quaterniond q{normal(rng), normal(rng), normal(rng), normal(rng)};
    return q.normalized().toRotationMatrix();
}

// The mesh moved by x -> scale * rotation * x.
Mesh moved(Mesh mesh, const Eigen::Matrix3d& rotation, double scale) {
    for (Vec3& p : mesh.positions) p = scale * (rotation * p);
    return mesh;
}

Mesh midpoint_subdivision(const Mesh& mesh) { return subdivide_midpoints(mesh, Connectivity(mesh)); }

Mesh with_holes_at(const Mesh& mesh, const std::vector<Vec3>& points) {
    std::vector<int> centres;
    for (const Vec3& p : points) {
        int best = 0;
        for (int v = 1; v < mesh.vertex_count(); ++v)
            if ((mesh.positions[size_t(v)] - p).squaredNorm() < (mesh.positions[size_t(best)] - p).squaredNorm())
                best = v;
        centres.push_back(best);
    }
    std::vector<int> kept;
    for (int f = 0; f < mesh.face_count(); ++f) {
        bool around = false;
        for (const int v : mesh.faces[size_t(f)]) around = around || std::count(centres.begin(), centres.end(), v) > 0;
        if (!around) kept.push_back(f);
    }
    return extract_faces(mesh, kept).mesh;
}

}  // namespace smap::test
