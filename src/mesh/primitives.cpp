#include "mesh/primitives.h"

#include "core/error.h"
#include "core/numbers.h"
#include "mesh/connectivity.h"
#include "mesh/implicit_surface.h"
#include "mesh/topology_summary.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace smap {

namespace {

constexpr double kSqrt3 = 1.73205080756887729353;
// Beyond this a primitive would need gigabytes; asking for it is almost surely a mistake.
constexpr double kMaxVertices = double(1 << 25);

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", value);
    return text;
}

void require_positive(double value, const char* name) {
    if (!(value > 0.0) || !std::isfinite(value))
        fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(name) + " must be positive and finite (got " + number(value) + ")");
}

void require_less(double small, const char* small_name, double large, const char* large_name) {
    if (!(small < large))
        fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(small_name) + " (" + number(small) + ") must be less than " +
                                              large_name + " (" + number(large) + ")");
}

void require_resolution(int resolution) {
    if (resolution < 3)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "resolution must be at least 3 (got " + std::to_string(resolution) + ")");
}

void require_size(double vertices, const std::string& what) {
    if (!(vertices <= kMaxVertices))
        fail(SMAP_ERROR_INVALID_ARGUMENT, what + " would have about " + number(std::round(vertices)) +
                                              " vertices (limit " + number(kMaxVertices) + "); lower the resolution");
}

// Vertices of a near-equilateral mesh of the given area and edge length (V = F / 2).
double equilateral_vertex_count(double area, double edge) { return 2.0 * area / (kSqrt3 * edge * edge); }

// Mean edge length over cell size after relax_on_surface, measured on these shapes.
constexpr double kEdgePerCell = 0.52;

int rounded(double x, int minimum) { return std::max(minimum, int(std::lround(x))); }

// A closed ring of `count` consecutive vertices starting at `first`; vertex q sits at angle
// 2 pi (offset + q / count), counter-clockwise about the ring's axis.
struct Ring {
    int first = 0;
    int count = 1;
    double offset = 0.0;  // in turns, within [0, 1 / count)

    int vertex(int q) const { return first + q % count; }
    double turn(int q) const { return offset + double(q) / double(count); }
};

// Triangulates the band between rings a and b by merging their vertices in angular order, which
// gives near-equilateral triangles when the rings are staggered by half a step. Each triangle
// is (a_i, b_j, next): with t the direction of increasing angle, its normal is (b - a) x t.
void stitch(const Ring& a, const Ring& b, std::vector<Face>& faces) {
    if (a.count == 1) {
        for (int j = 0; j < b.count; ++j) faces.push_back({a.first, b.vertex(j), b.vertex(j + 1)});
        return;
    }
    if (b.count == 1) {
        for (int i = 0; i < a.count; ++i) faces.push_back({a.vertex(i), b.first, a.vertex(i + 1)});
        return;
    }
    int i = 0, j = 0;
    while (i < a.count || j < b.count) {
        const bool advance_a = j == b.count || (i < a.count && a.turn(i + 1) <= b.turn(j + 1));
        if (advance_a) {
            faces.push_back({a.vertex(i), b.vertex(j), a.vertex(i + 1)});
            ++i;
        } else {
            faces.push_back({a.vertex(i), b.vertex(j), b.vertex(j + 1)});
            ++j;
        }
    }
}

// Appends a ring of points p(angle) and returns it.
template <class Position>
Ring add_ring(Mesh& mesh, int count, double offset, Position position) {
    Ring ring{mesh.vertex_count(), count, offset};
    for (int q = 0; q < count; ++q) mesh.positions.push_back(position(2.0 * kPi * ring.turn(q)));
    return ring;
}

double stagger(int ring_index, int count) { return (ring_index % 2) * 0.5 / double(count); }

// Smallest angle in a planar band between rings of radius 1 and q with n vertices each, the
// outer one turned by `shift` of a step (0 or 1/2): the band holds two triangle shapes.
double band_min_angle(double q, int n, double shift) {
    auto at = [&](double radius, double step) {
        return Vec3(radius * std::cos(2.0 * kPi * step / n), radius * std::sin(2.0 * kPi * step / n), 0.0);
    };
    const Vec3 a0 = at(1.0, 0.0), a1 = at(1.0, 1.0), b0 = at(q, shift), b1 = at(q, shift + 1.0);
    double smallest = kPi;
    for (const auto& t : {std::array<Vec3, 3>{a0, b0, a1}, std::array<Vec3, 3>{a1, b0, b1}})
        for (int k = 0; k < 3; ++k) {
            const Vec3 u = t[size_t((k + 1) % 3)] - t[size_t(k)], v = t[size_t((k + 2) % 3)] - t[size_t(k)];
            // Signed: a folded triangle counts as a negative angle.
            smallest = std::min(smallest, std::atan2(u.cross(v).z(), u.dot(v)));
        }
    return smallest;
}

