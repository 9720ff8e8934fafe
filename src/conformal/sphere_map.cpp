#include "conformal/sphere_map.h"

#include "conformal/cholesky.h"
#include "conformal/moebius.h"
#include "conformal/solvers.h"
#include "conformal/topology_check.h"
#include "mesh/predicates.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>

namespace smap::conformal {

namespace {

using Matrix3X = Eigen::Matrix<double, Eigen::Dynamic, 3>;

// Lumped vertex areas scaled so that they sum to 4 pi, the area of the unit sphere: the map's
// energy density is then about 1 and the time step and tolerance are scale-free.
Eigen::VectorXd sphere_scaled_areas(const LaplaceOperators& operators) {
    const std::vector<double>& a = operators.areas;
    double total = 0.0;
    for (double x : a) total += x;
    Eigen::VectorXd m(Eigen::Index(a.size()));
    for (size_t i = 0; i < a.size(); ++i) m[Eigen::Index(i)] = a[i] * 4.0 * kPi / total;
    return m;
}

Matrix3X to_matrix(const std::vector<Vec3>& p) {
    Matrix3X m(Eigen::Index(p.size()), 3);
    for (size_t i = 0; i < p.size(); ++i) m.row(Eigen::Index(i)) = p[i].transpose();
    return m;
}

// Splits L phi into its normal part (returned rows) and tangential part g, and measures how far
// phi is from a harmonic map among centred maps: the area-weighted RMS of the tangential
// Laplacian density after removing the part a centring constraint can balance, g_v = m_v P_v
// lambda with P_v the projection onto the tangent plane at phi_v and one vector lambda (the
// Lagrange multiplier of the constraint "centre of mass at the origin").
double tangential_laplacian(const SparseMatrix& L, const Eigen::VectorXd& mass, const Matrix3X& phi, Matrix3X& normal_part) {
    const Matrix3X lp = L * phi;
    const Eigen::Index n = phi.rows();
    normal_part.resize(n, 3);
    Matrix3X g(n, 3);
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::RowVector3d p = phi.row(i);
        normal_part.row(i) = lp.row(i).dot(p) * p;
        g.row(i) = lp.row(i) - normal_part.row(i);
        A += mass[i] * (Eigen::Matrix3d::Identity() - p.transpose() * p);
        b += g.row(i).transpose();
    }
    const Eigen::Vector3d lambda = A.ldlt().solve(b);
    double sum = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::RowVector3d p = phi.row(i);
        const Eigen::RowVector3d balanced = mass[i] * (lambda.transpose() - lambda.dot(p.transpose()) * p);
        sum += (g.row(i) - balanced).squaredNorm() / mass[i];
    }
    return std::sqrt(sum / (4.0 * kPi));
}

std::vector<double> mass_weights(const Eigen::VectorXd& m) { return std::vector<double>(m.data(), m.data() + m.size()); }

int best_shaped_face(const Mesh& mesh) {
    int best = 0;
    double best_q = -1.0;
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        const Face& t = mesh.faces[f];
        const Vec3 &a = mesh.positions[size_t(t[0])], &b = mesh.positions[size_t(t[1])], &c = mesh.positions[size_t(t[2])];
        const double area2 = (b - a).cross(c - a).norm();
        const double l2 = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
        const double q = l2 > 0.0 ? 2.0 * std::sqrt(3.0) * area2 / l2 : 0.0;  // 1 for equilateral
        if (q > best_q + 1e-12) {
            best_q = q;
            best = int(f);
        }
    }
    return best;
}

// The vertex farthest (in edge steps) from the given face: pinning it keeps the pin away from
// the pole.
int farthest_vertex(const Connectivity& c, const Face& from) {
    std::vector<int> depth(size_t(c.vertex_count()), -1);
    std::queue<int> queue;
    for (int v : from) {
        depth[size_t(v)] = 0;
        queue.push(v);
    }
    int last = from[0];
    while (!queue.empty()) {
        const int v = queue.front();
        queue.pop();
        last = v;
        c.for_each_neighbor(v, [&](int w) {
            if (depth[size_t(w)] >= 0) return;
            depth[size_t(w)] = depth[size_t(v)] + 1;
            queue.push(w);
        });
    }
    return last;
}

