#include "surfacemap/fold_refinement.h"

#include "core/error.h"
#include "mesh/connectivity.h"
#include "mesh/intrinsic_triangulation.h"
#include "mesh/predicates.h"
#include "mesh/topology_summary.h"
#include "surfacemap/map_quality.h"
#include "surfacemap/refinement_link.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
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

// The start of a map's chain that the overlay reads: the spherical link, the direction the map
// takes it in, and the refinement link before it where the map's source needed one for its
// sphere map.
struct SphericalStart {
    const SphericalLink* link = nullptr;
    bool reversed = false;                      // the map goes from the link's mesh b to its mesh a
    const RefinementLink* source_link = nullptr;
};

// The source's sphere-side mesh (the input, or the refinement its sphere map is bijective on),
// its spherical link to the target's, and the target's connectivity for walking across it.
class SphereOverlay {
public:
    SphereOverlay(const Mesh& input, const SphericalStart& start)
        : source_link_(start.source_link),
          link_(*start.link),
          reversed_(start.reversed),
          sphere_side_(reversed_ ? *link_.mesh_b() : *link_.mesh_a()),
          sphere_side_directions_(reversed_ ? link_.b_sphere() : link_.a_sphere()),
          target_(reversed_ ? *link_.mesh_a() : *link_.mesh_b()),
          target_directions_(reversed_ ? link_.a_sphere() : link_.b_sphere()),
          target_connectivity_(target_) {
        const Mesh& sphere_side = sphere_side_;
        const RefinementLink* source_link = source_link_;
        children_.resize(input.faces.size());
        for (int g = 0; g < sphere_side.face_count(); ++g)
            children_[size_t(source_link ? source_link->refinement().parent_face[size_t(g)] : g)].push_back(g);
    }

    // The cells of input face f: each child face of the sphere-side mesh intersected with every
    // target face it overlaps, on the sphere, as convex polygons in counter-clockwise order.
    // False when the cells' areas do not add up to the face's.
    bool cells_of(int f, std::vector<std::vector<OverlayPoint>>& cells) const {
        for (int g : children_[size_t(f)]) {
            const Face& corners = sphere_side_.faces[size_t(g)];
            const std::vector<Vec3>& directions = sphere_side_directions_;
            const std::array<Vec3, 3> a = {directions[size_t(corners[0])], directions[size_t(corners[1])],
                                           directions[size_t(corners[2])]};
            const Eigen::Matrix3d in_parent = source_link_ ? source_link_->in_parent(g) : Eigen::Matrix3d::Identity();
            double area = 0.0;  // of the cells, in the child's barycentric plane, where the child has 1/2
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
                for (size_t i = 1; i + 1 < cell.size(); ++i) {
                    const Vec3 u = cell[i].bary - cell[0].bary, v = cell[i + 1].bary - cell[0].bary;
                    area += 0.5 * (u[1] * v[2] - u[2] * v[1]);
                }
                for (OverlayPoint& v : cell) v.bary = in_parent * v.bary;
                cells.push_back(std::move(cell));
            }
            if (!(std::abs(area - 0.5) < 1e-9)) return false;
        }
        return true;
    }

