#include "surfacemap/hyperbolic_map.h"

#include "core/complex_arithmetic.h"
#include "core/error.h"
#include "core/timing.h"
#include "location/triangle_tree.h"
#include "mesh/connectivity.h"
#include "mesh/geometry.h"
#include "mesh/predicates.h"
#include "surfacemap/fold_refinement.h"
#include "surfacemap/homotopy_class.h"
#include "surfacemap/polygon_initial_map.h"
#include "surfacemap/refinement_link.h"
#include "topology/system_of_loops.h"
#include "uniformization/ricci_flow.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <optional>
#include <string>
#include <unordered_map>

namespace smap::surfacemap {

using uniformization::Geometry;

const char* initial_map_name(InitialMap initial) {
    switch (initial) {
        case InitialMap::Auto:
            return "auto";
        case InitialMap::ClosestPoint:
            return "closest-point";
        case InitialMap::Polygon:
            return "polygon";
    }
    return "unknown";
}

InitialMap initial_map_named(const std::string& name, const std::string& what) {
    for (InitialMap m : {InitialMap::Auto, InitialMap::ClosestPoint, InitialMap::Polygon})
        if (name == initial_map_name(m)) return m;
    fail(SMAP_ERROR_INVALID_ARGUMENT, "unknown " + what + " '" + name + "': auto, closest-point, polygon");
}

namespace {

std::array<double, 3> as_array(const Vec3& v) { return {v[0], v[1], v[2]}; }
Vec3 as_vec3(const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); }

std::string message_figure(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3g", x);
    return buffer;
}

// A walk's frame: a short product of the layout's deck elements, whose entries reach 50 and more
// where the domain comes near the disk's rim (fertility: |z| up to 0.998), so the identity carries
// rounding of 1e-9; a non-trivial element of translation length l is at least about l^2 / 8 away,
// far above 1e-6 for any loop a mesh can resolve.
bool is_identity(const Moebius& m) { return m.distance(Moebius::identity()) < 1e-6; }

// The derivative of a determinant-1 Moebius transformation at z.
Complex derivative(const Moebius& m, Complex z) {
    const Complex denominator = m.c * z + m.d;
    return 1.0 / (denominator * denominator);
}

// exp at the origin of the Poincare disk of a tangent vector v in hyperbolic units.
Complex exp_at_origin(Complex v) {
    const double length = std::abs(v);
    if (length == 0.0) return 0.0;
    return std::tanh(0.5 * length) * (v / length);
}

}  // namespace

HyperbolicSurface::HyperbolicSurface(std::shared_ptr<const Mesh> input,
                                     const uniformization::UniformizeOptions& options, const Progress& progress)
    : input_(std::move(input)), tiling_(uniformization_.domain) {
    if (!input_) fail(SMAP_ERROR_INVALID_ARGUMENT, "hyperbolic surface: missing mesh");
    genus_ = uniformization::closed_surface_genus(*input_);
    if (genus_ < 2)
        fail(SMAP_ERROR_WRONG_TOPOLOGY,
             "the surface has genus " + std::to_string(genus_) + "; the hyperbolic map needs genus >= 2");
    uniformization_ = uniformization::uniformize(*input_, options, progress);
    const Mesh& surface = uniformization_.loops.mesh;
    if (surface.vertex_count() != input_->vertex_count() || surface.faces != input_->faces) {
        auto refinement = std::make_shared<CommonSubdivision>();
        refinement->mesh = surface;
        refinement->parent_face = uniformization_.loops.face_origin;
        refinement->input_vertices = input_->vertex_count();
        refinement_ = refinement;
        mesh_ = std::shared_ptr<const Mesh>(refinement_, &refinement_->mesh);
    } else {
        mesh_ = input_;
    }
    for (int f = 0; f < domain().cut.disk.face_count(); ++f) {
        const auto p = tiling_.corners(f);
        area_ += std::abs(uniformization::disk_triangle_signed_area(p[0], p[1], p[2]));
    }
}

location::WalkResult HyperbolicSurface::locate(Complex z, int face, const Moebius& copy) const {
    return location::walk_to(tiling_, z, face, copy);
}

Complex HyperbolicSurface::position(const SurfacePoint& p) const {
    return location::domain_point(domain(), p.face, as_array(p.bary));
}

namespace {

// The copy, relative to the copy of face `from` in which it lies, of the nearest copy of face
// `to` reached across the cover (breadth first by faces: the lift of a short path between the
// two faces, which is the right one for points much closer than the target's shortest loop).
// `queue` and `visited_stamp` are the caller's, reused across calls (one search per source edge).
std::optional<Moebius> nearest_copy(const HyperbolicSurface& target, int from, int to, int max_faces,
                                    std::vector<int>& visited_stamp, int stamp,
                                    std::deque<std::pair<int, Moebius>>& queue) {
    if (from == to) return Moebius::identity();
    queue.clear();
    queue.emplace_back(from, Moebius::identity());
    visited_stamp[size_t(from)] = stamp;
    int seen = 0;
    while (!queue.empty() && seen < max_faces) {
        auto [face, copy] = queue.front();
        queue.pop_front();
        ++seen;
        for (int k = 0; k < 3; ++k) {
            const location::TilingCrossing next = target.tiling().cross(face, k);
            if (next.face < 0 || visited_stamp[size_t(next.face)] == stamp) continue;
            visited_stamp[size_t(next.face)] = stamp;
            const Moebius next_copy = copy * next.change;
            if (next.face == to) return next_copy;
            queue.emplace_back(next.face, next_copy);
        }
    }
    return std::nullopt;
}

// The nearest lifts of all source edges, from the images of the vertices.
}  // namespace

void assign_nearest_transitions(const Connectivity& c, const HyperbolicSurface& target, HyperbolicLift& lift) {
    lift.g.assign(size_t(c.halfedge_count()), Moebius::identity());
    std::vector<int> stamp(size_t(target.mesh()->face_count()), -1);
    std::deque<std::pair<int, Moebius>> queue;
    for (int h = 0; h < c.halfedge_count(); ++h) {
        const int o = c.opposite(h);
        if (o >= 0 && o < h) {
            lift.g[size_t(h)] = lift.g[size_t(o)].inverse();
            continue;
        }
        const int i = c.from(h), j = c.to(h);
        const auto copy = nearest_copy(target, lift.face[size_t(i)], lift.face[size_t(j)], 1 << 16, stamp, h, queue);
        if (!copy)
            fail(SMAP_ERROR_NOT_CONVERGED, "hyperbolic map: the images of source vertices " + std::to_string(i) +
                                               " and " + std::to_string(j) + " are too far apart on the target");
        lift.g[size_t(h)] = *copy;
    }
}

bool face_closes(const Connectivity& c, const HyperbolicLift& lift, int f) {
    // The deck elements around a face compose to a deck element; the identity fixes every point,
    // any other moves every point by at least the target's shortest loop. Applied one after the
    // other to the image of the face's corner 0 (a point of P, where the disk is well resolved),
    // they measure that move without the cancellation of multiplying matrices whose entries reach
    // 1e3 near a domain's corners.
    constexpr double kClosed = 1e-5;  // hyperbolic units; loops a mesh resolves are 1e-2 and longer
    const Complex z = lift.z[size_t(c.from(3 * f))];
    const Complex around = lift.g[size_t(3 * f)](lift.g[size_t(3 * f + 1)](lift.g[size_t(3 * f + 2)](z)));
    return uniformization::disk_distance(z, around) < kClosed;
}

int discontinuous_faces(const Connectivity& c, const HyperbolicLift& lift) {
    int count = 0;
    for (int f = 0; f < c.face_count(); ++f)
        if (!face_closes(c, lift, f)) ++count;
    return count;
}

