#include "volume/solid.h"

#include "core/error.h"
#include "mesh/connectivity.h"
#include "mesh/validation.h"

#include <cmath>
#include <string>

namespace smap::volume {

double enclosed_volume(const std::vector<Vec3>& positions, const std::vector<Face>& faces) {
    double six_volume = 0.0;
    for (const Face& f : faces)
        six_volume += positions[size_t(f[0])].dot(positions[size_t(f[1])].cross(positions[size_t(f[2])]));
    return six_volume / 6.0;
}

namespace {

std::string face_text(int f) { return "face " + std::to_string(f); }

// Each component, probed just behind and just in front of its largest face, must see the
// solid's inside behind (winding 1) and outside in front (winding 0). Exact winding numbers:
// the probes sit very close to one face, where the far-field approximation is not meant to be
// used anyway, and there are only two probes per component.
void check_orientation(const Mesh& mesh, const location::TriangleTree& tree, const std::vector<int>& face_component,
                       int component_count) {
    std::vector<int> largest(size_t(component_count), -1);
    std::vector<double> largest_area(size_t(component_count), -1.0);
    for (int f = 0; f < mesh.face_count(); ++f) {
        const double a = face_area(mesh, f);
        const int c = face_component[size_t(f)];
        if (a > largest_area[size_t(c)]) {
            largest_area[size_t(c)] = a;
            largest[size_t(c)] = f;
        }
    }
    for (int c = 0; c < component_count; ++c) {
        const int f = largest[size_t(c)];
        const Face& t = mesh.faces[size_t(f)];
        const Vec3& a = mesh.positions[size_t(t[0])];
        const Vec3& b = mesh.positions[size_t(t[1])];
        const Vec3& d = mesh.positions[size_t(t[2])];
        const Vec3 n = (b - a).cross(d - a).normalized();
        const Vec3 centroid = (a + b + d) / 3.0;
        const double eps = 1e-3 * std::sqrt(largest_area[size_t(c)]);
        const double behind = tree.winding_number_exact(centroid - eps * n);
        const double front = tree.winding_number_exact(centroid + eps * n);
        const long wb = std::lround(behind), wf = std::lround(front);
        if (wb == 1 && wf == 0) continue;
        std::string message = "boundary component " + std::to_string(c) + " is not oriented as the boundary of a solid: ";
        if (wb == 0 && wf == -1)
            message += "it faces inward (winding number -1 just in front of " + face_text(f) +
                       "); reverse its faces so that normals point out of the solid";
        else if (wb == 2 && wf == 1)
            message += "it lies inside the solid with outward normals (winding number 1 just in front of " +
                       face_text(f) + "); an inner surface of a hollow solid must be reversed to face the cavity";
        else
            message += "the winding number is " + std::to_string(wb) + " just behind and " + std::to_string(wf) +
                       " just in front of " + face_text(f) + " (expected 1 and 0; are the surfaces intersecting?)";
        fail(SMAP_ERROR_INCONSISTENT_ORIENTATION, message);
    }
}

}  // namespace

Solid::Solid(const Mesh& boundary) {
    const std::vector<Problem> problems = validate(boundary, MeshOptions{}, 1);
    if (!problems.empty()) fail(problems.front().status, "solid boundary: " + problems.front().message);
    boundary_.positions = boundary.positions;
    boundary_.faces = boundary.faces;
    const Connectivity connectivity(boundary_);
    const auto loops = connectivity.boundary_vertex_loops();
    if (!loops.empty())
        fail(SMAP_ERROR_WRONG_TOPOLOGY,
             "the boundary surface is not closed: it has " + std::to_string(loops.size()) +
                 " boundary loop(s), the first with " + std::to_string(loops.front().size()) +
                 " edges through vertex " + std::to_string(loops.front().front()) +
                 "; a solid needs a closed boundary surface");
    component_count_ = connectivity.face_components(face_component_);
    tree_ = location::TriangleTree(boundary_.positions, boundary_.faces);
    check_orientation(boundary_, tree_, face_component_, component_count_);
    box_ = bounding_box(boundary_);
    volume_ = enclosed_volume(boundary_.positions, boundary_.faces);
    if (!(volume_ > 0.0)) fail(SMAP_ERROR_BAD_GEOMETRY, "the solid encloses no volume");
}

double Solid::signed_distance(const Vec3& p) const {
    const double d = tree_.closest(p).distance;
    return contains(p) ? -d : d;
}

}  // namespace smap::volume
