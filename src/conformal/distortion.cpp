#include "conformal/distortion.h"

#include "conformal/solvers.h"
#include "core/error.h"
#include "mesh/predicates.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace smap::conformal {

namespace {

constexpr double kDegenerateRatio = 1e-12;  // gamma / Gamma below this: the image collapsed

// A triangle in its own plane: the first vertex at the origin, the second on the +x axis.
struct PlaneTriangle {
    Vec2 p[3];
    double signed_area() const {
        const Vec2 a = p[1] - p[0], b = p[2] - p[0];
        return 0.5 * (a.x() * b.y() - a.y() * b.x());
    }
};

PlaneTriangle flatten(const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 e1 = b - a, e2 = c - a;
    const double l1 = e1.norm();
    PlaneTriangle t;
    t.p[0] = Vec2::Zero();
    if (l1 == 0.0) {
        t.p[1] = t.p[2] = Vec2::Zero();
        return t;
    }
    const Vec3 x = e1 / l1;
    t.p[1] = Vec2(l1, 0.0);
    t.p[2] = Vec2(e2.dot(x), e1.cross(e2).norm() / l1);
    return t;
}

// A 3D image triangle in the plane whose normal agrees with `reference`, so that a triangle
// turned against the reference gets a negative signed area.
PlaneTriangle flatten_oriented(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& reference) {
    PlaneTriangle t = flatten(a, b, c);
    const Vec3 n = (b - a).cross(c - a);
    if (n.dot(reference) < 0.0) t.p[2].y() = -t.p[2].y();
    return t;
}

double corner_angle(const Vec2& at, const Vec2& u, const Vec2& v) {
    const Vec2 a = u - at, b = v - at;
    return std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b));
}

struct Accumulator {
    const Mesh& source;
    const DistortionOptions& options;
    DistortionReport report;
    double source_total = 0.0, image_total = 0.0;
    std::vector<double> source_area, image_area;
    std::vector<PlaneTriangle> source_tri, image_tri;

    Accumulator(const Mesh& m, const DistortionOptions& o) : source(m), options(o) {
        const size_t F = m.faces.size();
        source_area.resize(F);
        image_area.resize(F);
        source_tri.resize(F);
        image_tri.resize(F);
        for (size_t f = 0; f < F; ++f) {
            const Face& t = m.faces[f];
            source_tri[f] = flatten(m.positions[size_t(t[0])], m.positions[size_t(t[1])], m.positions[size_t(t[2])]);
            source_area[f] = std::abs(source_tri[f].signed_area());
            source_total += source_area[f];
        }
    }

    void finish() {
        const size_t F = source.faces.size();
        for (size_t f = 0; f < F; ++f) image_total += std::abs(image_tri[f].signed_area());
        DistortionSummary& s = report.summary;
        s = DistortionSummary{};
        s.max_dilatation = s.max_area_distortion = 1.0;
        double weight = 0.0, sum_d = 0.0, sum_angle = 0.0, sum_area = 0.0;
        if (options.keep_per_face) report.faces.resize(F);
        for (size_t f = 0; f < F; ++f) {
            FaceDistortion fd;
            const PlaneTriangle& q = source_tri[f];
            const PlaneTriangle& p = image_tri[f];
            const double sa = q.signed_area();
            const double ia = p.signed_area();
            // Jacobian J = P Q^-1 with the edge vectors as columns.
            Eigen::Matrix2d Q, P;
            Q.col(0) = q.p[1] - q.p[0];
            Q.col(1) = q.p[2] - q.p[0];
            P.col(0) = p.p[1] - p.p[0];
            P.col(1) = p.p[2] - p.p[0];
            double sigma_max = 0.0, sigma_min = 0.0;
            if (sa > 0.0) {
                const Eigen::Matrix2d J = P * Q.inverse();
                const double E = J.col(0).squaredNorm(), G = J.col(1).squaredNorm(), Fm = J.col(0).dot(J.col(1));
                const double root = std::sqrt((E - G) * (E - G) + 4.0 * Fm * Fm);
                sigma_max = std::sqrt(0.5 * (E + G + root));
                sigma_min = sigma_max > 0.0 ? std::abs(J.determinant()) / sigma_max : 0.0;
                s.harmonic_energy += 0.5 * source_area[f] * (E + G);
            }
            fd.flipped = ia < 0.0;
            fd.degenerate = !(sa > 0.0) || !(sigma_max > 0.0) || sigma_min <= kDegenerateRatio * sigma_max;
            if (fd.flipped && !fd.degenerate) ++s.flipped_count;
            if (fd.degenerate) ++s.degenerate_count;
            if (fd.degenerate) {
                fd.dilatation = std::numeric_limits<double>::infinity();
                fd.area_ratio = 0.0;
                fd.angle_error = 0.0;
            } else {
                fd.dilatation = sigma_max / sigma_min;
                fd.area_ratio = (std::abs(ia) / image_total) / (source_area[f] / source_total);
                for (int k = 0; k < 3; ++k) {
                    const double a0 = corner_angle(q.p[k], q.p[(k + 1) % 3], q.p[(k + 2) % 3]);
                    const double a1 = corner_angle(p.p[k], p.p[(k + 1) % 3], p.p[(k + 2) % 3]);
                    fd.angle_error = std::max(fd.angle_error, std::abs(a1 - a0));
                }
                const double area_distortion = std::max(fd.area_ratio, 1.0 / fd.area_ratio);
                const double w = source_area[f];
                weight += w;
                sum_d += w * fd.dilatation;
                sum_angle += w * fd.angle_error;
                sum_area += w * area_distortion;
                s.max_dilatation = std::max(s.max_dilatation, fd.dilatation);
                s.max_angle_error = std::max(s.max_angle_error, fd.angle_error);
                s.max_area_distortion = std::max(s.max_area_distortion, area_distortion);
            }
            if (options.keep_per_face) report.faces[f] = fd;
        }
        if (weight > 0.0) {
            s.mean_dilatation = sum_d / weight;
            s.mean_angle_error = sum_angle / weight;
            s.mean_area_distortion = sum_area / weight;
        }
    }
};