private:
    // Child face (corners, directions a) intersected with target face b: the child's corners
    // inside b, b's corners inside the child, and the crossings of their edges, every one of them
    // decided by exact orientation signs (side()). Barycentric coordinates in the child.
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
            Vec3 bary(triple_product(p[j], a[1], a[2]), triple_product(a[0], p[j], a[2]), triple_product(a[0], a[1], p[j]));
            bary /= bary.sum();
            cell.push_back({{1, t[j], 0, 0, 0}, bary});
        }
        for (int k = 0; k < 3; ++k) {
            const int k1 = (k + 1) % 3;
            for (int j = 0; j < 3; ++j) {
                const int j1 = (j + 1) % 3;
                if (side(p[j], t[j], p[j1], t[j1], a[k]) == side(p[j], t[j], p[j1], t[j1], a[k1])) continue;
                if (side(a[k], corners[k], a[k1], corners[k1], p[j]) == side(a[k], corners[k], a[k1], corners[k1], p[j1])) continue;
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
                cell.push_back({{2, std::min(corners[k], corners[k1]), std::max(corners[k], corners[k1]), std::min(t[j], t[j1]),
                                 std::max(t[j], t[j1])},
                                bary});
            }
        }
        if (cell.size() < 3) return cell;
        // Convex: counter-clockwise by angle about the mean, in the child's (b1, b2) plane, which
        // keeps the child's orientation.
        Vec3 mean = Vec3::Zero();
        for (const OverlayPoint& v : cell) mean += v.bary;
        mean /= double(cell.size());
        std::sort(cell.begin(), cell.end(), [&](const OverlayPoint& x, const OverlayPoint& y) {
            return std::atan2(x.bary[2] - mean[2], x.bary[1] - mean[1]) < std::atan2(y.bary[2] - mean[2], y.bary[1] - mean[1]);
        });
        return cell;
    }

    const RefinementLink* source_link_;
    const SphericalLink& link_;
    bool reversed_;
    const Mesh& sphere_side_;
    const std::vector<Vec3>& sphere_side_directions_;
    const Mesh& target_;
    const std::vector<Vec3>& target_directions_;
    Connectivity target_connectivity_;
    std::vector<std::vector<int>> children_;  // per input face, its faces on the sphere-side mesh
};

// The refinement of a map's source in which chosen faces are cut into their overlay cells.
class OverlayRefiner {
public:
    OverlayRefiner(const Mesh& input, const Connectivity& connectivity, OverlayCells cells, OverlaySpreads spreads)
        : input_(input), connectivity_(connectivity), cells_(std::move(cells)), spreads_(std::move(spreads)) {}