namespace {

// Corner positions of source face f in the frame of its corner 0.
std::array<Complex, 3> image_triangle(const Mesh& source, const HyperbolicLift& lift, int f) {
    const Face& t = source.faces[size_t(f)];
    const Moebius& g01 = lift.g[size_t(3 * f)];
    const Moebius g02 = g01 * lift.g[size_t(3 * f + 1)];
    return {lift.z[size_t(t[0])], g01(lift.z[size_t(t[1])]), g02(lift.z[size_t(t[2])])};
}

class Relaxation {
public:
    Relaxation(const Mesh& source, const Connectivity& connectivity, const HyperbolicSurface& target,
               HyperbolicLift lift, std::vector<char> fixed)
        : source_(source), c_(connectivity), target_(target), lift_(std::move(lift)), fixed_(std::move(fixed)) {
        const auto cot = corner_cotangents(source_);
        weight_.assign(size_t(c_.edge_count()), 0.0);
        weight_sum_.assign(size_t(source_.vertex_count()), 0.0);
        for (int e = 0; e < c_.edge_count(); ++e) {
            const int h = c_.edge_halfedge(e), o = c_.opposite(h);
            double w = 0.5 * cot[size_t(h / 3)][size_t((h + 2) % 3)];
            if (o >= 0) w += 0.5 * cot[size_t(o / 3)][size_t((o + 2) % 3)];
            if (!(w > 0.0)) {
                ++clamped_;
                w = 0.0;
            }
            weight_[size_t(e)] = w;
            weight_sum_[size_t(c_.from(h))] += w;
            weight_sum_[size_t(c_.to(h))] += w;
        }
        face_area_ = face_areas(source_);
        frame_.assign(size_t(source_.vertex_count()), Complex(1.0, 0.0));
        // Each source face in an orthonormal frame of its plane (edge 0 -> 1 along x), inverted
        // once: D' needs the linear map from it to the image.
        source_frame_inverse_.resize(size_t(source_.face_count()));
        for (int f = 0; f < source_.face_count(); ++f) {
            const Face& t = source_.faces[size_t(f)];
            const Vec3 e1 = source_.positions[size_t(t[1])] - source_.positions[size_t(t[0])];
            const Vec3 e2 = source_.positions[size_t(t[2])] - source_.positions[size_t(t[0])];
            const double l1 = e1.norm();
            const double x2 = l1 > 0.0 ? e2.dot(e1) / l1 : 0.0;
            const double y2 = l1 > 0.0 ? (e2 - x2 * e1 / l1).norm() : 0.0;
            Eigen::Matrix2d frame;
            frame << l1, x2, 0.0, y2;
            source_frame_inverse_[size_t(f)] = std::abs(frame.determinant()) > 0.0
                                                   ? Eigen::Matrix2d(frame.inverse())
                                                   : Eigen::Matrix2d::Constant(std::numeric_limits<double>::infinity());
        }
    }

    int clamped() const { return clamped_; }
    const HyperbolicLift& lift() const { return lift_; }

    double energy(const std::vector<Complex>& z) const {
        double e = 0.0;
        for (int edge = 0; edge < c_.edge_count(); ++edge) {
            const int h = c_.edge_halfedge(edge);
            const double d =
                uniformization::disk_distance(z[size_t(c_.from(h))], lift_.g[size_t(h)](z[size_t(c_.to(h))]));
            e += weight_[size_t(edge)] * d * d;
        }
        return e;
    }

    HyperbolicIteration measure() const {
        HyperbolicIteration r = dilatation_figures();
        r.energy = energy(lift_.z);
        return r;
    }

    // D' of the current map (mean and max); the energy is left 0.
    HyperbolicIteration dilatation_figures() const {
        HyperbolicIteration r;
        double weighted = 0.0, total = 0.0;
        for (int f = 0; f < source_.face_count(); ++f) {
            const double d = dilatation(f);
            weighted += face_area_[size_t(f)] * d;
            total += face_area_[size_t(f)];
            r.max_dilatation = std::max(r.max_dilatation, d);
        }
        r.mean_dilatation = total > 0.0 ? weighted / total : 0.0;
        return r;
    }

    // One Newton-like step with backtracking; false when no step decreases the energy.
    bool iterate(HyperbolicIteration& record) {
        const int n = source_.vertex_count();
        // The factorization is the step's costliest part (two thirds of an iteration at 15k
        // vertices) and the connection Laplacian changes little between steps once the map has
        // settled, so it is kept as the preconditioner while steps go through whole: refactored
        // after a step that had to be shortened and every kRefactorEvery steps (written in
        // frames that follow the vertices into other copies of P, it does not jump there). Any
        // Hermitian positive definite matrix gives a descent direction, so a kept factor costs
        // at most some speed, never monotonicity.
        const bool refactor = needs_factor_ || steps_since_factor_ >= kRefactorEvery;
        Eigen::VectorXcd b = Eigen::VectorXcd::Zero(n);
        std::vector<Eigen::Triplet<Complex>> entries;
        entries.reserve(size_t(n + 2 * c_.edge_count()));
        std::vector<double> diagonal(size_t(n), 0.0);
        double length_sum = 0.0;
        for (int edge = 0; edge < c_.edge_count(); ++edge) {
            const int h = c_.edge_halfedge(edge);
            const int i = c_.from(h), j = c_.to(h);
            const double w = weight_[size_t(edge)];
            const Complex zi = lift_.z[size_t(i)], zj = lift_.z[size_t(j)];
            const Moebius& g = lift_.g[size_t(h)];
            // j's image seen from i (recentred at the origin: w -> (w - zi) / (1 - conj(zi) w)),
            // and i's seen from j; the points are moved, no transformation is composed.
            const Complex j_next_to_i = g(zj), i_next_to_j = g.inverse()(zi);
            const Complex i_denominator = 1.0 - plain_product(std::conj(zi), j_next_to_i);
            const Complex q = plain_quotient(j_next_to_i - zi, i_denominator);
            const Complex p = plain_quotient(i_next_to_j - zj, 1.0 - plain_product(std::conj(zj), i_next_to_j));
            const double d = 2.0 * std::atanh(std::min(std::abs(q), 1.0 - 1e-16));
            length_sum += d;
            if (std::abs(q) > 0.0) {
                b(i) += w * d * (q / std::abs(q));
                b(j) += w * d * (p / std::abs(p));
            }
            if (!refactor) continue;
            // Frames: the disk's directions at each vertex (the recentring's derivative there is
            // real), carried by j's recentring inverse, g, and i's recentring; parallel transport
            // along a ray from the origin keeps directions.
            // The derivative at 0 of (recentring at i) o g o (recentring at j)^-1 is, up to a
            // positive factor, 1 / ((1 - conj(zi) g(zj)) (c zj + d))^2 (g = (a z + b) / (c z + d)).
            const Complex chain = plain_product(i_denominator, plain_product(g.c, zj) + g.d);
            const Complex turn = std::conj(plain_product(chain, chain));
            const Complex rho = std::conj(frame_[size_t(i)]) * (turn / std::abs(turn)) * frame_[size_t(j)];
            // Hessian of d^2 / 2: 1 along the geodesic, d coth d across it; the mean of the two.
            const double curvature = d > 1e-8 ? 0.5 * (d / std::tanh(d) - 1.0) : 0.0;
            diagonal[size_t(i)] += w * (1.0 + curvature);
            diagonal[size_t(j)] += w * (1.0 + curvature);
            if (!fixed_[size_t(i)] && !fixed_[size_t(j)]) {
                entries.emplace_back(i, j, -w * rho);
                entries.emplace_back(j, i, -w * std::conj(rho));
            } else {
                entries.emplace_back(i, j, 0.0);
                entries.emplace_back(j, i, 0.0);
            }
        }
        // Fixed vertices, and vertices whose weights were all clamped, stay where they are.
        for (int i = 0; i < n; ++i) {
            if (fixed_[size_t(i)] || !(weight_sum_[size_t(i)] > 0.0)) {
                diagonal[size_t(i)] = 1.0;
                b(i) = 0.0;
            }
            if (refactor) entries.emplace_back(i, i, diagonal[size_t(i)]);
        }
        for (int i = 0; i < n; ++i) b(i) *= std::conj(frame_[size_t(i)]);  // into the vertices' frames
        const double mean_length = length_sum / std::max(1, c_.edge_count());
        if (refactor) {
            Eigen::SparseMatrix<Complex> laplacian(n, n);
            laplacian.setFromTriplets(entries.begin(), entries.end());
            if (!analyzed_) {
                solver_.analyzePattern(laplacian);
                analyzed_ = true;
            }
            solver_.factorize(laplacian);
            if (solver_.info() != Eigen::Success)
                fail(SMAP_ERROR_NUMERICAL, "hyperbolic map: the connection Laplacian could not be factorized");
            needs_factor_ = false;
            steps_since_factor_ = 0;
        }
        ++steps_since_factor_;
        Eigen::VectorXcd delta = solver_.solve(b);
        const double slope = -2.0 * (b.conjugate().transpose() * delta)(0).real();
        for (int i = 0; i < n; ++i) delta(i) *= frame_[size_t(i)];  // back to the charts' directions

        // (slope: the directional derivative of E along delta; the gradient at i is -2 b_i, and
        // the frames' rotations leave the inner product unchanged.)
        // The energy of the accepted step (rewrapping moves vertices between copies of P with
        // their edges' deck elements, which leaves every distance unchanged).
        if (!current_energy_) current_energy_ = energy(lift_.z);
        const double e0 = *current_energy_;
        if (!(slope < 0.0)) {
            if (steps_since_factor_ > 1) {
                // A kept factor that no longer gives a descent direction: refactor and retry.
                needs_factor_ = true;
                return iterate(record);
            }
            return false;
        }
        std::vector<Complex> trial(static_cast<size_t>(n));
        double t = 1.0;
        for (int attempt = 0; attempt < 40; ++attempt, t *= 0.5) {
            for (int i = 0; i < n; ++i)
                trial[size_t(i)] = Moebius::disk_recentre(lift_.z[size_t(i)]).inverse()(exp_at_origin(t * delta(i)));
            const double e = energy(trial);
            if (e <= e0 + 1e-4 * t * slope) {
                if (attempt > 0) needs_factor_ = true;
                lift_.z = trial;
                current_energy_ = e;
                record.energy = e;
                record.step = t;
                record.largest_move = t * delta.cwiseAbs().maxCoeff() / std::max(mean_length, 1e-300);
                rewrap();
                return true;
            }
        }
        return false;
    }

