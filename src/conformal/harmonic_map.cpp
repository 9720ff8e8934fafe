#include "conformal/harmonic_map.h"

#include "conformal/solvers.h"
#include "conformal/topology_check.h"

#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>

namespace smap::conformal {

namespace {

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

std::vector<double> cumulative_lengths(const Mesh& mesh, const std::vector<int>& loop) {
    std::vector<double> s(loop.size() + 1, 0.0);
    for (size_t i = 0; i < loop.size(); ++i)
        s[i + 1] = s[i] + (mesh.positions[size_t(loop[(i + 1) % loop.size()])] - mesh.positions[size_t(loop[i])]).norm();
    return s;
}

void polygon_boundary(const Mesh& mesh, const std::vector<int>& loop, const HarmonicMapOptions& o, std::vector<Vec2>& uv) {
    const size_t k = o.corners.size();
    if (k < 3) fail(SMAP_ERROR_INVALID_ARGUMENT, "a polygon boundary needs at least 3 corners, got " + std::to_string(k));
    if (o.corner_positions.size() != k)
        fail(SMAP_ERROR_SIZE_MISMATCH, std::to_string(k) + " corners but " + std::to_string(o.corner_positions.size()) +
                                           " corner positions");
    for (size_t i = 0; i < k; ++i) {
        const Vec2 &a = o.corner_positions[i], &b = o.corner_positions[(i + 1) % k], &c = o.corner_positions[(i + 2) % k];
        if (!a.allFinite()) fail(SMAP_ERROR_INVALID_ARGUMENT, "corner position " + std::to_string(i) + " is not finite");
        if (!(cross2(b - a, c - b) > 0.0))
            fail(SMAP_ERROR_INVALID_ARGUMENT, "the corner polygon is not strictly convex and counter-clockwise at corner " +
                                                  std::to_string((i + 1) % k));
    }
    // The corners' positions along the loop must increase cyclically from the first corner.
    std::vector<int> position(mesh.positions.size(), -1);
    for (size_t i = 0; i < loop.size(); ++i) position[size_t(loop[i])] = int(i);
    std::vector<int> at(k);
    for (size_t i = 0; i < k; ++i) {
        const int v = o.corners[i];
        if (v < 0 || v >= int(position.size()) || position[size_t(v)] < 0)
            fail(SMAP_ERROR_INVALID_ARGUMENT, "corner vertex " + std::to_string(v) + " is not on the boundary");
        at[i] = position[size_t(v)];
    }
    const int n = int(loop.size());
    int total = 0;
    for (size_t i = 0; i < k; ++i) total += ((at[(i + 1) % k] - at[i]) % n + n) % n;
    if (total != n)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "the corner vertices are not distinct and in the boundary loop's counter-clockwise order");
    for (size_t i = 0; i < k; ++i) {
        const int first = at[i], steps = ((at[(i + 1) % k] - first) % n + n) % n;
        double length = 0.0;
        std::vector<double> s(size_t(steps) + 1, 0.0);
        for (int j = 0; j < steps; ++j) {
            const int v = loop[size_t((first + j) % n)], w = loop[size_t((first + j + 1) % n)];
            length += (mesh.positions[size_t(w)] - mesh.positions[size_t(v)]).norm();
            s[size_t(j) + 1] = length;
        }
        const Vec2 &a = o.corner_positions[i], &b = o.corner_positions[(i + 1) % k];
        for (int j = 0; j < steps; ++j) uv[size_t(loop[size_t((first + j) % n)])] = a + (b - a) * (s[size_t(j)] / length);
    }
}

// Mean-value weights (Floater): w_ij = (tan(alpha/2) + tan(beta/2)) / |x_i - x_j|, alpha and
// beta the angles at i beside edge ij. Rows of free vertices only; not symmetric.
std::vector<Eigen::Triplet<double>> mean_value_rows(const Mesh& mesh) {
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(mesh.faces.size() * 12);
    for (const Face& f : mesh.faces) {
        for (int k = 0; k < 3; ++k) {
            const int i = f[size_t(k)], j = f[size_t((k + 1) % 3)], l = f[size_t((k + 2) % 3)];
            const Vec3 a = mesh.positions[size_t(j)] - mesh.positions[size_t(i)];
            const Vec3 b = mesh.positions[size_t(l)] - mesh.positions[size_t(i)];
            const double la = a.norm(), lb = b.norm();
            const double half_tan = a.cross(b).norm() / (la * lb + a.dot(b));
            t.emplace_back(i, j, -half_tan / la);
            t.emplace_back(i, l, -half_tan / lb);
            t.emplace_back(i, i, half_tan / la + half_tan / lb);
        }
    }
    return t;
}

std::vector<Vec2> solve_mean_value(const Mesh& mesh, const std::vector<char>& fixed, const std::vector<Vec2>& boundary) {
    const int n = mesh.vertex_count();
    std::vector<int> index(size_t(n), -1);
    int m = 0;
    for (int i = 0; i < n; ++i)
        if (!fixed[size_t(i)]) index[size_t(i)] = m++;
    std::vector<Eigen::Triplet<double>> a;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, 2);
    for (const auto& t : mean_value_rows(mesh)) {
        const int r = index[size_t(t.row())];
        if (r < 0) continue;
        const int c = index[size_t(t.col())];
        if (c >= 0)
            a.emplace_back(r, c, t.value());
        else {
            rhs(r, 0) -= t.value() * boundary[size_t(t.col())].x();
            rhs(r, 1) -= t.value() * boundary[size_t(t.col())].y();
        }
    }
    SparseMatrix A(m, m);
    A.setFromTriplets(a.begin(), a.end());
    std::vector<Vec2> uv = boundary;
    if (m == 0) return uv;
    Eigen::SparseLU<SparseMatrix> lu;
    lu.compute(A);
    if (lu.info() != Eigen::Success) fail(SMAP_ERROR_NUMERICAL, "mean-value system could not be factored");
    const Eigen::MatrixXd x = lu.solve(rhs);
    for (int i = 0; i < n; ++i)
        if (index[size_t(i)] >= 0) uv[size_t(i)] = Vec2(x(index[size_t(i)], 0), x(index[size_t(i)], 1));
    return uv;
}