// The regular icosahedron inscribed in the unit sphere, faces outward.
Mesh icosahedron() {
    const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
    Mesh mesh;
    for (double s : {-1.0, 1.0})
        for (double t : {-1.0, 1.0}) {
            mesh.positions.push_back(Vec3(0.0, s, t * phi).normalized());
            mesh.positions.push_back(Vec3(s, t * phi, 0.0).normalized());
            mesh.positions.push_back(Vec3(t * phi, 0.0, s).normalized());
        }
    // The 20 faces are the triples of mutually adjacent vertices (the shortest distance).
    const double edge = 2.0 / std::sqrt(phi * phi + 1.0);
    auto adjacent = [&](int a, int b) { return std::abs((mesh.positions[size_t(a)] - mesh.positions[size_t(b)]).norm() - edge) < 1e-9; };
    for (int a = 0; a < 12; ++a)
        for (int b = a + 1; b < 12; ++b)
            for (int c = b + 1; c < 12; ++c)
                if (adjacent(a, b) && adjacent(b, c) && adjacent(a, c)) {
                    const Vec3& A = mesh.positions[size_t(a)];
                    const Vec3 n = (mesh.positions[size_t(b)] - A).cross(mesh.positions[size_t(c)] - A);
                    if (n.dot(A) > 0) mesh.faces.push_back({a, b, c});
                    else mesh.faces.push_back({a, c, b});
                }
    return mesh;
}

// Splits every face of a unit-sphere mesh into four at its edge midpoints, pushed out onto the
// sphere. Old vertices keep their indices; each edge's midpoint is created once.
void subdivide_on_sphere(Mesh& mesh) {
    std::map<std::pair<int, int>, int> midpoint_of;
    auto midpoint = [&](int a, int b) {
        const auto key = std::make_pair(std::min(a, b), std::max(a, b));
        const auto it = midpoint_of.find(key);
        if (it != midpoint_of.end()) return it->second;
        const int id = mesh.vertex_count();
        mesh.positions.push_back((mesh.positions[size_t(a)] + mesh.positions[size_t(b)]).normalized());
        midpoint_of.emplace(key, id);
        return id;
    };
    std::vector<Face> faces;
    faces.reserve(4 * mesh.faces.size());
    for (const Face& t : mesh.faces) {
        const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
        faces.push_back({t[0], ab, ca});
        faces.push_back({ab, t[1], bc});
        faces.push_back({ca, bc, t[2]});
        faces.push_back({ab, bc, ca});
    }
    mesh.faces.swap(faces);
}

// Smooth (C2) minimum: equals min(a, b) when |a - b| >= k, and rounds the crease otherwise.
// Returns the value; weight_b receives d/db (d/da is 1 - weight_b).
double smooth_min(double a, double b, double k, double& weight_b) {
    const double h = std::max(k - std::abs(a - b), 0.0) / k;
    const double w = 0.5 * h * h;
    weight_b = a < b ? w : 1.0 - w;
    return std::min(a, b) - h * h * h * k / 6.0;
}

// g tori of revolution (major radius 1, minor radius kTube) side by side along x, each touching
// the next, fused by a smooth minimum of their distance functions: a slab-like surface with g
// round holes in a row, smooth (C2) everywhere, and with a gradient of length close to 1.
class HandleChain : public ScalarField {
public:
    static constexpr double kMajor = 1.0;
    static constexpr double kTube = 0.5;
    static constexpr double kSpacing = 2.0;  // centre to centre: neighbouring core circles touch
    static constexpr double kBlend = 0.3;

    explicit HandleChain(int genus) : genus_(genus) {}

    double centre(int j) const { return (j - 0.5 * (genus_ - 1)) * kSpacing; }

