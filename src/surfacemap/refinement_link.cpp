#include "surfacemap/refinement_link.h"

#include "core/error.h"

#include <Eigen/LU>

#include <algorithm>
#include <limits>
#include <string>

namespace smap::surfacemap {

RefinementLink::RefinementLink(std::shared_ptr<const Mesh> input, std::shared_ptr<const CommonSubdivision> refinement)
    : input_(std::move(input)), refinement_(std::move(refinement)) {
    if (!input_ || !refinement_) fail(SMAP_ERROR_INVALID_ARGUMENT, "refinement link: missing mesh");
    refined_ = std::shared_ptr<const Mesh>(refinement_, &refinement_->mesh);
    const Mesh& in = *input_;
    const Mesh& fine = *refined_;
    const int input_faces = in.face_count();
    if (refinement_->input_vertices != in.vertex_count() || fine.vertex_count() < in.vertex_count() ||
        refinement_->parent_face.size() != fine.faces.size())
        fail(SMAP_ERROR_SIZE_MISMATCH, "refinement link: the refinement (" + std::to_string(fine.vertex_count()) +
                                           " vertices, " + std::to_string(refinement_->input_vertices) +
                                           " of them input) is not one of this mesh (" +
                                           std::to_string(in.vertex_count()) + " vertices)");
    for (int v = 0; v < in.vertex_count(); ++v)
        if (fine.positions[size_t(v)] != in.positions[size_t(v)])
            fail(SMAP_ERROR_SIZE_MISMATCH,
                 "refinement link: refined vertex " + std::to_string(v) + " is not at the input vertex of that index");
    for (int parent : refinement_->parent_face)
        if (parent < 0 || parent >= input_faces)
            fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, "refinement link: parent face " + std::to_string(parent) +
                                                    " is not one of the " + std::to_string(input_faces) +
                                                    " input faces");

    // Parents of each refined vertex: a vertex in faces of two parents lies on their common edge
    // (or corner), so its coordinates for the parent corners off that edge are exactly zero.
    std::vector<std::vector<int>> parents_of(size_t(fine.vertex_count()));
    for (size_t g = 0; g < fine.faces.size(); ++g)
        for (int w : fine.faces[g]) {
            std::vector<int>& list = parents_of[size_t(w)];
            const int parent = refinement_->parent_face[g];
            if (std::find(list.begin(), list.end(), parent) == list.end()) list.push_back(parent);
        }

    in_parent_.resize(fine.faces.size());
    from_parent_.resize(fine.faces.size());
    child_start_.assign(size_t(input_faces) + 1, 0);
    for (size_t g = 0; g < fine.faces.size(); ++g) {
        const int f = refinement_->parent_face[g];
        ++child_start_[size_t(f) + 1];
        const Face& parent = in.faces[size_t(f)];
        const Vec3 &p0 = in.positions[size_t(parent[0])], &p1 = in.positions[size_t(parent[1])],
                   &p2 = in.positions[size_t(parent[2])];
        for (int k = 0; k < 3; ++k) {
            const int w = fine.faces[g][size_t(k)];
            Vec3 b = Vec3::Zero();
            const auto corner = std::find(parent.begin(), parent.end(), w);
            if (corner != parent.end()) {
                b[corner - parent.begin()] = 1.0;
            } else {
                b = barycentric_in_plane(fine.positions[size_t(w)], p0, p1, p2);
                for (int other : parents_of[size_t(w)]) {
                    if (other == f) continue;
                    const Face& o = in.faces[size_t(other)];
                    for (int i = 0; i < 3; ++i)
                        if (std::find(o.begin(), o.end(), parent[size_t(i)]) == o.end()) b[i] = 0.0;
                }
                b = b.cwiseMax(0.0);
                const double sum = b.sum();
                b = sum > 0.0 ? Vec3(b / sum) : Vec3(1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0);
            }
            in_parent_[g].col(k) = b;
        }
        bool invertible = false;
        double determinant = 0.0;
        in_parent_[g].computeInverseAndDetWithCheck(from_parent_[g], determinant, invertible, 0.0);
        // A cell of zero area never holds a point by itself: NaN keeps it from being chosen.
        if (!invertible) from_parent_[g].setConstant(std::numeric_limits<double>::quiet_NaN());
    }
    for (int f = 0; f < input_faces; ++f) child_start_[size_t(f) + 1] += child_start_[size_t(f)];
    children_.resize(fine.faces.size());
    std::vector<int> fill(child_start_.begin(), child_start_.end() - 1);
    for (size_t g = 0; g < fine.faces.size(); ++g)
        children_[size_t(fill[size_t(refinement_->parent_face[g])]++)] = int(g);

    refined_vertex_ = vertex_points(fine);
    refined_vertex_.resize(size_t(in.vertex_count()));
}

Location RefinementLink::a_to_b(const SurfacePoint& p) const {
    const Face& parent = input_->faces[size_t(p.face)];
    for (int k = 0; k < 3; ++k)
        if (p.bary[k] == 1.0 && p.bary[(k + 1) % 3] == 0.0 && p.bary[(k + 2) % 3] == 0.0)
            return Location{refined_vertex_[size_t(parent[size_t(k)])], true};
    Location best{SurfacePoint{-1, Vec3(1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0)}, false};
    double best_score = -std::numeric_limits<double>::infinity();
    for (int i = child_start_[size_t(p.face)]; i < child_start_[size_t(p.face) + 1]; ++i) {
        const int g = children_[size_t(i)];
        const Vec3 own = from_parent_[size_t(g)] * p.bary;
        const double score = own.minCoeff();
        if (score > best_score && own.allFinite()) {
            best_score = score;
            best.point = SurfacePoint{g, own};
        }
    }
    if (best.point.face < 0)
        fail(SMAP_ERROR_BAD_GEOMETRY,
             "refinement link: input face " + std::to_string(p.face) + " has no refined face of positive area");
    // The cells tile their parent, so one holds the point up to rounding of the inverse.
    best.inside = best_score >= -1e-9;
    Vec3 b = best.point.bary.cwiseMax(0.0);
    best.point.bary = b / b.sum();
    return best;
}

Location RefinementLink::b_to_a(const SurfacePoint& p) const {
    return Location{SurfacePoint{refinement_->parent_face[size_t(p.face)], in_parent_[size_t(p.face)] * p.bary}, true};
}

DomainDiagnostics RefinementLink::diagnostics() const {
    DomainDiagnostics d;
    d.domain = "refinement";
    return d;
}

}  // namespace smap::surfacemap
