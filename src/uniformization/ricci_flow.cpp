#include "uniformization/ricci_flow.h"

#include "conformal/cholesky.h"
#include "core/error.h"
#include "core/numbers.h"
#include "core/timing.h"
#include "mesh/connectivity.h"
#include "mesh/geometry.h"
#include "mesh/topology_summary.h"
#include "uniformization/penner_flips.h"

#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace smap::uniformization {

namespace {

// Length of the edge opposite corner k (edge k runs from corner k to corner k + 1).
inline double opposite_length(const std::array<double, 3>& l, int k) { return l[size_t((k + 1) % 3)]; }

double length_derivative(Geometry geometry, double length) {
    // d l~ / d u_i for either end i of the edge.
    return geometry == Geometry::Euclidean ? 0.5 * length : std::tanh(0.5 * length);
}

struct Evaluation {
    std::vector<double> curvature;  // K_i = target - angle sum (2 pi inside, pi on the boundary)
    int degenerate_faces = 0;
    double max_abs = 0.0;
    double norm2 = 0.0;
};

class VertexScaling {
public:
    VertexScaling(const Mesh& mesh, Geometry geometry, const std::vector<char>& on_boundary, bool flips)
        : geometry_(geometry), flips_(flips) {
        // Target angle sums: 2 pi inside, pi on the boundary (geodesic curvature 0).
        target_.resize(mesh.positions.size());
        for (size_t v = 0; v < target_.size(); ++v) target_[v] = on_boundary[v] ? kPi : 2.0 * kPi;
        tri_ = penner_triangulation(mesh);
        if (flips_) mesh_triangulation_ = tri_;
    }

    std::array<double, 3> original(size_t f) const {
        return {tri_.length[3 * f], tri_.length[3 * f + 1], tri_.length[3 * f + 2]};
    }
    std::array<double, 3> corner_u(const std::vector<double>& u, size_t f) const {
        const Face& face = tri_.faces[f];
        return {u[size_t(face[0])], u[size_t(face[1])], u[size_t(face[2])]};
    }

