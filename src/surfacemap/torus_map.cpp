#include "surfacemap/torus_map.h"

#include "core/error.h"
#include "core/numbers.h"
#include "core/timing.h"
#include "mesh/geometry.h"
#include "surfacemap/refinement_link.h"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

namespace smap::surfacemap {

namespace {

using Vector2 = Eigen::Vector2d;
using Plane = std::complex<double>;

double cross(const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

FlatTorus::FlatTorus(std::shared_ptr<const Mesh> mesh, const uniformization::UniformizeOptions& options,
                     const Progress& progress)
    : mesh_(std::move(mesh)) {
    // The genus first: it is cheap, and a hyperbolic uniformization would be wasted.
    const int genus = uniformization::closed_surface_genus(*mesh_);
    if (genus != 1)
        fail(SMAP_ERROR_WRONG_TOPOLOGY,
             "the surface has genus " + std::to_string(genus) + "; the flat-torus map needs genus 1");
    const uniformization::Uniformization u = uniformization::uniformize(*mesh_, options, progress.sub(0.0, 0.9));
    if (u.subdivision_vertices > 0) {
        auto refinement = std::make_shared<CommonSubdivision>();
        refinement->mesh = u.loops.mesh;
        refinement->parent_face = u.loops.face_origin;
        refinement->input_vertices = mesh_->vertex_count();
        refinement_ = refinement;
        mesh_ = std::shared_ptr<const Mesh>(refinement_, &refinement_->mesh);
    }
    metric_ = u.metric;
    basis_ = uniformization::reduced_periods(u.domain);
    Eigen::Matrix2d to_lattice;
    to_lattice << basis_[0].real(), basis_[1].real(), basis_[0].imag(), basis_[1].imag();
    to_lattice = to_lattice.inverse().eval();

    // The layout's surface starts with the mesh's vertices; any copy of each will do, since faces
    // are unwrapped below.
    const int n = mesh_->vertex_count();
    coordinates_.assign(size_t(n), Vector2(std::numeric_limits<double>::quiet_NaN(), 0.0));
    const auto& disk_to_surface = u.domain.cut.disk_to_surface;
    for (size_t d = 0; d < disk_to_surface.size(); ++d) {
        const int v = disk_to_surface[d];
        if (v < n && std::isnan(coordinates_[size_t(v)].x())) {
            const Plane z = u.domain.position[d];
            coordinates_[size_t(v)] = location::PeriodicLocator::wrap(to_lattice * Vector2(z.real(), z.imag()));
        }
    }
    for (int v = 0; v < n; ++v)
        if (std::isnan(coordinates_[size_t(v)].x()))
            fail(SMAP_ERROR_NUMERICAL, "flat torus: vertex " + std::to_string(v) + " has no layout position");

    // Unwrapped faces: orientation and area (in lattice units the torus has area 1).
    std::vector<location::PeriodicLocator::Triangle> faces(size_t(mesh_->face_count()));
    double area = 0.0;
    for (int f = 0; f < mesh_->face_count(); ++f) {
        const auto& q = faces[size_t(f)] = unwrapped_face(f);
        const double signed_area = 0.5 * cross(q[1] - q[0], q[2] - q[0]);
        area += std::abs(signed_area);
        if (!(signed_area > 0.0)) ++flipped_;
    }
    area_error_ = std::abs(area - 1.0);
    locator_ = location::PeriodicLocator(std::move(faces));
    progress.report(1.0);
}

std::array<Vector2, 3> FlatTorus::unwrapped_face(int face) const {
    const Face& f = mesh_->faces[size_t(face)];
    std::array<Vector2, 3> q;
    q[0] = coordinates_[size_t(f[0])];
    for (int k = 1; k < 3; ++k) {
        // The copy of the corner nearest to corner 0 in the plane (faces are far smaller than
        // the shortest period); in the reduced basis the nearest copy is among the rounded
        // offset's neighbours.
        const Vector2 d = coordinates_[size_t(f[size_t(k)])] - q[0];
        Vector2 best = d;
        double best_length = std::numeric_limits<double>::infinity();
        for (int i = -1; i <= 1; ++i)
            for (int j = -1; j <= 1; ++j) {
                const Vector2 c = d - Vector2(std::round(d.x()) + i, std::round(d.y()) + j);
                const double length = std::norm(c.x() * basis_[0] + c.y() * basis_[1]);
                if (length < best_length) best_length = length, best = c;
            }
        q[size_t(k)] = q[0] + best;
    }
    return q;
}

FlatTorusLink::FlatTorusLink(std::shared_ptr<const FlatTorus> a, std::shared_ptr<const FlatTorus> b,
                             const Eigen::Matrix2d& change, const Vector2& shift)
    : a_(std::move(a)), b_(std::move(b)), change_(change), inverse_(change.inverse()), shift_(shift) {}

namespace {

Vector2 point_coordinates(const FlatTorus& torus, const SurfacePoint& p) {
    const auto q = torus.face_coordinates(p.face);
    return p.bary[0] * q[0] + p.bary[1] * q[1] + p.bary[2] * q[2];
}

}  // namespace

Location FlatTorusLink::a_to_b(const SurfacePoint& p) const {
#if defined(SMAP_MUTANT) && SMAP_MUTANT == 2  // scripts/mutants.sh only: the lattice map 1% off
    return b_->locate(change_ * (Eigen::Vector2d(1.01, 1.0).asDiagonal() * point_coordinates(*a_, p)) + shift_);
#else
    return b_->locate(change_ * point_coordinates(*a_, p) + shift_);
#endif
}

Location FlatTorusLink::b_to_a(const SurfacePoint& p) const {
    return a_->locate(inverse_ * (point_coordinates(*b_, p) - shift_));
}

DomainDiagnostics FlatTorusLink::diagnostics() const {
    DomainDiagnostics d;
    d.domain = "flat torus";
    d.a_flipped_triangles = a_->flipped_triangles();
    d.b_flipped_triangles = b_->flipped_triangles();
    d.a_area_error = a_->area_error();
    d.b_area_error = b_->area_error();
    return d;
}

std::vector<Eigen::Matrix2d> small_unimodular_changes() {
    std::vector<Eigen::Matrix2d> changes;
    for (int p = -1; p <= 1; ++p)
        for (int q = -1; q <= 1; ++q)
            for (int r = -1; r <= 1; ++r)
                for (int s = -1; s <= 1; ++s)
                    if (p * s - q * r == 1) {
                        Eigen::Matrix2d C;
                        C << p, q, r, s;
                        changes.push_back(C);
                    }
    return changes;
}

TorusMap map_genus1(std::shared_ptr<const Mesh> source, std::shared_ptr<const Mesh> target,
                    const TorusMapOptions& options, const Progress& progress) {
    const auto start = std::chrono::steady_clock::now();
    if (!source || !target) fail(SMAP_ERROR_INVALID_ARGUMENT, "torus map: missing mesh");
    auto flat = [&](const std::shared_ptr<const Mesh>& mesh, const char* which, const Progress& part) {
        try {
            return std::make_shared<const FlatTorus>(mesh, options.uniformize, part);
        } catch (const Error& e) {
            if (e.status() == SMAP_ERROR_CANCELLED) throw;
            throw Error(e.status(), std::string(which) + ": " + e.what());
        }
    };
    for (const Landmark& l : options.landmarks)
        if (l.source_vertex < 0 || l.source_vertex >= source->vertex_count() || l.target_vertex < 0 ||
            l.target_vertex >= target->vertex_count())
            fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, "landmark (" + std::to_string(l.source_vertex) + ", " +
                                                    std::to_string(l.target_vertex) + ") names a vertex out of range");
    const auto a = flat(source, "source", progress.sub(0.0, 0.45));
    const auto b = flat(target, "target", progress.sub(0.45, 0.9));

    // The homotopy class of least distortion (see the header). M = B_b C B_a^-1 with the bases
    // as columns and C the basis change in lattice coordinates.
    auto columns = [](const std::array<Plane, 2>& w) {
        Eigen::Matrix2d m;
        m << w[0].real(), w[1].real(), w[0].imag(), w[1].imag();
        return m;
    };
    const Eigen::Matrix2d Ba = columns(a->basis()), Bb = columns(b->basis());
    struct {
        Eigen::Matrix2d basis_change = Eigen::Matrix2d::Identity(), linear = Eigen::Matrix2d::Identity();
        double conformal_distortion = 1.0;
    } result;
    double best = std::numeric_limits<double>::infinity(), best_from_identity = 0.0;
    for (const Eigen::Matrix2d& C : small_unimodular_changes()) {
        // C maps a's lattice coordinates to b's, so M = Bb C Ba^-1.
        const Eigen::Matrix2d M = Bb * C * Ba.inverse();
        const Eigen::Vector2d sigma = Eigen::JacobiSVD<Eigen::Matrix2d>(M).singularValues();
        const double distortion = sigma(0) / sigma(1);
        // Ties (C and -C always, more on square and hexagonal lattices) go to the
        // change closest to the identity: it keeps the reduced bases' directions.
        const double from_identity = (C - Eigen::Matrix2d::Identity()).squaredNorm();
        if (distortion < best * (1.0 - 1e-9) ||
            (distortion < best * (1.0 + 1e-9) && from_identity < best_from_identity)) {
            best = distortion;
            best_from_identity = from_identity;
            result.basis_change = C;
            result.linear = M;
        }
    }
    result.conformal_distortion = best;

    // Translation: circular mean of the landmark offsets per lattice direction, or vertex 0.
    std::vector<Landmark> anchors = options.landmarks;
    if (anchors.empty()) anchors.push_back({0, 0});
    Eigen::Vector2d shift;
    for (int axis = 0; axis < 2; ++axis) {
        Plane sum = 0.0;
        for (const Landmark& l : anchors) {
            const double offset = b->vertex_coordinates()[size_t(l.target_vertex)](axis) -
                                  (result.basis_change * a->vertex_coordinates()[size_t(l.source_vertex)])(axis);
            sum += std::polar(1.0, 2.0 * kPi * offset);
        }
        shift(axis) = std::arg(sum) / (2.0 * kPi);
    }
    // Tori drawn on a common subdivision are joined between the refined surfaces, and refinement
    // links at both ends express the map on the input meshes.
    std::vector<SurfaceMap::Step> steps;
    if (a->refinement()) steps.push_back({std::make_shared<const RefinementLink>(source, a->refinement()), false});
    steps.push_back({std::make_shared<const FlatTorusLink>(a, b, result.basis_change, shift), false});
    if (b->refinement()) steps.push_back({std::make_shared<const RefinementLink>(target, b->refinement()), true});
    TorusMap map{SurfaceMap::chain(std::move(steps))};
    map.source_modulus = a->modulus();
    map.target_modulus = b->modulus();
    map.linear = result.linear;
    map.conformal_distortion = result.conformal_distortion;
    map.basis_change = result.basis_change;
    progress.report(1.0);
    map.seconds = seconds_since(start);
    return map;
}

}  // namespace smap::surfacemap
