#include "conformal/disk_map.h"

#include "conformal/harmonic_map.h"
#include "conformal/solvers.h"
#include "conformal/sphere_map.h"
#include "conformal/topology_check.h"

#include <Eigen/Dense>

#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace smap::conformal {

const char* disk_method_name(DiskMethod method) { return method == DiskMethod::DoubleCover ? "double-cover" : "fast"; }

DiskMethod disk_method_named(const std::string& name, const std::string& what) {
    for (DiskMethod m : {DiskMethod::Fast, DiskMethod::DoubleCover})
        if (name == disk_method_name(m)) return m;
    if (name.empty()) return DiskMethod::Fast;
    fail(SMAP_ERROR_INVALID_ARGUMENT, "unknown " + what + " '" + name + "' (fast, double-cover)");
}

int deepest_interior_vertex(const Mesh& mesh, const Connectivity& c) {
    const int n = mesh.vertex_count();
    std::vector<double> dist(size_t(n), std::numeric_limits<double>::infinity());
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (int v = 0; v < n; ++v)
        if (c.is_boundary_vertex(v)) {
            dist[size_t(v)] = 0.0;
            queue.push({0.0, v});
        }
    while (!queue.empty()) {
        const double d = queue.top().first;  // no structured binding: clang 14 cannot capture one in a lambda
        const int v = queue.top().second;
        queue.pop();
        if (d > dist[size_t(v)]) continue;
        c.for_each_neighbor(v, [&](int w) {
            const double nd = d + (mesh.positions[size_t(w)] - mesh.positions[size_t(v)]).norm();
            if (nd < dist[size_t(w)]) {
                dist[size_t(w)] = nd;
                queue.push({nd, w});
            }
        });
    }
    int best = -1;
    for (int v = 0; v < n; ++v)
        if (!c.is_boundary_vertex(v) && !c.is_isolated(v) && (best < 0 || dist[size_t(v)] > dist[size_t(best)])) best = v;
    if (best < 0) fail(SMAP_ERROR_BAD_GEOMETRY, "the disk has no interior vertex");
    return best;
}

namespace {

constexpr double kCrowdingFloor = 1e-4;

}  // namespace

std::vector<Vec2> riemann_map_onto_disk(const Mesh& mesh, const SparseMatrix& L, const std::vector<char>& fixed,
                                        const std::vector<int>& loop, int pole, int& crowded, const Progress& progress,
                                        double* solve_residual) {
    const int n = mesh.vertex_count();
    const DirichletSystem system(L, fixed, "fast disk map");
    progress.report(0.5);
    Eigen::VectorXd delta = Eigen::VectorXd::Zero(n);
    delta[pole] = 1.0;
    double residuals[3] = {0.0, 0.0, 0.0};
    const Eigen::VectorXd g = system.solve(Eigen::VectorXd::Zero(n), delta, &residuals[0]);
    // Flux of the Green's function out through each boundary vertex's dual cell: the harmonic
    // measure of that cell seen from the pole (the fluxes sum to 1).
    const Eigen::VectorXd flux = -(L * g);
    double total = 0.0;
    for (int v : loop) total += flux[v];
    if (!(total > 0.0)) fail(SMAP_ERROR_NUMERICAL, "fast disk map: the Green's function has no boundary flux");
    // Each dual cell spans half of the two boundary edges at its vertex, so the arc between
    // boundary vertices i - 1 and i is the mean of their two cells' harmonic measures
    // (trapezoid rule). Shapes with long appendages crowd: the measure of an appendage seen
    // from the pole falls exponentially with its length, below what double precision can place
    // on the circle (alligator.obj, camel_b.obj). No arc is allowed below kCrowdingFloor times
    // its share of the boundary's length, which keeps the boundary strictly increasing, so the
    // harmonic extension with the non-negative Delaunay weights embeds the disk (Tutte,
    // Floater); the map is then conformal wherever the floor is not reached.
    const size_t m = loop.size();
    double perimeter = 0.0;
    std::vector<double> arc(m), edge(m);
    for (size_t i = 0; i < m; ++i) {
        const size_t before = (i + m - 1) % m;
        edge[i] = (mesh.positions[size_t(loop[i])] - mesh.positions[size_t(loop[before])]).norm();
        perimeter += edge[i];
        arc[i] = 0.5 * (flux[loop[before]] + flux[loop[i]]) / total;
    }
    double arc_sum = 0.0;
    for (size_t i = 0; i < m; ++i) {
        const double floor = kCrowdingFloor * edge[i] / perimeter;
        if (!(arc[i] >= floor)) {
            arc[i] = floor;
            ++crowded;
        }
        arc_sum += arc[i];
    }
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n), y = Eigen::VectorXd::Zero(n);
    double measure = 0.0;
    for (size_t i = 0; i < m; ++i) {
        if (i > 0) measure += arc[i] / arc_sum;
        const double t = 2.0 * kPi * measure;
        x[loop[i]] = std::cos(t);
        y[loop[i]] = std::sin(t);
    }
    progress.report(0.7);
    // The real and imaginary parts of the Riemann map are harmonic: extend the boundary values.
    const Eigen::VectorXd u = system.solve(x, {}, &residuals[1]), v = system.solve(y, {}, &residuals[2]);
    if (solve_residual) *solve_residual = std::max({residuals[0], residuals[1], residuals[2]});
    std::vector<Vec2> uv(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) uv[size_t(i)] = Vec2(u[i], v[i]);
    progress.report(1.0);
    return uv;
}

