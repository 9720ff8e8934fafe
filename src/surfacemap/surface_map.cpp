#include "surfacemap/surface_map.h"

#include "core/error.h"
#include "mesh/predicates.h"

#include <Eigen/Geometry>

#include <cmath>
#include <string>

namespace smap::surfacemap {

namespace {

void check_embedding(const Mesh& mesh, const std::vector<Vec3>& sphere, const char* which) {
    if (sphere.size() != mesh.positions.size())
        fail(SMAP_ERROR_SIZE_MISMATCH, std::string("spherical link: ") + which + " mesh has " +
                                           std::to_string(mesh.positions.size()) + " vertices but " +
                                           std::to_string(sphere.size()) + " sphere positions");
    for (size_t v = 0; v < sphere.size(); ++v)
        if (!(std::abs(sphere[v].norm() - 1.0) < 1e-6))
            fail(SMAP_ERROR_BAD_GEOMETRY, std::string("spherical link: ") + which + " sphere position of vertex " +
                                              std::to_string(v) + " is not a unit vector");
}

// Flipped (inverted or degenerate) spherical triangles and the overlap of the embedding:
// (sum of unsigned solid angles - 4 pi) / 4 pi, which is 0 exactly for an embedding.
void embedding_quality(const Mesh& mesh, const std::vector<Vec3>& sphere, int& flipped, double& overlap) {
    flipped = 0;
    double total = 0.0;
    for (const Face& f : mesh.faces) {
        const Vec3& a = sphere[size_t(f[0])];
        const Vec3& b = sphere[size_t(f[1])];
        const Vec3& c = sphere[size_t(f[2])];
        double det;
        if (orientation(a, b, c, &det) <= 0) ++flipped;
        // Solid angle (Van Oosterom and Strackee).
        const double omega = 2.0 * std::atan2(det, 1.0 + a.dot(b) + b.dot(c) + c.dot(a));
        total += std::abs(omega);
    }
    overlap = std::abs(total - 4.0 * M_PI) / (4.0 * M_PI);
}

bool same_mesh(const std::shared_ptr<const Mesh>& a, const std::shared_ptr<const Mesh>& b) {
    if (a == b) return true;
    return a->faces == b->faces && a->positions == b->positions;
}

}  // namespace

SphericalLink::SphericalLink(std::shared_ptr<const Mesh> a, std::vector<Vec3> a_sphere, std::shared_ptr<const Mesh> b,
                             std::vector<Vec3> b_sphere)
    : a_(std::move(a)), b_(std::move(b)), a_sphere_(std::move(a_sphere)), b_sphere_(std::move(b_sphere)) {
    if (!a_ || !b_) fail(SMAP_ERROR_INVALID_ARGUMENT, "spherical link: missing mesh");
    check_embedding(*a_, a_sphere_, "first");
    check_embedding(*b_, b_sphere_, "second");
    a_locator_ = location::SphereLocator(a_sphere_, a_->faces);
    b_locator_ = location::SphereLocator(b_sphere_, b_->faces);
}

Location SphericalLink::a_to_b(const SurfacePoint& p) const {
    return b_locator_.locate(interpolate(a_sphere_, a_->faces[size_t(p.face)], p.bary));
}

Location SphericalLink::b_to_a(const SurfacePoint& p) const {
    return a_locator_.locate(interpolate(b_sphere_, b_->faces[size_t(p.face)], p.bary));
}

DomainDiagnostics SphericalLink::diagnostics() const {
    DomainDiagnostics d;
    d.domain = "sphere";
    embedding_quality(*a_, a_sphere_, d.a_flipped_triangles, d.a_area_error);
    embedding_quality(*b_, b_sphere_, d.b_flipped_triangles, d.b_area_error);
    return d;
}

SurfaceMap::SurfaceMap(std::shared_ptr<const MapLink> link) {
    if (!link) fail(SMAP_ERROR_INVALID_ARGUMENT, "surface map: missing link");
    steps_.push_back(Step{std::move(link), false});
    source_ = steps_.front().link->mesh_a();
    target_ = steps_.front().link->mesh_b();
    build_tables();
}

SurfaceMap::SurfaceMap(std::vector<Step> steps) : steps_(std::move(steps)) {
    const Step& first = steps_.front();
    const Step& last = steps_.back();
    source_ = first.reversed ? first.link->mesh_b() : first.link->mesh_a();
    target_ = last.reversed ? last.link->mesh_a() : last.link->mesh_b();
}

void SurfaceMap::build_tables() {
    auto run = [&](const std::vector<SurfacePoint>& starts, bool backwards, std::vector<SurfacePoint>& out,
                   int& misses) {
        out.resize(starts.size());
        misses = 0;
        for (size_t v = 0; v < starts.size(); ++v) {
            SurfacePoint p = starts[v];
            if (p.face < 0)
                fail(SMAP_ERROR_BAD_GEOMETRY, "surface map: vertex " + std::to_string(v) + " belongs to no face");
            bool inside = true;
            if (!backwards) {
                for (const Step& s : steps_) {
                    const Location l = s.reversed ? s.link->b_to_a(p) : s.link->a_to_b(p);
                    p = l.point;
                    inside = inside && l.inside;
                }
            } else {
                for (auto it = steps_.rbegin(); it != steps_.rend(); ++it) {
                    const Location l = it->reversed ? it->link->a_to_b(p) : it->link->b_to_a(p);
                    p = l.point;
                    inside = inside && l.inside;
                }
            }
            out[v] = p;
            if (!inside) ++misses;
        }
    };
    run(vertex_points(*source_), false, forward_, forward_misses_);
    run(vertex_points(*target_), true, inverse_, inverse_misses_);
}

SurfaceMap SurfaceMap::chain(std::vector<Step> steps) {
    if (steps.empty()) fail(SMAP_ERROR_INVALID_ARGUMENT, "surface map: empty chain of links");
    for (const Step& s : steps)
        if (!s.link) fail(SMAP_ERROR_INVALID_ARGUMENT, "surface map: missing link");
    for (size_t i = 1; i < steps.size(); ++i) {
        const Step &before = steps[i - 1], &after = steps[i];
        const auto& joined_from = before.reversed ? before.link->mesh_a() : before.link->mesh_b();
        const auto& joined_to = after.reversed ? after.link->mesh_b() : after.link->mesh_a();
        if (joined_from != joined_to)
            fail(SMAP_ERROR_SIZE_MISMATCH, "surface map: link " + std::to_string(i) +
                                               " does not start on the mesh link " + std::to_string(i - 1) +
                                               " ends on");
    }
    SurfaceMap m(std::move(steps));
    m.build_tables();
    return m;
}

SurfacePoint SurfaceMap::evaluate(const SurfacePoint& p) const {
    if (p.face < 0 || p.face >= source_->face_count())
        fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, "surface map: face " + std::to_string(p.face) + " is not a source face");
    SurfacePoint q = p;
    for (const Step& s : steps_) q = (s.reversed ? s.link->b_to_a(q) : s.link->a_to_b(q)).point;
    return q;
}