    // Flips the triangulation until it is Delaunay for the scaled Penner lengths at u (opposite
    // angles of every interior edge summing to at most pi in the Euclidean triangles of those
    // lengths, a triangle beyond the triangle inequality counting as (pi, 0, 0)). Delaunay
    // triangles satisfy the triangle inequality, so every face has a shape (Gillespie,
    // Springborn and Crane 2021; for the hyperbolic target the same Penner cells, Springborn
    // 2020). Flips happen where the two triangulations give the same metric, so the curvature
    // stays a continuous function of u.
    void make_delaunay(const std::vector<double>& u) {
        if (!flips_) return;
        const size_t halfedges = tri_.twin.size();
        // A stack of half-edges to check, without "queued" marks: a flip renames the half-edges
        // of its two faces, so a mark would stick to the wrong edge. The edges whose test a flip
        // can change are its quad's (pushed under their new names); duplicates only cost a test.
        std::vector<int> stack;
        for (size_t h = 0; h < halfedges; ++h)
            if (tri_.twin[h] > int(h)) stack.push_back(int(h));
        // Rounding can make a cocircular quad look non-Delaunay both ways; the cap ends such a
        // cycle (the metric is the same either way).
        size_t budget = 20 * halfedges + 1000;
        scale_.resize(u.size());
        for (size_t v = 0; v < u.size(); ++v) scale_[v] = std::exp(0.5 * u[v]);
        // cot of the angle opposite h in its face, from squared scaled lengths (no trigonometry:
        // this runs on every edge at every evaluation); +inf or -inf for a face beyond the
        // triangle inequality, whose angle opposite its longest edge counts as pi, the others 0.
        auto opposite_cot = [&](int h) {
            const size_t f = size_t(h / 3), k = size_t(h % 3);
            const Face& face = tri_.faces[f];
            std::array<double, 3> q;  // squared scaled length of edge k, k + 1, k + 2 (from h on)
            for (size_t e = 0; e < 3; ++e) {
                const size_t c = (k + e) % 3;
                const double l = tri_.length[3 * f + c] * scale_[size_t(face[c])] * scale_[size_t(face[(c + 1) % 3])];
                q[e] = l * l;
            }
            const double area16 = 2.0 * (q[0] * q[1] + q[1] * q[2] + q[2] * q[0]) - (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
            const double numerator = q[1] + q[2] - q[0];
            if (!(area16 > 0.0)) return numerator < 0.0 ? -std::numeric_limits<double>::infinity()
                                                        : std::numeric_limits<double>::infinity();
            return numerator / std::sqrt(area16);  // 4 A cot = b^2 + c^2 - a^2, 16 A^2 = area16
        };
        while (!stack.empty() && budget > 0) {
            const int h = stack.back();
            stack.pop_back();
            const int th = tri_.twin[size_t(h)];
            if (th < 0) continue;
            // alpha + beta <= pi  <=>  cot alpha + cot beta >= 0.
            if (opposite_cot(h) + opposite_cot(th) >= -1e-12) continue;
            FlipRecord record;
            if (!ptolemy_flip(tri_, h, record)) continue;
            --budget;
            history_.push_back(record);
            for (int e : {3 * record.f, 3 * record.f + 1, 3 * record.g, 3 * record.g + 1}) stack.push_back(e);
        }
    }

    Evaluation evaluate(const std::vector<double>& u) {
        make_delaunay(u);
        Evaluation e;
        e.curvature = target_;
        for (size_t f = 0; f < tri_.faces.size(); ++f) {
            std::array<double, 3> angle;
            if (!triangle_angles(geometry_, scaled_lengths(geometry_, original(f), corner_u(u, f)), angle))
                ++e.degenerate_faces;
            for (int k = 0; k < 3; ++k) e.curvature[size_t(tri_.faces[f][size_t(k)])] -= angle[size_t(k)];
        }
        for (double k : e.curvature) {
            e.max_abs = std::max(e.max_abs, std::abs(k));
            e.norm2 += k * k;
        }
        e.norm2 = std::sqrt(e.norm2);
        if (!std::isfinite(e.norm2)) e.max_abs = e.norm2 = std::numeric_limits<double>::infinity();
        return e;
    }

    // Hessian dK/du on the current triangulation, lower triangle, with vertex `pinned` removed
    // (-1: none).
    SparseMatrix hessian(const std::vector<double>& u, int pinned) const {
        const int n = int(target_.size());
        auto index = [pinned](int v) { return pinned < 0 || v < pinned ? v : v == pinned ? -1 : v - 1; };
        std::vector<Eigen::Triplet<double>> triplets;
        triplets.reserve(tri_.faces.size() * 9);
        for (size_t f = 0; f < tri_.faces.size(); ++f) {
            const auto J = angle_jacobian(geometry_, original(f), corner_u(u, f));
            for (int i = 0; i < 3; ++i)
                for (int m = 0; m < 3; ++m) {
                    const int r = index(tri_.faces[f][size_t(i)]), c = index(tri_.faces[f][size_t(m)]);
                    if (r < 0 || c < 0 || r < c) continue;
                    triplets.emplace_back(r, c, -J[size_t(i)][size_t(m)]);
                }
        }
        const int size = pinned < 0 ? n : n - 1;
        SparseMatrix H(size, size);
        H.setFromTriplets(triplets.begin(), triplets.end());
        return H;
    }

    // Lengths of the metric at u on the current triangulation, per half-edge.
    std::vector<double> current_lengths(const std::vector<double>& u) const {
        std::vector<double> out(3 * tri_.faces.size());
        for (size_t f = 0; f < tri_.faces.size(); ++f) {
            const auto l = scaled_lengths(geometry_, original(f), corner_u(u, f));
            for (int k = 0; k < 3; ++k) out[3 * f + size_t(k)] = l[size_t(k)];
        }
        return out;
    }

    // Back to the mesh's triangulation, forgetting the flips (see uniformization_metric).
    void reset() {
        if (!flips_) return;
        tri_ = mesh_triangulation_;
        history_.clear();
    }

    size_t flip_count() const { return history_.size(); }
    // The flipped half-edges in order (see UniformizationMetric::flip_sequence).
    std::vector<int> flip_sequence() const {
        std::vector<int> out;
        for (const FlipRecord& r : history_) out.push_back(3 * r.f + r.c);
        return out;
    }

    // The metric at u on the mesh's own triangulation: the flips are undone in reverse order in
    // the new metric itself, each restored edge getting its geodesic length across the quad
    // (law of cosines with the quad's angle at an end of the flipped diagonal), so the mesh's
    // edges are geodesics of the same metric and its angle sums are the solver's. Where a quad
    // is not convex in the new metric the mesh's edge has no straight realization; it gets the
    // Ptolemy length (the vertex-scaling length) and is listed in `inexact` (as the undo left it:
    // a later undo may change it again, so an edge can be listed when only its final state matters).
    std::vector<double> mesh_lengths(const std::vector<double>& u, std::vector<std::array<int, 2>>& inexact) {
        inexact.clear();
        PennerTriangulation metric = tri_;
        metric.length = current_lengths(u);
        for (size_t r = history_.size(); r-- > 0;) {
            const FlipRecord& record = history_[r];
            // Now f = (l, j, k), g = (k, i, l); the restored diagonal joins i and j.
            const size_t f = size_t(record.f), g = size_t(record.g);
            std::array<double, 3> af, ag;
            triangle_angles(geometry_, {metric.length[3 * f], metric.length[3 * f + 1], metric.length[3 * f + 2]}, af);
            triangle_angles(geometry_, {metric.length[3 * g], metric.length[3 * g + 1], metric.length[3 * g + 2]}, ag);
            const double at_k = af[2] + ag[0], at_l = af[0] + ag[2];
            const double a = metric.length[3 * f + 1], b = metric.length[3 * g];  // k - j and k - i
            double diagonal;
            if (at_k < kPi && at_l < kPi) {
                const double s = std::sin(0.5 * at_k);
                if (geometry_ == Geometry::Euclidean) {
                    diagonal = 2.0 * std::sqrt(0.25 * (a - b) * (a - b) + a * b * s * s);
                } else {
                    const double half = std::sinh(0.5 * (a - b));
                    diagonal = 2.0 * std::asinh(std::sqrt(half * half + std::sinh(a) * std::sinh(b) * s * s));
                }
            } else {
                inexact.push_back({metric.faces[g][1], metric.faces[f][1]});
                const double L_lj = metric.length[3 * f], L_kl = metric.length[3 * f + 2];
                const double L_il = metric.length[3 * g + 1];
                // Ptolemy on the scaled Penner lengths (Euclidean, or 2 sinh(l / 2) hyperbolic).
                auto penner = [&](double l) { return geometry_ == Geometry::Euclidean ? l : 2.0 * std::sinh(0.5 * l); };
                const double p = (penner(b) * penner(L_lj) + penner(a) * penner(L_il)) / penner(L_kl);
                diagonal = geometry_ == Geometry::Euclidean ? p : 2.0 * std::asinh(0.5 * p);
            }
            undo_flip(metric, record, diagonal);
        }
        return metric.length;
    }

private:
    Geometry geometry_;
    bool flips_;
    PennerTriangulation tri_, mesh_triangulation_;
    std::vector<FlipRecord> history_;
    std::vector<double> scale_;  // e^{u / 2} per vertex, for the Delaunay test
    std::vector<double> target_;
};

}  // namespace

SurfaceTopology surface_topology(const Mesh& mesh) {
    if (mesh.faces.empty()) fail(SMAP_ERROR_EMPTY_MESH, "uniformization metric: the mesh has no faces");
    const Connectivity connectivity(mesh);
    for (int v = 0; v < connectivity.vertex_count(); ++v)
        if (connectivity.is_isolated(v))
            fail(SMAP_ERROR_WRONG_TOPOLOGY, "uniformization metric: vertex " + std::to_string(v) + " is in no face");
    const TopologySummary summary = summarize_topology(mesh, connectivity);
    if (summary.component_count != 1) fail(SMAP_ERROR_WRONG_TOPOLOGY, "uniformization metric: the mesh is not connected");
    SurfaceTopology t;
    t.euler_characteristic = int(summary.euler_characteristic);
    t.boundary_loops = summary.boundary_loop_count;
    t.genus = int(summary.genus);
    t.on_boundary.resize(size_t(connectivity.vertex_count()));
    for (int v = 0; v < connectivity.vertex_count(); ++v) t.on_boundary[size_t(v)] = connectivity.is_boundary_vertex(v);
    return t;
}

int closed_surface_genus(const Mesh& mesh) {
    const SurfaceTopology t = surface_topology(mesh);
    if (t.boundary_loops > 0)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "uniformization: the surface has " + std::to_string(t.boundary_loops) +
                                            " boundary loops; the layout needs a closed surface");
    if (t.genus == 0)
        fail(SMAP_ERROR_WRONG_TOPOLOGY,
             "uniformization metric: the surface has genus 0; its uniformization is the sphere map "
             "(smap_sphere_map / conformal::sphere_map)");
    return t.genus;
}