namespace {

// The dissertation's route through the double cover (see the header).
std::vector<Vec2> double_cover_disk(const Mesh& mesh, const Connectivity& c, const DiskMapOptions& o, DiskMapResult& r,
                                    const Progress& progress) {
    const int n = mesh.vertex_count();
    const HarmonicMapResult start = harmonic_map(mesh, c, {}, progress.sub(0.0, 0.05));
    Mesh cover;
    cover.positions = mesh.positions;
    std::vector<int> mirror(static_cast<size_t>(n));
    for (int v = 0; v < n; ++v) {
        if (c.is_boundary_vertex(v)) {
            mirror[size_t(v)] = v;
        } else {
            mirror[size_t(v)] = int(cover.positions.size());
            cover.positions.push_back(mesh.positions[size_t(v)]);
        }
    }
    cover.faces = mesh.faces;
    for (const Face& f : mesh.faces) cover.faces.push_back({mirror[size_t(f[0])], mirror[size_t(f[2])], mirror[size_t(f[1])]});
    // Start: the harmonic disk map on the upper hemisphere for the first copy (orientation
    // preserving seen from outside) and its mirror image below for the second.
    std::vector<Vec3> lift(cover.positions.size());
    for (int v = 0; v < n; ++v) {
        const Vec2 z = start.uv[size_t(v)];
        const double s = z.squaredNorm();
        const Vec3 up(2.0 * z.x() / (1.0 + s), 2.0 * z.y() / (1.0 + s), (1.0 - s) / (1.0 + s));
        lift[size_t(v)] = up;
        lift[size_t(mirror[size_t(v)])] = Vec3(up.x(), up.y(), -up.z());
        if (mirror[size_t(v)] == v) lift[size_t(v)].z() = 0.0;
    }
    SphereMapOptions so;
    so.tolerance = o.tolerance;
    so.max_iterations = o.max_iterations;
    const Connectivity cover_connectivity(cover);
    const LaplaceOperators cover_operators(cover, cover_connectivity);
    const SphereMapResult flow = spherical_heat_flow(cover, cover_operators, lift, so, progress.sub(0.05, 0.95));
    r.iterations = flow.iterations;
    r.residual = flow.residual;
    r.converged = flow.converged;
    // The boundary lies on a great circle by symmetry; rotate its plane to the equator with the
    // first copy above, then project from the south pole.
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    Vec3 first_copy = Vec3::Zero();
    for (int v = 0; v < n; ++v) {
        const Vec3& p = flow.positions[size_t(v)];
        if (c.is_boundary_vertex(v))
            scatter += p * p.transpose();
        else
            first_copy += p;
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
    Vec3 axis = eig.eigenvectors().col(0);
    if (axis.dot(first_copy) < 0.0) axis = -axis;
    const Eigen::Matrix3d rotation = Eigen::Quaterniond::FromTwoVectors(axis, Vec3::UnitZ()).toRotationMatrix();
    std::vector<Vec2> uv(static_cast<size_t>(n));
    for (int v = 0; v < n; ++v) {
        const Vec3 p = rotation * flow.positions[size_t(v)];
        Vec2 w(p.x() / (1.0 + p.z()), p.y() / (1.0 + p.z()));
        if (c.is_boundary_vertex(v)) w.normalize();
        uv[size_t(v)] = w;
    }
    if (count_flips(mesh, uv) * 2 > mesh.face_count())
        for (Vec2& w : uv) w.y() = -w.y();
    progress.report(1.0);
    return uv;
}

}  // namespace

DiskMapResult disk_map(const Mesh& mesh, const Connectivity& c, const DiskMapOptions& o, const Progress& progress) {
    require_topology(mesh, c, 0, 1, "disk map needs a topological disk (genus 0, one boundary loop)");
    if (!(o.tolerance > 0.0)) fail(SMAP_ERROR_INVALID_ARGUMENT, "disk map tolerance must be positive");
    if (o.max_iterations < 0) fail(SMAP_ERROR_INVALID_ARGUMENT, "disk map max_iterations must be >= 0");
    DiskMapResult r;
    const int deepest = deepest_interior_vertex(mesh, c);
    r.marker = o.marker >= 0 ? o.marker : deepest;
    DiskNormalization norm;
    norm.marker = r.marker;
    norm.direction_vertex = o.direction_vertex;
    norm.tangent = o.tangent;
    if (r.marker >= mesh.vertex_count() || c.is_boundary_vertex(r.marker))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "disk marker " + std::to_string(r.marker) + " is not an interior vertex");
    if (o.method == DiskMethod::Fast) {
        std::vector<char> boundary(size_t(mesh.vertex_count()), 0);
        for (int v = 0; v < mesh.vertex_count(); ++v) boundary[size_t(v)] = c.is_boundary_vertex(v) ? 1 : 0;
        const std::vector<int> loop = c.boundary_vertex_loops().at(0);
        int attempt = 0;
        r = solve_certified(
            mesh, c, 1,
            [&](const LaplaceOperators& operators, int) {
                DiskMapResult s = r;
                s.method = disk_method_name(DiskMethod::Fast);
                const Progress part = attempt++ == 0 ? progress.sub(0.0, 0.6) : progress.sub(0.6, 0.95);
                s.uv = riemann_map_onto_disk(mesh, operators.laplacian, boundary, loop, s.marker, s.crowded_boundary_vertices,
                                             part, &s.residual);
                // A direct route: converged is the check of its three sparse solves.
                s.converged = s.residual <= kDirectSolveTolerance;
                normalize_disk(s.uv, mesh, c, norm);
                return s;
            },
            &DiskMapResult::uv, "disk map");
    } else {
        // Solved on the double cover's own triangulations, so certified on the mesh's faces only.
        r.method = disk_method_name(DiskMethod::DoubleCover);
        r.uv = double_cover_disk(mesh, c, o, r, progress.sub(0.0, 0.9));
        normalize_disk(r.uv, mesh, c, norm);
        r.certificate = require_bijective(mesh, c, r.uv, "disk map (double cover)");
    }
    progress.report(1.0);
    return r;
}

}  // namespace smap::conformal