    double value(const Vec3& p) const override { return evaluate(p, nullptr); }
    Vec3 gradient(const Vec3& p) const override {
        Vec3 g;
        evaluate(p, &g);
        return g;
    }
    double value_and_gradient(const Vec3& p, Vec3& g) const override { return evaluate(p, &g); }

private:
    double torus(const Vec3& p, int j, Vec3* gradient) const {
        const double x = p.x() - centre(j), y = p.y(), z = p.z();
        const double rho = std::sqrt(x * x + y * y);
        const double q = rho - kMajor;
        const double length = std::sqrt(q * q + z * z);
        if (gradient) {
            const Vec3 radial = rho > 0.0 ? Vec3(x / rho, y / rho, 0.0) : Vec3(1.0, 0.0, 0.0);
            *gradient = length > 0.0 ? Vec3(q / length * radial + Vec3(0.0, 0.0, z / length)) : Vec3(0.0, 0.0, 1.0);
        }
        return length - kTube;
    }

    // Tori two or more places from the nearest centre are at least 3 - 1.5 away in x alone, so
    // wherever the nearest torus is within 1.2 (a neighbourhood of the whole surface, where the
    // grid signs and the Newton steps are decided) they lie a blend width above the minimum and
    // smooth_min would ignore them exactly; farther out f stays positive either way. The same
    // bound, |x - centre| - (R + r) <= d, skips a neighbour that cannot matter.
    double evaluate(const Vec3& p, Vec3* gradient) const {
        const int nearest = std::clamp(int(std::lround(p.x() / kSpacing + 0.5 * (genus_ - 1))), 0, genus_ - 1);
        Vec3 g_value;
        double value = torus(p, nearest, gradient ? &g_value : nullptr);
        for (int j : {nearest - 1, nearest + 1}) {
            if (j < 0 || j >= genus_ || std::abs(p.x() - centre(j)) - (kMajor + kTube) >= value + kBlend) continue;
            Vec3 g_j;
            const double d_j = torus(p, j, gradient ? &g_j : nullptr);
            double w = 0.0;
            value = smooth_min(value, d_j, kBlend, w);
            if (gradient) g_value = (1.0 - w) * g_value + w * g_j;
        }
        if (gradient) *gradient = g_value;
        return value;
    }

    int genus_;
};

// The tori of a list of HandleRings, fused like HandleChain's. With a handful of rings every
// torus is evaluated, except those whose bounding cylinder is a blend width farther than the
// minimum so far, which smooth_min would ignore exactly.
class RingChain : public ScalarField {
public:
    static constexpr double kBlend = 0.3;

    RingChain(std::vector<HandleRing> rings, double tube) : rings_(std::move(rings)), tube_(tube) {}

    double value(const Vec3& p) const override { return evaluate(p, nullptr); }
    Vec3 gradient(const Vec3& p) const override {
        Vec3 g;
        evaluate(p, &g);
        return g;
    }
    double value_and_gradient(const Vec3& p, Vec3& g) const override { return evaluate(p, &g); }

private:
    double planar_distance(const Vec3& p, const HandleRing& ring) const {
        return std::hypot(p.x() - ring.x, p.y() - ring.y);
    }

    double torus(const Vec3& p, const HandleRing& ring, Vec3* gradient) const {
        const double x = p.x() - ring.x, y = p.y() - ring.y, z = p.z();
        const double rho = std::hypot(x, y);
        const double q = rho - ring.core_radius;
        const double length = std::sqrt(q * q + z * z);
        if (gradient) {
            const Vec3 radial = rho > 0.0 ? Vec3(x / rho, y / rho, 0.0) : Vec3(1.0, 0.0, 0.0);
            *gradient = length > 0.0 ? Vec3(q / length * radial + Vec3(0.0, 0.0, z / length)) : Vec3(0.0, 0.0, 1.0);
        }
        return length - tube_;
    }

    double evaluate(const Vec3& p, Vec3* gradient) const {
        Vec3 g_value(0.0, 0.0, 1.0);
        double value = torus(p, rings_[0], gradient ? &g_value : nullptr);
        for (size_t j = 1; j < rings_.size(); ++j) {
            const HandleRing& ring = rings_[j];
            if (planar_distance(p, ring) - (ring.core_radius + tube_) >= value + kBlend) continue;
            Vec3 g_j;
            const double d_j = torus(p, ring, gradient ? &g_j : nullptr);
            double w = 0.0;
            value = smooth_min(value, d_j, kBlend, w);
            if (gradient) g_value = (1.0 - w) * g_value + w * g_j;
        }
        if (gradient) *gradient = g_value;
        return value;
    }

