#include "mesh/intrinsic_triangulation.h"

#include "core/error.h"
#include "core/numbers.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace smap {

namespace {


// Angle opposite side c in a triangle with sides a, b, c (clamped law of cosines).
double angle_opposite(double a, double b, double c) {
    const double q = (a * a + b * b - c * c) / (2.0 * a * b);
    return std::acos(std::clamp(q, -1.0, 1.0));
}

// Cotangent of the angle opposite c, from lengths (Heron for the area, 4A cot = a^2 + b^2 - c^2).
double cotangent_opposite(double a, double b, double c) {
    const double s = 0.5 * (a + b + c);
    const double area2 = s * (s - a) * (s - b) * (s - c);
    const double area = area2 > 0.0 ? std::sqrt(area2) : 0.0;
    if (!(area > 0.0)) return 0.0;
    return (a * a + b * b - c * c) / (4.0 * area);
}

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Third corner of a triangle on the left of p -> q with |p r| = a and |q r| = b.
Vec2 left_apex(const Vec2& p, const Vec2& q, double a, double b) {
    const Vec2 d = q - p;
    const double c = d.norm();
    const double x = (a * a - b * b + c * c) / (2.0 * c);
    const double y = std::sqrt(std::max(0.0, a * a - x * x));
    const Vec2 e = d / c;
    return p + x * e + y * Vec2(-e.y(), e.x());
}

int next_h(int h) { return h - h % 3 + (h % 3 + 1) % 3; }
int prev_h(int h) { return h - h % 3 + (h % 3 + 2) % 3; }

}  // namespace

IntrinsicTriangulation::IntrinsicTriangulation(const Mesh& mesh, const Connectivity& c)
    : mesh_(&mesh), mesh_connectivity_(&c), faces_(mesh.faces) {
    const size_t hc = 3 * mesh.faces.size();
    twin_.resize(hc);
    length_.resize(hc);
    mesh_halfedge_.resize(hc);
    for (size_t h = 0; h < hc; ++h) {
        twin_[h] = c.opposite(int(h));
        length_[h] = (mesh.positions[size_t(c.to(int(h)))] - mesh.positions[size_t(c.from(int(h)))]).norm();
        mesh_halfedge_[h] = int(h);
    }
    // Signposts of the mesh half-edges: cumulative corner angles counter-clockwise from each
    // vertex's first outgoing half-edge (the boundary one at boundary vertices).
    mesh_signpost_.assign(hc, 0.0);
    vertex_angle_sum_.assign(size_t(mesh.vertex_count()), 0.0);
    for (int v = 0; v < mesh.vertex_count(); ++v) {
        double angle = 0.0;
        c.for_each_outgoing(v, [&](int h) {
            mesh_signpost_[size_t(h)] = angle;
            angle += corner_angle(h);
        });
        vertex_angle_sum_[size_t(v)] = angle;
    }
    signpost_ = mesh_signpost_;
}

double IntrinsicTriangulation::corner_angle(int h) const {
    // At from(h): between h (length a) and prev(h) reversed (length b), opposite next(h).
    return angle_opposite(length_[size_t(h)], length_[size_t(prev_h(h))], length_[size_t(next_h(h))]);
}

double IntrinsicTriangulation::cotan_weight(int h) const {
    return 0.5 * cotangent_opposite(length_[size_t(next_h(h))], length_[size_t(prev_h(h))], length_[size_t(h)]);
}

bool IntrinsicTriangulation::is_delaunay(int h) const {
    const int t = twin_[size_t(h)];
    if (t < 0) return true;
    // Opposite angles: at the apex of h's face and at the apex of the twin's face.
    const double cot_a = cotangent_opposite(length_[size_t(next_h(h))], length_[size_t(prev_h(h))], length_[size_t(h)]);
    const double cot_b = cotangent_opposite(length_[size_t(next_h(t))], length_[size_t(prev_h(t))], length_[size_t(t)]);
    // cot a + cot b >= 0 is a + b <= pi; the slack keeps co-circular quads from flipping back and forth.
    return cot_a + cot_b >= -1e-12 * (1.0 + std::abs(cot_a) + std::abs(cot_b));
}

