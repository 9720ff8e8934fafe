// The overlay cells of a spherical link (surface_map.h): both meshes on the unit sphere, a face
// of one cut by the other's faces it overlaps. See fold_refinement.h for what the cells are for.
#include "mesh/connectivity.h"
#include "mesh/predicates.h"
#include "surfacemap/surface_map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <set>

namespace smap::surfacemap {

namespace {

// Which side of the great circle through p and q (vertex indices pi, qi) the direction x lies on:
// the exact sign of det[p, q, x], with the circle oriented from its smaller index. A direction on
// the circle counts as left of the oriented circle: the same answer for the two faces that share
// the edge (for one of them it is then outside), so no cell is lost or counted twice.
int side(const Vec3& p, int pi, const Vec3& q, int qi, const Vec3& x) {
    if (pi < qi) {
        const int s = orientation(p, q, x);
        return s == 0 ? 1 : s;
    }
    const int s = orientation(q, p, x);
    return s == 0 ? -1 : -s;
}

// One side's mesh of a spherical link, the other's, and the other's connectivity for walking
// across it.
class SphereOverlay {
public:
    SphereOverlay(const SphericalLink& link, bool b_side)
        : link_(link),
          reversed_(b_side),
          sphere_side_(reversed_ ? *link_.mesh_b() : *link_.mesh_a()),
          sphere_side_directions_(reversed_ ? link_.b_sphere() : link_.a_sphere()),
          target_(reversed_ ? *link_.mesh_a() : *link_.mesh_b()),
          target_directions_(reversed_ ? link_.a_sphere() : link_.b_sphere()),
          target_connectivity_(target_) {}

    // The cells of face g: the face intersected with every other-side face it overlaps, on the
    // sphere, as convex polygons in counter-clockwise order. False when the cells' areas do not
    // add up to the face's.
    bool cells_of(int g, std::vector<std::vector<OverlayPoint>>& cells) const {
        const Face& corners = sphere_side_.faces[size_t(g)];
        const std::vector<Vec3>& directions = sphere_side_directions_;
        const std::array<Vec3, 3> a = {directions[size_t(corners[0])], directions[size_t(corners[1])],
                                       directions[size_t(corners[2])]};
        double area = 0.0;  // of the cells, in the face's barycentric plane, where the face has 1/2
        std::set<int> seen;
        std::vector<int> queue;
        for (int k = 0; k < 3; ++k) {
            SurfacePoint corner{g, Vec3::Zero()};
            corner.bary[k] = 1.0;
            const int start = (reversed_ ? link_.b_to_a(corner) : link_.a_to_b(corner)).point.face;
            if (start >= 0 && seen.insert(start).second) queue.push_back(start);
        }
        while (!queue.empty()) {
            const int b = queue.back();
            queue.pop_back();
            std::vector<OverlayPoint> cell = cell_of(corners, a, b);
            if (cell.size() < 3) continue;
            for (int k = 0; k < 3; ++k) {
                const int h = target_connectivity_.opposite(3 * b + k);
                if (h >= 0 && seen.insert(Connectivity::face_of(h)).second) queue.push_back(Connectivity::face_of(h));
            }
            area += cell_area(cell);
            cells.push_back(std::move(cell));
        }
        return std::abs(area - 0.5) < 1e-9;
    }

private:
    // Face (corners, directions a) intersected with other-side face b: the face's corners
    // inside b, b's corners inside the face, and the crossings of their edges, every one of them
    // decided by exact orientation signs (side()). Barycentric coordinates in the face.
    std::vector<OverlayPoint> cell_of(const Face& corners, const std::array<Vec3, 3>& a, int b) const {
        const Face& t = target_.faces[size_t(b)];
        const std::vector<Vec3>& sphere = target_directions_;
        const std::array<Vec3, 3> p = {sphere[size_t(t[0])], sphere[size_t(t[1])], sphere[size_t(t[2])]};
        std::vector<OverlayPoint> cell;
        for (int k = 0; k < 3; ++k) {
            bool inside = true;
            for (int j = 0; j < 3 && inside; ++j) inside = side(p[j], t[j], p[(j + 1) % 3], t[(j + 1) % 3], a[k]) > 0;
            if (!inside) continue;
            Vec3 bary = Vec3::Zero();
            bary[k] = 1.0;
            cell.push_back({{0, corners[k], 0, 0, 0}, bary});
        }
        for (int j = 0; j < 3; ++j) {
            bool inside = true;
            for (int k = 0; k < 3 && inside; ++k)
                inside = side(a[k], corners[k], a[(k + 1) % 3], corners[(k + 1) % 3], p[j]) > 0;
            if (!inside) continue;
            Vec3 bary(triple_product(p[j], a[1], a[2]), triple_product(a[0], p[j], a[2]),
                      triple_product(a[0], a[1], p[j]));
            bary /= bary.sum();
            cell.push_back({{1, t[j], 0, 0, 0}, bary});
        }
        for (int k = 0; k < 3; ++k) {
            const int k1 = (k + 1) % 3;
            for (int j = 0; j < 3; ++j) {
                const int j1 = (j + 1) % 3;
                if (side(p[j], t[j], p[j1], t[j1], a[k]) == side(p[j], t[j], p[j1], t[j1], a[k1])) continue;
                if (side(a[k], corners[k], a[k1], corners[k1], p[j]) ==
                    side(a[k], corners[k], a[k1], corners[k1], p[j1]))
                    continue;
                if ((a[k] + a[k1]).dot(p[j] + p[j1]) <= 0.0) continue;  // the antipodal crossing of the two circles
                // Along the source edge from its smaller index, where the target edge's plane cuts it.
                const bool forward = corners[k] < corners[k1];
                const Vec3& from = forward ? a[k] : a[k1];
                const Vec3& to = forward ? a[k1] : a[k];
                const Vec3 normal = t[j] < t[j1] ? p[j].cross(p[j1]) : p[j1].cross(p[j]);
                const double nf = normal.dot(from), nt = normal.dot(to);
                const double s = std::clamp(nf / (nf - nt), 0.0, 1.0);
                Vec3 bary = Vec3::Zero();
                bary[forward ? k : k1] = 1.0 - s;
                bary[forward ? k1 : k] = s;
                cell.push_back({{2, std::min(corners[k], corners[k1]), std::max(corners[k], corners[k1]),
                                 std::min(t[j], t[j1]), std::max(t[j], t[j1])},
                                bary});
            }
        }
        if (cell.size() < 3) return cell;
        order_counter_clockwise(cell);
        return cell;
    }

    const SphericalLink& link_;
    bool reversed_;
    const Mesh& sphere_side_;
    const std::vector<Vec3>& sphere_side_directions_;
    const Mesh& target_;
    const std::vector<Vec3>& target_directions_;
    Connectivity target_connectivity_;
};

}  // namespace

OverlayCells SphericalLink::overlay_cells(bool b_side) const {
    // Built on the first call: the link's maps are only refined where something folds.
    auto overlay = std::make_shared<std::unique_ptr<SphereOverlay>>();
    return [this, b_side, overlay](int face, std::vector<std::vector<OverlayPoint>>& cells) {
        if (!*overlay) *overlay = std::make_unique<SphereOverlay>(*this, b_side);
        return (*overlay)->cells_of(face, cells);
    };
}

}  // namespace smap::surfacemap