    std::vector<HandleRing> rings_;
    double tube_;
};

class EllipsoidField : public ScalarField {
public:
    explicit EllipsoidField(const Vec3& axes) : axes_(axes), scale_(axes.minCoeff()) {}
    // Scaled so that |grad| is about 1 near the surface along the shortest axis.
    double value(const Vec3& p) const override { return scale_ * (p.cwiseQuotient(axes_).norm() - 1.0); }
    Vec3 gradient(const Vec3& p) const override {
        const Vec3 u = p.cwiseQuotient(axes_);
        const double length = u.norm();
        if (!(length > 0.0)) return Vec3(0.0, 0.0, 1.0);
        return scale_ / length * u.cwiseQuotient(axes_);
    }

private:
    Vec3 axes_;
    double scale_;
};

long euler_characteristic(const Mesh& mesh, int* components) {
    const Connectivity connectivity(mesh);
    const TopologySummary summary = summarize_topology(mesh, connectivity);
    if (components) *components = summary.component_count;
    return summary.euler_characteristic;
}

// Polygonizes and relaxes a closed surface of known Euler characteristic; if the grid was too
// coarse for its thinnest part (the topology came out wrong), refines the grid and tries again.
Mesh contour_closed_surface(const ScalarField& field, const Vec3& lo, const Vec3& hi, double cell_size,
                            long expected_chi, const std::string& what, const Progress& progress) {
    for (int attempt = 0; attempt < 3; ++attempt) {
        const Vec3 pad = Vec3::Constant(2.0 * cell_size);
        Mesh mesh = polygonize(field, lo - pad, hi + pad, cell_size, progress.sub(0.0, 0.3));
        int components = 0;
        if (!mesh.faces.empty() && euler_characteristic(mesh, &components) == expected_chi && components == 1) {
            relax_on_surface(mesh, field, RelaxOptions{}, progress.sub(0.3, 1.0));
            return mesh;
        }
        cell_size *= 0.7;
    }
    fail(SMAP_ERROR_INTERNAL, what + ": the polygonization did not reach the expected topology");
}

}  // namespace

Mesh make_uv_sphere(double radius, int resolution) {
    require_positive(radius, "radius");
    require_resolution(resolution);
    const int bands = rounded(resolution / 2.0, 2);
    require_size(double(resolution) * bands, "uv sphere");
    Mesh mesh;
    mesh.name = "uv_sphere";
    mesh.positions.push_back(Vec3(0.0, 0.0, radius));
    Ring previous{0, 1, 0.0};
    for (int band = 1; band < bands; ++band) {
        const double theta = kPi * band / bands;
        const Ring ring = add_ring(mesh, resolution, stagger(band, resolution), [&](double angle) {
            return Vec3(radius * std::sin(theta) * std::cos(angle), radius * std::sin(theta) * std::sin(angle),
                        radius * std::cos(theta));
        });
        // Upper ring first: (down) x (counter-clockwise) points outward.
        stitch(previous, ring, mesh.faces);
        previous = ring;
    }
    const Ring south{mesh.vertex_count(), 1, 0.0};
    mesh.positions.push_back(Vec3(0.0, 0.0, -radius));
    stitch(previous, south, mesh.faces);
    return mesh;
}

Mesh make_icosphere(double radius, int subdivisions) {
    require_positive(radius, "radius");
    if (subdivisions < 0 || subdivisions > 8)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "subdivisions must be in [0, 8] (got " + std::to_string(subdivisions) + ")");
    Mesh mesh = icosahedron();
    for (int level = 0; level < subdivisions; ++level) subdivide_on_sphere(mesh);
    for (Vec3& p : mesh.positions) p *= radius;
    mesh.name = "icosphere";
    return mesh;
}