void IntrinsicTriangulation::flip(int h) {
    // Quad: face f = (i, j, k) with h = i -> j at corner c, face g = (j, i, l) with the twin at
    // corner m. After the flip f = (l, j, k) and g = (k, i, l), the new edge k -> l at corner 2 of
    // f (as uniformization's Ptolemy flips lay them out).
    const int th = twin_[size_t(h)];
    const int f = h / 3, c = h % 3, g = th / 3, m = th % 3;
    const int h_jk = 3 * f + (c + 1) % 3, h_ki = 3 * f + (c + 2) % 3;
    const int t_il = 3 * g + (m + 1) % 3, t_lj = 3 * g + (m + 2) % 3;
    const int i = faces_[size_t(f)][size_t(c)], j = faces_[size_t(f)][size_t((c + 1) % 3)];
    const int k = faces_[size_t(f)][size_t((c + 2) % 3)], l = faces_[size_t(g)][size_t((m + 2) % 3)];
    const double L_ij = length_[size_t(h)], L_jk = length_[size_t(h_jk)], L_ki = length_[size_t(h_ki)];
    const double L_il = length_[size_t(t_il)], L_lj = length_[size_t(t_lj)];
    // Unfold: i at the origin, j on the x axis, k above, l below.
    const Vec2 pi(0.0, 0.0), pj(L_ij, 0.0);
    const Vec2 pk = left_apex(pi, pj, L_ki, L_jk);
    const Vec2 pl = left_apex(pj, pi, L_lj, L_il);
    const double L_kl = (pk - pl).norm();
    // Signposts of the new edge: at k, counter-clockwise past k -> i by the angle (i k l); at l,
    // past l -> j by the angle (j l k).
    const double angle_k = angle_opposite(L_ki, L_kl, L_il);
    const double angle_l = angle_opposite(L_lj, L_kl, L_jk);
    const double sp_k = std::fmod(signpost_[size_t(h_ki)] + angle_k, vertex_angle_sum_[size_t(k)]);
    const double sp_l = std::fmod(signpost_[size_t(t_lj)] + angle_l, vertex_angle_sum_[size_t(l)]);

    struct Half {
        int twin;
        double length, signpost;
        int mesh_halfedge;
    };
    auto save = [&](int x) { return Half{twin_[size_t(x)], length_[size_t(x)], signpost_[size_t(x)], mesh_halfedge_[size_t(x)]}; };
    const Half lj = save(t_lj), jk = save(h_jk), ki = save(h_ki), il = save(t_il);
    faces_[size_t(f)] = {l, j, k};
    faces_[size_t(g)] = {k, i, l};
    auto put = [&](int slot, const Half& x) {
        twin_[size_t(slot)] = x.twin;
        if (x.twin >= 0) twin_[size_t(x.twin)] = slot;
        length_[size_t(slot)] = x.length;
        signpost_[size_t(slot)] = x.signpost;
        mesh_halfedge_[size_t(slot)] = x.mesh_halfedge;
    };
    put(3 * f, lj);
    put(3 * f + 1, jk);
    put(3 * g, ki);
    put(3 * g + 1, il);
    const int kl = 3 * f + 2, lk = 3 * g + 2;
    twin_[size_t(kl)] = lk;
    twin_[size_t(lk)] = kl;
    length_[size_t(kl)] = length_[size_t(lk)] = L_kl;
    signpost_[size_t(kl)] = sp_k;
    signpost_[size_t(lk)] = sp_l;
    find_mesh_halfedge(kl);
    mesh_halfedge_[size_t(lk)] = mesh_halfedge_[size_t(kl)] >= 0 ? mesh_connectivity_->opposite(mesh_halfedge_[size_t(kl)]) : -1;
    ++flips_;
}

// A flip can restore a mesh edge (flipping it away and back): recognise it by its end, its
// direction and its length, so that it is not traced along a mesh edge.
void IntrinsicTriangulation::find_mesh_halfedge(int h) {
    mesh_halfedge_[size_t(h)] = -1;
    const int a = from(h), b = to(h);
    const double full = vertex_angle_sum_[size_t(a)];
    mesh_connectivity_->for_each_outgoing(a, [&](int e) {
        if (mesh_connectivity_->to(e) != b) return;
        double d = std::abs(mesh_signpost_[size_t(e)] - signpost_[size_t(h)]);
        d = std::min(d, full - d);
        const double len = (mesh_->positions[size_t(b)] - mesh_->positions[size_t(a)]).norm();
        if (d < 1e-9 && std::abs(len - length_[size_t(h)]) <= 1e-9 * len) mesh_halfedge_[size_t(h)] = e;
    });
}

