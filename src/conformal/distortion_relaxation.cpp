#include "conformal/distortion_relaxation.h"

#include "conformal/harmonic_map.h"
#include "conformal/solvers.h"
#include "core/error.h"
#include "mesh/geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

namespace smap::conformal {

namespace {

// The source's share of each face in both terms: area |J|^2 / det J = k N / D with N = tr(E^T E q)
// and D twice the area of its image with edges E = (a, b) from corner 0, q the inverse
// Gram matrix of the face's own edges in space and k = 2 area^2.
struct SourceFace {
    double k = 0.0;
    Eigen::Matrix2d q = Eigen::Matrix2d::Zero();
    bool cell = true, chord = true;  // whether the term is counted
};

// The target where the source's vertices and layout centroids are.
struct Placement {
    std::vector<LayoutPoint> at_vertex;
    std::vector<Eigen::Matrix2d> metric;  // per face, J^T J at its layout centroid
    std::vector<double> root_det;         // sqrt(det metric)
    std::vector<Vec3> normal;             // per face, the target's normal at its corners' images
};

double layout_cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

DistortionRelaxation relax_distortion(const Mesh& mesh, const std::vector<Vec2>& start, const std::vector<char>& fixed,
                                      const LayoutEmbedding& embed, int max_iterations, double tolerance) {
    const int n = mesh.vertex_count();
    if (int(start.size()) != n || int(fixed.size()) != n)
        fail(SMAP_ERROR_SIZE_MISMATCH, "relax_distortion: " + std::to_string(start.size()) + " positions and " +
                                           std::to_string(fixed.size()) + " fixed flags for " + std::to_string(n) +
                                           " vertices");
    std::vector<SourceFace> faces(mesh.faces.size());
    double area = 0.0;
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        const Face& t = mesh.faces[f];
        const Vec3 a = mesh.positions[size_t(t[1])] - mesh.positions[size_t(t[0])];
        const Vec3 b = mesh.positions[size_t(t[2])] - mesh.positions[size_t(t[0])];
        const double face_area = 0.5 * a.cross(b).norm();
        if (!(face_area > 0.0)) continue;  // a degenerate source face has no Jacobian to measure
        Eigen::Matrix2d gram;
        gram << a.dot(a), a.dot(b), a.dot(b), b.dot(b);
        faces[f].q = gram.inverse();
        faces[f].k = 2.0 * face_area * face_area;
        area += face_area;
    }
    // Each term is divided by the area and halved, so that E is 2 for a conformal map.
    const double scale = area > 0.0 ? 0.5 / area : 0.5;