Mesh make_ellipsoid(double a, double b, double c, int resolution, const Progress& progress) {
    require_positive(a, "a");
    require_positive(b, "b");
    require_positive(c, "c");
    require_resolution(resolution);
    const Vec3 axes(a, b, c);
    // Edge length: the longest principal ellipse (the two largest semi-axes) split into
    // `resolution` edges; Ramanujan's perimeter approximation is far more accurate than needed.
    Vec3 sorted = axes;
    std::sort(sorted.data(), sorted.data() + 3);
    const double p = sorted[2], q = sorted[1];
    const double hq = (p - q) * (p - q) / ((p + q) * (p + q));
    const double perimeter = kPi * (p + q) * (1.0 + 3.0 * hq / (10.0 + std::sqrt(4.0 - 3.0 * hq)));
    // Relaxed marching tetrahedra at cell size h give edges of about kEdgePerCell h; the cell
    // must also resolve the thinnest direction.
    const double cell = std::min(perimeter / resolution / kEdgePerCell, 0.5 * sorted[0]);
    // Knud Thomsen's surface-area approximation (within about 1%), for the size check only.
    const double e = 1.6075;
    const double area = 4.0 * kPi * std::pow((std::pow(a * b, e) + std::pow(a * c, e) + std::pow(b * c, e)) / 3.0, 1.0 / e);
    require_size(equilateral_vertex_count(area, kEdgePerCell * cell), "ellipsoid");
    const EllipsoidField field(axes);
    Mesh mesh = contour_closed_surface(field, -axes, axes, cell, 2, "ellipsoid", progress);
    mesh.name = "ellipsoid";
    return mesh;
}

Mesh make_disk(double radius, int resolution) {
    require_positive(radius, "radius");
    require_resolution(resolution);
    // Ring spacing equals the height of an equilateral triangle on a boundary edge.
    const int rings = rounded(resolution * kSqrt3 / (4.0 * kPi), 1);
    require_size(double(resolution) * rings, "disk");
    Mesh mesh;
    mesh.name = "disk";
    mesh.positions.push_back(Vec3::Zero());
    Ring previous{0, 1, 0.0};
    for (int i = 1; i <= rings; ++i) {
        const double r = radius * i / rings;
        const int count = i == rings ? resolution : rounded(double(resolution) * i / rings, 3);
        // Staggering counted from the rim leaves a boundary vertex on the positive x axis.
        const Ring ring = add_ring(mesh, count, stagger(rings - i, count),
                                   [&](double angle) { return Vec3(r * std::cos(angle), r * std::sin(angle), 0.0); });
        stitch(previous, ring, mesh.faces);  // inner first: (outward) x (counter-clockwise) = +z
        previous = ring;
    }
    return mesh;
}

Mesh make_annulus(double inner_radius, double outer_radius, int resolution) {
    require_positive(inner_radius, "inner_radius");
    require_positive(outer_radius, "outer_radius");
    require_less(inner_radius, "inner_radius", outer_radius, "outer_radius");
    require_resolution(resolution);
    // Rings in geometric progression, all with `resolution` vertices: the image of a uniform
    // triangular lattice under exp, so every band has the same near-equilateral shape.
    const double log_ratio = std::log(outer_radius / inner_radius);
    const double bands_wanted = log_ratio * resolution / (kSqrt3 * kPi);
    require_size(double(resolution) * (bands_wanted + 1.0), "annulus");
    const int bands = rounded(bands_wanted, 1);
    // A band much thinner than designed (a narrow annulus at low resolution) can put a staggered
    // inner vertex beyond the outer chord; keep whichever pattern has the larger smallest angle.
    const double q = std::exp(log_ratio / bands);
    const bool staggered = band_min_angle(q, resolution, 0.5) > band_min_angle(q, resolution, 0.0);
    Mesh mesh;
    mesh.name = "annulus";
    Ring previous;
    for (int i = 0; i <= bands; ++i) {
        const double r = i == bands ? outer_radius : inner_radius * std::exp(log_ratio * i / bands);
        const Ring ring = add_ring(mesh, resolution, staggered ? stagger(i, resolution) : 0.0,
                                   [&](double angle) { return Vec3(r * std::cos(angle), r * std::sin(angle), 0.0); });
        if (i > 0) stitch(previous, ring, mesh.faces);
        previous = ring;
    }
    return mesh;
}

Mesh make_rectangle(double width, double height, int resolution) {
    require_positive(width, "width");
    require_positive(height, "height");
    require_resolution(resolution);
    const int columns = resolution;
    const double rows_wanted = resolution * height / width;
    require_size((columns + 1.0) * (rows_wanted + 2.0), "rectangle");
    const int rows = rounded(rows_wanted, 1);
    Mesh mesh;
    mesh.name = "rectangle";
    for (int j = 0; j <= rows; ++j)
        for (int i = 0; i <= columns; ++i) mesh.positions.push_back(Vec3(width * i / columns, height * j / rows, 0.0));
    auto id = [&](int i, int j) { return j * (columns + 1) + i; };
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < columns; ++i) {
            const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
            // Alternating diagonals keep the grid free of a preferred direction.
            if ((i + j) % 2 == 0) {
                mesh.faces.push_back({a, b, c});
                mesh.faces.push_back({a, c, d});
            } else {
                mesh.faces.push_back({a, b, d});
                mesh.faces.push_back({b, c, d});
            }
        }
    return mesh;
}