std::array<double, 3> scaled_lengths(Geometry geometry, const std::array<double, 3>& original,
                                     const std::array<double, 3>& u) {
    std::array<double, 3> l;
    for (int k = 0; k < 3; ++k) {
        const double factor = std::exp(0.5 * (u[size_t(k)] + u[size_t((k + 1) % 3)]));
        l[size_t(k)] = geometry == Geometry::Euclidean ? factor * original[size_t(k)]
                                                       : 2.0 * std::asinh(0.5 * factor * original[size_t(k)]);
    }
    return l;
}

bool triangle_angles(Geometry geometry, const std::array<double, 3>& l, std::array<double, 3>& angle) {
    const double s = 0.5 * (l[0] + l[1] + l[2]);
    std::array<double, 3> gap;  // s minus the length opposite each corner
    for (int k = 0; k < 3; ++k) gap[size_t(k)] = s - opposite_length(l, k);
    if (!(gap[0] > 0.0 && gap[1] > 0.0 && gap[2] > 0.0)) {
        const int widest = int(std::min_element(gap.begin(), gap.end()) - gap.begin());
        angle = {0.0, 0.0, 0.0};
        angle[size_t(widest)] = kPi;
        return false;
    }
    // Half-angle formulas: accurate for needles and, unlike the cosine law, free of the
    // cancellation cosh b cosh c - cosh a in small hyperbolic triangles.
    for (int k = 0; k < 3; ++k) {
        const double b = gap[size_t((k + 1) % 3)], c = gap[size_t((k + 2) % 3)], a = gap[size_t(k)];
#if defined(SMAP_MUTANT) && SMAP_MUTANT == 3  // scripts/mutants.sh only: cosh for sinh
        const double t = geometry == Geometry::Euclidean ? std::sqrt(b * c / (s * a))
                                                         : std::sqrt(std::sinh(b) * std::sinh(c) / (std::cosh(s) * std::sinh(a)));
#else
        const double t = geometry == Geometry::Euclidean ? std::sqrt(b * c / (s * a))
                                                         : std::sqrt(std::sinh(b) * std::sinh(c) / (std::sinh(s) * std::sinh(a)));
#endif
        angle[size_t(k)] = 2.0 * std::atan(t);
    }
    return true;
}