std::vector<Vec3> fast_sphere(const Mesh& mesh, const Connectivity& c, const LaplaceOperators& ops, const SphereMapOptions& o,
                              const Progress& progress, double* solve_residual) {
    const int n = mesh.vertex_count();
    const int pf = o.puncture_face >= 0 ? o.puncture_face : best_shaped_face(mesh);
    if (pf >= mesh.face_count())
        fail(SMAP_ERROR_INVALID_ARGUMENT, "puncture face " + std::to_string(pf) + " is not a face");
    const Face& t = mesh.faces[size_t(pf)];
    // b_i = (d/dx - i d/dy) of hat function i at the pole, in an orthonormal frame of the face:
    // the weak form of Laplace(z) = (d/dx - i d/dy) delta.
    const Vec3 &p0 = mesh.positions[size_t(t[0])], &p1 = mesh.positions[size_t(t[1])], &p2 = mesh.positions[size_t(t[2])];
    const Vec3 normal = (p1 - p0).cross(p2 - p0);
    const double twice_area = normal.norm();
    const Vec3 nu = normal / twice_area;
    const Vec3 ex = (p1 - p0).normalized(), ey = nu.cross(ex);
    const Vec3 grad[3] = {nu.cross(p2 - p1) / twice_area, nu.cross(p0 - p2) / twice_area, nu.cross(p1 - p0) / twice_area};
    Eigen::VectorXd bx = Eigen::VectorXd::Zero(n), by = Eigen::VectorXd::Zero(n);
    for (int k = 0; k < 3; ++k) {
        bx[t[size_t(k)]] = grad[k].dot(ex);
        by[t[size_t(k)]] = -grad[k].dot(ey);
    }
    std::vector<char> fixed(size_t(n), 0);
    fixed[size_t(farthest_vertex(c, t))] = 1;
    const SparseMatrix& L = ops.laplacian;
    const DirichletSystem system(L, fixed, "fast sphere map");
    progress.report(0.5);
    double residual_x = 0.0, residual_y = 0.0;
    const Eigen::VectorXd x = system.solve(Eigen::VectorXd::Zero(n), bx, &residual_x);
    const Eigen::VectorXd y = system.solve(Eigen::VectorXd::Zero(n), by, &residual_y);
    *solve_residual = std::max(residual_x, residual_y);
    progress.report(0.7);

    // Centre and scale the plane so that the inverse stereographic projection spreads the area
    // over both hemispheres; the balancing then starts close to its answer.
    const Eigen::VectorXd m = sphere_scaled_areas(ops);
    std::vector<char> pole(size_t(n), 0);
    for (int v : t) pole[size_t(v)] = 1;
    Complex centre = 0.0;
    double weight = 0.0;
    for (int i = 0; i < n; ++i)
        if (!pole[size_t(i)]) {
            centre += m[i] * Complex(x[i], y[i]);
            weight += m[i];
        }
    centre /= weight;
    std::vector<std::pair<double, double>> radius;  // (|z - centre|, mass)
    for (int i = 0; i < n; ++i) radius.push_back({std::abs(Complex(x[i], y[i]) - centre), m[i]});
    std::sort(radius.begin(), radius.end());
    double acc = 0.0, median = 1.0;
    for (const auto& [r, w] : radius) {
        acc += w;
        if (acc >= 0.5 * m.sum()) {
            median = r > 0.0 ? r : 1.0;
            break;
        }
    }
    std::vector<Complex> zeta(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) zeta[size_t(i)] = (Complex(x[i], y[i]) - centre) / median;
    // Near the pole the discrete dipole is inaccurate (its error pattern does not shrink with
    // the mesh), but 1 / zeta is holomorphic there. So on the outer half {|zeta| > 1}, which
    // contains the pole, replace zeta by the harmonic extension of 1 / zeta from the rest.
    std::vector<char> inner(static_cast<size_t>(n), 0);
    Eigen::VectorXd wx = Eigen::VectorXd::Zero(n), wy = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < n; ++i) {
        if (std::abs(zeta[size_t(i)]) > 1.0 || pole[size_t(i)]) continue;
        inner[size_t(i)] = 1;
        const Complex w = 1.0 / zeta[size_t(i)];
        wx[i] = w.real();
        wy[i] = w.imag();
    }
    const DirichletSystem outer(L, inner, "fast sphere map (polar chart)");
    progress.report(0.85);
    const Eigen::VectorXd ex_w = outer.solve(wx), ey_w = outer.solve(wy);
    std::vector<Vec3> p(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        if (inner[size_t(i)]) {
            p[size_t(i)] = inverse_stereographic(zeta[size_t(i)]);
        } else {
            // zeta = 1 / w; the inverse stereographic image of 1 / w is that of conj(w) mirrored
            // in the equator, which stays finite at w = 0.
            const Vec3 q = inverse_stereographic(std::conj(Complex(ex_w[i], ey_w[i])));
            p[size_t(i)] = Vec3(q.x(), q.y(), -q.z());
        }
    }
    // Keep the orientation: outward normals of the image must point away from the origin.
    double volume = 0.0;
    for (const Face& f : mesh.faces) volume += p[size_t(f[0])].dot(p[size_t(f[1])].cross(p[size_t(f[2])]));
    if (volume < 0.0)
        for (Vec3& q : p) q.y() = -q.y();
    return p;
}

}  // namespace