    // Moves every image back into P (its face and copy found by walking from its old face),
    // passing the change of copy to the vertex's edges. Returns how many changed copy.
    int rewrap() {
        int moved = 0;
        for (int i = 0; i < source_.vertex_count(); ++i) {
            const location::WalkResult r =
                target_.locate(lift_.z[size_t(i)], lift_.face[size_t(i)], Moebius::identity());
            if (!r.found)
                fail(SMAP_ERROR_NUMERICAL,
                     "hyperbolic map: the image of source vertex " + std::to_string(i) + " left the target's cover");
            lift_.face[size_t(i)] = r.face;
            lift_.bary[size_t(i)] = as_vec3(r.barycentric);
            if (is_identity(r.frame)) continue;
            ++moved;
            const Moebius back = r.frame.inverse();
            const Complex turn = derivative(back, lift_.z[size_t(i)]);
            frame_[size_t(i)] *= turn / std::abs(turn);
            lift_.z[size_t(i)] = back(lift_.z[size_t(i)]);
            c_.for_each_outgoing(i, [&](int h) {
                lift_.g[size_t(h)] = back * lift_.g[size_t(h)];
                const int o = c_.opposite(h);
                lift_.g[size_t(o)] = lift_.g[size_t(o)] * r.frame;
            });
        }
        return moved;
    }

    // D' of source face f: the singular value ratio of the linear map from the face (in its
    // plane) to its image in the chart recentred at corner 0, where the Poincare metric is
    // conformal to the Euclidean one.
    double dilatation(int f) const {
        const auto image = image_triangle(source_, lift_, f);
        const Moebius to_origin = Moebius::disk_recentre(image[0]);
        const Complex b = to_origin(image[1]), c = to_origin(image[2]);
        Eigen::Matrix2d to;
        to << b.real(), c.real(), b.imag(), c.imag();
        const Eigen::Matrix2d j = to * source_frame_inverse_[size_t(f)];
        // Singular values of a 2 x 2 matrix: sigma_max / sigma_min from |J|_F^2 and det J.
        const double frobenius = j.squaredNorm(), determinant = std::abs(j.determinant());
        if (!(determinant > 0.0)) return std::numeric_limits<double>::infinity();
        const double root = std::sqrt(std::max(0.0, frobenius * frobenius - 4.0 * determinant * determinant));
        return (frobenius + root) / (2.0 * determinant);
    }

private:
    const Mesh& source_;
    const Connectivity& c_;
    const HyperbolicSurface& target_;
    HyperbolicLift lift_;
    std::vector<char> fixed_;
    std::vector<double> weight_, weight_sum_, face_area_;
    std::vector<Eigen::Matrix2d> source_frame_inverse_;
    int clamped_ = 0;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<Complex>, Eigen::Lower> solver_;
    bool analyzed_ = false;
    std::optional<double> current_energy_;
    bool needs_factor_ = true;
    int steps_since_factor_ = 0;
    static constexpr int kRefactorEvery = 8;
    // Per vertex, the direction of its tangent frame relative to the disk's at z_i: carried
    // along when the vertex moves into another copy, so that the connection Laplacian, written
    // in these frames, changes only as much as the map does.
    std::vector<Complex> frame_;
};

// The overlay of two triangulations of the cover (fold_refinement.h's cells): the image of the
// source (ImageTiling below) and the target's tiling, either one cut by the other. A face is
// seen in the Klein model of a chart recentred at its corner 0: there geodesics are straight,
// each cell a convex polygon, and the map is projective on it (hyperboloid barycentric
// coordinates on both sides), so a face cut into its cells has straight image triangles inside
// one face of the other side each, oriented as their cells. Every decision is the side of a line
// through two vertices that a third vertex lies on, an exact sign (mesh/predicates.h) with a
// point on the line counted on one fixed side; each is computed once and kept, so the two faces
// beside an edge, which see it in different charts, decide alike. A face whose cells do not tile
// it is left whole.
class HyperbolicOverlay {
public:
    // One side: its faces as a tiling of the disk, and the mesh vertex at each face corner.
    struct Side {
        const location::DiskTiling& tiling;
        std::function<int(int face, int corner)> vertex;
    };
    // For a face of the cut side, a face of the other side that meets its corner 0, and that
    // face's frame in the cut face's (its corners at frame(corners)); none when not found.
    using Start = std::function<std::optional<std::pair<int, Moebius>>(int face)>;

    HyperbolicOverlay(Side cut, Side other, Start start)
        : cut_(std::move(cut)), other_(std::move(other)), start_(std::move(start)) {}

    bool cells_of(int f, std::vector<std::vector<OverlayPoint>>& cells) {
        const std::array<Complex, 3> image = cut_.tiling.corners(f);
        const Moebius chart = Moebius::disk_recentre(image[0]);
        Triangle a;
        for (int k = 0; k < 3; ++k) {
            a.vertex[size_t(k)] = cut_.vertex(f, k);
            a.corner[size_t(k)] = klein(chart(image[size_t(k)]));
            a.key[size_t(k)] = 2 * a.vertex[size_t(k)];  // even: the cut side's vertices; odd: the other's
        }
        if (orientation(lifted(a.corner[0]), lifted(a.corner[1]), lifted(a.corner[2])) <= 0) return false;
        // Per corner, the hyperboloid weight 1 / X_0 that turns Klein barycentric coordinates
        // into the map's (X_0 = (1 + |w|^2) / (1 - |w|^2) at the chart point w).
        std::array<double, 3> weight{};
        for (int k = 0; k < 3; ++k) {
            const double r2 = std::norm(chart(image[size_t(k)]));
            weight[size_t(k)] = (1.0 - r2) / (1.0 + r2);
        }
        const auto begin = start_(f);
        if (!begin) return false;
        const int start = begin->first;
        std::deque<std::pair<int, Moebius>> queue{{start, chart * begin->second}};
        std::set<int> seen{start};
        double area = 0.0;  // of the cells in Klein coordinates, against the face's
        const double face_area = signed_area(a.corner[0], a.corner[1], a.corner[2]);
        while (!queue.empty()) {
            const auto [face, copy] = queue.front();
            queue.pop_front();
            const std::array<Complex, 3> p = other_.tiling.corners(face);
            Triangle b;
            for (int k = 0; k < 3; ++k) {
                b.vertex[size_t(k)] = other_.vertex(face, k);
                b.corner[size_t(k)] = klein(copy(p[size_t(k)]));
                b.key[size_t(k)] = 2 * b.vertex[size_t(k)] + 1;
            }
            std::vector<Point> cell;
            if (!cell_of(a, b, cell)) return false;
            // (The face under corner 0 has it on its boundary or inside: its neighbours are
            // searched even when its cell is empty.)
            if (cell.size() < 3 && face != start) continue;
            if (seen.size() > 4096) return false;  // a face far larger than the other side's: leave it whole
            for (int k = 0; k < 3; ++k) {
                const location::TilingCrossing next = other_.tiling.cross(face, k);
                if (next.face >= 0 && seen.insert(next.face).second) queue.emplace_back(next.face, copy * next.change);
            }
            if (cell.size() < 3) continue;
            std::vector<OverlayPoint> out;
            for (size_t i = 0; i < cell.size(); ++i) {
                Vec3 w;
                double sum = 0.0;
                for (int k = 0; k < 3; ++k) sum += (w[k] = std::max(0.0, cell[i].klein[size_t(k)]) * weight[size_t(k)]);
                out.push_back({cell[i].key, w / sum});
                if (i >= 2) area += signed_area(cell[0].position, cell[i - 1].position, cell[i].position);
            }
            cells.push_back(std::move(out));
        }
        // The other side's corners come through chains of deck elements, which round: on
        // fertility.off (genus 4) the cells' area is off by up to 4.2e-8 of the face's. A lost cell
        // leaves a hole, which the refinement's topology check refuses.
        return std::abs(area - face_area) < 1e-6 * std::abs(face_area) + 1e-15;
    }

private:
    using Point2 = Eigen::Vector2d;
    struct Triangle {
        std::array<int, 3> vertex{}, key{};
        std::array<Point2, 3> corner;
    };
    struct Point {
        OverlayKey key;
        Point2 position;
        std::array<double, 3> klein;  // barycentric in the source triangle, Klein model
    };