std::array<std::array<double, 3>, 3> angle_jacobian(Geometry geometry, const std::array<double, 3>& original,
                                                    const std::array<double, 3>& u) {
    std::array<std::array<double, 3>, 3> J{};
    const auto l = scaled_lengths(geometry, original, u);
    std::array<double, 3> angle;
    if (!triangle_angles(geometry, l, angle)) return J;  // the extension is flat there
    // dtheta_i / d a_i (a_i opposite corner i) from the cosine law; dtheta_i / d a_j =
    // -dtheta_i / d a_i cos theta_k for the other corners (Chow and Luo's derivative cosine law,
    // the same in both geometries).
    std::array<double, 3> own;
    for (int i = 0; i < 3; ++i) {
        const double a = opposite_length(l, i), b = opposite_length(l, (i + 1) % 3), c = opposite_length(l, (i + 2) % 3);
        const double sine = std::sin(angle[size_t(i)]);
        own[size_t(i)] = geometry == Geometry::Euclidean ? a / (b * c * sine)
                                                         : std::sinh(a) / (std::sinh(b) * std::sinh(c) * sine);
    }
    std::array<std::array<double, 3>, 3> by_opposite{};  // [i][j] = dtheta_i / d a_j
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const int k = 3 - i - j;
            by_opposite[size_t(i)][size_t(j)] = i == j ? own[size_t(i)] : -own[size_t(i)] * std::cos(angle[size_t(k)]);
        }
    for (int j = 0; j < 3; ++j) {
        // a_j is edge (j + 1) % 3, joining corners (j + 1) % 3 and (j + 2) % 3.
        const double dl = length_derivative(geometry, opposite_length(l, j));
        for (int i = 0; i < 3; ++i) {
            J[size_t(i)][size_t((j + 1) % 3)] += by_opposite[size_t(i)][size_t(j)] * dl;
            J[size_t(i)][size_t((j + 2) % 3)] += by_opposite[size_t(i)][size_t(j)] * dl;
        }
    }
    return J;
}