int IntrinsicTriangulation::flip_to_delaunay() {
    const int before = flips_;
    std::vector<int> stack;
    stack.reserve(twin_.size());
    for (int h = 0; h < int(twin_.size()); ++h)
        if (twin_[size_t(h)] > h) stack.push_back(h);
    // Each flip increases the Delaunay energy, so the loop ends; the cap only guards against a
    // rounding cycle, after which the triangulation is still valid, only not perfectly Delaunay.
    const long long cap = 100LL * (long long)twin_.size() + 1000;
    long long steps = 0;
    // Flips that would leave a vertex of degree 2 are refused: at a sharp cone (a tip whose angle
    // sum is small) the Delaunay triangulation can fold two triangles around the vertex, and any
    // harmonic map with non-negative weights then puts it on the segment between its two
    // neighbours, collapsing both triangles. Such an edge keeps its (negative) weight.
    std::vector<int> degree(size_t(vertex_count()), 0);
    for (int h = 0; h < int(twin_.size()); ++h) {
        ++degree[size_t(from(h))];
        if (twin_[size_t(h)] < 0) ++degree[size_t(to(h))];
    }
    while (!stack.empty() && steps++ < cap) {
        const int h = stack.back();
        stack.pop_back();
        const int t = twin_[size_t(h)];
        if (t < 0 || h / 3 == t / 3 || is_delaunay(h)) continue;
        // A quad glued to itself (a vertex of degree 1 inside) cannot flip.
        bool self_glued = false;
        for (int o : {twin_[size_t(next_h(h))], twin_[size_t(prev_h(h))], twin_[size_t(next_h(t))], twin_[size_t(prev_h(t))]})
            if (o >= 0 && (o / 3 == h / 3 || o / 3 == t / 3)) self_glued = true;
        if (self_glued) continue;
        const int i = from(h), j = to(h);
        if (degree[size_t(i)] <= 3 || degree[size_t(j)] <= 3) continue;
        const int k = faces_[size_t(h / 3)][size_t((h % 3 + 2) % 3)], l = faces_[size_t(t / 3)][size_t((t % 3 + 2) % 3)];
        --degree[size_t(i)], --degree[size_t(j)], ++degree[size_t(k)], ++degree[size_t(l)];
        const int f = h / 3, g = t / 3;
        flip(h);
        for (int x : {3 * f, 3 * f + 1, 3 * g, 3 * g + 1}) stack.push_back(x);
    }
    return flips_ - before;
}

SparseMatrix IntrinsicTriangulation::cotan_laplacian() const {
    return assemble_laplacian(vertex_count(), [&](auto&& emit) {
        for (int h = 0; h < int(twin_.size()); ++h) emit(from(h), to(h), cotan_weight(h));
    });
}

std::vector<double> IntrinsicTriangulation::vertex_areas() const {
    std::vector<double> area(size_t(vertex_count()), 0.0);
    for (size_t f = 0; f < faces_.size(); ++f) {
        const double a = length_[3 * f], b = length_[3 * f + 1], c = length_[3 * f + 2];
        const double s = 0.5 * (a + b + c);
        const double q = s * (s - a) * (s - b) * (s - c);
        const double third = q > 0.0 ? std::sqrt(q) / 3.0 : 0.0;
        for (int v : faces_[f]) area[size_t(v)] += third;
    }
    return area;
}

