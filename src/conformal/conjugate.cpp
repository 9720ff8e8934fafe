#include "conformal/conjugate.h"

#include "conformal/solvers.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <map>
#include <queue>

namespace smap::conformal {

namespace {

int next_halfedge(int h) { return h - h % 3 + (h % 3 + 1) % 3; }
int prev_halfedge(int h) { return h - h % 3 + (h % 3 + 2) % 3; }

// Outgoing half-edges of every vertex in counter-clockwise order; a boundary vertex's fan
// starts at its outgoing boundary half-edge (the one with no twin), which has nothing clockwise
// of it.
std::vector<std::vector<int>> vertex_fans(const IntrinsicTriangulation& t) {
    const int halfedges = 3 * t.face_count();
    std::vector<int> start(size_t(t.vertex_count()), -1);
    for (int h = 0; h < halfedges; ++h)
        if (start[size_t(t.from(h))] < 0 || t.twin(h) < 0) start[size_t(t.from(h))] = h;
    std::vector<std::vector<int>> fans(static_cast<size_t>(t.vertex_count()));
    for (int v = 0; v < t.vertex_count(); ++v) {
        for (int h = start[size_t(v)]; h >= 0;) {
            fans[size_t(v)].push_back(h);
            h = t.twin(prev_halfedge(h));
            if (h == start[size_t(v)] || int(fans[size_t(v)].size()) > halfedges) break;
        }
    }
    return fans;
}

// right[h] = 1 when the corner of h's face at from(h) lies to the right of the cut (walking from
// the inner to the outer loop). Around a cut vertex, counter-clockwise, the right side runs
// from the backward cut edge to the forward one; at the cut's ends, from the fan's start to the
// forward edge and from the backward edge to the fan's end.
std::vector<char> right_of_cut(const IntrinsicTriangulation& t, const std::vector<int>& cut) {
    const std::vector<std::vector<int>> fans = vertex_fans(t);
    std::vector<char> right(size_t(3 * t.face_count()), 0);
    const size_t m = cut.size();
    for (size_t i = 0; i <= m; ++i) {
        const int v = i < m ? t.from(cut[i]) : t.to(cut[m - 1]);
        const int forward = i < m ? cut[i] : -1;
        const int backward = i > 0 ? t.twin(cut[i - 1]) : -1;
        if (i > 0 && backward < 0) fail(SMAP_ERROR_INTERNAL, "annulus cut runs along a boundary edge");
        const std::vector<int>& fan = fans[size_t(v)];
        const int F = int(fan.size());
        auto position = [&](int h) { return int(std::find(fan.begin(), fan.end(), h) - fan.begin()); };
        const int jf = forward >= 0 ? position(forward) : F;
        const int jb = backward >= 0 ? position(backward) : 0;
        if (jf > F || (forward >= 0 && jf == F) || (backward >= 0 && jb == F))
            fail(SMAP_ERROR_INTERNAL, "annulus cut is not a path of edges");
        const int end = jf >= jb ? jf : jf + F;
        for (int j = jb; j < end; ++j) right[size_t(fan[size_t(j % F)])] = 1;
    }
    return right;
}

}  // namespace

std::vector<int> shortest_cut(const IntrinsicTriangulation& t, const std::vector<char>& on_inner,
                              const std::vector<char>& on_outer) {
    const int n = t.vertex_count();
    std::vector<std::vector<int>> outgoing(static_cast<size_t>(n));
    for (int h = 0; h < 3 * t.face_count(); ++h) outgoing[size_t(t.from(h))].push_back(h);
    std::vector<double> dist(size_t(n), std::numeric_limits<double>::infinity());
    std::vector<int> parent(size_t(n), -1);  // the half-edge that reached the vertex
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (int v = 0; v < n; ++v)
        if (on_inner[size_t(v)]) {
            dist[size_t(v)] = 0.0;
            queue.push({0.0, v});
        }
    int reached = -1;
    while (!queue.empty()) {
        const double d = queue.top().first;
        const int v = queue.top().second;
        queue.pop();
        if (d > dist[size_t(v)]) continue;
        if (on_outer[size_t(v)]) {
            reached = v;
            break;
        }
        for (int h : outgoing[size_t(v)]) {
            const int w = t.to(h);
            // Boundary edges run along one loop; the cut crosses the interior.
            if (on_inner[size_t(w)] || t.twin(h) < 0) continue;
            const double nd = d + t.length(h);
            if (nd < dist[size_t(w)]) {
                dist[size_t(w)] = nd;
                parent[size_t(w)] = h;
                queue.push({nd, w});
            }
        }
    }
    if (reached < 0) fail(SMAP_ERROR_BAD_GEOMETRY, "no edge path joins the two boundary loops through interior vertices");
    std::vector<int> path;
    for (int v = reached; parent[size_t(v)] >= 0; v = t.from(parent[size_t(v)])) path.push_back(parent[size_t(v)]);
    std::reverse(path.begin(), path.end());
    return path;
}

Conjugate harmonic_conjugate(const IntrinsicTriangulation& t, const SparseMatrix& L, const Eigen::VectorXd& u,
                             const std::vector<char>& on_outer, const std::vector<int>& cut) {
    const int n = t.vertex_count();
    Conjugate r;
    const Eigen::VectorXd Lu = L * u;
    for (int i = 0; i < n; ++i)
        if (on_outer[size_t(i)]) r.period += Lu[i];
    if (!(r.period > 0.0)) fail(SMAP_ERROR_NUMERICAL, "the harmonic function has no flux across the annulus");

    // The jump as a closed edge cochain: c(h) = right(head corner) - right(tail corner) in h's
    // face, which both faces of an edge agree on.
    const std::vector<char> right = right_of_cut(t, cut);
    const int halfedges = 3 * t.face_count();
    auto jump = [&](int h) { return double(right[size_t(next_halfedge(h))]) - double(right[size_t(h)]); };
    for (int h = 0; h < halfedges; ++h)
        if (t.twin(h) >= 0 && jump(h) != -jump(t.twin(h)))
            fail(SMAP_ERROR_INTERNAL, "annulus cut marks disagree across edge (" + std::to_string(t.from(h)) + ", " +
                                          std::to_string(t.to(h)) + ")");

    // Edge weights of `L` itself (it may have clamped weights); parallel edges between one pair
    // of vertices (an intrinsic triangulation may have them) share their entry by their own
    // cotangent weights.
    struct Edge {
        int h, i, j;
        double raw;
    };
    std::vector<Edge> edges;
    std::map<std::pair<int, int>, std::pair<double, int>> pair_total;  // raw sum, count
    for (int h = 0; h < halfedges; ++h) {
        const int tw = t.twin(h);
        if (tw >= 0 && tw < h) continue;
        const Edge e{h, t.from(h), t.to(h), t.cotan_weight(h) + (tw >= 0 ? t.cotan_weight(tw) : 0.0)};
        auto& total = pair_total[{std::min(e.i, e.j), std::max(e.i, e.j)}];
        total.first += e.raw;
        total.second += 1;
        edges.push_back(e);
    }
    std::vector<double> weight(edges.size());
    for (size_t k = 0; k < edges.size(); ++k) {
        const Edge& e = edges[k];
        const auto& total = pair_total[{std::min(e.i, e.j), std::max(e.i, e.j)}];
        const double share = total.second == 1 ? 1.0 : (total.first > 0.0 && e.raw > 0.0 ? e.raw / total.first : 1.0 / total.second);
        weight[k] = -L.coeff(e.i, e.j) * share;
    }

    // Least energy sum_e w_e (v_j - v_i + P c_e)^2: (L v)_i = P sum_e w_e c_e(i -> j).
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    for (size_t k = 0; k < edges.size(); ++k) {
        const double c = jump(edges[k].h);
        if (c == 0.0) continue;
        rhs[edges[k].i] += r.period * weight[k] * c;
        rhs[edges[k].j] -= r.period * weight[k] * c;
    }
    std::vector<char> fixed(size_t(n), 0);
    fixed[0] = 1;  // v is defined up to a constant
    r.v = DirichletSystem(L, fixed, "harmonic conjugate").solve(Eigen::VectorXd::Zero(n), rhs);

    // The jump's sign follows the cut's sides; (u, v) must keep the triangles' orientation, which
    // the opposite jump (the mirror image -v) does when this one does not.
    double signed_area = 0.0;
    for (int f = 0; f < t.face_count(); ++f) {
        Vec2 p[3];
        for (int k = 0; k < 3; ++k) {
            const int h = 3 * f + k;
            p[k] = Vec2(u[t.from(h)], r.v[t.from(h)] + r.period * double(right[size_t(h)]));
        }
        const Vec2 a = p[1] - p[0], b = p[2] - p[0];
        signed_area += a.x() * b.y() - a.y() * b.x();
    }
    if (signed_area < 0.0) r.v = -r.v;

    double energy_u = 0.0, energy_v = 0.0;
    const double sign = signed_area < 0.0 ? -1.0 : 1.0;
    for (size_t k = 0; k < edges.size(); ++k) {
        const Edge& e = edges[k];
        const double du = u[e.j] - u[e.i], dv = r.v[e.j] - r.v[e.i] + sign * r.period * jump(e.h);
        energy_u += weight[k] * du * du;
        energy_v += weight[k] * dv * dv;
    }
    r.residual = std::abs(energy_v - energy_u) / energy_u;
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