std::vector<double> vertex_angle_sums(const Mesh& mesh, Geometry geometry, const std::vector<double>& halfedge_length) {
    if (halfedge_length.size() != 3 * mesh.faces.size())
        fail(SMAP_ERROR_SIZE_MISMATCH, "vertex_angle_sums: need 3 lengths per face");
    std::vector<double> sums(mesh.positions.size(), 0.0);
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        std::array<double, 3> angle;
        triangle_angles(geometry, {halfedge_length[3 * f], halfedge_length[3 * f + 1], halfedge_length[3 * f + 2]}, angle);
        for (int k = 0; k < 3; ++k) sums[size_t(mesh.faces[f][size_t(k)])] += angle[size_t(k)];
    }
    return sums;
}

double metric_area(const Mesh& mesh, Geometry geometry, const std::vector<double>& halfedge_length) {
    if (halfedge_length.size() != 3 * mesh.faces.size())
        fail(SMAP_ERROR_SIZE_MISMATCH, "metric_area: need 3 lengths per face");
    double area = 0.0;
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        const std::array<double, 3> l = {halfedge_length[3 * f], halfedge_length[3 * f + 1], halfedge_length[3 * f + 2]};
        if (geometry == Geometry::Euclidean) {
            const double s = 0.5 * (l[0] + l[1] + l[2]);
            area += std::sqrt(std::max(0.0, s * (s - l[0]) * (s - l[1]) * (s - l[2])));
        } else {
            std::array<double, 3> angle;
            triangle_angles(geometry, l, angle);
            area += kPi - angle[0] - angle[1] - angle[2];
        }
    }
    return area;
}

