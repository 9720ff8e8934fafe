#include "mesh/validation.h"

#include "core/error.h"
#include "mesh/repair.h"

#include <cmath>

namespace smap {

namespace {

double squared_bbox_diagonal(const Mesh& mesh) {
    if (mesh.positions.empty()) return 0.0;
    Vec3 lo = mesh.positions[0], hi = lo;
    for (const Vec3& p : mesh.positions) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return (hi - lo).squaredNorm();
}

}  // namespace

std::vector<Problem> validate(const Mesh& mesh, const MeshOptions& options, size_t max_problems) {
    std::vector<Problem> problems;
    auto add = [&](smap_status s, std::string m) {
        if (problems.size() < max_problems) problems.push_back({s, std::move(m)});
    };
    if (mesh.faces.empty() || mesh.positions.empty()) {
        add(SMAP_ERROR_EMPTY_MESH, "mesh is empty (" + std::to_string(mesh.positions.size()) + " vertices, " +
                                       std::to_string(mesh.faces.size()) + " faces)");
        return problems;
    }
    for (size_t v = 0; v < mesh.positions.size(); ++v)
        if (!mesh.positions[v].allFinite()) {
            const Vec3& p = mesh.positions[v];
            add(SMAP_ERROR_NON_FINITE_COORDINATE, "vertex " + std::to_string(v) + " has a non-finite coordinate (" +
                                                      std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " +
                                                      std::to_string(p.z()) + ")");
        }
    const int nv = mesh.vertex_count();
    bool indices_ok = true;
    for (size_t f = 0; f < mesh.faces.size(); ++f)
        for (int i : mesh.faces[f])
            if (i < 0 || i >= nv) {
                add(SMAP_ERROR_INDEX_OUT_OF_RANGE, "face " + std::to_string(f) + " has vertex index " + std::to_string(i) +
                                                       " outside [0, " + std::to_string(nv) + ")");
                indices_ok = false;
                break;
            }
    if (!indices_ok || !problems.empty()) return problems;

    const double area_floor = options.area_epsilon * squared_bbox_diagonal(mesh);
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        const Face& t = mesh.faces[f];
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;  // reported by the connectivity
        const Vec3& a = mesh.positions[size_t(t[0])];
        const double area = 0.5 * (mesh.positions[size_t(t[1])] - a).cross(mesh.positions[size_t(t[2])] - a).norm();
        if (!(area > area_floor))
            add(SMAP_ERROR_DEGENERATE_FACE, "face " + std::to_string(f) + " (" + std::to_string(t[0]) + ", " +
                                                std::to_string(t[1]) + ", " + std::to_string(t[2]) + ") has zero area");
    }
    if (problems.size() >= max_problems) return problems;
    Connectivity::build_collecting(mesh.faces, nv, problems, max_problems);
    return problems;
}

Mesh prepare_mesh(const Mesh& mesh, const MeshOptions& options, std::string* report) {
    Mesh out = mesh;
    if (options.repair != 0) out = repair_mesh(mesh, options, report);
    const auto problems = validate(out, options, 1);
    if (!problems.empty()) fail(problems[0].status, problems[0].message);
    return out;
}

}  // namespace smap