SurfacePoint SurfaceMap::evaluate_inverse(const SurfacePoint& p) const {
    if (p.face < 0 || p.face >= target_->face_count())
        fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, "surface map: face " + std::to_string(p.face) + " is not a target face");
    SurfacePoint q = p;
    for (auto it = steps_.rbegin(); it != steps_.rend(); ++it)
        q = (it->reversed ? it->link->a_to_b(q) : it->link->b_to_a(q)).point;
    return q;
}

SurfaceMap SurfaceMap::inverted() const {
    std::vector<Step> steps(steps_.rbegin(), steps_.rend());
    for (Step& s : steps) s.reversed = !s.reversed;
    SurfaceMap m(std::move(steps));
    m.forward_ = inverse_;
    m.inverse_ = forward_;
    m.forward_misses_ = inverse_misses_;
    m.inverse_misses_ = forward_misses_;
    return m;
}

std::vector<Vec3> SurfaceMap::image_positions() const {
    std::vector<Vec3> out(forward_.size());
    for (size_t v = 0; v < forward_.size(); ++v) out[v] = position_of(*target_, forward_[v]);
    return out;
}

SurfaceMap compose(const SurfaceMap& first, const SurfaceMap& second) {
    if (!same_mesh(first.target_ptr(), second.source_ptr()))
        fail(SMAP_ERROR_SIZE_MISMATCH, "compose: the first map's target (" +
                                           std::to_string(first.target().vertex_count()) +
                                           " vertices) is not the second map's source (" +
                                           std::to_string(second.source().vertex_count()) + " vertices)");
    std::vector<SurfaceMap::Step> steps = first.steps_;
    steps.insert(steps.end(), second.steps_.begin(), second.steps_.end());
    SurfaceMap m(std::move(steps));
    m.build_tables();
    return m;
}

}  // namespace smap::surfacemap
