#include "location/triangle_tree.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace smap::location {

namespace {

constexpr double kFourPi = 12.566370614359172953850573533118;
constexpr int kLeafSize = 6;

double box_distance_squared(const Vec3& q, const Vec3& lo, const Vec3& hi) {
    double d2 = 0.0;
    for (int k = 0; k < 3; ++k) {
        const double e = std::max({lo[k] - q[k], 0.0, q[k] - hi[k]});
        d2 += e * e;
    }
    return d2;
}

Vec3 closest_point_on_segment(const Vec3& q, const Vec3& a, const Vec3& b) {
    const Vec3 ab = b - a;
    const double l2 = ab.squaredNorm();
    if (!(l2 > 0.0)) return a;
    return a + std::clamp((q - a).dot(ab) / l2, 0.0, 1.0) * ab;
}

}  // namespace

double triangle_solid_angle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& q) {
    const Vec3 x = a - q, y = b - q, z = c - q;
    const double lx = x.norm(), ly = y.norm(), lz = z.norm();
    const double numerator = x.dot(y.cross(z));
    const double denominator = lx * ly * lz + x.dot(y) * lz + y.dot(z) * lx + z.dot(x) * ly;
    return 2.0 * std::atan2(numerator, denominator);
}

Vec3 closest_point_on_triangle(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
    // Voronoi regions of the vertices, then of the edges, then the face (barycentric signs).
    const Vec3 ab = b - a, ac = c - a, ap = q - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0) return a;
    const Vec3 bp = q - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
    const Vec3 cp = q - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
    const double sum = va + vb + vc;
    if (!(sum > 0.0)) {
        // Degenerate (collinear) triangle: the closest point lies on one of its edges.
        const std::array<Vec3, 3> candidates = {closest_point_on_segment(q, a, b), closest_point_on_segment(q, b, c),
                                                closest_point_on_segment(q, c, a)};
        Vec3 best = candidates[0];
        for (const Vec3& p : candidates)
            if ((p - q).squaredNorm() < (best - q).squaredNorm()) best = p;
        return best;
    }
    return a + ab * (vb / sum) + ac * (vc / sum);
}

TriangleTree::TriangleTree(const std::vector<Vec3>& positions, const std::vector<Face>& faces)
    : positions_(positions), faces_(faces) {
    const int n = int(faces_.size());
    order_.resize(size_t(n));
    std::vector<Vec3> centroids(static_cast<size_t>(n));
    for (int f = 0; f < n; ++f) {
        order_[size_t(f)] = f;
        const Face& t = faces_[size_t(f)];
        centroids[size_t(f)] = (positions_[size_t(t[0])] + positions_[size_t(t[1])] + positions_[size_t(t[2])]) / 3.0;
    }
    if (n > 0) {
        nodes_.reserve(size_t(2 * (n / kLeafSize + 1)));
        build(0, n, centroids);
    }
}

int TriangleTree::build(int first, int count, std::vector<Vec3>& centroids) {
    const int index = int(nodes_.size());
    nodes_.emplace_back();
    Node node;
    node.first = first;
    node.count = count;
    node.lo = Vec3::Constant(std::numeric_limits<double>::infinity());
    node.hi = -node.lo;
    Vec3 clo = node.lo, chi = node.hi;
    Vec3 weighted = Vec3::Zero();
    Vec3 normal = Vec3::Zero();
    double area = 0.0;
    for (int i = first; i < first + count; ++i) {
        const int f = order_[size_t(i)];
        const Face& t = faces_[size_t(f)];
        const Vec3& a = positions_[size_t(t[0])];
        const Vec3& b = positions_[size_t(t[1])];
        const Vec3& c = positions_[size_t(t[2])];
        for (const Vec3* p : {&a, &b, &c}) {
            node.lo = node.lo.cwiseMin(*p);
            node.hi = node.hi.cwiseMax(*p);
        }
        clo = clo.cwiseMin(centroids[size_t(f)]);
        chi = chi.cwiseMax(centroids[size_t(f)]);
        const Vec3 vector_area = 0.5 * (b - a).cross(c - a);
        const double face_area = vector_area.norm();
        normal += vector_area;
        weighted += face_area * centroids[size_t(f)];
        area += face_area;
    }
    node.dipole_normal = normal;
    node.dipole_center = area > 0.0 ? Vec3(weighted / area) : Vec3(0.5 * (node.lo + node.hi));
    double r2 = 0.0;
    for (int i = first; i < first + count; ++i)
        for (int v : faces_[size_t(order_[size_t(i)])])
            r2 = std::max(r2, (positions_[size_t(v)] - node.dipole_center).squaredNorm());
    node.radius = std::sqrt(r2);

    if (count > kLeafSize) {
        int axis = 0;
        (chi - clo).maxCoeff(&axis);
        const int half = count / 2;
        std::nth_element(order_.begin() + first, order_.begin() + first + half, order_.begin() + first + count,
                         [&](int x, int y) { return centroids[size_t(x)][axis] < centroids[size_t(y)][axis]; });
        node.left = build(first, half, centroids);
        node.right = build(first + half, count - half, centroids);
    }
    nodes_[size_t(index)] = node;
    return index;
}