double orient(const Vec2& a, const Vec2& b, const Vec2& c) {
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
    return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
           p.y() <= std::max(a.y(), b.y());
}

// Closed segments [a, b] and [c, d] share a point.
bool segments_touch(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
    const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
    if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return true;
    if (o1 == 0 && on_segment(a, b, c)) return true;
    if (o2 == 0 && on_segment(a, b, d)) return true;
    if (o3 == 0 && on_segment(c, d, a)) return true;
    if (o4 == 0 && on_segment(c, d, b)) return true;
    return false;
}

double loop_signed_area(const std::vector<int>& loop, const std::vector<Vec2>& pts) {
    double a = 0.0;
    for (size_t i = 0; i < loop.size(); ++i) {
        const Vec2& p = pts[size_t(loop[i])];
        const Vec2& q = pts[size_t(loop[(i + 1) % loop.size()])];
        a += p.x() * q.y() - p.y() * q.x();
    }
    return 0.5 * a;
}

}  // namespace

bool loops_are_simple_and_disjoint(const std::vector<std::vector<int>>& loops, const std::vector<Vec2>& points) {
    struct Segment {
        int a, b;       // vertex indices
        int loop, pos;  // position in its loop
    };
    std::vector<Segment> segs;
    for (size_t l = 0; l < loops.size(); ++l) {
        const auto& loop = loops[l];
        if (loop.size() < 3) return false;
        for (size_t i = 0; i < loop.size(); ++i)
            segs.push_back({loop[i], loop[(i + 1) % loop.size()], int(l), int(i)});
    }
    if (segs.empty()) return true;
    Vec2 lo = points[size_t(segs[0].a)], hi = lo;
    double total_length = 0.0;
    for (const Segment& s : segs) {
        const Vec2& p = points[size_t(s.a)];
        const Vec2& q = points[size_t(s.b)];
        if (!p.allFinite()) return false;
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
        total_length += (q - p).norm();
    }
    // Uniform grid of cells about one segment long: each segment meets O(1) others per cell.
    const double extent = std::max((hi - lo).maxCoeff(), 1e-300);
    const double cell = std::max(total_length / double(segs.size()), extent / 4096.0);
    const long nx = long(std::floor((hi.x() - lo.x()) / cell)) + 1;
    std::unordered_map<long, std::vector<int>> grid;
    auto cell_of = [&](double x, double y, long& cx, long& cy) {
        cx = long(std::floor((x - lo.x()) / cell));
        cy = long(std::floor((y - lo.y()) / cell));
    };
    for (size_t i = 0; i < segs.size(); ++i) {
        const Vec2& p = points[size_t(segs[i].a)];
        const Vec2& q = points[size_t(segs[i].b)];
        long x0, y0, x1, y1;
        cell_of(std::min(p.x(), q.x()), std::min(p.y(), q.y()), x0, y0);
        cell_of(std::max(p.x(), q.x()), std::max(p.y(), q.y()), x1, y1);
        for (long y = y0; y <= y1; ++y)
            for (long x = x0; x <= x1; ++x) grid[y * nx + x].push_back(int(i));
    }
    for (const auto& entry : grid) {
        const std::vector<int>& in = entry.second;
        for (size_t i = 0; i < in.size(); ++i) {
            for (size_t j = i + 1; j < in.size(); ++j) {
                const Segment& s = segs[size_t(in[i])];
                const Segment& t = segs[size_t(in[j])];
                const Vec2 &a = points[size_t(s.a)], &b = points[size_t(s.b)];
                const Vec2 &c = points[size_t(t.a)], &d = points[size_t(t.b)];
                const bool consecutive = s.loop == t.loop && (s.b == t.a || t.b == s.a);
                if (consecutive) {
                    if (s.b == t.a && t.b == s.a) return false;  // a loop of two segments
                    // Neighbours share a vertex; they must not fold back onto each other.
                    const Vec2 shared = s.b == t.a ? b : a;
                    const Vec2 u = (s.b == t.a ? a : b) - shared;
                    const Vec2 v = (s.b == t.a ? d : c) - shared;
                    if (u.x() * v.y() - u.y() * v.x() == 0.0 && u.dot(v) > 0.0) return false;
                    if (u.squaredNorm() == 0.0 || v.squaredNorm() == 0.0) return false;
                    continue;
                }
                if (segments_touch(a, b, c, d)) return false;
            }
        }
    }
    return true;
}