    static Point2 klein(Complex w) {
        const Complex k = 2.0 * w / (1.0 + std::norm(w));
        return Point2(k.real(), k.imag());
    }
    static Vec3 lifted(const Point2& p) { return Vec3(p.x(), p.y(), 1.0); }
    static double signed_area(const Point2& a, const Point2& b, const Point2& c) {
        return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    }

    // The side of the line through the vertices with keys p and q that the vertex with key x lies
    // on, oriented from the smaller key, a point on the line counted on its left: computed once.
    int side(int pk, const Point2& p, int qk, const Point2& q, int xk, const Point2& x) {
        const bool forward = pk < qk;
        const std::array<int, 3> key = {forward ? pk : qk, forward ? qk : pk, xk};
        const auto known = sides_.find(key);
        int s;
        if (known != sides_.end()) {
            s = known->second;
        } else {
            const int r =
                forward ? orientation(lifted(p), lifted(q), lifted(x)) : orientation(lifted(q), lifted(p), lifted(x));
            s = r == 0 ? 1 : r;
            sides_.emplace(key, s);
        }
        return forward ? s : -s;
    }
    // x (key xk) strictly inside triangle t, by the rule above.
    bool inside(const Triangle& t, int xk, const Point2& x) {
        for (int k = 0; k < 3; ++k) {
            const int k1 = (k + 1) % 3;
            if (side(t.key[size_t(k)], t.corner[size_t(k)], t.key[size_t(k1)], t.corner[size_t(k1)], xk, x) <= 0)
                return false;
        }
        return true;
    }
    static std::array<double, 3> klein_coordinates(const Triangle& a, const Point2& x) {
        const double total = signed_area(a.corner[0], a.corner[1], a.corner[2]);
        return {signed_area(x, a.corner[1], a.corner[2]) / total, signed_area(a.corner[0], x, a.corner[2]) / total,
                signed_area(a.corner[0], a.corner[1], x) / total};
    }

    // The cell of source triangle a in target triangle b: its corners (not yet in order), then
    // sorted counter-clockwise about their mean.
    bool cell_of(const Triangle& a, const Triangle& b, std::vector<Point>& cell) {
        for (int k = 0; k < 3; ++k)
            if (inside(b, a.key[size_t(k)], a.corner[size_t(k)])) {
                std::array<double, 3> w{};
                w[size_t(k)] = 1.0;
                cell.push_back({{0, a.vertex[size_t(k)], 0, 0, 0}, a.corner[size_t(k)], w});
            }
        for (int j = 0; j < 3; ++j)
            if (inside(a, b.key[size_t(j)], b.corner[size_t(j)]))
                cell.push_back({{1, b.vertex[size_t(j)], 0, 0, 0},
                                b.corner[size_t(j)],
                                klein_coordinates(a, b.corner[size_t(j)])});
        for (int k = 0; k < 3; ++k) {
            const int k1 = (k + 1) % 3;
            const int ak = a.key[size_t(k)], ak1 = a.key[size_t(k1)];
            for (int j = 0; j < 3; ++j) {
                const int j1 = (j + 1) % 3;
                const int bj = b.key[size_t(j)], bj1 = b.key[size_t(j1)];
                const Point2 &p = b.corner[size_t(j)], &q = b.corner[size_t(j1)];
                if (side(bj, p, bj1, q, ak, a.corner[size_t(k)]) == side(bj, p, bj1, q, ak1, a.corner[size_t(k1)]))
                    continue;
                if (side(ak, a.corner[size_t(k)], ak1, a.corner[size_t(k1)], bj, p) ==
                    side(ak, a.corner[size_t(k)], ak1, a.corner[size_t(k1)], bj1, q))
                    continue;
                // Along the source side from its smaller key, where the target side's line cuts it.
                const bool forward = ak < ak1;
                const int from_corner = forward ? k : k1, to_corner = forward ? k1 : k;
                const Point2& from = a.corner[size_t(from_corner)];
                const Point2& to = a.corner[size_t(to_corner)];
                const Point2& origin = bj < bj1 ? p : q;
                const Point2 e = bj < bj1 ? Point2(q - p) : Point2(p - q);
                const auto cross = [&](const Point2& x) { return e.x() * (x - origin).y() - e.y() * (x - origin).x(); };
                const double nf = cross(from), nt = cross(to);
                const double along = std::clamp(nf / (nf - nt), 0.0, 1.0);
                std::array<double, 3> w{};
                w[size_t(from_corner)] = 1.0 - along;
                w[size_t(to_corner)] = along;
                const int s0 = std::min(a.vertex[size_t(k)], a.vertex[size_t(k1)]),
                          s1 = std::max(a.vertex[size_t(k)], a.vertex[size_t(k1)]);
                const int t0 = std::min(b.vertex[size_t(j)], b.vertex[size_t(j1)]),
                          t1 = std::max(b.vertex[size_t(j)], b.vertex[size_t(j1)]);
                cell.push_back({{2, s0, s1, t0, t1}, from + along * (to - from), w});
            }
        }
        if (cell.size() < 3) return true;
        Point2 mean = Point2::Zero();
        for (const Point& x : cell) mean += x.position;
        mean /= double(cell.size());
        std::sort(cell.begin(), cell.end(), [&](const Point& x, const Point& y) {
            return std::atan2(x.position.y() - mean.y(), x.position.x() - mean.x()) <
                   std::atan2(y.position.y() - mean.y(), y.position.x() - mean.x());
        });
        return true;
    }

    Side cut_, other_;
    Start start_;
    std::map<std::array<int, 3>, int> sides_;
};

struct Certificate {
    int flipped = 0, degenerate = 0, unwound = 0;
    double area = 0.0;
};

Certificate certify(const Mesh& source, const HyperbolicLift& lift) {
    Certificate r;
    std::vector<double> angle_sum(size_t(source.vertex_count()), 0.0);
    for (int f = 0; f < source.face_count(); ++f) {
        const auto p = image_triangle(source, lift, f);
        const auto angles = uniformization::disk_triangle_angles(p[0], p[1], p[2]);
        const double sum = angles[0] + angles[1] + angles[2];
        const double area = sum == 0.0 ? 0.0 : (sum > 0.0 ? 1.0 : -1.0) * (M_PI - std::abs(sum));
        r.area += area;
        if (area == 0.0 || std::abs(area) < 1e-300)
            ++r.degenerate;
        else if (!(angles[0] > 0.0 && angles[1] > 0.0 && angles[2] > 0.0))
            ++r.flipped;
        for (int k = 0; k < 3; ++k) angle_sum[size_t(source.faces[size_t(f)][size_t(k)])] += angles[size_t(k)];
    }
    // The image triangles around a vertex close up (their deck elements compose to the
    // identity), so the angles add up to 2 pi k up to rounding; k is the vertex's winding.
    for (double s : angle_sum)
        if (std::lround(s / (2.0 * M_PI)) != 1) ++r.unwound;
    return r;
}

// The lift as a triangulation of the disk: source face f's image in the frame of its corner 0,
// its neighbour's frame through the deck elements of the shared corner.
class ImageTiling : public location::DiskTiling {
public:
    ImageTiling(const Mesh& source, const Connectivity& c, const HyperbolicLift& lift) : c_(c) {
        corners_.resize(size_t(source.face_count()));
        prefix_.resize(size_t(source.face_count()));
        for (int f = 0; f < source.face_count(); ++f) {
            corners_[size_t(f)] = image_triangle(source, lift, f);
            prefix_[size_t(f)] = {Moebius::identity(), lift.g[size_t(3 * f)],
                                  lift.g[size_t(3 * f)] * lift.g[size_t(3 * f + 1)]};
        }
    }
    Geometry geometry() const override { return Geometry::Hyperbolic; }
    int face_count() const override { return int(corners_.size()); }
    std::array<Complex, 3> corners(int face) const override { return corners_[size_t(face)]; }
    location::TilingCrossing cross(int face, int corner) const override {
        const int o = c_.opposite(3 * face + corner);
        location::TilingCrossing next;
        if (o < 0) return next;
        next.face = o / 3;
        // The shared edge's first corner here is corner o + 1 of the neighbour.
        next.change =
            prefix_[size_t(face)][size_t(corner)] * prefix_[size_t(next.face)][size_t((o % 3 + 1) % 3)].inverse();
        return next;
    }
    // Frame of face f's corner 0 when its corner k is seen in `frame`.
    Moebius corner0_frame(int f, int k, const Moebius& frame) const {
        return frame * prefix_[size_t(f)][size_t(k)].inverse();
    }

private:
    const Connectivity& c_;
    std::vector<std::array<Complex, 3>> corners_;
    std::vector<std::array<Moebius, 3>> prefix_;
};

class HyperbolicLink : public MapLink {
public:
    HyperbolicLink(std::shared_ptr<const Mesh> source, std::shared_ptr<const HyperbolicSurface> target,
                   HyperbolicLift lift)
        : source_(std::move(source)),
          target_(std::move(target)),
          connectivity_(*source_),
          lift_(std::move(lift)),
          image_(*source_, connectivity_, lift_) {
        // Per target face, a source vertex whose image is near it and the copy that image is
        // seen in from the face (multi-source breadth first search over the target's faces).
        const int faces = target_->mesh()->face_count();
        start_vertex_.assign(size_t(faces), -1);
        start_copy_.assign(size_t(faces), Moebius::identity());
        std::deque<int> queue;
        for (int i = 0; i < source_->vertex_count(); ++i) {
            const int f = lift_.face[size_t(i)];
            if (start_vertex_[size_t(f)] >= 0) continue;
            start_vertex_[size_t(f)] = i;
            queue.push_back(f);
        }
        while (!queue.empty()) {
            const int f = queue.front();
            queue.pop_front();
            for (int k = 0; k < 3; ++k) {
                const location::TilingCrossing next = target_->tiling().cross(f, k);
                if (next.face < 0 || start_vertex_[size_t(next.face)] >= 0) continue;
                start_vertex_[size_t(next.face)] = start_vertex_[size_t(f)];
                start_copy_[size_t(next.face)] = next.change.inverse() * start_copy_[size_t(f)];
                queue.push_back(next.face);
            }
        }
    }
    const std::shared_ptr<const Mesh>& mesh_a() const override { return source_; }
    const std::shared_ptr<const Mesh>& mesh_b() const override { return target_->mesh(); }