namespace {

// One solve of the metric on the mesh's triangulation (flips false) or on the intrinsic
// Delaunay triangulation (flips true); `result` comes with the topology filled in.
UniformizationMetric solve_metric(const Mesh& mesh, const SurfaceTopology& topology, UniformizationMetric result,
                                  bool flips, const MetricOptions& options, const Progress& progress,
                                  std::chrono::steady_clock::time_point start) {
    const Geometry geometry = result.geometry;
    VertexScaling scaling(mesh, geometry, topology.on_boundary, flips);
    const int n = mesh.vertex_count();
    const double euclidean_area = total_area(mesh);

    std::vector<double> u(size_t(n), 0.0);
    if (geometry == Geometry::Hyperbolic) {
        // Small hyperbolic triangles have about e^u times their Euclidean area, so this start
        // already has the area 4 pi (g - 1) that Gauss-Bonnet demands of the solution.
        std::fill(u.begin(), u.end(), std::log(-2.0 * kPi * topology.euler_characteristic / euclidean_area));
    }

    Evaluation current = scaling.evaluate(u);
    const double initial = std::max(current.max_abs, options.tolerance * 10.0);
    conformal::SparseCholesky cholesky;
    const int pinned = geometry == Geometry::Euclidean ? 0 : -1;
    auto report = [&]() {
        const double done = std::log(initial / std::max(current.max_abs, options.tolerance)) / std::log(initial / options.tolerance);
        progress.report(std::clamp(done, 0.0, 1.0));
    };

    int polish_left = options.solver == MetricSolver::Newton ? options.polish_steps : 0;
    while (result.iterations < options.max_iterations) {
        result.residual_history.push_back(current.max_abs);
        if (current.max_abs <= options.tolerance && polish_left-- <= 0) break;
        if (options.max_seconds > 0.0 && seconds_since(start) > options.max_seconds) break;
        report();
        if (options.solver == MetricSolver::GradientFlow) {
            for (int v = 0; v < n; ++v) u[size_t(v)] -= options.gradient_step * current.curvature[size_t(v)];
            current = scaling.evaluate(u);
            ++result.iterations;
            continue;
        }
        scaling.make_delaunay(u);  // a rejected trial of the line search may have flipped it
        const SparseMatrix H = scaling.hessian(u, pinned);
        if (!cholesky.compute(H)) break;  // cannot happen for a valid metric; keep the best so far
        Eigen::VectorXd rhs(H.rows());
        for (int v = 0, r = 0; v < n; ++v)
            if (v != pinned) rhs[r++] = -current.curvature[size_t(v)];
        const Eigen::VectorXd step = cholesky.solve(rhs);
        std::vector<double> direction(static_cast<size_t>(n), 0.0);
        for (int v = 0, r = 0; v < n; ++v)
            if (v != pinned) direction[size_t(v)] = step[r++];

        double t = 1.0;
        bool accepted = false;
        std::vector<double> trial(static_cast<size_t>(n));
        while (t > 1e-12) {
            for (int v = 0; v < n; ++v) trial[size_t(v)] = u[size_t(v)] + t * direction[size_t(v)];
            Evaluation next = scaling.evaluate(trial);
            if (next.norm2 <= (1.0 - 1e-4 * t) * current.norm2) {
                u.swap(trial);
                current = std::move(next);
                accepted = true;
                break;
            }
            t *= 0.5;
        }
        ++result.iterations;
        if (!accepted) {
            // At the limit of double precision no step reduces |K| further. A failed polish
            // step is not counted, so that the iteration count is that of the kept metric.
            if (current.max_abs <= options.tolerance) --result.iterations;
            break;
        }
    }
    if (result.residual_history.empty() || result.residual_history.back() != current.max_abs)
        result.residual_history.push_back(current.max_abs);

    // The Delaunay triangulation at the final u, reached again from the mesh's triangulation
    // in one pass: the same triangulation and metric as the solver's (Delaunay triangulations
    // of a decorated surface are unique up to ties, and Ptolemy flips do not depend on the
    // path), but the shortest flip sequence to undo, without the back-and-forth of the search.
    scaling.reset();
    scaling.make_delaunay(u);
    if (geometry == Geometry::Euclidean) {
        // Curvature is invariant under a constant shift of u; choose it to preserve the area
        // (a shift c scales lengths by e^c, areas by e^{2c}; the Delaunay triangulation stays).
        const double area = metric_area(mesh, geometry, scaling.current_lengths(u));
        const double shift = 0.5 * std::log(euclidean_area / area);
        for (double& value : u) value += shift;
    }
    result.u = u;
    result.solver_residual = current.max_abs;
    result.flips = int(scaling.flip_count());
    result.flip_sequence = scaling.flip_sequence();
    result.halfedge_length = scaling.mesh_lengths(u, result.inexact_edges);
    // What the caller gets is the metric on the mesh's own triangulation: measure it there.
    const std::vector<double> sums = vertex_angle_sums(mesh, geometry, result.halfedge_length);
    result.residual = 0.0;
    for (size_t v = 0; v < sums.size(); ++v)
        result.residual = std::max(result.residual, std::abs((topology.on_boundary[v] ? kPi : 2.0 * kPi) - sums[v]));
    if (!std::isfinite(result.residual)) result.residual = std::numeric_limits<double>::infinity();
    result.degenerate_faces = 0;
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        std::array<double, 3> angle;
        if (!triangle_angles(geometry, {result.halfedge_length[3 * f], result.halfedge_length[3 * f + 1],
                                        result.halfedge_length[3 * f + 2]}, angle))
            ++result.degenerate_faces;
    }
    // Undoing the flips recomputes each restored edge from its quad's angles, a few rounding
    // errors of an angle sum (2 pi) per vertex: not a failure to converge.
    const double replay_slack = result.flips > 0 ? 64.0 * std::numeric_limits<double>::epsilon() * 2.0 * kPi : 0.0;
    result.converged = current.max_abs <= options.tolerance && result.residual <= options.tolerance + replay_slack &&
                       result.degenerate_faces == 0;
    result.total_area = metric_area(mesh, geometry, result.halfedge_length);
    result.seconds = seconds_since(start);
    progress.report(1.0);
    return result;
}

}  // namespace

