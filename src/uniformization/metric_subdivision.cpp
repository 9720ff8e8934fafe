#include "uniformization/metric_subdivision.h"

#include "core/error.h"
#include "core/numbers.h"
#include "mesh/connectivity.h"
#include "uniformization/penner_flips.h"
#include "uniformization/poincare_disk.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace smap::uniformization {

namespace {

// A vector of R^{2,1} in the basis of one face's light-like vectors, by corner.
using Coefficients = std::array<double, 3>;

using smap::Connectivity;
// Counter-clockwise around a vertex of a closed triangulation: the next outgoing half-edge.
int rotate_ccw(const PennerTriangulation& t, int h) { return t.twin[size_t(Connectivity::prev(h))]; }

// The arc of the horocycle at from(h) that h's face spans, from h counter-clockwise to the
// face's other edge there (Penner 1987: l_jk / (l_ij l_ik) in decorated lengths).
double corner_arc(const PennerTriangulation& t, int h) {
    return t.length[size_t(Connectivity::next(h))] / (t.length[size_t(h)] * t.length[size_t(Connectivity::prev(h))]);
}

// Per half-edge, where it leaves its tail's horocycle: the arc from the tail's reference
// half-edge, counter-clockwise. The horocycles belong to the decorated surface, not to a
// triangulation, so positions carried through flips stay comparable with the mesh's.
struct Signposts {
    std::vector<double> position;   // per half-edge
    std::vector<double> horocycle;  // per vertex: the length of the whole horocycle
};

Signposts signposts_of(const PennerTriangulation& m, int vertex_count) {
    Signposts s;
    s.position.assign(m.twin.size(), 0.0);
    s.horocycle.assign(size_t(vertex_count), 0.0);
    std::vector<char> done(static_cast<size_t>(vertex_count), 0);
    for (int start = 0; start < int(m.twin.size()); ++start) {
        const int v = m.from(start);
        if (done[size_t(v)]) continue;
        done[size_t(v)] = 1;
        double arc = 0.0;
        int h = start;
        size_t guard = 0;
        do {
            s.position[size_t(h)] = arc;
            arc += corner_arc(m, h);
            h = rotate_ccw(m, h);
            if (h < 0 || ++guard > m.twin.size())
                fail(SMAP_ERROR_WRONG_TOPOLOGY, "metric subdivision: the surface is not closed at vertex " + std::to_string(v));
        } while (h != start);
        s.horocycle[size_t(v)] = arc;
    }
    return s;
}

// Replays the solver's flips (penner_flips.h: afterwards f = (l, j, k), g = (k, i, l)), giving
// the two new half-edges their horocyclic positions next to the edges they follow.
void replay_flips(PennerTriangulation& t, Signposts& s, const std::vector<int>& sequence) {
    for (size_t r = 0; r < sequence.size(); ++r) {
        const int h = sequence[r];
        const int th = h >= 0 && h < int(t.twin.size()) ? t.twin[size_t(h)] : -1;
        FlipRecord record;
        if (th < 0) fail(SMAP_ERROR_NUMERICAL, "metric subdivision: flip " + std::to_string(r) + " names no interior edge");
        const int f = h / 3, c = h % 3, g = th / 3, m = th % 3;
        const double at_jk = s.position[size_t(3 * f + (c + 1) % 3)], at_ki = s.position[size_t(3 * f + (c + 2) % 3)];
        const double at_il = s.position[size_t(3 * g + (m + 1) % 3)], at_lj = s.position[size_t(3 * g + (m + 2) % 3)];
        if (!ptolemy_flip(t, h, record))
            fail(SMAP_ERROR_NUMERICAL, "metric subdivision: flip " + std::to_string(r) + " of the solver cannot be replayed");
        s.position[size_t(3 * f)] = at_lj;
        s.position[size_t(3 * f + 1)] = at_jk;
        s.position[size_t(3 * g)] = at_ki;
        s.position[size_t(3 * g + 1)] = at_il;
        s.position[size_t(3 * f + 2)] = at_ki + corner_arc(t, 3 * g);  // k -> l follows k -> i
        s.position[size_t(3 * g + 2)] = at_lj + corner_arc(t, 3 * f);  // l -> k follows l -> j
    }
}

// Penner length of the edge joining corners a != b of face f.
double length_between(const PennerTriangulation& t, int f, int a, int b) {
    return t.length[size_t(3 * f + ((a + 1) % 3 == b ? a : b))];
}

// Minkowski inner product in face f's basis: <v_a, v_b> = -l_ab^2 / 2, <v_a, v_a> = 0.
double inner(const PennerTriangulation& t, int f, const Coefficients& x, const Coefficients& y) {
    double sum = 0.0;
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
            if (a != b) {
                const double l = length_between(t, f, a, b);
                sum -= 0.5 * l * l * x[size_t(a)] * y[size_t(b)];
            }
    return sum;
}

Coefficients cross(const Coefficients& a, const Coefficients& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Coefficients& a, const Coefficients& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Traces the edges of T over the mesh M (both decorated at the metric's u).
class Tracer {
public:
    Tracer(const PennerTriangulation& m, const Signposts& ms, const std::vector<double>& u)
        : m_(m), ms_(ms), scale_(u.size()), outgoing_(u.size()) {
        for (size_t v = 0; v < u.size(); ++v) scale_[v] = std::exp(u[v]);
        for (int h = 0; h < int(m.twin.size()); ++h) outgoing_[size_t(m.from(h))].push_back(h);
    }

    // Edge h of t, with tail position `theta` on its horocycle. Sets `along` to the mesh
    // half-edge it runs on when it is a mesh edge (no crossings), else -1.
    TracedEdge trace(const PennerTriangulation& t, int h, double theta, int& along) const {
        const int a = t.from(h), d = t.to(h);
        TracedEdge edge{a, d, {}, h / 3, t.twin[size_t(h)] / 3};
        along = -1;
        // The mesh corner at a whose arc holds theta: the outgoing half-edge closest before it.
        const double horocycle = ms_.horocycle[size_t(a)];
        int first = -1;
        double offset = horocycle;
        for (int y : outgoing_[size_t(a)]) {
            double o = std::fmod(theta - ms_.position[size_t(y)], horocycle);
            if (o < 0.0) o += horocycle;
            if (o < offset) offset = o, first = y;
        }
        if (first < 0) fail(SMAP_ERROR_NUMERICAL, "metric subdivision: vertex " + std::to_string(a) + " has no edges");
        const double arc = corner_arc(m_, first), tie = 1e-10 * horocycle;
        const int following = rotate_ccw(m_, first);
        if (offset <= tie && m_.to(first) == d) {
            along = first;
            return edge;
        }
        if (arc - offset <= tie && m_.to(following) == d) {
            along = following;
            return edge;
        }

        // First face: the geodesic from corner k leaves through the opposite side at the ray
        // (1 - tau) v_b / l_ab^2 + tau v_c / l_ac^2, tau the fraction of the corner's arc.
        int face = first / 3, exit = Connectivity::next(first);
        const int k = first % 3;
        const double tau = std::clamp(offset / arc, 0.0, 1.0);
        const double l_ab = m_.length[size_t(first)], l_ca = m_.length[size_t(Connectivity::prev(first))];
        Coefficients start = {0.0, 0.0, 0.0}, p = start, r = start;
        start[size_t(k)] = p[size_t(k)] = 1.0;
        r[size_t((k + 1) % 3)] = (1.0 - tau) / (l_ab * l_ab);
        r[size_t((k + 2) % 3)] = tau / (l_ca * l_ca);
        const double span = t.length[size_t(h)];
        record(edge, face, exit, r, start, span);
        for (size_t steps = 0;; ++steps) {
            const int across = m_.twin[size_t(exit)];
            if (across < 0 || steps > m_.twin.size())
                fail(SMAP_ERROR_NUMERICAL, "metric subdivision: the trace of the metric's edge (" + std::to_string(a) + ", " +
                                               std::to_string(d) + ") over the mesh does not arrive");
            // Quad: this face's side P -> Q (corner i to i + 1, apex K) and the face beyond,
            // G = (Q, P, X) from its corner j.
            const int i = exit % 3, P = i, Q = (i + 1) % 3, K = (i + 2) % 3;
            const int g = across / 3, j = across % 3;
            const double l_pq = m_.length[size_t(exit)], l_qk = m_.length[size_t(3 * face + Q)];
            const double l_kp = m_.length[size_t(3 * face + K)];
            const double l_px = m_.length[size_t(3 * g + (j + 1) % 3)], l_xq = m_.length[size_t(3 * g + (j + 2) % 3)];
            // v_X = alpha v_P + beta v_Q + gamma v_K: <v_X, v_P> = -l_px^2 / 2, <v_X, v_Q> =
            // -l_xq^2 / 2, <v_X, v_X> = 0, on the far side of the plane of P and Q (gamma < 0).
            const double gamma = -(l_px * l_xq) / (l_kp * l_qk);
            const double alpha = (l_xq * l_xq - gamma * l_qk * l_qk) / (l_pq * l_pq);
            const double beta = (l_px * l_px - gamma * l_kp * l_kp) / (l_pq * l_pq);
            Coefficients x = {0.0, 0.0, 0.0};
            x[size_t(P)] = alpha, x[size_t(Q)] = beta, x[size_t(K)] = gamma;
            // The geodesic is the plane through the origin, p and r; which side X is on.
            const Coefficients normal = cross(p, r);
            const double sP = normal[size_t(P)], sQ = normal[size_t(Q)], sX = dot(normal, x);
            const int X = m_.faces[size_t(g)][size_t((j + 2) % 3)];
            if (X == d && std::abs(sX) <= 1e-9 * std::max(std::abs(sP), std::abs(sQ))) return edge;
            const bool through_px = sX == 0.0 || (sX > 0.0) == (sQ > 0.0);
            // Into G's basis: v_K = (v_X - alpha v_P - beta v_Q) / gamma.
            const int gP = (j + 1) % 3, gQ = j, gX = (j + 2) % 3;
            auto into_g = [&](const Coefficients& w) {
                Coefficients out;
                out[size_t(gP)] = w[size_t(P)] - w[size_t(K)] * alpha / gamma;
                out[size_t(gQ)] = w[size_t(Q)] - w[size_t(K)] * beta / gamma;
                out[size_t(gX)] = w[size_t(K)] / gamma;
                return out;
            };
            start = into_g(start);
            p = into_g(r);
            r = {0.0, 0.0, 0.0};
            if (through_px) {
                const double mu = sX, nu = -sP, sum = mu + nu;
                r[size_t(gP)] = mu / sum, r[size_t(gX)] = nu / sum;
                exit = 3 * g + gP;
            } else {
                const double mu = sQ, nu = -sX, sum = mu + nu;
                r[size_t(gX)] = mu / sum, r[size_t(gQ)] = nu / sum;
                exit = 3 * g + gX;
            }
            face = g;
            record(edge, face, exit, r, start, span);
        }
    }

private:
    // The crossing at r of mesh half-edge `exit` of `face`: t along it in the mesh's own
    // lengths (v_i = e^{u_i} v_i^0), s along the traced edge in its own decorated triangle, from
    // r = sigma v_a + omega v_d: <r, v_a> = omega <v_d, v_a>, <r, r> = 2 sigma omega <v_a, v_d>.
    void record(TracedEdge& edge, int face, int exit, const Coefficients& r, const Coefficients& start, double span) const {
        const int tail = exit % 3, head = (tail + 1) % 3;
        const double w_tail = r[size_t(tail)] * scale_[size_t(m_.from(exit))];
        const double w_head = r[size_t(head)] * scale_[size_t(m_.to(exit))];
        const double t = w_head / (w_tail + w_head);
        const double inner_ad = -0.5 * span * span;
        const double omega = inner(m_, face, r, start) / inner_ad;
        const double sigma = inner(m_, face, r, r) / (2.0 * omega * inner_ad);
        const double s = omega / (sigma + omega);
        if (!(t > 0.0 && t < 1.0 && s > 0.0 && s < 1.0))
            fail(SMAP_ERROR_NUMERICAL, "metric subdivision: the metric's edge (" + std::to_string(edge.from) + ", " +
                                           std::to_string(edge.to) + ") crosses a mesh edge at a vertex");
        edge.crossings.push_back({exit, t, s});
    }

    const PennerTriangulation& m_;
    const Signposts& ms_;
    std::vector<double> scale_;  // e^{u} per vertex
    std::vector<std::vector<int>> outgoing_;
};

void scale_by(PennerTriangulation& t, const std::vector<double>& u) {
    for (int h = 0; h < int(t.length.size()); ++h)
        t.length[size_t(h)] *= std::exp(0.5 * (u[size_t(t.from(h))] + u[size_t(t.to(h))]));
}

// The metric on the refined mesh: each face lies in one triangle of T, laid out in the model
// geometry; its corners are points of that triangle by their weights (barycentric_point).
void measure_on_refinement(const CommonSubdivision& refinement, const PennerTriangulation& t, UniformizationMetric& out) {
    const Mesh& mesh = refinement.mesh;
    const Geometry geometry = out.geometry;
    out.halfedge_length.assign(3 * mesh.faces.size(), 0.0);
    for (size_t rf = 0; rf < mesh.faces.size(); ++rf) {
        const int f = rf < refinement.intrinsic_face.size() ? refinement.intrinsic_face[rf] : -1;
        if (f < 0) fail(SMAP_ERROR_NUMERICAL, "metric subdivision: refined face " + std::to_string(rf) + " lies in no triangle");
        const Face& corners = t.faces[size_t(f)];
        if (corners[0] == corners[1] || corners[1] == corners[2] || corners[2] == corners[0])
            fail(SMAP_ERROR_NUMERICAL, "metric subdivision: triangle " + std::to_string(f) +
                                           " of the Delaunay triangulation has a repeated vertex");
        std::array<double, 3> l;
        for (int k = 0; k < 3; ++k) {
            const double penner = t.length[size_t(3 * f + k)];
            l[size_t(k)] = geometry == Geometry::Euclidean ? penner : 2.0 * std::asinh(0.5 * penner);
        }
        std::array<double, 3> angle;
        if (!triangle_angles(geometry, l, angle))
            fail(SMAP_ERROR_NUMERICAL, "metric subdivision: triangle " + std::to_string(f) + " of the Delaunay triangulation is degenerate");
        const Complex A = 0.0, B = geometry == Geometry::Euclidean ? l[0] : disk_radius_of_distance(l[0]);
        const std::array<Complex, 3> triangle = {A, B, place_third_vertex(geometry, A, B, l[2], angle[0])};
        std::array<Complex, 3> at;
        for (int k = 0; k < 3; ++k) {
            const size_t v = size_t(mesh.faces[rf][size_t(k)]);
            std::array<double, 3> weight = {0.0, 0.0, 0.0};
            for (int e = 0; e < 3; ++e) {
                const double w = refinement.intrinsic_weights[v][size_t(e)];
                if (w == 0.0) continue;
                const auto slot = std::find(corners.begin(), corners.end(), refinement.intrinsic_vertices[v][size_t(e)]);
                if (slot == corners.end())
                    fail(SMAP_ERROR_NUMERICAL, "metric subdivision: refined vertex " + std::to_string(v) + " is not in triangle " +
                                                   std::to_string(f) + " of the Delaunay triangulation");
                weight[size_t(slot - corners.begin())] += w;
            }
            at[size_t(k)] = barycentric_point(geometry, triangle, weight);
        }
        for (int k = 0; k < 3; ++k)
            out.halfedge_length[3 * rf + size_t(k)] = model_distance(geometry, at[size_t(k)], at[size_t((k + 1) % 3)]);
    }
}

}  // namespace

MetricSubdivision subdivide_for_metric(const Mesh& mesh, const UniformizationMetric& metric, double tolerance) {
    if (metric.u.size() != mesh.positions.size())
        fail(SMAP_ERROR_SIZE_MISMATCH, "metric subdivision: the metric has " + std::to_string(metric.u.size()) +
                                           " scale factors for " + std::to_string(mesh.vertex_count()) + " vertices");
    PennerTriangulation m = penner_triangulation(mesh);
    scale_by(m, metric.u);
    const Signposts ms = signposts_of(m, mesh.vertex_count());
    PennerTriangulation t = m;
    Signposts ts = ms;
    replay_flips(t, ts, metric.flip_sequence);

    const Tracer tracer(m, ms, metric.u);
    std::vector<TracedEdge> edges;
    std::vector<int> uncut_face_in(mesh.faces.size(), -1);
    for (int h = 0; h < int(t.twin.size()); ++h) {
        if (t.twin[size_t(h)] < h) continue;
        int along = -1;
        edges.push_back(tracer.trace(t, h, ts.position[size_t(h)], along));
        if (along >= 0) {
            uncut_face_in[size_t(along / 3)] = h / 3;
            uncut_face_in[size_t(m.twin[size_t(along)] / 3)] = t.twin[size_t(h)] / 3;
        }
    }

    MetricSubdivision out;
    out.refinement = common_subdivision(mesh, edges, uncut_face_in);
    UniformizationMetric& result = out.metric;
    result = metric;
    result.inexact_edges.clear();
    result.flip_sequence.clear();
    result.u = out.refinement.interpolate(metric.u);
    measure_on_refinement(out.refinement, t, result);
    const Mesh& refined = out.refinement.mesh;
    const std::vector<double> sums = vertex_angle_sums(refined, result.geometry, result.halfedge_length);
    result.residual = 0.0;
    for (double sum : sums) result.residual = std::max(result.residual, std::abs(2.0 * kPi - sum));
    if (!std::isfinite(result.residual)) result.residual = std::numeric_limits<double>::infinity();
    result.degenerate_faces = 0;
    for (size_t f = 0; f < refined.faces.size(); ++f) {
        std::array<double, 3> angle;
        if (!triangle_angles(result.geometry, {result.halfedge_length[3 * f], result.halfedge_length[3 * f + 1],
                                               result.halfedge_length[3 * f + 2]}, angle))
            ++result.degenerate_faces;
    }
    // Each refined vertex's angle sum adds up a few of its cells' angles: rounding, not a failure.
    const double slack = 64.0 * std::numeric_limits<double>::epsilon() * 2.0 * kPi;
    result.converged = metric.solver_residual <= tolerance && result.residual <= tolerance + slack && result.degenerate_faces == 0;
    result.total_area = metric_area(refined, result.geometry, result.halfedge_length);
    return out;
}

}  // namespace smap::uniformization