    Location a_to_b(const SurfacePoint& p) const override {
        const Complex z =
            uniformization::barycentric_point(Geometry::Hyperbolic, image_.corners(p.face), as_array(p.bary));
        const int corner0 = source_->faces[size_t(p.face)][0];
        const location::WalkResult r = target_->locate(z, lift_.face[size_t(corner0)], Moebius::identity());
        return Location{SurfacePoint{r.face, as_vec3(r.barycentric)}, r.found};
    }

    Location b_to_a(const SurfacePoint& p) const override {
        const location::WalkResult r = walk_to_image(target_->position(p), p.face);
        return Location{SurfacePoint{r.face, as_vec3(r.barycentric)}, r.found};
    }

    DomainDiagnostics diagnostics() const override {
        DomainDiagnostics d;
        d.domain = "hyperbolic disk";
        return d;
    }

    // A source face's image cut by the target's faces, or a target face cut by the source's
    // images (the inverse map's cells, where texture transfer cuts the target).
    OverlayCells overlay_cells(bool b_side) const override {
        const topology::DiskCut& disk = target_->domain().cut;
        HyperbolicOverlay::Side image{image_, [this](int f, int k) { return source_->faces[size_t(f)][size_t(k)]; }};
        HyperbolicOverlay::Side target{
            target_->tiling(), [&disk](int face, int k) {
                return disk.disk_to_surface[size_t(disk.disk.faces[size_t(face)][size_t(k)])];
            }};
        std::shared_ptr<HyperbolicOverlay> overlay;
        if (!b_side) {
            overlay = std::make_shared<HyperbolicOverlay>(image, target, [this](int f) {
                return std::optional<std::pair<int, Moebius>>(
                    {lift_.face[size_t(source_->faces[size_t(f)][0])], Moebius::identity()});
            });
        } else {
            overlay = std::make_shared<HyperbolicOverlay>(target, image, [this](int t) {
                const location::WalkResult r = walk_to_image(target_->tiling().corners(t)[0], t);
                return r.found ? std::optional<std::pair<int, Moebius>>({r.face, r.frame}) : std::nullopt;
            });
        }
        return [overlay](int face, std::vector<std::vector<OverlayPoint>>& cells) {
            return overlay->cells_of(face, cells);
        };
    }

private:
    // The source face whose image holds w, a point of target face t's frame, walking from the
    // image of a source vertex near t.
    location::WalkResult walk_to_image(Complex w, int t) const {
        const int i = start_vertex_[size_t(t)];
        const int h = connectivity_.vertex_halfedge(i);
        const Moebius frame = image_.corner0_frame(h / 3, h % 3, start_copy_[size_t(t)]);
        return location::walk_to(image_, w, h / 3, frame);
    }

    std::shared_ptr<const Mesh> source_;
    std::shared_ptr<const HyperbolicSurface> target_;
    Connectivity connectivity_;
    HyperbolicLift lift_;
    ImageTiling image_;
    std::vector<int> start_vertex_;
    std::vector<Moebius> start_copy_;
};

}  // namespace

CoverTransfer::CoverTransfer(const HyperbolicSurface& from, const HyperbolicSurface& to) : to_(to) {
    const Mesh &input = *from.input(), &other = *to.input();
    if (from.input() != to.input() && (input.faces != other.faces || input.positions != other.positions))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "hyperbolic map: paths can move only between uniformizations of one mesh");
    if (from.refinement()) from_link_ = std::make_unique<RefinementLink>(from.input(), from.refinement());
    if (to.refinement()) to_link_ = std::make_unique<RefinementLink>(to.input(), to.refinement());
    to_face_.resize(size_t(from.mesh()->face_count()));
    for (size_t f = 0; f < to_face_.size(); ++f)
        to_face_[f] = point(SurfacePoint{int(f), Vec3::Constant(1.0 / 3.0)}).face;
    stamp_.assign(size_t(to.mesh()->face_count()), -1);
}

CoverTransfer::~CoverTransfer() = default;

SurfacePoint CoverTransfer::point(const SurfacePoint& on_from) const {
    const SurfacePoint on_input = from_link_ ? from_link_->b_to_a(on_from).point : on_from;
    return to_link_ ? to_link_->a_to_b(on_input).point : on_input;
}

std::optional<Moebius> CoverTransfer::follow(int start, const std::vector<int>& path, int end) {
    Moebius copy;
    int at = start;
    const auto step_to = [&](int next) {
        if (next == at) return true;
        const auto step = nearest_copy(to_, at, next, 1 << 16, stamp_, stamp_value_++, queue_);
        if (!step) return false;
        copy = copy * *step;
        at = next;
        return true;
    };
    for (int f : path)
        if (!step_to(to_face_[size_t(f)])) return std::nullopt;
    if (!step_to(end)) return std::nullopt;
    return copy;
}

void snap_transitions(const Connectivity& c, const HyperbolicSurface& target, HyperbolicLift& lift) {
    std::vector<int> stamp(size_t(target.mesh()->face_count()), -1);
    std::deque<std::pair<int, Moebius>> queue;
    int stamp_value = 0;
    for (int h = 0; h < c.halfedge_count(); ++h) {
        const int o = c.opposite(h);
        if (o < h) continue;
        const int i = c.from(h), j = c.to(h);
        const location::WalkResult r =
            target.locate(lift.g[size_t(h)](lift.z[size_t(j)]), lift.face[size_t(i)], Moebius::identity());
        if (!r.found) continue;
        Moebius g = r.frame;
        if (r.face != lift.face[size_t(j)]) {
            // The head on an edge or a corner of its face: the walk ends in a neighbour.
            const auto step = nearest_copy(target, r.face, lift.face[size_t(j)], 64, stamp, stamp_value++, queue);
            if (!step) continue;
            g = g * *step;
        }
        lift.g[size_t(h)] = g;
        lift.g[size_t(o)] = g.inverse();
    }
}

