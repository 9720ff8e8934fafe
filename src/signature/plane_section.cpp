#include "signature/plane_section.h"

#include "core/error.h"
#include "mesh/connectivity.h"
#include "surfacemap/alignment.h"

#include <string>

namespace smap::signature {
namespace {

// Per vertex, the halfedge of the positive faces' boundary leaving it (-1: none). Vertices that
// have more than one are moved to the negative side until none has; returns the last pass's.
std::vector<int> section_halfedges(const Connectivity& c, std::vector<char>& positive) {
    const int n = c.vertex_count();
    for (;;) {
        std::vector<int> leaving(size_t(n), -1);
        std::vector<int> pinched;
        const auto inside = [&](int f) {
            const Face& t = c.faces()[size_t(f)];
            return positive[size_t(t[0])] && positive[size_t(t[1])] && positive[size_t(t[2])];
        };
        for (int h = 0; h < c.halfedge_count(); ++h) {
            const int o = c.opposite(h);
            if (o < 0 || !inside(Connectivity::face_of(h)) || inside(Connectivity::face_of(o))) continue;
            int& slot = leaving[size_t(c.from(h))];
            if (slot >= 0) pinched.push_back(c.from(h));
            slot = h;
        }
        if (pinched.empty()) return leaving;
        for (int v : pinched) positive[size_t(v)] = 0;
    }
}

}  // namespace

std::vector<int> plane_section_cycle(const Mesh& mesh, int axis) {
    if (axis < 0 || axis > 2)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "plane section: axis " + std::to_string(axis) + " is not 0, 1 or 2");
    const surfacemap::PrincipalAxes axes = surfacemap::principal_axes(mesh);
    const Vec3 normal = axes.axes.col(axis);
    const Connectivity c(mesh);
    std::vector<char> positive(size_t(mesh.vertex_count()), 0);
    for (int v = 0; v < mesh.vertex_count(); ++v)
        positive[size_t(v)] = !c.is_isolated(v) && !c.is_boundary_vertex(v) &&
                              (mesh.positions[size_t(v)] - axes.centroid).dot(normal) >= 0.0;
    const std::vector<int> leaving = section_halfedges(c, positive);

    // Each vertex has at most one boundary halfedge leaving it and (the mesh being oriented) as
    // many arriving, so the halfedges chain into disjoint simple cycles.
    std::vector<char> taken(leaving.size(), 0);
    std::vector<int> best;
    double best_length = -1.0;
    for (int start = 0; start < mesh.vertex_count(); ++start) {
        if (leaving[size_t(start)] < 0 || taken[size_t(start)]) continue;
        std::vector<int> cycle;
        double length = 0.0;
        int v = start;
        do {
            if (leaving[size_t(v)] < 0 || taken[size_t(v)])
                fail(SMAP_ERROR_INTERNAL,
                     "plane section: the section's edges do not close at vertex " + std::to_string(v));
            taken[size_t(v)] = 1;
            cycle.push_back(v);
            const int next = c.to(leaving[size_t(v)]);
            length += (mesh.positions[size_t(next)] - mesh.positions[size_t(v)]).norm();
            v = next;
        } while (v != start);
        if (length > best_length) {
            best_length = length;
            best = std::move(cycle);
        }
    }
    if (best.size() < 3)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "plane section: the plane through the centroid normal to principal axis " +
                                              std::to_string(axis) + " leaves no closed vertex cycle on the surface");
    return best;
}

}  // namespace smap::signature
