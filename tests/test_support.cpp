#include "test_support.h"
#include "core/numbers.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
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
    const Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
    return q.normalized().toRotationMatrix();
}

// The mesh moved by x -> scale * rotation * x.
Mesh moved(Mesh mesh, const Eigen::Matrix3d& rotation, double scale) {
    for (Vec3& p : mesh.positions) p = scale * (rotation * p);
    return mesh;
}

// Every triangle split into four at its edge midpoints (the same surface, the input's vertices
// first and in order).
Mesh midpoint_subdivision(const Mesh& mesh) {
    Mesh out;
    out.positions = mesh.positions;
    std::map<std::pair<int, int>, int> midpoint;
    auto middle = [&](int a, int b) {
        const std::pair<int, int> key(std::min(a, b), std::max(a, b));
        const auto it = midpoint.find(key);
        if (it != midpoint.end()) return it->second;
        out.positions.push_back(0.5 * (mesh.positions[size_t(a)] + mesh.positions[size_t(b)]));
        const int index = int(out.positions.size()) - 1;
        midpoint.emplace(key, index);
        return index;
    };
    for (const Face& f : mesh.faces) {
        const int ab = middle(f[0], f[1]), bc = middle(f[1], f[2]), ca = middle(f[2], f[0]);
        out.faces.push_back(Face{f[0], ab, ca});
        out.faces.push_back(Face{f[1], bc, ab});
        out.faces.push_back(Face{f[2], ca, bc});
        out.faces.push_back(Face{ab, bc, ca});
    }
    return out;
}

}  // namespace smap::test