namespace {

// After a Dehn twist (homotopy_class.h): deck elements snapped to the group, the lift relaxed
// until the images of neighbours are near again (a largest move under a thousandth of the mean
// image edge), and snapped once more, so that the next twist starts from a precise lift.
void settle(const Mesh& source, const Connectivity& c, const HyperbolicSurface& target, HyperbolicLift& lift) {
    snap_transitions(c, target, lift);
    if (const int broken = discontinuous_faces(c, lift); broken > 0)
        fail(SMAP_ERROR_NOT_CONVERGED, "hyperbolic map: a twisted lift lost continuity on " + std::to_string(broken) +
                                           " faces (its deck elements exceed double precision)");
    Relaxation relaxation(source, c, target, std::move(lift), std::vector<char>(size_t(source.vertex_count()), 0));
    HyperbolicIteration record;
    for (int iteration = 0; iteration < 500; ++iteration)
        if (!relaxation.iterate(record) || record.largest_move < 1e-3) break;
    lift = relaxation.lift();
    snap_transitions(c, target, lift);
}

// Initial map by proximity (see the header).
HyperbolicLift closest_point_lift(const Mesh& source, const Connectivity& c, const HyperbolicSurface& target,
                                  const SpatialAlignment& alignment) {
    const Mesh& input = *target.input();
    const location::TriangleTree tree(input.positions, input.faces);
    std::unique_ptr<RefinementLink> to_refined;
    if (target.refinement()) to_refined = std::make_unique<RefinementLink>(target.input(), target.refinement());
    HyperbolicLift lift;
    const int n = source.vertex_count();
    lift.z.resize(size_t(n));
    lift.face.resize(size_t(n));
    lift.bary.resize(size_t(n));
    for (int i = 0; i < n; ++i) {
        const location::ClosestPoint cp = tree.closest(alignment.apply(source.positions[size_t(i)]));
        const Face& t = input.faces[size_t(cp.face)];
        SurfacePoint on_input{
            cp.face, barycentric_in_plane(cp.point, input.positions[size_t(t[0])], input.positions[size_t(t[1])],
                                          input.positions[size_t(t[2])])};
        const SurfacePoint on_mesh = to_refined ? to_refined->a_to_b(on_input).point : on_input;
        lift.face[size_t(i)] = on_mesh.face;
        lift.bary[size_t(i)] = on_mesh.bary;
        lift.z[size_t(i)] = target.position(on_mesh);
    }
    assign_nearest_transitions(c, target, lift);
    return lift;
}

// Holds each landmark's source vertex at its target vertex (the copy nearest to its image).
std::vector<char> pin_landmarks(const std::vector<Landmark>& landmarks, const Connectivity& c,
                                const HyperbolicSurface& target, HyperbolicLift& lift) {
    std::vector<char> fixed(lift.z.size(), 0);
    const Mesh& mesh = *target.mesh();
    const Connectivity target_connectivity(mesh);
    std::vector<int> stamp(size_t(mesh.face_count()), -1);
    std::deque<std::pair<int, Moebius>> queue;
    int stamp_value = 0;
    for (const Landmark& l : landmarks) {
        const int s = l.source_vertex, t = l.target_vertex;
        const int h = target_connectivity.vertex_halfedge(t);
        const int face = h / 3;
        const Face& corners = target.domain().cut.disk.faces[size_t(face)];
        const Complex at = target.domain().position[size_t(corners[size_t(h % 3)])];
        const auto copy = nearest_copy(target, lift.face[size_t(s)], face, 1 << 20, stamp, stamp_value++, queue);
        if (!copy) fail(SMAP_ERROR_INTERNAL, "hyperbolic map: landmark target " + std::to_string(t) + " not reached");
        // Moving s inside the lift keeps its edges' deck elements; rewrapping follows.
        lift.z[size_t(s)] = (*copy)(at);
        const location::WalkResult r = target.locate(lift.z[size_t(s)], lift.face[size_t(s)], Moebius::identity());
        lift.face[size_t(s)] = r.face;
        lift.bary[size_t(s)] = as_vec3(r.barycentric);
        if (!is_identity(r.frame)) {
            const Moebius back = r.frame.inverse();
            lift.z[size_t(s)] = back(lift.z[size_t(s)]);
            c.for_each_outgoing(s, [&](int e) {
                lift.g[size_t(e)] = back * lift.g[size_t(e)];
                lift.g[size_t(c.opposite(e))] = lift.g[size_t(c.opposite(e))] * r.frame;
            });
        }
        fixed[size_t(s)] = 1;
    }
    return fixed;
}

}  // namespace

namespace {

void check_options(const HyperbolicMapOptions& options) {
    if (!(options.tolerance > 0.0) || !std::isfinite(options.tolerance))
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "hyperbolic map: tolerance must be positive, got " + message_figure(options.tolerance));
    if (options.max_iterations < 0) fail(SMAP_ERROR_INVALID_ARGUMENT, "hyperbolic map: max_iterations must be >= 0");
}

// Runs body, prefixing its error's message with the surface it concerns.
template <class Body>
auto named(const char* which, Body&& body) {
    try {
        return body();
    } catch (const Error& e) {
        if (e.status() == SMAP_ERROR_CANCELLED) throw;
        throw Error(e.status(), std::string(which) + ": " + e.what());
    }
}

HyperbolicMap relax_and_certify(std::shared_ptr<const Mesh> source, std::shared_ptr<const HyperbolicSurface> surface,
                                const Connectivity& connectivity, HyperbolicLift lift, HyperbolicMapStats stats,
                                const HyperbolicMapOptions& options, const Progress& progress,
                                std::chrono::steady_clock::time_point start) {
    const int broken = discontinuous_faces(connectivity, lift);
    if (broken > 0)
        fail(SMAP_ERROR_NOT_CONVERGED,
             "hyperbolic map: the " + stats.initial_map + " initial map is not continuous on " +
                 std::to_string(broken) + " of " + std::to_string(source->face_count()) + " source faces" +
                 (stats.initial_map == "closest point"
                      ? " (alignment distance " + message_figure(stats.alignment.relative_distance) +
                            " of the diagonal): the shapes are too far apart for an initial map by proximity"
                      : ""));
    std::vector<char> fixed = pin_landmarks(options.landmarks, connectivity, *surface, lift);
    progress.report(0.35);

    const auto relax_start = std::chrono::steady_clock::now();
    Relaxation relaxation(*source, connectivity, *surface, std::move(lift), std::move(fixed));
    stats.clamped_weights = relaxation.clamped();
    stats.history.push_back(relaxation.measure());
    for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
        HyperbolicIteration record;
        if (!relaxation.iterate(record)) {
            // No step decreases E: the gradient is at rounding level.
            stats.converged = true;
            break;
        }
        const HyperbolicIteration measured = relaxation.dilatation_figures();
        record.mean_dilatation = measured.mean_dilatation;
        record.max_dilatation = measured.max_dilatation;
        stats.history.push_back(record);
        stats.iterations = iteration + 1;
        progress.report(0.35 + 0.6 * double(iteration + 1) / double(std::max(1, options.max_iterations)));
        if (record.largest_move < options.tolerance) {
            stats.converged = true;
            break;
        }
    }
    stats.relaxation_seconds = seconds_since(relax_start);

    const Certificate certificate = certify(*source, relaxation.lift());
    stats.flipped_triangles = certificate.flipped;
    stats.degenerate_triangles = certificate.degenerate;
    stats.image_area = certificate.area;
    stats.vertices_not_wound_once = certificate.unwound;
    stats.bijective = certificate.flipped == 0 && certificate.degenerate == 0 && certificate.unwound == 0 &&
                      std::abs(certificate.area - stats.target_area) < 1e-6 * stats.target_area;
    if (!stats.bijective)
        fail(SMAP_ERROR_NOT_BIJECTIVE,
             "hyperbolic map: the relaxed map is not certified: " + std::to_string(certificate.flipped) +
                 " flipped and " + std::to_string(certificate.degenerate) + " degenerate image triangles, " +
                 std::to_string(certificate.unwound) + " vertices whose image angles do not sum to 2 pi, image area " +
                 message_figure(certificate.area) + " of the target's " + message_figure(stats.target_area) +
                 " after " + std::to_string(stats.iterations) + " iterations");

    auto link = std::make_shared<const HyperbolicLink>(source, surface, relaxation.lift());
    std::vector<SurfaceMap::Step> steps{{link, false}};
    if (surface->refinement())
        steps.push_back({std::make_shared<const RefinementLink>(surface->input(), surface->refinement()), true});
    SurfaceMap map = SurfaceMap::chain(std::move(steps));
    // Certified in the disk, the map can still fold where a straight 3D image triangle spans a
    // crease of the target (a needle's vertex just off its edge): there the source is cut into
    // its overlay cells.
    const auto fold_start = std::chrono::steady_clock::now();
    map = refine_where_folded(map, options.fold_refinement_rounds, &stats.fold_refinement);
    stats.fold_refinement_seconds = seconds_since(fold_start);
    HyperbolicMap result{std::move(map), std::move(stats), std::make_shared<const HyperbolicLift>(relaxation.lift()),
                         surface};
    progress.report(1.0);
    result.stats.seconds = seconds_since(start);
    return result;
}