// Solves the periodic Laplace system from Laplacian rows (triplets over all vertices).
std::vector<Vec2> solve_periodic(const std::vector<Eigen::Triplet<double>>& rows, const std::vector<char>& fixed,
                                 const std::vector<Vec2>& values, const std::vector<int>& translate_of,
                                 const Vec2& period) {
    const int n = int(fixed.size());
    std::vector<int> index(size_t(n), -1);
    int m = 0;
    for (int i = 0; i < n; ++i)
        if (!fixed[size_t(i)] && translate_of[size_t(i)] < 0) index[size_t(i)] = m++;
    const auto unknown = [&](int i) {
        return translate_of[size_t(i)] >= 0 ? index[size_t(translate_of[size_t(i)])] : index[size_t(i)];
    };
    std::vector<Eigen::Triplet<double>> a;
    a.reserve(rows.size());
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, 2);
    for (const auto& t : rows) {
        const int r = fixed[size_t(t.row())] ? -1 : unknown(t.row());
        if (r < 0) continue;
        const int j = t.col();
        if (fixed[size_t(j)]) {
            rhs(r, 0) -= t.value() * values[size_t(j)].x();
            rhs(r, 1) -= t.value() * values[size_t(j)].y();
            continue;
        }
        a.emplace_back(r, unknown(j), t.value());
        if (translate_of[size_t(j)] >= 0) {
            rhs(r, 0) -= t.value() * period.x();
            rhs(r, 1) -= t.value() * period.y();
        }
    }
    std::vector<Vec2> uv = values;
    if (m == 0) return uv;
    SparseMatrix A(m, m);
    A.setFromTriplets(a.begin(), a.end());
    Eigen::SparseLU<SparseMatrix> lu;
    lu.compute(A);
    if (lu.info() != Eigen::Success) fail(SMAP_ERROR_NUMERICAL, "periodic harmonic system could not be factored");
    const Eigen::MatrixXd x = lu.solve(rhs);
    for (int i = 0; i < n; ++i) {
        const int u = fixed[size_t(i)] ? -1 : unknown(i);
        if (u < 0) continue;
        uv[size_t(i)] = Vec2(x(u, 0), x(u, 1));
        if (translate_of[size_t(i)] >= 0) uv[size_t(i)] += period;
    }
    return uv;
}

}  // namespace

