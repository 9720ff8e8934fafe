#include "uniformization/ricci_flow.h"

#include "conformal/cholesky.h"
#include "core/error.h"
#include "mesh/connectivity.h"
#include "mesh/geometry.h"

#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace smap::uniformization {

namespace {

constexpr double kPi = 3.14159265358979323846;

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
    VertexScaling(const Mesh& mesh, Geometry geometry, const std::vector<char>& on_boundary)
        : mesh_(mesh), geometry_(geometry) {
        // Target angle sums: 2 pi inside, pi on the boundary (geodesic curvature 0).
        target_.resize(mesh.positions.size());
        for (size_t v = 0; v < target_.size(); ++v) target_[v] = on_boundary[v] ? kPi : 2.0 * kPi;
        original_.resize(mesh.faces.size());
        for (size_t f = 0; f < mesh.faces.size(); ++f)
            for (int k = 0; k < 3; ++k) {
                const Vec3& p = mesh.positions[size_t(mesh.faces[f][size_t(k)])];
                const Vec3& q = mesh.positions[size_t(mesh.faces[f][size_t((k + 1) % 3)])];
                original_[f][size_t(k)] = (q - p).norm();
                if (!(original_[f][size_t(k)] > 0.0))
                    fail(SMAP_ERROR_DEGENERATE_FACE, "face " + std::to_string(f) + " has an edge of zero length");
            }
    }

    std::array<double, 3> corner_u(const std::vector<double>& u, size_t f) const {
        const Face& face = mesh_.faces[f];
        return {u[size_t(face[0])], u[size_t(face[1])], u[size_t(face[2])]};
    }

    Evaluation evaluate(const std::vector<double>& u) const {
        Evaluation e;
        e.curvature = target_;
        for (size_t f = 0; f < mesh_.faces.size(); ++f) {
            std::array<double, 3> angle;
            if (!triangle_angles(geometry_, scaled_lengths(geometry_, original_[f], corner_u(u, f)), angle))
                ++e.degenerate_faces;
            for (int k = 0; k < 3; ++k) e.curvature[size_t(mesh_.faces[f][size_t(k)])] -= angle[size_t(k)];
        }
        for (double k : e.curvature) {
            e.max_abs = std::max(e.max_abs, std::abs(k));
            e.norm2 += k * k;
        }
        e.norm2 = std::sqrt(e.norm2);
        if (!std::isfinite(e.norm2)) e.max_abs = e.norm2 = std::numeric_limits<double>::infinity();
        return e;
    }

    // Hessian dK/du, lower triangle, with vertex `pinned` removed (-1: none).
    SparseMatrix hessian(const std::vector<double>& u, int pinned) const {
        const int n = int(mesh_.positions.size());
        auto index = [pinned](int v) { return pinned < 0 || v < pinned ? v : v == pinned ? -1 : v - 1; };
        std::vector<Eigen::Triplet<double>> triplets;
        triplets.reserve(mesh_.faces.size() * 9);
        for (size_t f = 0; f < mesh_.faces.size(); ++f) {
            const auto J = angle_jacobian(geometry_, original_[f], corner_u(u, f));
            for (int i = 0; i < 3; ++i)
                for (int m = 0; m < 3; ++m) {
                    const int r = index(mesh_.faces[f][size_t(i)]), c = index(mesh_.faces[f][size_t(m)]);
                    if (r < 0 || c < 0 || r < c) continue;
                    triplets.emplace_back(r, c, -J[size_t(i)][size_t(m)]);
                }
        }
        const int size = pinned < 0 ? n : n - 1;
        SparseMatrix H(size, size);
        H.setFromTriplets(triplets.begin(), triplets.end());
        return H;
    }

    std::vector<double> halfedge_lengths(const std::vector<double>& u) const {
        std::vector<double> out(3 * mesh_.faces.size());
        for (size_t f = 0; f < mesh_.faces.size(); ++f) {
            const auto l = scaled_lengths(geometry_, original_[f], corner_u(u, f));
            for (int k = 0; k < 3; ++k) out[3 * f + size_t(k)] = l[size_t(k)];
        }
        return out;
    }

private:
    const Mesh& mesh_;
    Geometry geometry_;
    std::vector<std::array<double, 3>> original_;
    std::vector<double> target_;
};

}  // namespace

SurfaceTopology surface_topology(const Mesh& mesh) {
    if (mesh.faces.empty()) fail(SMAP_ERROR_EMPTY_MESH, "uniformization metric: the mesh has no faces");
    const Connectivity connectivity(mesh);
    for (int v = 0; v < connectivity.vertex_count(); ++v)
        if (connectivity.is_isolated(v))
            fail(SMAP_ERROR_WRONG_TOPOLOGY, "uniformization metric: vertex " + std::to_string(v) + " is in no face");
    std::vector<int> component;
    if (connectivity.face_components(component) != 1)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "uniformization metric: the mesh is not connected");
    SurfaceTopology t;
    t.euler_characteristic = connectivity.vertex_count() - connectivity.edge_count() + connectivity.face_count();
    t.boundary_loops = int(connectivity.boundary_loops().size());
    t.genus = (2 - t.euler_characteristic - t.boundary_loops) / 2;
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

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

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
        const double t = geometry == Geometry::Euclidean ? std::sqrt(b * c / (s * a))
                                                         : std::sqrt(std::sinh(b) * std::sinh(c) / (std::sinh(s) * std::sinh(a)));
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
    const Geometry geometry = result.geometry;
    const VertexScaling scaling(mesh, geometry, topology.on_boundary);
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

    if (geometry == Geometry::Euclidean) {
        // Curvature is invariant under a constant shift of u; choose it to preserve the area
        // (a shift c scales lengths by e^c, areas by e^{2c}).
        const double area = metric_area(mesh, geometry, scaling.halfedge_lengths(u));
        const double shift = 0.5 * std::log(euclidean_area / area);
        for (double& value : u) value += shift;
    }
    result.u = u;
    result.halfedge_length = scaling.halfedge_lengths(u);
    result.residual = current.max_abs;
    result.degenerate_faces = current.degenerate_faces;
    result.converged = current.max_abs <= options.tolerance && current.degenerate_faces == 0;
    result.total_area = metric_area(mesh, geometry, result.halfedge_length);
    result.seconds = seconds_since(start);
    progress.report(1.0);
    return result;
}

}  // namespace smap::uniformization