namespace {

// Anderson acceleration (type II, Walker and Ni 2011) of a fixed-point iteration x <- G(x):
// the next iterate combines the last few images so as to cancel the last few residuals
// G(x) - x in least squares. The heat flow's tail converges linearly with a rate near 0.7,
// set by a few slow modes that the combination removes.
class AndersonMixing {
public:
    explicit AndersonMixing(int window) : window_(window) {}

    // The accelerated successor of x, whose plain image is g.
    Matrix3X next(const Matrix3X& x, const Matrix3X& g) {
        const Matrix3X difference = g - x;
        const Eigen::VectorXd f = Eigen::Map<const Eigen::VectorXd>(difference.data(), difference.size());
        const Eigen::VectorXd gv = Eigen::Map<const Eigen::VectorXd>(g.data(), g.size());
        if (previous_f_.size() == f.size()) {
            residual_steps_.push_back(f - previous_f_);
            image_steps_.push_back(gv - previous_g_);
            if (int(residual_steps_.size()) > window_) {
                residual_steps_.erase(residual_steps_.begin());
                image_steps_.erase(image_steps_.begin());
            }
        }
        previous_f_ = f;
        previous_g_ = gv;
        const int k = int(residual_steps_.size());
        if (k == 0) return g;
        Eigen::MatrixXd gram(k, k);
        Eigen::VectorXd rhs(k);
        for (int a = 0; a < k; ++a) {
            rhs[a] = residual_steps_[size_t(a)].dot(f);
            for (int b = 0; b <= a; ++b)
                gram(a, b) = gram(b, a) = residual_steps_[size_t(a)].dot(residual_steps_[size_t(b)]);
        }
        // A relative ridge keeps nearly dependent steps from blowing the combination up.
        gram.diagonal().array() += 1e-12 * gram.diagonal().maxCoeff() + std::numeric_limits<double>::min();
        const Eigen::VectorXd gamma = gram.ldlt().solve(rhs);
        Eigen::VectorXd mixed = gv;
        for (int a = 0; a < k; ++a) mixed -= gamma[a] * image_steps_[size_t(a)];
        return Eigen::Map<const Matrix3X>(mixed.data(), x.rows(), 3);
    }

    void restart() {
        residual_steps_.clear();
        image_steps_.clear();
        previous_f_.resize(0);
    }

private:
    int window_;
    std::vector<Eigen::VectorXd> residual_steps_, image_steps_;
    Eigen::VectorXd previous_f_, previous_g_;
};

void normalize_rows(Matrix3X& phi, const Matrix3X& fallback) {
    for (Eigen::Index i = 0; i < phi.rows(); ++i) {
        const double len = phi.row(i).norm();
        if (len > 0.0 && std::isfinite(len))
            phi.row(i) /= len;
        else
            phi.row(i) = fallback.row(i);
    }
}

}  // namespace

double sphere_map_residual(const Mesh& mesh, const std::vector<Vec3>& positions) {
    const Connectivity c(mesh);
    const LaplaceOperators ops(mesh, c);
    Matrix3X normal;
    return tangential_laplacian(ops.laplacian, sphere_scaled_areas(ops), to_matrix(positions), normal);
}