Mesh make_cylinder(double radius, double height, int resolution) {
    require_positive(radius, "radius");
    require_positive(height, "height");
    require_resolution(resolution);
    const double bands_wanted = height / (0.5 * kSqrt3 * 2.0 * kPi * radius / resolution);
    require_size(double(resolution) * (bands_wanted + 2.0), "cylinder");
    const int bands = rounded(bands_wanted, 1);
    Mesh mesh;
    mesh.name = "cylinder";
    Ring below;
    for (int i = 0; i <= bands; ++i) {
        const double z = height * i / bands;
        const Ring ring = add_ring(mesh, resolution, stagger(i, resolution), [&](double angle) {
            return Vec3(radius * std::cos(angle), radius * std::sin(angle), z);
        });
        if (i > 0) stitch(ring, below, mesh.faces);  // upper first: (down) x (ccw) points outward
        below = ring;
    }
    return mesh;
}

Mesh make_torus(double major_radius, double minor_radius, int resolution) {
    require_positive(major_radius, "major_radius");
    require_positive(minor_radius, "minor_radius");
    require_less(minor_radius, "minor_radius", major_radius, "major_radius");
    require_resolution(resolution);
    const double R = major_radius, r = minor_radius;
    // `resolution` edges of length s = 2 pi R / resolution around the core circle; minor rings
    // one equilateral height apart, each with as many vertices as keeps its edges near s.
    const double rings_wanted = 2.0 * kPi * r / (0.5 * kSqrt3 * 2.0 * kPi * R / resolution);
    require_size(double(resolution) * (1.0 + r / R) * (rings_wanted + 4.0), "torus");
    const int rings = 2 * rounded(rings_wanted / 2.0, 2);  // even, so the stagger closes up
    Mesh mesh;
    mesh.name = "torus";
    std::vector<Ring> ring_list;
    for (int j = 0; j < rings; ++j) {
        const double v = 2.0 * kPi * j / rings;
        const double rho = R + r * std::cos(v);
        const int count = rounded(resolution * rho / R, 3);
        ring_list.push_back(add_ring(mesh, count, stagger(j, count), [&](double u) {
            return Vec3(rho * std::cos(u), rho * std::sin(u), r * std::sin(v));
        }));
    }
    // Ring j + 1 first: (-d/dv) x (d/du) is the outward normal.
    for (int j = 0; j < rings; ++j) stitch(ring_list[size_t((j + 1) % rings)], ring_list[size_t(j)], mesh.faces);
    return mesh;
}

Mesh make_genus_surface(int genus, int resolution, const Progress& progress) {
    if (genus < 1 || genus > 64)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "genus must be in [1, 64] (got " + std::to_string(genus) + ")");
    require_resolution(resolution);
    using C = HandleChain;
    // The cell must stay below the tube radius for the grid to see every handle; the retry in
    // contour_closed_surface catches what this bound misses.
    const double cell = std::min(2.0 * kPi * C::kMajor / resolution / kEdgePerCell, 0.8 * C::kTube);
    const double area_per_handle = 4.0 * kPi * kPi * C::kMajor * C::kTube;
    require_size(equilateral_vertex_count(genus * area_per_handle, kEdgePerCell * cell), "genus surface");
    const HandleChain field(genus);
    const double reach = C::kMajor + C::kTube + C::kBlend;
    const Vec3 lo(field.centre(0) - reach, -reach, -C::kTube - C::kBlend);
    const Vec3 hi(field.centre(genus - 1) + reach, reach, C::kTube + C::kBlend);
    Mesh mesh = contour_closed_surface(field, lo, hi, cell, 2 - 2 * long(genus), "genus surface", progress);
    mesh.name = "genus_" + std::to_string(genus);
    return mesh;
}

