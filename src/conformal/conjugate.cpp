#include "conformal/conjugate.h"

#include "conformal/solvers.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <queue>

namespace smap::conformal {

std::vector<int> shortest_cut(const Mesh& mesh, const Connectivity& c, const std::vector<char>& on_inner,
                              const std::vector<char>& on_outer) {
    const int n = mesh.vertex_count();
    std::vector<double> dist(size_t(n), std::numeric_limits<double>::infinity());
    std::vector<int> parent(size_t(n), -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (int v = 0; v < n; ++v)
        if (on_inner[size_t(v)]) {
            dist[size_t(v)] = 0.0;
            queue.push({0.0, v});
        }
    int reached = -1;
    while (!queue.empty()) {
        const double d = queue.top().first;  // no structured binding: clang 14 cannot capture one in a lambda
        const int v = queue.top().second;
        queue.pop();
        if (d > dist[size_t(v)]) continue;
        if (on_outer[size_t(v)]) {
            reached = v;
            break;
        }
        c.for_each_neighbor(v, [&](int w) {
            if (on_inner[size_t(w)]) return;
            const double nd = d + (mesh.positions[size_t(w)] - mesh.positions[size_t(v)]).norm();
            if (nd < dist[size_t(w)]) {
                dist[size_t(w)] = nd;
                parent[size_t(w)] = v;
                queue.push({nd, w});
            }
        });
    }
    if (reached < 0) fail(SMAP_ERROR_BAD_GEOMETRY, "no edge path joins the two boundary loops through interior vertices");
    std::vector<int> path;
    for (int v = reached; v >= 0; v = parent[size_t(v)]) path.push_back(v);
    std::reverse(path.begin(), path.end());
    return path;
}

namespace {

// right[3 f + k] = 1 when corner k of face f is a cut vertex and face f lies to the right of
// the cut (walking from the inner to the outer loop). Faces around a cut vertex are visited
// counter-clockwise: the right side runs from the backward cut edge to the forward one.
std::vector<char> right_of_cut(const Connectivity& c, const std::vector<int>& cut) {
    std::vector<char> right(size_t(c.halfedge_count()), 0);
    const size_t m = cut.size();
    std::vector<int> fan;
    for (size_t i = 0; i < m; ++i) {
        const int v = cut[i];
        const int next = i + 1 < m ? cut[i + 1] : -1;
        const int prev = i > 0 ? cut[i - 1] : -1;
        fan.clear();
        c.for_each_outgoing(v, [&](int h) { fan.push_back(h); });
        int jf = -1, jb = -1;
        for (size_t j = 0; j < fan.size(); ++j) {
            if (c.to(fan[j]) == next) jf = int(j);
            if (c.to(fan[j]) == prev) jb = int(j);
        }
        const int F = int(fan.size());
        int begin, end;  // fan positions [begin, end) cyclically
        if (i == 0) {
            begin = 0;
            end = jf;
        } else if (i + 1 == m) {
            begin = jb;
            end = F;
        } else {
            begin = jb;
            end = jf >= jb ? jf : jf + F;
        }
        if ((i > 0 && jb < 0) || (i + 1 < m && jf < 0)) fail(SMAP_ERROR_INTERNAL, "cut path is not an edge path");
        for (int j = begin; j < end; ++j) right[size_t(fan[size_t(j % F)])] = 1;
    }
    return right;
}

struct FaceFrame {
    Vec3 grad[3];  // gradients of the hat functions
    Vec3 normal;   // unit
    double area;
};

FaceFrame face_frame(const Mesh& mesh, const Face& f) {
    const Vec3 &p0 = mesh.positions[size_t(f[0])], &p1 = mesh.positions[size_t(f[1])], &p2 = mesh.positions[size_t(f[2])];
    const Vec3 n = (p1 - p0).cross(p2 - p0);
    FaceFrame fr;
    const double twice = n.norm();
    fr.area = 0.5 * twice;
    fr.normal = n / twice;
    fr.grad[0] = fr.normal.cross(p2 - p1) / twice;
    fr.grad[1] = fr.normal.cross(p0 - p2) / twice;
    fr.grad[2] = fr.normal.cross(p1 - p0) / twice;
    return fr;
}

}  // namespace

Conjugate harmonic_conjugate(const Mesh& mesh, const Connectivity& c, const SparseMatrix& L, const Eigen::VectorXd& u,
                             const std::vector<char>& on_outer, const std::vector<int>& cut) {
    const int n = mesh.vertex_count();
    Conjugate r;
    const Eigen::VectorXd Lu = L * u;
    for (int i = 0; i < n; ++i)
        if (on_outer[size_t(i)]) r.period += Lu[i];
    if (!(r.period > 0.0)) fail(SMAP_ERROR_NUMERICAL, "the harmonic function has no flux across the annulus");
    const std::vector<char> right = right_of_cut(c, cut);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    std::vector<FaceFrame> frames(mesh.faces.size());
    std::vector<Vec3> target(mesh.faces.size());
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        const Face& t = mesh.faces[f];
        const FaceFrame fr = face_frame(mesh, t);
        Vec3 grad_u = Vec3::Zero(), jump = Vec3::Zero();
        for (int k = 0; k < 3; ++k) {
            grad_u += u[t[size_t(k)]] * fr.grad[k];
            if (right[3 * f + size_t(k)]) jump += r.period * fr.grad[k];
        }
        target[f] = fr.normal.cross(grad_u) - jump;
        for (int k = 0; k < 3; ++k) rhs[t[size_t(k)]] += fr.area * fr.grad[k].dot(target[f]);
        frames[f] = fr;
    }
    // v is defined up to a constant: pin a vertex off the cut.
    std::vector<char> fixed(size_t(n), 0);
    std::vector<char> on_cut(size_t(n), 0);
    for (int v : cut) on_cut[size_t(v)] = 1;
    int pin = 0;
    while (pin < n && on_cut[size_t(pin)]) ++pin;
    fixed[size_t(pin < n ? pin : 0)] = 1;
    const DirichletSystem system(L, fixed, "harmonic conjugate");
    r.v = system.solve(Eigen::VectorXd::Zero(n), rhs);
    double misfit = 0.0, norm = 0.0;
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        const Face& t = mesh.faces[f];
        Vec3 grad_v = Vec3::Zero();
        for (int k = 0; k < 3; ++k) grad_v += r.v[t[size_t(k)]] * frames[f].grad[k];
        const Vec3 jump_free_target = target[f];
        misfit += frames[f].area * (grad_v - jump_free_target).squaredNorm();
        Vec3 grad_u = Vec3::Zero();
        for (int k = 0; k < 3; ++k) grad_u += u[t[size_t(k)]] * frames[f].grad[k];
        norm += frames[f].area * grad_u.squaredNorm();
    }
    r.residual = std::sqrt(misfit / norm);
    return r;
}

std::vector<Vec2> exponential_map(const Eigen::VectorXd& u, const Eigen::VectorXd& v, double period) {
    std::vector<Vec2> z(size_t(u.size()));
    const double s = 2.0 * kPi / period;
    for (Eigen::Index i = 0; i < u.size(); ++i) {
        const std::complex<double> w = std::exp(std::complex<double>(s * u[i], s * v[i]));
        z[size_t(i)] = Vec2(w.real(), w.imag());
    }
    return z;
}

}  // namespace smap::conformal