    // The refinement of the input in which every face of `cut` is cut into its overlay cells,
    // and every other face that then has vertices on its edges is cut so that none hangs. A face
    // whose cells do not tile it (a degenerate configuration the rules below leave ambiguous) is
    // left whole; `cut_faces` counts the faces that were cut.
    CommonSubdivision refine(const std::set<int>& cut, int* cut_faces) {
        added_.clear();
        index_.clear();
        on_edge_.clear();
        std::vector<Face> faces;
        std::vector<int> parents;
        std::set<int> done;
        const auto overlay = [&](int f) {
            std::vector<std::vector<OverlayPoint>> cells;
            if (!cells_(f, cells)) return false;
            done.insert(f);
            for (const auto& cell : cells) {
                std::vector<int> ids;
                for (const OverlayPoint& v : cell) ids.push_back(vertex_of(v.key, f, v.bary));
                for (size_t i = 1; i + 1 < ids.size(); ++i) {
                    faces.push_back({ids[0], ids[i], ids[i + 1]});
                    parents.push_back(f);
                }
            }
            return true;
        };
        // Faces that then have vertices on their edges (neighbours of cut faces) and that the
        // construction wants in cells too, and so on for theirs.
        std::vector<int> queue;
        const auto cut_with_neighbours = [&](int f) {
            if (!overlay(f)) return;
            for (int k = 0; k < 3; ++k) {
                const int h = connectivity_.opposite(3 * f + k);
                if (h >= 0) queue.push_back(Connectivity::face_of(h));
            }
        };
        for (int f : cut) cut_with_neighbours(f);
        std::set<int> tried;
        while (spreads_ && !queue.empty()) {
            const int f = queue.back();
            queue.pop_back();
            if (done.count(f) || tried.count(f) || !has_edge_vertices(f)) continue;
            tried.insert(f);
            if (spreads_(f)) cut_with_neighbours(f);
        }
        if (cut_faces) *cut_faces = int(done.size());
        for (int f = 0; f < input_.face_count(); ++f)
            if (!done.count(f)) cut_around_edge_vertices(f, faces, parents);
        return refinement_of_faces(input_, added_, std::move(faces), std::move(parents));
    }

private:
    bool has_edge_vertices(int f) const {
        const Face& t = input_.faces[size_t(f)];
        for (int k = 0; k < 3; ++k)
            if (on_edge_.count({std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])})) return true;
        return false;
    }

    // The refined mesh's vertex for a key: an input vertex keeps its index; any other is added
    // once, at its coordinates in input face f, and remembered on the input edge it lies on.
    int vertex_of(const OverlayKey& key, int f, Vec3 bary) {
        if (key[0] == 0 && key[1] < input_.vertex_count()) return key[1];
        auto found = index_.find(key);
        if (found != index_.end()) return found->second;
        // Coordinates within rounding of zero are zero: the point is on that edge of f, so the
        // neighbour across it gets the same vertex (and the corner channels skip the far corner).
        for (int k = 0; k < 3; ++k)
            if (std::abs(bary[k]) < 1e-12) bary[k] = 0.0;
        bary /= bary.sum();
        const int id = input_.vertex_count() + int(added_.size());
        added_.push_back(FacePoint{f, {bary[0], bary[1], bary[2]}});
        index_.emplace(key, id);
        const Face& t = input_.faces[size_t(f)];
        for (int k = 0; k < 3; ++k)
            if (bary[k] == 0.0 && bary[(k + 1) % 3] > 0.0 && bary[(k + 2) % 3] > 0.0) {
                const int x = t[(k + 1) % 3], y = t[(k + 2) % 3];
                on_edge_[{std::min(x, y), std::max(x, y)}].push_back({x < y ? bary[(k + 2) % 3] : bary[(k + 1) % 3], id});
            }
        return id;
    }

    // An uncut face with vertices on its edges: a fan from the opposite corner when they are on
    // one edge, else a star about an added centre (either way no vertex hangs on an edge and every
    // triangle keeps the face's orientation).
    void cut_around_edge_vertices(int f, std::vector<Face>& faces, std::vector<int>& parents) {
        const Face& t = input_.faces[size_t(f)];
        std::vector<int> boundary;
        int edges_with_points = 0, split_edge = -1;
        for (int k = 0; k < 3; ++k) {
            const int x = t[k], y = t[(k + 1) % 3];
            boundary.push_back(x);
            auto found = on_edge_.find({std::min(x, y), std::max(x, y)});
            if (found == on_edge_.end()) continue;
            std::vector<std::pair<double, int>> points = found->second;  // by the weight of the larger index
            std::sort(points.begin(), points.end());
            if (x > y) std::reverse(points.begin(), points.end());
            for (const auto& point : points) boundary.push_back(point.second);
            ++edges_with_points;
            split_edge = k;
        }
        if (edges_with_points == 0) {
            faces.push_back(t);
            parents.push_back(f);
            return;
        }
        if (edges_with_points == 1) {
            // Rotate so the boundary starts at the corner opposite the split edge.
            const int apex = t[(split_edge + 2) % 3];
            std::rotate(boundary.begin(), std::find(boundary.begin(), boundary.end(), apex), boundary.end());
            for (size_t i = 1; i + 1 < boundary.size(); ++i) {
                faces.push_back({apex, boundary[i], boundary[i + 1]});
                parents.push_back(f);
            }
            return;
        }
        const int centre = input_.vertex_count() + int(added_.size());
        added_.push_back(FacePoint{f, {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0}});
        for (size_t i = 0; i < boundary.size(); ++i) {
            faces.push_back({centre, boundary[i], boundary[(i + 1) % boundary.size()]});
            parents.push_back(f);
        }
    }

    const Mesh& input_;
    const Connectivity& connectivity_;
    OverlayCells cells_;
    OverlaySpreads spreads_;
    std::vector<FacePoint> added_;
    std::map<OverlayKey, int> index_;
    std::map<std::pair<int, int>, std::vector<std::pair<double, int>>> on_edge_;
};

// The map's spherical link (either way round) and, before it, the refinement its source's
// sphere map needed (if any), when the chain starts that way (as map_genus0 builds it, and its
// inverse); else no link.
SphericalStart spherical_start(const SurfaceMap& map) {
    const auto& steps = map.steps();
    SphericalStart start;
    size_t i = 0;
    if (!steps.empty() && !steps[0].reversed)
        if (const auto* refinement = dynamic_cast<const RefinementLink*>(steps[0].link.get())) {
            start.source_link = refinement;
            i = 1;
        }
    if (i >= steps.size()) return start;
    start.link = dynamic_cast<const SphericalLink*>(steps[i].link.get());
    start.reversed = steps[i].reversed;
    return start;
}

}  // namespace