HyperbolicMapStats initial_stats(const HyperbolicSurface& surface, const HyperbolicMapOptions& options) {
    HyperbolicMapStats stats;
    stats.genus = surface.genus();
    stats.tolerance = options.tolerance;
    stats.target_area = surface.area();
    stats.target_refined_vertices = surface.mesh()->vertex_count() - surface.input()->vertex_count();
    return stats;
}

}  // namespace

HyperbolicMap map_hyperbolic(std::shared_ptr<const Mesh> source, std::shared_ptr<const Mesh> target,
                             const HyperbolicMapOptions& options, const Progress& progress) {
    const auto start = std::chrono::steady_clock::now();
    if (!source || !target) fail(SMAP_ERROR_INVALID_ARGUMENT, "hyperbolic map: missing mesh");
    check_options(options);
    const int source_genus = named("source", [&] { return uniformization::closed_surface_genus(*source); });
    const int target_genus = named("target", [&] { return uniformization::closed_surface_genus(*target); });
    if (source_genus != target_genus)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "the source has genus " + std::to_string(source_genus) +
                                            " and the target genus " + std::to_string(target_genus) +
                                            "; a map needs surfaces of the same genus");
    check_landmarks(options.landmarks, source->vertex_count(), target->vertex_count());
    if (options.handle_shift < -1 || options.handle_shift >= source_genus)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "hyperbolic map: handle_shift " + std::to_string(options.handle_shift) +
                                              " is not -1 or a shift 0 .. " + std::to_string(source_genus - 1));
    std::optional<topology::IntegerMatrix> wanted;
    if (!options.pairing.empty()) wanted = pairing_action(pairing_from_signed(options.pairing, source_genus));
    const Connectivity connectivity = named("source", [&] { return Connectivity(*source); });
    const Connectivity target_connectivity = named("target", [&] { return Connectivity(*target); });
    const SpatialAlignment alignment = align_in_space(*source, *target);

    // The two homology bases, computed once when the class is measured or chosen.
    std::optional<HomologyBasis> source_basis, target_basis;
    HandlePairing by_position;
    double class_seconds = 0.0;
    auto bases = [&] {
        if (!source_basis) {
            const auto bases_start = std::chrono::steady_clock::now();
            source_basis = named("source", [&] { return homology_basis(*source, connectivity); });
            target_basis = named("target", [&] { return homology_basis(*target, target_connectivity); });
            by_position = positional_pairing(*source, *source_basis, *target, *target_basis, alignment);
            class_seconds += seconds_since(bases_start);
        }
    };
    auto measure = [&](const HyperbolicLift& lift, const HyperbolicSurface& surface) {
        bases();
        const auto measure_start = std::chrono::steady_clock::now();
        topology::IntegerMatrix action =
            homology_action(connectivity, *source_basis, lift, surface, target_connectivity, *target_basis);
        class_seconds += seconds_since(measure_start);
        return action;
    };
    // The handles the landmarks lie on, once the bases are known.
    std::optional<std::pair<std::vector<int>, std::vector<int>>> landmark_handles;
    auto record = [&](HyperbolicMapStats& stats, const topology::IntegerMatrix& action, const std::string& origin) {
        stats.homology_action.assign(size_t(action.rows()), {});
        for (long i = 0; i < action.rows(); ++i)
            for (long j = 0; j < action.cols(); ++j) stats.homology_action[size_t(i)].push_back(action(i, j));
        HandlePairing pairing;
        const bool is_pairing = action_pairing(action, pairing);
        if (is_pairing && !options.landmarks.empty()) {
            if (!landmark_handles) {
                std::vector<int> from, to;
                for (const Landmark& l : options.landmarks) {
                    from.push_back(l.source_vertex);
                    to.push_back(l.target_vertex);
                }
                landmark_handles.emplace(nearest_handles(*source, connectivity, *source_basis, from),
                                         nearest_handles(*target, target_connectivity, *target_basis, to));
            }
            check_landmark_handles(options.landmarks, landmark_handles->first, landmark_handles->second, pairing,
                                   origin);
        }
        stats.pairing = is_pairing ? pairing_text(pairing) : "";
        stats.pairing_origin = origin;
        stats.positional_pairing = pairing_text(by_position);
        stats.source_loops = source_basis->loop_paths;
        stats.target_loops = target_basis->loop_paths;
        stats.class_seconds = class_seconds;
    };
    // The class of a lift where it is only reported: a surface whose handle and tunnel loops
    // cannot be had (linking numbers off integers on a self-touching mesh) still gets its map,
    // with the reason in the report instead of the class.
    auto report_only_measure = [&](const HyperbolicLift& lift, const HyperbolicSurface& surface,
                                   HyperbolicMapStats& stats) -> std::optional<topology::IntegerMatrix> {
        try {
            return measure(lift, surface);
        } catch (const Error& e) {
            if (e.status() == SMAP_ERROR_CANCELLED || wanted) throw;
            stats.class_failure = e.what();
            return std::nullopt;
        }
    };
    // An initial lift, its class, and how many twists take it into the class asked for.
    struct Candidate {
        std::shared_ptr<const HyperbolicSurface> surface;
        HyperbolicLift lift;
        HyperbolicMapStats stats;
        topology::IntegerMatrix action;
        size_t twists = 0;
    };
    // Twists from a class to the one asked for, counted as twist_into_class counts them.
    auto twists_to = [&](const topology::IntegerMatrix& action) {
        size_t twists = 0;
        if (wanted && action != *wanted)
            for (const Transvection& t : transvection_factors(topology::unimodular_inverse(action) * *wanted))
                twists += size_t(std::abs(t.power));
        return twists;
    };
    auto candidate = [&](std::shared_ptr<const HyperbolicSurface> surface, HyperbolicLift lift,
                         HyperbolicMapStats stats) {
        Candidate c{std::move(surface), std::move(lift), std::move(stats), {}, 0};
        c.action = measure(c.lift, *c.surface);
        c.twists = twists_to(c.action);
        return c;
    };
    // The candidate twisted into `wanted`, relaxed, and its class checked on the relaxed lift (where
    // the images are near again and the walks of the measurement are precise).
    auto realize = [&](Candidate c, const std::string& origin, const Progress& part) {
        const auto twist_start = std::chrono::steady_clock::now();
        // Each pair order of the factorization is another path of intermediate classes; one whose
        // twists outrun double precision gives way to the next.
        const HyperbolicLift initial = c.lift;
        for (int first_pair = 0;; ++first_pair) {
            try {
                c.stats.twists = named("source", [&] {
                    return twist_into_class(
                        *source, connectivity, *source_basis, c.action, *wanted, c.lift,
                        [&](HyperbolicLift& twisted) { settle(*source, connectivity, *c.surface, twisted); },
                        first_pair);
                });
                break;
            } catch (const Error& e) {
                if (e.status() != SMAP_ERROR_NOT_CONVERGED || first_pair + 1 >= source_genus) throw;
                c.lift = initial;
            }
        }
        c.stats.initial_map_seconds += seconds_since(twist_start);
        record(c.stats, *wanted, origin);
        HyperbolicMap result = relax_and_certify(source, c.surface, connectivity, std::move(c.lift), std::move(c.stats),
                                                 options, part, start);
        if (result.stats.twists > 0 && measure(*result.lift, *result.surface) != *wanted)
            fail(SMAP_ERROR_INTERNAL, "hyperbolic map: the twisted map is not in the class asked for");
        return result;
    };

    int discontinuous = 0;
    std::optional<Candidate> closest;
    // The target in the greedy loops' domain, where every map is relaxed.
    const auto uniformize_start = std::chrono::steady_clock::now();
    const auto surface = named("target", [&] {
        return std::make_shared<const HyperbolicSurface>(target, options.uniformize, progress.sub(0.0, 0.3));
    });
    const double uniformization_seconds = seconds_since(uniformize_start);
    if (options.initial_map != InitialMap::Polygon) {
        HyperbolicMapStats stats = initial_stats(*surface, options);
        stats.uniformization_seconds = uniformization_seconds;
        const auto initial_start = std::chrono::steady_clock::now();
        stats.alignment = alignment;
        stats.initial_map = "closest point";
        HyperbolicLift lift = closest_point_lift(*source, connectivity, *surface, alignment);
        discontinuous = discontinuous_faces(connectivity, lift);
        stats.initial_map_seconds = seconds_since(initial_start);
        std::optional<topology::IntegerMatrix> action;
        if (discontinuous == 0 && (wanted || options.report_class)) action = report_only_measure(lift, *surface, stats);
        if (action) {
            closest = Candidate{surface, std::move(lift), std::move(stats), *action, twists_to(*action)};
            if (!wanted || closest->twists == 0) {
                record(closest->stats, closest->action, wanted ? "caller" : "closest point");
                return relax_and_certify(source, std::move(closest->surface), connectivity, std::move(closest->lift),
                                         std::move(closest->stats), options, progress, start);
            }
        } else if (discontinuous == 0 || options.initial_map == InitialMap::ClosestPoint) {
            return relax_and_certify(source, surface, connectivity, std::move(lift), std::move(stats), options,
                                     progress, start);
        }
        // Closest points asked for, in a class they are not in: twisted there, no 4g-gon.
        if (options.initial_map == InitialMap::ClosestPoint)
            return realize(std::move(*closest), "caller", progress.sub(0.3, 1.0));
    }

    // The 4g-gon: both canonical systems grown from corresponding base points; the lift is
    // written in the greedy loops' domain.
    const auto canonical_start = std::chrono::steady_clock::now();
    const int source_base = named("source", [&] { return topology::system_of_loops(*source).base_vertex; });
    const Vec3 base_position = alignment.apply(source->positions[size_t(source_base)]);
    int target_base = 0;
    for (int v = 1; v < target->vertex_count(); ++v)
        if ((target->positions[size_t(v)] - base_position).squaredNorm() <
            (target->positions[size_t(target_base)] - base_position).squaredNorm())
            target_base = v;
    uniformization::UniformizeOptions canonical = polygon_target_options(options.uniformize);
    canonical.loops.base_vertex = target_base;
    const auto polygon = named("target", [&] {
        try {
            return std::make_shared<const HyperbolicSurface>(target, canonical, progress.sub(0.3, 0.4));
        } catch (const Error& e) {
            // The canonical loops are longer than the greedy ones, and their polygon's corners
            // can come nearer the disk's rim than double precision resolves (fertility.off).
            if (e.status() != SMAP_ERROR_NUMERICAL) throw;
            throw Error(SMAP_ERROR_NUMERICAL, std::string("the canonical 4g-gon could not be laid out in double "
                                                          "precision (its corners reach the disk's rim: ") +
                                                  e.what() + "); the closest-point initial map needs no 4g-gon");
        }
    });
    const double polygon_seconds = uniformization_seconds + seconds_since(canonical_start);

    auto polygon_stats = [&](int shift) {
        HyperbolicMapStats stats = initial_stats(*surface, options);
        stats.alignment = alignment;
        stats.initial_map = "4g-gon";
        stats.closest_point_discontinuous_faces = discontinuous;
        stats.handle_shift = shift;
        stats.uniformization_seconds = polygon_seconds;
        return stats;
    };
    auto polygon_lift = [&](int shift) {
        std::vector<int> pairing(static_cast<size_t>(source_genus));
        for (int i = 0; i < source_genus; ++i) pairing[size_t(i)] = (i + shift) % source_genus;
        return named("source",
                     [&] { return polygon_initial_lift(*source, *polygon, pairing, nullptr, surface.get()); });
    };

    // A class asked for, or (automatic initial map) the positional pairing: of the initial lifts
    // (the closest points, each handle shift of the 4g-gon), the one fewest twists away from it.
    std::optional<Error> positional_failure;
    if (wanted || (options.initial_map == InitialMap::Auto && options.handle_shift < 0)) {
        std::string origin = wanted ? "caller" : "positional";
        try {
            if (!wanted) {
                bases();
                wanted = pairing_action(by_position);
            }
            std::vector<Candidate> candidates;
            if (closest) candidates.push_back(std::move(*closest));
            for (int shift = 0; shift < source_genus; ++shift) {
                if (options.handle_shift >= 0 && shift != options.handle_shift) continue;
                if (!candidates.empty() && candidates.front().twists == 0) break;
                const auto initial_start = std::chrono::steady_clock::now();
                HyperbolicLift lift = polygon_lift(shift);
                HyperbolicMapStats stats = polygon_stats(shift);
                stats.initial_map_seconds = seconds_since(initial_start);
                candidates.push_back(candidate(surface, std::move(lift), std::move(stats)));
            }
            // Fewest twists first; a chain of twists that outruns double precision (a lift whose
            // deck elements drift off the group) gives way to the next candidate.
            std::stable_sort(candidates.begin(), candidates.end(),
                             [](const Candidate& a, const Candidate& b) { return a.twists < b.twists; });
            for (size_t k = 0;; ++k) {
                try {
                    return realize(std::move(candidates[k]), origin, progress.sub(0.4, 1.0));
                } catch (const Error& e) {
                    if (e.status() != SMAP_ERROR_NOT_CONVERGED || k + 1 == candidates.size()) throw;
                }
            }
        } catch (const Error& e) {
            if (e.status() == SMAP_ERROR_CANCELLED) throw;
            if (origin == "caller") {
                HandlePairing asked;
                action_pairing(*wanted, asked);
                throw Error(e.status(), "hyperbolic map: the class of pairing " + pairing_text(asked) +
                                            " was not reached: " + e.what());
            }
            positional_failure = e;
            wanted.reset();  // the shifts below are only measured, not held to the positional class
        }
    }

    std::vector<int> shifts;
    if (options.handle_shift >= 0)
        shifts.push_back(options.handle_shift);
    else
        for (int r = 0; r < source_genus; ++r) shifts.push_back(r);
    std::optional<HyperbolicMap> best;
    std::vector<double> energies;
    std::optional<Error> last_failure;
    for (size_t k = 0; k < shifts.size(); ++k) {
        const int shift = shifts[k];
        const double from = 0.4 + 0.6 * double(k) / double(shifts.size());
        const Progress part = progress.sub(from, from + 0.6 / double(shifts.size()));
        // A shift whose lift cannot be walked, whose class contradicts the landmarks, or whose
        // map fails its certificate gives way to the others.
        try {
            const auto initial_start = std::chrono::steady_clock::now();
            HyperbolicLift lift = polygon_lift(shift);
            HyperbolicMapStats stats = polygon_stats(shift);
            if (options.report_class || !options.landmarks.empty())
                if (const auto action = report_only_measure(lift, *surface, stats))
                    record(stats, *action, positional_failure ? "least energy" : "handle shift");
            stats.initial_map_seconds = seconds_since(initial_start);
            HyperbolicMap result = relax_and_certify(source, surface, connectivity, std::move(lift), std::move(stats),
                                                     options, part, start);
            energies.push_back(result.stats.history.back().energy);
            if (!best || energies.back() < best->stats.history.back().energy) best.emplace(std::move(result));
        } catch (const Error& e) {
            if (e.status() == SMAP_ERROR_CANCELLED || shifts.size() == 1) throw;
            energies.push_back(std::numeric_limits<double>::quiet_NaN());
            last_failure = e;
        }
    }
    if (!best) throw *last_failure;
    if (shifts.size() > 1) best->stats.shift_energies = energies;
    if (positional_failure) best->stats.positional_pairing_failure = positional_failure->what();
    best->stats.seconds = seconds_since(start);
    return std::move(*best);
}

