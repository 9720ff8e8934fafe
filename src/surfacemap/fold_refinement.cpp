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
                on_edge_[{std::min(x, y), std::max(x, y)}].push_back(
                    {x < y ? bary[(k + 2) % 3] : bary[(k + 1) % 3], id});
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

// The first link of a map's chain that is not the refinement its source needed (the genus-0
// sphere map's, or the target's uniformization refinement at the start of a hyperbolic map's
// inverse), and that refinement.
struct ChainStart {
    const MapLink* link = nullptr;
    bool reversed = false;  // the map goes from the link's mesh b to its mesh a
    const RefinementLink* source_link = nullptr;
};

ChainStart chain_start(const SurfaceMap& map) {
    const auto& steps = map.steps();
    ChainStart start;
    size_t i = 0;
    if (!steps.empty() && !steps[0].reversed)
        if (const auto* refinement = dynamic_cast<const RefinementLink*>(steps[0].link.get())) {
            start.source_link = refinement;
            i = 1;
        }
    if (i >= steps.size()) return start;
    start.link = steps[i].link.get();
    start.reversed = steps[i].reversed;
    return start;
}

// The cells of the input's faces from those of its refinement's faces (each inside one input
// face): a refinement vertex keeps its index in the keys, so neighbours agree.
OverlayCells through_refinement(const RefinementLink& link, OverlayCells child_cells) {
    auto children = std::make_shared<std::vector<std::vector<int>>>(size_t(link.mesh_a()->face_count()));
    const std::vector<int>& parents = link.refinement().parent_face;
    for (int g = 0; g < int(parents.size()); ++g) (*children)[size_t(parents[size_t(g)])].push_back(g);
    return [refinement = &link, children, child_cells = std::move(child_cells)](
               int f, std::vector<std::vector<OverlayPoint>>& cells) {
        for (int g : (*children)[size_t(f)]) {
            const size_t first = cells.size();
            if (!child_cells(g, cells)) return false;
            // The matrix copied first, as the sphere overlay always did: multiplying through the
            // link's reference in place gave a wrong first coordinate in the wasm build (0.45 for
            // 0.11 on decimated Max's refinement, test_refinement_link.cpp).
            const Eigen::Matrix3d in_parent = refinement->in_parent(g);
            for (size_t c = first; c < cells.size(); ++c)
                for (OverlayPoint& v : cells[c]) v.bary = in_parent * v.bary;
        }
        return true;
    };
}

}  // namespace

void order_counter_clockwise(std::vector<OverlayPoint>& cell) {
    if (cell.empty()) return;
    Vec3 mean = Vec3::Zero();
    for (const OverlayPoint& v : cell) mean += v.bary;
    mean /= double(cell.size());
    std::sort(cell.begin(), cell.end(), [&](const OverlayPoint& x, const OverlayPoint& y) {
        return std::atan2(x.bary[2] - mean[2], x.bary[1] - mean[1]) <
               std::atan2(y.bary[2] - mean[2], y.bary[1] - mean[1]);
    });
}

double cell_area(const std::vector<OverlayPoint>& cell) {
    double area = 0.0;
    for (size_t i = 1; i + 1 < cell.size(); ++i) {
        const Vec3 u = cell[i].bary - cell[0].bary, v = cell[i + 1].bary - cell[0].bary;
        area += 0.5 * (u[1] * v[2] - u[2] * v[1]);
    }
    return area;
}

SurfaceMap refine_where_folded(const SurfaceMap& map, int max_rounds, FoldRefinement* summary,
                               const FoldedFaces& folded_faces) {
    const ChainStart start = chain_start(map);
    OverlayCells cells = start.link ? start.link->overlay_cells(start.reversed) : OverlayCells{};
    if (cells && start.source_link) cells = through_refinement(*start.source_link, std::move(cells));
    return refine_where_folded(map, cells, max_rounds, summary, folded_faces);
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
        auto refinement_link = std::make_shared<const RefinementLink>(
            input, std::make_shared<const CommonSubdivision>(std::move(refinement)));
        std::vector<SurfaceMap::Step> steps{{refinement_link, true}};
        steps.insert(steps.end(), map.steps().begin(), map.steps().end());
        SurfaceMap refined = SurfaceMap::chain(std::move(steps));
        folded = judge(refined);
        if (int(folded.size()) < s.folded_after) {
            s.folded_after = int(folded.size());
            s.added_vertices = added;
            s.cut_faces = cut_faces;
            s.parent_face = parent_face;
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