SphereMapResult spherical_heat_flow(const Mesh& mesh, const LaplaceOperators& ops, std::vector<Vec3> start,
                                    const SphereMapOptions& o, const Progress& progress) {
    const Eigen::Index n = Eigen::Index(mesh.vertex_count());
    const SparseMatrix& L = ops.laplacian;
    const Eigen::VectorXd mass = sphere_scaled_areas(ops);
    const double tau = o.time_step > 0.0 ? o.time_step : 10.0;
    SparseMatrix K = L * tau;
    for (Eigen::Index i = 0; i < n; ++i) K.coeffRef(i, i) += mass[i];
    SparseCholesky solver;
    if (!solver.compute(K)) fail(SMAP_ERROR_NUMERICAL, "heat flow: M + tau L could not be factored");
    progress.report(0.05);

    Matrix3X phi = to_matrix(start);
    for (Eigen::Index i = 0; i < n; ++i) {
        const double len = phi.row(i).norm();
        if (!(len > 0.0) || !std::isfinite(len))
            fail(SMAP_ERROR_BAD_GEOMETRY, "heat flow: the start point of vertex " + std::to_string(i) + " is not a direction");
        phi.row(i) /= len;
    }
    SphereMapResult r;
    r.method = "heat-flow";
    Matrix3X best = phi, normal, plain;
    double best_residual = std::numeric_limits<double>::infinity();
    double first_residual = -1.0, previous_residual = std::numeric_limits<double>::infinity();
    AndersonMixing anderson(5);
    bool accelerated = false;
    for (int it = 0;; ++it) {
        double residual = tangential_laplacian(L, mass, phi, normal);
        // An accelerated step must lower the residual; else the plain step is taken and the
        // acceleration starts over, so the flow is never worse than without it.
        if (accelerated && !(residual < previous_residual)) {
            phi = plain;
            residual = tangential_laplacian(L, mass, phi, normal);
            anderson.restart();
        }
        if (!std::isfinite(residual)) fail(SMAP_ERROR_NUMERICAL, "heat flow diverged");
        if (first_residual < 0.0) first_residual = residual;
        if (residual < best_residual) {
            best_residual = residual;
            best = phi;
            r.iterations = it;
        }
        if (residual <= o.tolerance || it >= o.max_iterations) break;
        // Centring (the dissertation's step 5) enforced inside the step: a constraint force
        // M P lambda (P_v the tangent projection at phi_v) chosen so that the step's result has
        // its area-weighted centre at the origin. Since 1^T M (M + tau L)^-1 = 1^T, the centre
        // of the solution is the sum of the right-hand side, so lambda solves a 3 x 3 system.
        // Unlike subtracting the centre afterwards, this keeps the fixed points exactly the
        // centred harmonic maps (tangential Laplacian = M P lambda), so the residual goes to 0.
        Matrix3X rhs = mass.asDiagonal() * phi + tau * normal;
        Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
        for (Eigen::Index i = 0; i < n; ++i) A += mass[i] * (Eigen::Matrix3d::Identity() - phi.row(i).transpose() * phi.row(i));
        const Eigen::Vector3d lambda = -A.ldlt().solve(rhs.colwise().sum().transpose()) / tau;
        for (Eigen::Index i = 0; i < n; ++i) {
            const Eigen::RowVector3d p = phi.row(i);
            rhs.row(i) += tau * mass[i] * (lambda.transpose() - lambda.dot(p.transpose()) * p);
        }
        plain = solver.solve(Eigen::MatrixXd(rhs));
        normalize_rows(plain, phi);
        // Far from the fixed point the flow's steps are large and nonlinear, where mixing them
        // would not help; it starts once the residual is a thousandth of the first.
        Matrix3X next = plain;
        accelerated = residual < 1e-3 * first_residual;
        if (accelerated) {
            next = anderson.next(phi, plain);
            normalize_rows(next, plain);
        }
        previous_residual = residual;
        phi.swap(next);
        const double by_iterations = double(it + 1) / double(std::max(o.max_iterations, 1));
        const double by_residual = first_residual > o.tolerance && residual > 0.0
                                       ? std::log(first_residual / residual) / std::log(first_residual / o.tolerance)
                                       : 0.0;
        progress.report(0.05 + 0.95 * std::max(by_iterations, by_residual));
    }
    r.residual = best_residual;
    r.converged = best_residual <= o.tolerance;
    r.positions.resize(static_cast<size_t>(n));
    for (Eigen::Index i = 0; i < n; ++i) r.positions[size_t(i)] = best.row(i).transpose();
    return r;
}