    const auto place = [&](const std::vector<Vec2>& uv, Placement& p) {
        p.at_vertex.resize(size_t(n));
        for (int v = 0; v < n; ++v) p.at_vertex[size_t(v)] = embed(uv[size_t(v)], v);
        p.metric.resize(mesh.faces.size());
        p.root_det.resize(mesh.faces.size());
        p.normal.resize(mesh.faces.size());
        for (size_t f = 0; f < mesh.faces.size(); ++f) {
            const Face& t = mesh.faces[f];
            const LayoutPoint c = embed((uv[size_t(t[0])] + uv[size_t(t[1])] + uv[size_t(t[2])]) / 3.0, n + int(f));
            p.metric[f] = c.jacobian.transpose() * c.jacobian;
            p.root_det[f] = std::sqrt(std::max(0.0, p.metric[f].determinant()));
            const Vec3 sum =
                p.at_vertex[size_t(t[0])].normal + p.at_vertex[size_t(t[1])].normal + p.at_vertex[size_t(t[2])].normal;
            p.normal[f] = sum.norm() > 0.0 ? Vec3(sum.normalized()) : c.normal;
        }
    };
    const auto quadratic = [](const Eigen::Matrix2d& q, double aa, double ab, double bb) {
        return q(0, 0) * aa + 2.0 * q(0, 1) * ab + q(1, 1) * bb;
    };
    const auto energy = [&](const std::vector<Vec2>& uv, const Placement& p) {
        double e = 0.0;
        for (size_t f = 0; f < mesh.faces.size(); ++f) {
            if (faces[f].k == 0.0) continue;
            const Face& t = mesh.faces[f];
            const Eigen::Matrix2d& q = faces[f].q;
            const Eigen::Matrix2d& g = p.metric[f];
            const Vec2 a = uv[size_t(t[1])] - uv[size_t(t[0])], b = uv[size_t(t[2])] - uv[size_t(t[0])];
            const double cell = layout_cross(a, b) * p.root_det[f];
            const Vec3 x0 = p.at_vertex[size_t(t[0])].position;
            const Vec3 xa = p.at_vertex[size_t(t[1])].position - x0, xb = p.at_vertex[size_t(t[2])].position - x0;
            const Vec3 c = xa.cross(xb);
            if (faces[f].cell) {
                if (!(cell > 0.0)) return std::numeric_limits<double>::infinity();  // folded
                e += faces[f].k * quadratic(q, a.dot(g * a), a.dot(g * b), b.dot(g * b)) / cell;
            }
            if (faces[f].chord) {
                if (!(c.dot(p.normal[f]) > 0.0)) return std::numeric_limits<double>::infinity();
                e += faces[f].k * quadratic(q, xa.dot(xa), xa.dot(xb), xb.dot(xb)) / c.norm();
            }
        }
        return e * scale;
    };
    // dE/du, each face's metric and normal held where they are.
    const auto gradient = [&](const std::vector<Vec2>& uv, const Placement& p) {
        std::vector<Vec2> grad(size_t(n), Vec2::Zero());
        std::vector<Vec3> in_space(size_t(n), Vec3::Zero());
        for (size_t f = 0; f < mesh.faces.size(); ++f) {
            if (faces[f].k == 0.0) continue;
            const Face& t = mesh.faces[f];
            const Eigen::Matrix2d& q = faces[f].q;
            const Eigen::Matrix2d& g = p.metric[f];
            const double k = faces[f].k * scale;
            const Vec2 a = uv[size_t(t[1])] - uv[size_t(t[0])], b = uv[size_t(t[2])] - uv[size_t(t[0])];
            const double D = layout_cross(a, b);
            if (faces[f].cell && D > 0.0 && p.root_det[f] > 0.0) {
                const double N = quadratic(q, a.dot(g * a), a.dot(g * b), b.dot(g * b));
                const double kc = k / p.root_det[f];
                const Vec2 da = kc * (2.0 * g * (q(0, 0) * a + q(0, 1) * b) / D - N * Vec2(b.y(), -b.x()) / (D * D));
                const Vec2 db = kc * (2.0 * g * (q(0, 1) * a + q(1, 1) * b) / D - N * Vec2(-a.y(), a.x()) / (D * D));
                grad[size_t(t[1])] += da;
                grad[size_t(t[2])] += db;
                grad[size_t(t[0])] -= da + db;
            }
            const Vec3 x0 = p.at_vertex[size_t(t[0])].position;
            const Vec3 xa = p.at_vertex[size_t(t[1])].position - x0, xb = p.at_vertex[size_t(t[2])].position - x0;
            const Vec3 c = xa.cross(xb);
            const double C = c.norm();
            if (faces[f].chord && c.dot(p.normal[f]) > 0.0) {
                const Vec3 normal = c / C;
                const double N = quadratic(q, xa.dot(xa), xa.dot(xb), xb.dot(xb));
                const Vec3 da = k * (2.0 * (q(0, 0) * xa + q(0, 1) * xb) / C - N * xb.cross(normal) / (C * C));
                const Vec3 db = k * (2.0 * (q(0, 1) * xa + q(1, 1) * xb) / C - N * normal.cross(xa) / (C * C));
                in_space[size_t(t[1])] += da;
                in_space[size_t(t[2])] += db;
                in_space[size_t(t[0])] -= da + db;
            }
        }
        for (int v = 0; v < n; ++v)
            grad[size_t(v)] =
                fixed[size_t(v)]
                    ? Vec2::Zero()
                    : Vec2(grad[size_t(v)] + p.at_vertex[size_t(v)].jacobian.transpose() * in_space[size_t(v)]);
        return grad;
    };

    DistortionRelaxation result;
    result.uv = start;
    Placement placement;
    place(result.uv, placement);
    // A face folded at the start (in the layout, or its corner triangle against the target) has
    // no barrier to keep: its term is left out, and the fold is the caller's to mend.
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        if (faces[f].k == 0.0) continue;
        const Face& t = mesh.faces[f];
        const Vec2 a = start[size_t(t[1])] - start[size_t(t[0])], b = start[size_t(t[2])] - start[size_t(t[0])];
        faces[f].cell = layout_cross(a, b) * placement.root_det[f] > 0.0;
        const Vec3 x0 = placement.at_vertex[size_t(t[0])].position;
        faces[f].chord = (placement.at_vertex[size_t(t[1])].position - x0)
                             .cross(placement.at_vertex[size_t(t[2])].position - x0)
                             .dot(placement.normal[f]) > 0.0;
    }
    result.energies.push_back(energy(result.uv, placement));
    result.stopped_by = "iterations";
    const int m = int(std::count(fixed.begin(), fixed.end(), 0));
    if (m == 0 || max_iterations <= 0 || !std::isfinite(result.energies[0])) {
        result.converged = m == 0;
        result.stopped_by = m == 0 ? "tolerance" : result.energies[0] < HUGE_VAL ? "iterations" : "no descent";
        return result;
    }