UniformizationMetric uniformization_metric(const Mesh& mesh, const MetricOptions& options, const Progress& progress) {
    if (!(options.tolerance > 0.0)) fail(SMAP_ERROR_INVALID_ARGUMENT, "uniformization metric: tolerance must be positive");
    if (options.max_iterations < 0) fail(SMAP_ERROR_INVALID_ARGUMENT, "uniformization metric: max_iterations is negative");
    if (options.solver == MetricSolver::GradientFlow && !(options.gradient_step > 0.0))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "uniformization metric: gradient_step must be positive");
    const auto start = std::chrono::steady_clock::now();
    UniformizationMetric result;
    const SurfaceTopology topology = surface_topology(mesh);
    result.genus = topology.genus;
    result.boundary_loops = topology.boundary_loops;
    result.euler_characteristic = topology.euler_characteristic;
    if (topology.euler_characteristic > 0) {
        if (topology.boundary_loops == 0)
            fail(SMAP_ERROR_WRONG_TOPOLOGY,
                 "uniformization metric: the surface has genus 0; its uniformization is the sphere map "
                 "(smap_sphere_map / conformal::sphere_map)");
        fail(SMAP_ERROR_WRONG_TOPOLOGY,
             "uniformization metric: the surface is a topological disk, which has no flat or hyperbolic metric with "
             "geodesic boundary; use the disk map (smap_disk_map / conformal::disk_map)");
    }
    result.geometry = topology.euler_characteristic == 0 ? Geometry::Euclidean : Geometry::Hyperbolic;
    if (options.flips == FlipPolicy::Always)
        return solve_metric(mesh, topology, result, true, options, progress, start);
    UniformizationMetric classical = solve_metric(mesh, topology, result, false, options,
                                                  options.flips == FlipPolicy::Auto ? progress.sub(0.0, 0.5) : progress, start);
    // Auto: the classical vertex scaling of the mesh's triangulation has no solution on some
    // meshes (faces pushed beyond the triangle inequality, or Newton stalls short of the
    // tolerance); solve again with flips then. A stop at the iteration or time limit while
    // still descending with proper triangles is not such a failure.
    const bool timed_out = options.max_seconds > 0.0 && classical.seconds > options.max_seconds;
    const bool ran_out = classical.iterations >= options.max_iterations && classical.degenerate_faces == 0;
    if (options.flips == FlipPolicy::Never || classical.converged || timed_out || ran_out) return classical;
    UniformizationMetric flipped = solve_metric(mesh, topology, result, true, options, progress.sub(0.5, 1.0), start);
    flipped.classical_iterations = classical.iterations;
    // A metric solved on the Delaunay triangulation is kept even when the mesh's own triangles
    // cannot carry it: the common subdivision draws it exactly (metric_subdivision.h).
    const bool solved = flipped.solver_residual <= options.tolerance;
    return flipped.converged || solved || flipped.residual < classical.residual ? flipped : classical;
}

}  // namespace smap::uniformization