namespace {

int flipped_on_sphere(const std::vector<Face>& faces, const std::vector<Vec3>& p) {
    int flipped = 0;
    for (const Face& f : faces)
        if (orientation(p[size_t(f[0])], p[size_t(f[1])], p[size_t(f[2])]) <= 0) ++flipped;
    return flipped;
}

// Intrinsic triangles folded by a sphere map: these the common subdivision cannot repair.
int intrinsic_flips_on_sphere(const LaplaceOperators& ops, const std::vector<Vec3>& p) {
    return flipped_on_sphere(ops.triangulation.faces(), p);
}

// The intrinsic link of v, counter-clockwise, when it is a simple cycle of at least 3 vertices
// (intrinsic Delaunay triangulations can glue a vertex's star to itself); else empty.
std::vector<int> simple_intrinsic_link(const LaplaceOperators& ops, int v) {
    std::vector<std::pair<int, int>> edges;  // a -> b for each face (v, a, b)
    for (const Face& f : ops.triangulation.faces())
        for (int k = 0; k < 3; ++k)
            if (f[size_t(k)] == v) edges.push_back({f[size_t((k + 1) % 3)], f[size_t((k + 2) % 3)]});
    if (edges.size() < 3) return {};
    std::vector<int> link = {edges[0].first};
    std::vector<char> used(edges.size(), 0);
    used[0] = 1;
    int at = edges[0].second;
    while (at != link[0]) {
        if (std::find(link.begin(), link.end(), at) != link.end() || at == v) return {};
        link.push_back(at);
        bool found = false;
        for (size_t e = 0; e < edges.size() && !found; ++e)
            if (!used[e] && edges[e].first == at) {
                used[e] = 1;
                at = edges[e].second;
                found = true;
            }
        if (!found) return {};
    }
    return link.size() == edges.size() ? link : std::vector<int>();
}

// The punctured route, bijective by construction: remove the intrinsic star of a vertex v, map
// the remaining disk harmonically with the non-negative Delaunay weights onto the unit disk, its
// boundary placed as the conformal map places the link of v (an embedding: Tutte, Floater), send it by inverse
// stereographic projection into the sphere with v at the north pole, shrunk until no chord
// triangle is turned, then balance only by steps that keep every intrinsic triangle turned the
// right way. Conformal away from v; less balanced than the other routes where the guard stops
// the balancing, which the residual reports.
std::vector<Vec3> punctured_sphere(const Mesh& mesh, const LaplaceOperators& ops, const Eigen::VectorXd& mass,
                                   const Progress& progress, double* solve_residual, bool* centred) {
    const int n = mesh.vertex_count();
    // The vertex whose intrinsic star is most even (its largest corner the smallest share of its
    // angle sum), among those whose intrinsic link is simple.
    std::vector<double> largest(static_cast<size_t>(n), 0.0), total(static_cast<size_t>(n), 0.0);
    for (int h = 0; h < 3 * ops.triangulation.face_count(); ++h) {
        const size_t at = size_t(ops.triangulation.from(h));
        const double angle = ops.triangulation.corner_angle(h);
        largest[at] = std::max(largest[at], angle);
        total[at] += angle;
    }
    std::vector<int> order(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) order[size_t(i)] = i;
    std::sort(order.begin(), order.end(), [&](int a, int b) {
        return largest[size_t(a)] * total[size_t(b)] < largest[size_t(b)] * total[size_t(a)];
    });
    int v = -1;
    std::vector<int> link;
    for (int candidate : order) {
        link = simple_intrinsic_link(ops, candidate);
        if (!link.empty()) {
            v = candidate;
            break;
        }
    }
    if (v < 0) fail(SMAP_ERROR_NOT_BIJECTIVE, "sphere map: no vertex has a simple intrinsic star to puncture");
    // The link goes on the unit circle at the angles the conformal map has near v: the corner
    // angles at v scaled to 2 pi (z ~ w^(2 pi / angle sum) in a polar chart at v). With v chosen
    // as above every gap is below pi, so the fan triangles at v keep their orientation.
    std::vector<char> fixed(static_cast<size_t>(n), 0);
    fixed[size_t(v)] = 1;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n), y = Eigen::VectorXd::Zero(n);
    {
        std::vector<double> corner(link.size(), 0.0);
        for (int h = 0; h < 3 * ops.triangulation.face_count(); ++h) {
            if (ops.triangulation.from(h) != v) continue;
            const auto at = std::find(link.begin(), link.end(), ops.triangulation.to(h));
            corner[size_t(at - link.begin())] = ops.triangulation.corner_angle(h);
        }
        double angle = 0.0;
        for (size_t i = 0; i < link.size(); ++i) {
            const double t = -2.0 * kPi * angle / total[size_t(v)];
            fixed[size_t(link[i])] = 1;
            x[link[i]] = std::cos(t);
            y[link[i]] = std::sin(t);
            angle += corner[i];
        }
    }
    const DirichletSystem system(ops.laplacian, fixed, "punctured sphere map");
    progress.report(0.5);
    double residual_x = 0.0, residual_y = 0.0;
    const Eigen::VectorXd zx = system.solve(x, {}, &residual_x), zy = system.solve(y, {}, &residual_y);
    *solve_residual = std::max(residual_x, residual_y);
    std::vector<Vec2> z(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) z[size_t(i)] = Vec2(zx[i], zy[i]);
    // Orientation: inverse stereographic projection from the north pole mirrors (the plane seen
    // from above, the southern hemisphere from outside), so the disk must turn clockwise.
    double signed_area = 0.0;
    for (const Face& f : ops.triangulation.faces()) {
        if (f[0] == v || f[1] == v || f[2] == v) continue;
        const Vec2 a = z[size_t(f[1])] - z[size_t(f[0])], b = z[size_t(f[2])] - z[size_t(f[0])];
        signed_area += a.x() * b.y() - a.y() * b.x();
    }
    if (signed_area > 0.0)
        for (Vec2& w : z) w.y() = -w.y();
    std::vector<Vec3> p(static_cast<size_t>(n));
    for (double scale = 1.0;; scale *= 0.5) {
        for (int i = 0; i < n; ++i) p[size_t(i)] = inverse_stereographic(scale * Complex(z[size_t(i)].x(), z[size_t(i)].y()));
        p[size_t(v)] = Vec3(0.0, 0.0, 1.0);
        if (intrinsic_flips_on_sphere(ops, p) == 0) break;
        if (scale < 1e-6)
            fail(SMAP_ERROR_NOT_BIJECTIVE, "sphere map: the punctured disk map of vertex " + std::to_string(v) +
                                               " turns " + std::to_string(intrinsic_flips_on_sphere(ops, p)) +
                                               " intrinsic triangles at every scale");
    }
    progress.report(0.8);
    const BalanceResult b = balance_on_sphere(p, mass_weights(mass), 1e-12, 200, [&](const std::vector<Vec3>& q) {
        return intrinsic_flips_on_sphere(ops, q) == 0;
    });
    // Stopping where a further step would turn a triangle is the route's design, not a failure.
    *centred = b.residual <= kBalanceTolerance || b.constrained;
    progress.report(1.0);
    return p;
}