    // The preconditioner: the cotangent Laplacian's free block, factored once. A degenerate
    // hexagon whose block is not positive definite falls back to the plain gradient.
    std::optional<DirichletSystem> sobolev;
    try {
        sobolev.emplace(cotan_laplacian(mesh), fixed, "relax_distortion");
    } catch (const Error&) {
        sobolev.reset();
    }
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);

    const int flips_at_start = count_flips(mesh, start);
    double layout_area = 0.0;
    for (const Face& t : mesh.faces) {
        const Vec2 a = start[size_t(t[1])] - start[size_t(t[0])], b = start[size_t(t[2])] - start[size_t(t[0])];
        layout_area += 0.5 * std::abs(a.x() * b.y() - a.y() * b.x());
    }
    // The step the energy's curvature suggests near a conformal map: the layout's area per unit
    // of the source's (the Laplacian's scale against the energy's).
    double step = sobolev ? layout_area * scale : 0.1;
    std::vector<Vec2> candidate(result.uv.size());
    Placement trial, best_placement;  // reused: the line search's tries and the best of them
    for (int iteration = 0; iteration < max_iterations; ++iteration) {
        const std::vector<Vec2> grad = gradient(result.uv, placement);
        // Per vertex the step's direction: L d = -grad at the free vertices, d = 0 at the fixed.
        std::vector<Vec2> direction(size_t(n), Vec2::Zero());
        for (int c = 0; c < 2; ++c) {
            Eigen::VectorXd descent(n);
            for (int v = 0; v < n; ++v) descent[v] = -grad[size_t(v)][c];
            const Eigen::VectorXd d = sobolev ? sobolev->solve(zero, descent) : descent;
            for (int v = 0; v < n; ++v)
                if (!fixed[size_t(v)]) direction[size_t(v)][c] = d[v];
        }
        double slope = 0.0;  // dE/dt along the direction
        for (int v = 0; v < n; ++v) slope += grad[size_t(v)].dot(direction[size_t(v)]);
        if (!(slope < 0.0)) {
            result.converged = true;
            result.stopped_by = "tolerance";
            break;
        }
        const double e0 = result.energies.back();
        // The target moves with the faces: E at a step is evaluated with it where the step puts them.
        const auto try_step = [&](double t) {
            for (int v = 0; v < n; ++v) candidate[size_t(v)] = result.uv[size_t(v)] + t * direction[size_t(v)];
            if (count_flips(mesh, candidate) > flips_at_start) return std::numeric_limits<double>::infinity();
            place(candidate, trial);
            return energy(candidate, trial);
        };
        // Backtracking with a quadratic fit of E along the direction.
        double t = step, best_t = 0.0, best_e = e0;
        std::vector<Vec2> best_uv;
        for (int attempt = 0; attempt < 24 && best_t == 0.0; ++attempt) {
            const double e = try_step(t);
            if (!std::isfinite(e)) {
                t *= 0.25;
                continue;
            }
            if (e < best_e) {
                best_t = t;
                best_e = e;
                best_uv = candidate;
                std::swap(best_placement, trial);
            }
            const double curvature = (e - e0 - t * slope) / (t * t);
            const double fitted = curvature > 0.0 ? -slope / (2.0 * curvature) : 2.0 * t;
            if (best_t > 0.0 && std::abs(fitted - t) > 0.05 * t) {
                const double e_fitted = try_step(fitted);
                if (e_fitted < best_e) {
                    best_t = fitted;
                    best_e = e_fitted;
                    best_uv = candidate;
                    std::swap(best_placement, trial);
                }
            }
            if (best_t == 0.0) t = std::clamp(fitted, 0.1 * t, 0.5 * t);
        }
        if (best_t == 0.0) {
            result.stopped_by = "no descent";
            result.converged = true;  // no step along the descent direction lowers E
            break;
        }
        step = 2.0 * best_t;
        result.uv = std::move(best_uv);
        std::swap(placement, best_placement);
        result.energies.push_back(best_e);
        ++result.iterations;
        if (e0 - best_e <= tolerance * e0) {
            result.converged = true;
            result.stopped_by = "tolerance";
            break;
        }
    }
    return result;
}

}  // namespace smap::conformal