HyperbolicMap relax_hyperbolic(std::shared_ptr<const Mesh> source, std::shared_ptr<const HyperbolicSurface> target,
                               HyperbolicLift initial, std::string initial_map, const HyperbolicMapOptions& options,
                               const Progress& progress) {
    const auto start = std::chrono::steady_clock::now();
    if (!source || !target) fail(SMAP_ERROR_INVALID_ARGUMENT, "hyperbolic map: missing mesh");
    check_options(options);
    const int source_genus = named("source", [&] { return uniformization::closed_surface_genus(*source); });
    if (source_genus != target->genus())
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "the source has genus " + std::to_string(source_genus) +
                                            " and the target genus " + std::to_string(target->genus()) +
                                            "; a map needs surfaces of the same genus");
    check_landmarks(options.landmarks, source->vertex_count(), target->input()->vertex_count());
    const Connectivity connectivity = named("source", [&] { return Connectivity(*source); });
    const size_t n = size_t(source->vertex_count()), h = size_t(connectivity.halfedge_count());
    if (initial.z.size() != n || initial.face.size() != n || initial.bary.size() != n || initial.g.size() != h)
        fail(SMAP_ERROR_SIZE_MISMATCH, "hyperbolic map: the initial lift has " + std::to_string(initial.z.size()) +
                                           " vertices and " + std::to_string(initial.g.size()) +
                                           " half-edges, the source " + std::to_string(n) + " and " +
                                           std::to_string(h));
    HyperbolicMapStats stats = initial_stats(*target, options);
    stats.initial_map = std::move(initial_map);
    return relax_and_certify(std::move(source), std::move(target), connectivity, std::move(initial), std::move(stats),
                             options, progress, start);
}

}  // namespace smap::surfacemap