Mesh make_ring_chain_surface(const std::vector<HandleRing>& rings, double tube_radius, int resolution,
                             const Progress& progress) {
    const int genus = int(rings.size());
    if (genus < 1 || genus > 64)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "ring chain: 1 to 64 rings (got " + std::to_string(genus) + ")");
    require_positive(tube_radius, "tube_radius");
    require_resolution(resolution);
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    double area = 0.0;
    for (const HandleRing& ring : rings) {
        if (!std::isfinite(ring.x) || !std::isfinite(ring.y))
            fail(SMAP_ERROR_INVALID_ARGUMENT, "ring centres must be finite");
        require_positive(ring.core_radius, "core_radius");
        require_less(tube_radius, "tube_radius", ring.core_radius, "core_radius");
        const double reach = ring.core_radius + tube_radius + RingChain::kBlend;
        lo = lo.cwiseMin(Vec3(ring.x - reach, ring.y - reach, -tube_radius - RingChain::kBlend));
        hi = hi.cwiseMax(Vec3(ring.x + reach, ring.y + reach, tube_radius + RingChain::kBlend));
        area += 4.0 * kPi * kPi * ring.core_radius * tube_radius;
    }
    const double cell = std::min(2.0 * kPi / resolution / kEdgePerCell, 0.8 * tube_radius);
    require_size(equilateral_vertex_count(area, kEdgePerCell * cell), "ring chain surface");
    const RingChain field(rings, tube_radius);
    Mesh mesh = contour_closed_surface(field, lo, hi, cell, 2 - 2 * long(genus), "ring chain surface", progress);
    mesh.name = "ring_chain_" + std::to_string(genus);
    return mesh;
}

}  // namespace smap

namespace smap {

Vec3 trefoil_core_point(double t) {
    return Vec3(std::sin(t) + 2.0 * std::sin(2.0 * t), std::cos(t) - 2.0 * std::cos(2.0 * t), -std::sin(3.0 * t));
}

Mesh make_trefoil_tube(double tube_radius, int resolution) {
    require_positive(tube_radius, "tube_radius");
    require_less(tube_radius, "tube_radius", 0.5000001, "0.5 (half the core's strand separation)");
    require_resolution(resolution);
    const int rings = resolution + resolution % 2;  // even, so the stagger closes up
    const double core_length = 28.8256;             // of the curve above, to 6 digits
    const int count = rounded(2.0 * kPi * tube_radius * rings / core_length, 3);
    require_size(double(rings) * count, "trefoil tube");
    auto tangent = [](double t) {
        const Vec3 d(std::cos(t) + 4.0 * std::cos(2.0 * t), -std::sin(t) + 4.0 * std::sin(2.0 * t), -3.0 * std::cos(3.0 * t));
        return Vec3(d.normalized());
    };
    // Rotation-minimising normals by projecting each onto the next normal plane.
    std::vector<Vec3> normals(size_t(rings) + 1);
    Vec3 start = tangent(0.0).cross(Vec3(0, 0, 1));
    normals[0] = start.normalized();
    for (int j = 1; j <= rings; ++j) {
        const Vec3 t = tangent(2.0 * kPi * j / rings);
        normals[size_t(j)] = (normals[size_t(j - 1)] - normals[size_t(j - 1)].dot(t) * t).normalized();
    }
    const Vec3 t0 = tangent(0.0);
    const double holonomy = std::atan2(normals[0].cross(normals[size_t(rings)]).dot(t0), normals[0].dot(normals[size_t(rings)]));
    Mesh mesh;
    mesh.name = "trefoil_tube";
    std::vector<Ring> ring_list;
    for (int j = 0; j < rings; ++j) {
        const double s = 2.0 * kPi * j / rings;
        const Vec3 centre = trefoil_core_point(s), t = tangent(s);
        const double undo = -holonomy * double(j) / double(rings);
        const Vec3 n0 = normals[size_t(j)], b0 = t.cross(n0);
        const Vec3 n = std::cos(undo) * n0 + std::sin(undo) * b0, b = t.cross(n);
        ring_list.push_back(add_ring(mesh, count, stagger(j, count), [&](double angle) {
            return Vec3(centre + tube_radius * (std::cos(angle) * n + std::sin(angle) * b));
        }));
    }
    // Ring j + 1 first: (-T) x (d/d angle) is the outward normal cos n + sin b.
    for (int j = 0; j < rings; ++j) stitch(ring_list[size_t((j + 1) % rings)], ring_list[size_t(j)], mesh.faces);
    return mesh;
}

}  // namespace smap
