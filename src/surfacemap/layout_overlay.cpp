#include "surfacemap/layout_overlay.h"

#include "mesh/predicates.h"

#include <algorithm>
#include <cmath>

namespace smap::surfacemap {

namespace {

using Point2 = Eigen::Vector2d;

Vec3 lifted(const Point2& p) { return Vec3(p.x(), p.y(), 1.0); }

// The exact side of the line through p and q (indices pi, qi) that x lies on, a point on the
// line counted left of the line oriented from its smaller index (the sphere's rule).
int line_side(const Point2& p, int pi, const Point2& q, int qi, const Point2& x) {
    if (pi < qi) {
        const int r = orientation(lifted(p), lifted(q), lifted(x));
        return r == 0 ? 1 : r;
    }
    const int r = orientation(lifted(q), lifted(p), lifted(x));
    return r == 0 ? -1 : -r;
}

// x strictly inside the triangle as far as its sides off the curves say.
bool inside(const LayoutTriangle& t, const Point2& x) {
    for (int k = 0; k < 3; ++k) {
        const int k1 = (k + 1) % 3;
        if (t.edge_loop[size_t(k)] < 0 &&
            line_side(t.corner[size_t(k)], t.vertex[size_t(k)], t.corner[size_t(k1)], t.vertex[size_t(k1)], x) <= 0)
            return false;
    }
    return true;
}

// A direction out of a corner on a curve: along the curve forwards (the least angle, the
// patch being on its left), into the patch, or along it backwards (the greatest).
struct Direction {
    int kind;  // 0 forwards, 1 into the patch, 2 backwards
    Point2 d;
};
bool before(const Direction& x, const Direction& y) {
    if (x.kind != y.kind) return x.kind < y.kind;
    return x.kind == 1 && x.d.x() * y.d.y() - x.d.y() * y.d.x() > 0.0;
}
// The angle of triangle `t` at its corner k, from its side to the next corner to its side
// from the previous one.
std::array<Direction, 2> angle_at(const LayoutTriangle& t, int k) {
    const int next = (k + 1) % 3, previous = (k + 2) % 3;
    return {Direction{t.edge_loop[size_t(k)] >= 0 ? 0 : 1, t.corner[size_t(next)] - t.corner[size_t(k)]},
            Direction{t.edge_loop[size_t(previous)] >= 0 ? 2 : 1, t.corner[size_t(previous)] - t.corner[size_t(k)]}};
}

bool same_fraction(double u, double v) { return std::abs(u - v) < kSameLoopFraction; }

}  // namespace

bool layout_cell(const LayoutTriangle& a, const LayoutTriangle& b, std::vector<OverlayPoint>& cell) {
    // Source corners.
    for (int k = 0; k < 3; ++k) {
        bool in = false;
        const int l = a.loop[size_t(k)];
        if (l < 0) {
            in = inside(b, a.corner[size_t(k)]);
        } else {
            bool at_corner = false;
            for (int j = 0; j < 3 && !at_corner; ++j)
                if (b.loop[size_t(j)] == l && same_fraction(b.u[size_t(j)], a.u[size_t(k)])) {
                    at_corner = true;
                    const std::array<Direction, 2> x = angle_at(a, k), y = angle_at(b, j);
                    in = before(x[0], y[1]) && before(y[0], x[1]);
                }
            for (int j = 0; j < 3 && !at_corner && !in; ++j)
                in = b.edge_loop[size_t(j)] == l && b.edge_from[size_t(j)] < a.u[size_t(k)] &&
                     a.u[size_t(k)] < b.edge_to[size_t(j)];
        }
        if (!in) continue;
        Vec3 bary = Vec3::Zero();
        bary[k] = 1.0;
        cell.push_back({{0, a.vertex[size_t(k)], 0, 0, 0}, bary});
    }
    // Target corners.
    for (int j = 0; j < 3; ++j) {
        const int l = b.loop[size_t(j)];
        const OverlayKey key{1, b.vertex[size_t(j)], 0, 0, 0};
        if (l >= 0) {
            bool at_corner = false;
            for (int k = 0; k < 3; ++k)
                at_corner = at_corner || (a.loop[size_t(k)] == l && same_fraction(a.u[size_t(k)], b.u[size_t(j)]));
            if (at_corner) continue;
            for (int k = 0; k < 3; ++k) {
                if (a.edge_loop[size_t(k)] != l) continue;
                const double from = a.edge_from[size_t(k)], to = a.edge_to[size_t(k)], v = b.u[size_t(j)];
                if (!(from < v && v < to)) continue;
                const double along = (v - from) / (to - from);
                Vec3 bary = Vec3::Zero();
                bary[k] = 1.0 - along;
                bary[(k + 1) % 3] = along;
                cell.push_back({key, bary});
            }
            continue;
        }
        const Point2& x = b.corner[size_t(j)];
        if (!inside(a, x)) continue;
        const Point2 e1 = a.corner[1] - a.corner[0], e2 = a.corner[2] - a.corner[0], d = x - a.corner[0];
        const double det = e1.x() * e2.y() - e1.y() * e2.x();
        const double b1 = (d.x() * e2.y() - d.y() * e2.x()) / det, b2 = (e1.x() * d.y() - e1.y() * d.x()) / det;
        const Vec3 bary(1.0 - b1 - b2, b1, b2);
        if (bary.minCoeff() < -1e-9) return false;
        cell.push_back({key, bary});
    }
    // Crossings of the sides off the curves.
    for (int k = 0; k < 3; ++k) {
        const int k1 = (k + 1) % 3;
        if (a.edge_loop[size_t(k)] >= 0) continue;
        for (int j = 0; j < 3; ++j) {
            const int j1 = (j + 1) % 3;
            if (b.edge_loop[size_t(j)] >= 0) continue;
            // Sides that meet at one point of a curve cross nowhere else.
            bool meet = false;
            for (int x : {k, k1})
                for (int y : {j, j1})
                    meet = meet || (a.loop[size_t(x)] >= 0 && a.loop[size_t(x)] == b.loop[size_t(y)] &&
                                    same_fraction(a.u[size_t(x)], b.u[size_t(y)]));
            if (meet) continue;
            const Point2 &p = b.corner[size_t(j)], &q = b.corner[size_t(j1)];
            const int pi = b.vertex[size_t(j)], qi = b.vertex[size_t(j1)];
            if (line_side(p, pi, q, qi, a.corner[size_t(k)]) == line_side(p, pi, q, qi, a.corner[size_t(k1)])) continue;
            const int ai = a.vertex[size_t(k)], bi = a.vertex[size_t(k1)];
            if (line_side(a.corner[size_t(k)], ai, a.corner[size_t(k1)], bi, p) ==
                line_side(a.corner[size_t(k)], ai, a.corner[size_t(k1)], bi, q))
                continue;
            // Along the source side from its smaller index, where the target side's line cuts it.
            const bool forward = ai < bi;
            const Point2& from = a.corner[size_t(forward ? k : k1)];
            const Point2& to = a.corner[size_t(forward ? k1 : k)];
            const Point2 e = pi < qi ? Point2(q - p) : Point2(p - q);
            const Point2& origin = pi < qi ? p : q;
            const auto cross = [&](const Point2& x) { return e.x() * (x - origin).y() - e.y() * (x - origin).x(); };
            const double nf = cross(from), nt = cross(to);
            const double along = std::clamp(nf / (nf - nt), 0.0, 1.0);
            Vec3 bary = Vec3::Zero();
            bary[forward ? k : k1] = 1.0 - along;
            bary[forward ? k1 : k] = along;
            cell.push_back({{2, std::min(ai, bi), std::max(ai, bi), std::min(pi, qi), std::max(pi, qi)}, bary});
        }
    }
    if (cell.size() < 3) return true;
    order_counter_clockwise(cell);
    return true;
}

}  // namespace smap::surfacemap