std::vector<IntrinsicTriangulation::Crossing> IntrinsicTriangulation::trace(int h) const {
    std::vector<Crossing> out;
    if (mesh_halfedge_[size_t(h)] >= 0) return out;
    const Connectivity& mc = *mesh_connectivity_;
    const Mesh& mesh = *mesh_;
    const int a = from(h), b = to(h);
    const double theta = signpost_[size_t(h)];
    auto edge_length = [&](int e) { return (mesh.positions[size_t(mc.to(e))] - mesh.positions[size_t(mc.from(e))]).norm(); };
    auto fail_trace = [&](const std::string& why) {
        fail(SMAP_ERROR_NUMERICAL, "intrinsic edge (" + std::to_string(a) + ", " + std::to_string(b) +
                                       ") could not be traced over the mesh: " + why);
    };
    // The mesh corner at a whose wedge holds the direction.
    int start = -1;
    double best_gap = 1e300;
    mc.for_each_outgoing(a, [&](int e) {
        const double lo = mesh_signpost_[size_t(e)];
        const double wedge = angle_opposite(edge_length(e), edge_length(prev_h(e)), edge_length(next_h(e)));
        const double gap = theta < lo ? lo - theta : (theta > lo + wedge ? theta - lo - wedge : 0.0);
        if (gap < best_gap) best_gap = gap, start = e;
    });
    if (start < 0) fail_trace("no mesh face at its tail");
    // Unfold the start face: a at the origin, start along +x.
    const double wedge = angle_opposite(edge_length(start), edge_length(prev_h(start)), edge_length(next_h(start)));
    const double phi = std::clamp(theta - mesh_signpost_[size_t(start)], 0.0, wedge);
    const Vec2 origin(0.0, 0.0);
    const Vec2 direction(std::cos(phi), std::sin(phi));
    Vec2 P(edge_length(start), 0.0);  // to(start)
    Vec2 Q = edge_length(prev_h(start)) * Vec2(std::cos(wedge), std::sin(wedge));  // apex
    // The ray leaves the start face through next(start) = P -> Q.
    std::vector<int> crossed;
    std::vector<std::array<Vec2, 2>> crossed_at;
    int x = next_h(start);
    const double reach = 4.0 * length_[size_t(h)];
    Vec2 end(0.0, 0.0);
    for (size_t step = 0;; ++step) {
        if (step > 4 * size_t(mc.face_count()) + 16) fail_trace("the walk does not end");
        crossed.push_back(x);
        crossed_at.push_back({P, Q});
        const int y = mc.opposite(x);
        if (y < 0) fail_trace("it runs into the boundary at mesh edge (" + std::to_string(mc.from(x)) + ", " +
                              std::to_string(mc.to(x)) + ")");
        // Face of y: y runs Q -> P; its apex R lies on the left of Q -> P.
        const Vec2 R = left_apex(Q, P, edge_length(prev_h(y)), edge_length(next_h(y)));
        const int r = mc.apex(y);
        const double sR = cross2(direction, R - origin);
        const double along = direction.dot(R - origin);
        if (r == b && std::abs(along - length_[size_t(h)]) <= 1e-6 * length_[size_t(h)] &&
            std::abs(sR) <= 1e-6 * length_[size_t(h)]) {
            end = R;
            break;
        }
        if (along > reach) fail_trace("it passes its end");
        // Exit through R -> Q (prev(y)) when R is on P's side of the ray, else through P -> R
        // (next(y)); (P, Q) stay the unfolded from(x) and to(x).
        const double sP = cross2(direction, P - origin);
        if ((sR > 0.0) == (sP > 0.0)) {
            x = prev_h(y);
            P = R;
        } else {
            x = next_h(y);
            Q = R;
        }
    }
    // The edge is the straight segment from the origin to the unfolded end: cut each crossed
    // mesh edge with it (both ends exact, so crossings of neighbouring edges stay ordered).
    const Vec2 d = end - origin;
    out.reserve(crossed.size());
    for (size_t q = 0; q < crossed.size(); ++q) {
        const Vec2& p0 = crossed_at[q][0];
        const Vec2& p1 = crossed_at[q][1];
        const double den = cross2(d, p1 - p0);
        if (den == 0.0) fail_trace("it runs along a mesh edge");
        const double t = cross2(origin - p0, d) / -den;
        const double s = cross2(p0 - origin, p1 - p0) / den;
        out.push_back({crossed[q], std::clamp(t, 1e-15, 1.0 - 1e-15), std::clamp(s, 1e-15, 1.0 - 1e-15)});
    }
    return out;
}

}  // namespace smap