SurfaceMap refine_where_folded(const SurfaceMap& map, int max_rounds, FoldRefinement* summary,
                               const FoldedFaces& folded_faces) {
    const SphericalStart start = spherical_start(map);
    if (!start.link) return refine_where_folded(map, OverlayCells{}, max_rounds, summary, folded_faces);
    std::unique_ptr<SphereOverlay> overlay;  // built only where something folds
    return refine_where_folded(
        map,
        [&](int f, std::vector<std::vector<OverlayPoint>>& cells) {
            if (!overlay) overlay = std::make_unique<SphereOverlay>(map.source(), start);
            return overlay->cells_of(f, cells);
        },
        max_rounds, summary, folded_faces);
}

// The most vertices a refinement may add, per vertex of the input.
constexpr int kMaxAddedPerVertex = 2;

SurfaceMap refine_where_folded(const SurfaceMap& map, const OverlayCells& cells_of, int max_rounds,
                               FoldRefinement* summary, const FoldedFaces& folded_faces,
                               const OverlaySpreads& spreads) {
    const FoldedFaces judge = folded_faces ? folded_faces : FoldedFaces(folded_image_faces);
    FoldRefinement s;
    std::vector<int> folded = judge(map);
    s.folded_before = s.folded_after = int(folded.size());
    if (folded.empty() || max_rounds <= 0 || !cells_of) {
        if (summary) *summary = s;
        return map;
    }
    const std::shared_ptr<const Mesh>& input = map.source_ptr();
    const Connectivity input_connectivity(*input);
    const TopologySummary topology = summarize_topology(*input, input_connectivity);
    OverlayRefiner overlay(*input, input_connectivity, cells_of, spreads);
    std::set<int> cut(folded.begin(), folded.end());
    SurfaceMap best = map;
    while (s.rounds < max_rounds) {
        int cut_faces = 0;
        CommonSubdivision refinement = overlay.refine(cut, &cut_faces);
        ++s.rounds;
        // A refinement that is not a closed surface of the input's topology (a configuration
        // the exact rules leave ambiguous, even a non-manifold one) is not used.
        TopologySummary refined_topology;
        try {
            refined_topology = summarize_topology(refinement.mesh, Connectivity(refinement.mesh));
        } catch (const Error&) {
            break;
        }
        if (refined_topology.euler_characteristic != topology.euler_characteristic ||
            refined_topology.boundary_loop_count != topology.boundary_loop_count)
            break;
        const std::vector<int> parent_face = refinement.parent_face;
        const int added = refinement.added_vertices();
        // Cells are for creases, where few faces fold: a map that folds all over (slivers whose
        // cotangent weights were clamped) would be cut into a mesh many times its size, and is
        // better reported folded as it is.
        if (added > kMaxAddedPerVertex * input->vertex_count()) break;
        auto refinement_link =
            std::make_shared<const RefinementLink>(input, std::make_shared<const CommonSubdivision>(std::move(refinement)));
        std::vector<SurfaceMap::Step> steps{{refinement_link, true}};
        steps.insert(steps.end(), map.steps().begin(), map.steps().end());
        SurfaceMap refined = SurfaceMap::chain(std::move(steps));
        folded = judge(refined);
        if (int(folded.size()) < s.folded_after) {
            s.folded_after = int(folded.size());
            s.added_vertices = added;
            s.cut_faces = cut_faces;
            best = std::move(refined);
        }
        if (folded.empty()) break;
        // The faces cut around the overlay's edge vertices can straddle a crease themselves:
        // overlay them in the next round, with their neighbours (which would otherwise be the
        // next ones cut around vertices on their edges).
        const size_t before = cut.size();
        for (int g : folded) {
            const int f = parent_face[size_t(g)];
            cut.insert(f);
            for (int k = 0; k < 3; ++k) {
                const int h = input_connectivity.opposite(3 * f + k);
                if (h >= 0) cut.insert(Connectivity::face_of(h));
            }
        }
        if (cut.size() == before) break;
    }
    if (summary) *summary = s;
    return best;
}

}  // namespace smap::surfacemap