HarmonicMapResult periodic_harmonic_map(const Mesh& mesh, const std::vector<char>& fixed,
                                        const std::vector<Vec2>& values, const std::vector<int>& translate_of,
                                        const Vec2& period, HarmonicWeights weights) {
    const int n = mesh.vertex_count();
    if (int(fixed.size()) != n || int(values.size()) != n || int(translate_of.size()) != n)
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "periodic harmonic map: fixed, values and translate_of need one entry per vertex");
    for (int i = 0; i < n; ++i) {
        const int j = translate_of[size_t(i)];
        if (j < 0) continue;
        if (j >= n || fixed[size_t(i)] || fixed[size_t(j)] || translate_of[size_t(j)] >= 0)
            fail(SMAP_ERROR_INVALID_ARGUMENT, "periodic harmonic map: vertex " + std::to_string(i) +
                                                  " is the translate of " + std::to_string(j) +
                                                  ", which must be a free vertex that is no translate itself");
    }
    HarmonicMapResult r;
    if (weights != HarmonicWeights::MeanValue) {
        const SparseMatrix laplacian = cotan_laplacian(mesh);
        std::vector<Eigen::Triplet<double>> rows;
        rows.reserve(size_t(laplacian.nonZeros()));
        for (int k = 0; k < laplacian.outerSize(); ++k)
            for (SparseMatrix::InnerIterator it(laplacian, k); it; ++it)
                rows.emplace_back(int(it.row()), int(it.col()), it.value());
        r.uv = solve_periodic(rows, fixed, values, translate_of, period);
        r.weights = "cotangent";
        r.cotangent_flips = count_flips(mesh, r.uv);
        if (weights == HarmonicWeights::Cotangent || r.cotangent_flips == 0) return r;
    }
    r.uv = solve_periodic(mean_value_rows(mesh), fixed, values, translate_of, period);
    r.weights = "mean-value";
    return r;
}

int count_flips(const Mesh& mesh, const std::vector<Vec2>& uv) {
    int flips = 0;
    for (const Face& f : mesh.faces) {
        const Vec2 &a = uv[size_t(f[0])], &b = uv[size_t(f[1])], &c = uv[size_t(f[2])];
        if (!(cross2(b - a, c - a) > 0.0)) ++flips;
    }
    return flips;
}

std::vector<int> circle_boundary(const Mesh& mesh, const Connectivity& c, int start, std::vector<Vec2>& uv) {
    std::vector<int> loop = c.boundary_vertex_loops().at(0);
    if (start >= 0) {
        auto it = std::find(loop.begin(), loop.end(), start);
        if (it == loop.end())
            fail(SMAP_ERROR_INVALID_ARGUMENT, "start vertex " + std::to_string(start) + " is not on the boundary");
        std::rotate(loop.begin(), it, loop.end());
    }
    const std::vector<double> s = cumulative_lengths(mesh, loop);
    const double total = s.back();
    for (size_t i = 0; i < loop.size(); ++i) {
        const double t = 2.0 * kPi * s[i] / total;
        uv[size_t(loop[i])] = Vec2(std::cos(t), std::sin(t));
    }
    return loop;
}

HarmonicMapResult harmonic_map(const Mesh& mesh, const Connectivity& c, const HarmonicMapOptions& o, const Progress& progress) {
    require_topology(mesh, c, 0, 1, "harmonic disk map needs a topological disk (genus 0, one boundary loop)");
    const int n = mesh.vertex_count();
    std::vector<Vec2> boundary(size_t(n), Vec2::Zero());
    std::vector<char> fixed(size_t(n), 0);
    std::vector<int> loop;
    if (o.corners.empty()) {
        if (!o.corner_positions.empty())
            fail(SMAP_ERROR_INVALID_ARGUMENT, "corner positions were given without corner vertices");
        loop = circle_boundary(mesh, c, o.start_vertex, boundary);
    } else {
        loop = c.boundary_vertex_loops().at(0);
        polygon_boundary(mesh, loop, o, boundary);
    }
    for (int v : loop) fixed[size_t(v)] = 1;
    progress.report(0.1);

    HarmonicMapResult r;
    if (o.weights != HarmonicWeights::MeanValue) {
        const DirichletSystem system(cotan_laplacian(mesh), fixed, "harmonic disk map");
        progress.report(0.5);
        Eigen::VectorXd bx(n), by(n);
        for (int i = 0; i < n; ++i) {
            bx[i] = boundary[size_t(i)].x();
            by[i] = boundary[size_t(i)].y();
        }
        const Eigen::VectorXd x = system.solve(bx), y = system.solve(by);
        r.uv.resize(static_cast<size_t>(n));
        for (int i = 0; i < n; ++i) r.uv[size_t(i)] = Vec2(x[i], y[i]);
        r.weights = "cotangent";
        r.cotangent_flips = count_flips(mesh, r.uv);
        if (o.weights == HarmonicWeights::Cotangent || r.cotangent_flips == 0) {
            progress.report(1.0);
            return r;
        }
    }
    r.uv = solve_mean_value(mesh, fixed, boundary);
    r.weights = "mean-value";
    progress.report(1.0);
    return r;
}

}  // namespace smap::conformal