DistortionReport measure_distortion(const Mesh& source, const Connectivity& connectivity,
                                    const std::vector<Vec2>& image, const DistortionOptions& options) {
    if (image.size() != source.positions.size())
        fail(SMAP_ERROR_SIZE_MISMATCH, "image has " + std::to_string(image.size()) + " points, the mesh has " +
                                           std::to_string(source.positions.size()) + " vertices");
    Accumulator acc(source, options);
    for (size_t f = 0; f < source.faces.size(); ++f) {
        const Face& t = source.faces[f];
        PlaneTriangle& p = acc.image_tri[f];
        for (int k = 0; k < 3; ++k) p.p[k] = image[size_t(t[size_t(k)])];
    }
    acc.finish();
    DistortionSummary& s = acc.report.summary;
    const auto loops = connectivity.boundary_vertex_loops();
    s.boundary_injective = loops_are_simple_and_disjoint(loops, image);
    bool orientation_ok = true;
    if (!loops.empty()) {
        // The outer loop (largest enclosed area) must run counter-clockwise and holes clockwise,
        // since boundary half-edges keep the surface on their left.
        size_t outer = 0;
        std::vector<double> areas;
        for (const auto& loop : loops) areas.push_back(loop_signed_area(loop, image));
        for (size_t i = 1; i < areas.size(); ++i)
            if (std::abs(areas[i]) > std::abs(areas[outer])) outer = i;
        for (size_t i = 0; i < areas.size(); ++i)
            if ((i == outer) != (areas[i] > 0.0)) orientation_ok = false;
    } else {
        orientation_ok = false;  // a closed surface cannot be embedded in the plane
    }
    s.bijective = s.flipped_count == 0 && s.degenerate_count == 0 && s.boundary_injective && orientation_ok;
    return acc.report;
}

DistortionReport measure_distortion(const Mesh& source, const Connectivity& connectivity,
                                    const std::vector<Vec3>& image, const DistortionOptions& options) {
    if (image.size() != source.positions.size())
        fail(SMAP_ERROR_SIZE_MISMATCH, "image has " + std::to_string(image.size()) + " points, the mesh has " +
                                           std::to_string(source.positions.size()) + " vertices");
    if (!options.reference_normals.empty() && options.reference_normals.size() != source.faces.size())
        fail(SMAP_ERROR_SIZE_MISMATCH, "reference_normals has " + std::to_string(options.reference_normals.size()) +
                                           " normals, the mesh has " + std::to_string(source.faces.size()) + " faces");
    Accumulator acc(source, options);
    bool on_unit_sphere = true;
    for (const Vec3& p : image)
        if (!(std::abs(p.norm() - 1.0) <= 1e-6)) on_unit_sphere = false;
    double solid_angle = 0.0;
    for (size_t f = 0; f < source.faces.size(); ++f) {
        const Face& t = source.faces[f];
        const Vec3 &a = image[size_t(t[0])], &b = image[size_t(t[1])], &c = image[size_t(t[2])];
        const Vec3 reference = options.reference_normals.empty() ? Vec3(a + b + c) : options.reference_normals[f];
        acc.image_tri[f] = flatten_oriented(a, b, c, reference);
        if (on_unit_sphere) {
            // Signed solid angle of the triangle seen from the origin (Van Oosterom-Strackee).
            const double num = triple_product(a, b, c);
            const double den = 1.0 + a.dot(b) + b.dot(c) + c.dot(a);
            solid_angle += 2.0 * std::atan2(num, den);
        }
    }
    acc.finish();
    DistortionSummary& s = acc.report.summary;
    const auto loops = connectivity.boundary_vertex_loops();
    // Boundary injectivity in space: no two boundary vertices share an image point.
    std::vector<std::pair<Vec3, int>> boundary_points;
    for (const auto& loop : loops)
        for (int v : loop) boundary_points.push_back({image[size_t(v)], v});
    std::sort(boundary_points.begin(), boundary_points.end(), [](const auto& x, const auto& y) {
        return std::lexicographical_compare(x.first.data(), x.first.data() + 3, y.first.data(), y.first.data() + 3);
    });
    s.boundary_injective = true;
    for (size_t i = 1; i < boundary_points.size(); ++i)
        if (boundary_points[i].first == boundary_points[i - 1].first) s.boundary_injective = false;
    const bool locally_injective = s.flipped_count == 0 && s.degenerate_count == 0;
    if (on_unit_sphere && loops.empty() && options.reference_normals.empty()) {
        const double degree = solid_angle / (4.0 * kPi);
        s.bijective = locally_injective && std::abs(degree - 1.0) < 1e-6;
    } else {
        s.bijective = locally_injective && s.boundary_injective;
    }
    return acc.report;
}

}  // namespace smap::conformal