// heat_flow_start: where the heat flow starts (the Gauss map when empty); it keeps the flow's
// result, so the same flow with other operators starts from it.
SphereMapResult uncertified_sphere_map(const Mesh& mesh, const Connectivity& c, const LaplaceOperators& ops,
                                       const SphereMapOptions& o, const Progress& progress,
                                       std::vector<Vec3>& heat_flow_start) {
    SphereMapResult r;
    const Eigen::VectorXd mass = sphere_scaled_areas(ops);
    if (o.method == SphereMethod::Punctured) {
        r.method = "punctured";
        double solve_residual = 0.0;
        bool centred = false;
        r.positions = punctured_sphere(mesh, ops, mass, progress.sub(0.0, 0.95), &solve_residual, &centred);
        Matrix3X normal;
        r.residual = tangential_laplacian(ops.laplacian, mass, to_matrix(r.positions), normal);
        // Direct solves, then a balancing that may stop short of centred to keep every triangle
        // oriented: converged says whether the solves met their tolerance and the balancing
        // either centred the map or stopped at that constraint.
        r.converged = solve_residual <= kDirectSolveTolerance && centred;
        const bool markers = o.markers[0] >= 0 || o.markers[1] >= 0 || o.markers[2] >= 0;
        if (markers) fail(SMAP_ERROR_NOT_BIJECTIVE, "sphere map: the three-point normalization would turn triangles of the "
                                                    "only bijective map found (the punctured route); balance instead");
        progress.report(1.0);
        return r;
    }
    double solve_residual = 0.0;
    if (o.method == SphereMethod::HeatFlow) {
        r = spherical_heat_flow(mesh, ops, heat_flow_start.empty() ? vertex_normals(mesh) : heat_flow_start, o,
                                progress.sub(0.0, 0.95));
        heat_flow_start = r.positions;
    } else {
        r.method = "fast";
        r.positions = fast_sphere(mesh, c, ops, o, progress.sub(0.0, 0.9), &solve_residual);
    }
    const bool three_points = o.markers[0] >= 0 || o.markers[1] >= 0 || o.markers[2] >= 0;
    double balance_residual = 0.0;  // the three-point normalization is a closed formula
    if (three_points) {
        three_point_normalize(r.positions, o.markers, o.targets);
    } else {
        const BalanceResult b = balance_on_sphere(r.positions, mass_weights(mass));
        balance_residual = b.residual;
        if (o.method == SphereMethod::Fast) r.iterations = b.iterations;
    }
    if (o.method == SphereMethod::Fast) {
        Matrix3X normal;
        r.residual = tangential_laplacian(ops.laplacian, mass, to_matrix(r.positions), normal);
        r.converged = solve_residual <= kDirectSolveTolerance && balance_residual <= kBalanceTolerance;
    }
    progress.report(1.0);
    return r;
}

}  // namespace