ClosestPoint TriangleTree::closest(const Vec3& q, double max_distance) const {
    ClosestPoint best;
    if (nodes_.empty()) return best;
    double best2 = max_distance * max_distance;
    std::array<int, 128> stack{};
    int top = 0;
    stack[size_t(top++)] = 0;
    while (top > 0) {
        const Node& node = nodes_[size_t(stack[size_t(--top)])];
        if (box_distance_squared(q, node.lo, node.hi) > best2) continue;
        if (node.left < 0) {
            for (int i = node.first; i < node.first + node.count; ++i) {
                const int f = order_[size_t(i)];
                const Face& t = faces_[size_t(f)];
                const Vec3 p = closest_point_on_triangle(q, positions_[size_t(t[0])], positions_[size_t(t[1])],
                                                         positions_[size_t(t[2])]);
                const double d2 = (p - q).squaredNorm();
                if (d2 <= best2) {
                    best2 = d2;
                    best.face = f;
                    best.point = p;
                }
            }
            continue;
        }
        const Node& l = nodes_[size_t(node.left)];
        const Node& r = nodes_[size_t(node.right)];
        const double dl = box_distance_squared(q, l.lo, l.hi), dr = box_distance_squared(q, r.lo, r.hi);
        // Push the farther child first so the nearer one is searched first and tightens best2.
        if (dl < dr) {
            if (dr <= best2) stack[size_t(top++)] = node.right;
            if (dl <= best2) stack[size_t(top++)] = node.left;
        } else {
            if (dl <= best2) stack[size_t(top++)] = node.left;
            if (dr <= best2) stack[size_t(top++)] = node.right;
        }
    }
    if (best.face >= 0) best.distance = std::sqrt(best2);
    return best;
}

double TriangleTree::leaf_solid_angle(const Node& node, const Vec3& q) const {
    double omega = 0.0;
    for (int i = node.first; i < node.first + node.count; ++i) {
        const Face& t = faces_[size_t(order_[size_t(i)])];
        omega += triangle_solid_angle(positions_[size_t(t[0])], positions_[size_t(t[1])], positions_[size_t(t[2])], q);
    }
    return omega;
}

double TriangleTree::winding_number(const Vec3& q, double beta) const {
    if (nodes_.empty()) return 0.0;
    double omega = 0.0;
    std::array<int, 128> stack{};
    int top = 0;
    stack[size_t(top++)] = 0;
    while (top > 0) {
        const Node& node = nodes_[size_t(stack[size_t(--top)])];
        const Vec3 d = node.dipole_center - q;
        const double distance = d.norm();
        if (distance > beta * node.radius) {
            omega += node.dipole_normal.dot(d) / (distance * distance * distance);
        } else if (node.left < 0) {
            omega += leaf_solid_angle(node, q);
        } else {
            stack[size_t(top++)] = node.left;
            stack[size_t(top++)] = node.right;
        }
    }
    return omega / kFourPi;
}

double TriangleTree::winding_number_exact(const Vec3& q) const {
    double omega = 0.0;
    for (const Face& t : faces_)
        omega += triangle_solid_angle(positions_[size_t(t[0])], positions_[size_t(t[1])], positions_[size_t(t[2])], q);
    return omega / kFourPi;
}

}  // namespace smap::location