int count_flipped_on_sphere(const Mesh& mesh, const std::vector<Vec3>& positions) {
    return flipped_on_sphere(mesh.faces, positions);
}

namespace {

struct NamedSphereMethod {
    SphereMethod method;
    const char* name;
};
constexpr NamedSphereMethod kSphereMethods[] = {{SphereMethod::Auto, "auto"},
                                                {SphereMethod::Fast, "fast"},
                                                {SphereMethod::HeatFlow, "heat-flow"},
                                                {SphereMethod::Punctured, "punctured"}};

}  // namespace

const char* sphere_method_name(SphereMethod method) {
    for (const NamedSphereMethod& m : kSphereMethods)
        if (m.method == method) return m.name;
    return "unknown";
}

SphereMethod sphere_method_named(const std::string& name, const std::string& what) {
    if (name.empty()) return SphereMethod::Auto;
    std::string known;
    for (const NamedSphereMethod& m : kSphereMethods) {
        if (name == m.name) return m.method;
        known += std::string(known.empty() ? "" : ", ") + m.name;
    }
    fail(SMAP_ERROR_INVALID_ARGUMENT, "unknown " + what + " '" + name + "' (" + known + ")");
}

SphereMapResult sphere_map(const Mesh& mesh, const Connectivity& c, const SphereMapOptions& o, const Progress& progress) {
    require_topology(mesh, c, 0, 0, "sphere map needs a closed genus-0 surface");
    if (!(o.tolerance > 0.0)) fail(SMAP_ERROR_INVALID_ARGUMENT, "sphere map tolerance must be positive");
    if (o.max_iterations < 0) fail(SMAP_ERROR_INVALID_ARGUMENT, "sphere map max_iterations must be >= 0");
    if (!(o.time_step >= 0.0)) fail(SMAP_ERROR_INVALID_ARGUMENT, "sphere map time step must be >= 0");
    // Auto: the heat flow (at most kAutoHeatFlowIterations steps, and only where it converges),
    // then the fast route, then the punctured one (see SphereMethod).
    std::vector<SphereMapOptions> methods;
    if (o.method == SphereMethod::Auto) {
        for (SphereMethod m : {SphereMethod::HeatFlow, SphereMethod::Fast, SphereMethod::Punctured}) {
            methods.push_back(o);
            methods.back().method = m;
        }
        methods[0].max_iterations = std::min(o.max_iterations, kAutoHeatFlowIterations);
    } else {
        methods.push_back(o);
    }
    int attempt = 0;
    std::vector<Vec3> heat_flow_start;
    SphereMapResult r = solve_certified(
        mesh, c, int(methods.size()),
        [&](const LaplaceOperators& ops, int k) -> std::optional<SphereMapResult> {
            const double begin = std::min(0.9, 0.15 * attempt++);
            SphereMapResult s = uncertified_sphere_map(mesh, c, ops, methods[size_t(k)],
                                                       progress.sub(begin, begin + 0.1), heat_flow_start);
            // Auto takes the heat flow only where it converged; the direct routes after it report
            // their checks in `converged` and are taken as they are.
            if (o.method == SphereMethod::Auto && methods[size_t(k)].method == SphereMethod::HeatFlow && !s.converged)
                return std::nullopt;
            return s;
        },
        &SphereMapResult::positions, "sphere map");
    progress.report(1.0);
    return r;
}

}  // namespace smap::conformal
