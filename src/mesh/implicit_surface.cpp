#include "mesh/implicit_surface.h"

#include "core/error.h"
#include "core/numbers.h"
#include "mesh/connectivity.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

namespace smap {

Vec3 ScalarField::gradient(const Vec3& p) const {
    const double delta = 1e-6 * (1.0 + p.cwiseAbs().maxCoeff());
    Vec3 g;
    for (int axis = 0; axis < 3; ++axis) {
        Vec3 forward = p, backward = p;
        forward[axis] += delta;
        backward[axis] -= delta;
        g[axis] = (value(forward) - value(backward)) / (2.0 * delta);
    }
    return g;
}

double ScalarField::value_and_gradient(const Vec3& p, Vec3& g) const {
    g = gradient(p);
    return value(p);
}

Vec3 project_to_surface(const ScalarField& field, Vec3 p, int steps, Vec3* gradient) {
    Vec3 g = Vec3::Zero();
    for (int s = 0; s < steps; ++s) {
        const double f = field.value_and_gradient(p, g);
        const double g2 = g.squaredNorm();
        if (!(g2 > 0.0) || !std::isfinite(f)) break;
        p -= (f / g2) * g;
    }
    if (gradient) *gradient = g;
    return p;
}

namespace {

// A cube corner is a 3-bit mask (x = 1, y = 2, z = 4). The Freudenthal tetrahedra are the six
// monotone paths 0 -> e_a -> e_a + e_b -> 7, so every tetrahedron edge joins a corner to a
// superset corner: a lattice edge from the lower corner in one of seven positive directions.
struct Tetrahedra {
    std::array<std::array<int, 4>, 6> corners{};

    Tetrahedra() {
        const int orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
        for (int t = 0; t < 6; ++t) {
            const int a = 1 << orders[t][0];
            const int b = a | (1 << orders[t][1]);
            std::array<int, 4> tet = {0, a, b, 7};
            if (orientation(tet) < 0) std::swap(tet[2], tet[3]);
            corners[size_t(t)] = tet;
        }
    }

    static Vec3 corner_offset(int mask) { return Vec3(mask & 1, (mask >> 1) & 1, (mask >> 2) & 1); }
    static double orientation(const std::array<int, 4>& tet) {
        const Vec3 o = corner_offset(tet[0]);
        return (corner_offset(tet[1]) - o).dot((corner_offset(tet[2]) - o).cross(corner_offset(tet[3]) - o));
    }
};

// Even permutations of a positively oriented tetrahedron (a, b, c, d), so the reordered one
// stays positive: det(b - a, c - a, d - a) > 0 means triangle (b, c, d) faces away from a.
constexpr int kSingletonFirst[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1}, {3, 2, 1, 0}};
// Indexed by the pair (p, q), p < q, as p * 4 + q: the pair first, then the other two.
constexpr int kPairFirst[16][4] = {
    {}, {0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {}, {}, {1, 2, 0, 3}, {1, 3, 2, 0},
    {}, {}, {}, {2, 3, 0, 1}, {}, {}, {}, {}};

}  // namespace

Mesh polygonize(const ScalarField& field, const Vec3& lo, const Vec3& hi, double cell_size, const Progress& progress) {
    if (!lo.allFinite() || !hi.allFinite() || !(hi.array() > lo.array()).all())
        fail(SMAP_ERROR_INVALID_ARGUMENT, "polygonize: the box must be finite with hi > lo on every axis");
    if (!(cell_size > 0.0) || !std::isfinite(cell_size))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "polygonize: cell_size must be positive and finite");
    std::array<int64_t, 3> cells{};
    for (int axis = 0; axis < 3; ++axis) {
        const double n = std::ceil((hi[axis] - lo[axis]) / cell_size);
        if (n > double(INT32_MAX) / 4) fail(SMAP_ERROR_INVALID_ARGUMENT, "polygonize: cell_size too small for the box");
        cells[size_t(axis)] = std::max<int64_t>(1, int64_t(n));
    }
    // Memory goes with one y-z slice (two slices of values, eleven of edge ids): bound it too.
    if (double(cells[0] + 1) * double(cells[1] + 1) * double(cells[2] + 1) > double(INT32_MAX) ||
        double(cells[1] + 1) * double(cells[2] + 1) > double(1 << 25))
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "polygonize: more than 2^31 grid points or 2^25 per slice; use a larger cell_size");
    const int nx = int(cells[0]), ny = int(cells[1]), nz = int(cells[2]);
    const int sz = nz + 1;
    const size_t slice = size_t(ny + 1) * size_t(sz);

    auto grid_point = [&](int i, int j, int k) { return Vec3(lo + cell_size * Vec3(i, j, k)); };
    auto sample = [&](int i, std::vector<double>& values) {
        for (int j = 0; j <= ny; ++j)
            for (int k = 0; k <= nz; ++k) {
                double f = field.value(grid_point(i, j, k));
                if (!std::isfinite(f))
                    fail(SMAP_ERROR_NUMERICAL, "polygonize: the field is not finite at grid point (" +
                                                   std::to_string(i) + ", " + std::to_string(j) + ", " +
                                                   std::to_string(k) + ")");
                const bool on_box = i == 0 || i == nx || j == 0 || j == ny || k == 0 || k == nz;
                if (on_box) f = std::max(f, 1.0);
                values[size_t(j) * size_t(sz) + size_t(k)] = f;
            }
    };

    // Vertex ids of lattice edges by lower grid point and direction mask; `lower` holds the
    // slice at i (all seven directions), `upper` the slice at i + 1 (in-slice directions only).
    std::array<std::vector<int>, 8> lower, upper;
    for (auto* ids : {&lower, &upper})
        for (auto& v : *ids) v.assign(slice, -1);
    std::vector<double> f_lower(slice), f_upper(slice);
    const Tetrahedra tetrahedra;

    Mesh mesh;
    int slice_i = 0;
    // Where the surface crosses lattice edge (c0, c1) of the cube at (slice_i, j, k).
    auto edge_vertex = [&](int j, int k, int c0, int c1, const std::array<double, 8>& f) {
        const int from = c0 & c1, to = c0 | c1;
        const int direction = from ^ to;
        const size_t index = size_t(j + ((from >> 1) & 1)) * size_t(sz) + size_t(k + ((from >> 2) & 1));
        int& id = ((from & 1) ? upper : lower)[size_t(direction)][index];
        if (id < 0) {
            // Keeping the crossing off the grid points keeps every output triangle non-degenerate;
            // relax_on_surface moves the vertex onto the surface afterwards.
            const double t = std::clamp(f[size_t(from)] / (f[size_t(from)] - f[size_t(to)]), 0.02, 0.98);
            const Vec3 a = grid_point(slice_i, j, k) + cell_size * Tetrahedra::corner_offset(from);
            const Vec3 b = grid_point(slice_i, j, k) + cell_size * Tetrahedra::corner_offset(to);
            id = mesh.vertex_count();
            mesh.positions.push_back(a + t * (b - a));
        }
        return id;
    };

    sample(0, f_lower);
    for (slice_i = 0; slice_i < nx; ++slice_i) {
        if ((slice_i & 15) == 0) progress.report(double(slice_i) / double(nx));
        sample(slice_i + 1, f_upper);
        for (int j = 0; j < ny; ++j)
            for (int k = 0; k < nz; ++k) {
                std::array<double, 8> f{};
                int inside = 0;
                for (int c = 0; c < 8; ++c) {
                    const size_t index = size_t(j + ((c >> 1) & 1)) * size_t(sz) + size_t(k + ((c >> 2) & 1));
                    f[size_t(c)] = (c & 1) ? f_upper[index] : f_lower[index];
                    if (f[size_t(c)] < 0.0) inside |= 1 << c;
                }
                if (inside == 0 || inside == 255) continue;
                for (const auto& tet : tetrahedra.corners) {
                    int in_count = 0;
                    for (int q = 0; q < 4; ++q) in_count += (inside >> tet[size_t(q)]) & 1;
                    if (in_count == 0 || in_count == 4) continue;
                    auto corner = [&](const int* order, int q) { return tet[size_t(order[q])]; };
                    if (in_count == 1 || in_count == 3) {
                        const bool lone_inside = in_count == 1;
                        int lone = 0;
                        for (int q = 0; q < 4; ++q)
                            if ((((inside >> tet[size_t(q)]) & 1) != 0) == lone_inside) lone = q;
                        const int* order = kSingletonFirst[lone];
                        const int a = corner(order, 0);
                        const int p1 = edge_vertex(j, k, a, corner(order, 1), f);
                        const int p2 = edge_vertex(j, k, a, corner(order, 2), f);
                        const int p3 = edge_vertex(j, k, a, corner(order, 3), f);
                        // The triangle faces away from the lone corner: outward if it is inside.
                        if (lone_inside) mesh.faces.push_back({p1, p2, p3});
                        else mesh.faces.push_back({p1, p3, p2});
                    } else {
                        int pair[2], n = 0;
                        for (int q = 0; q < 4; ++q)
                            if ((inside >> tet[size_t(q)]) & 1) pair[n++] = q;
                        const int* order = kPairFirst[pair[0] * 4 + pair[1]];
                        const int a = corner(order, 0), b = corner(order, 1);
                        const int c = corner(order, 2), d = corner(order, 3);
                        // The quad (ac, ad, bd, bc) faces from the inside edge ab to the outside edge cd.
                        const int ac = edge_vertex(j, k, a, c, f), ad = edge_vertex(j, k, a, d, f);
                        const int bd = edge_vertex(j, k, b, d, f), bc = edge_vertex(j, k, b, c, f);
                        const auto& P = mesh.positions;
                        if ((P[size_t(ac)] - P[size_t(bd)]).squaredNorm() <= (P[size_t(ad)] - P[size_t(bc)]).squaredNorm()) {
                            mesh.faces.push_back({ac, ad, bd});
                            mesh.faces.push_back({ac, bd, bc});
                        } else {
                            mesh.faces.push_back({ad, bd, bc});
                            mesh.faces.push_back({ad, bc, ac});
                        }
                    }
                }
            }
        std::swap(f_lower, f_upper);
        for (int direction : {2, 4, 6}) std::swap(lower[size_t(direction)], upper[size_t(direction)]);
        for (int direction : {2, 4, 6}) std::fill(upper[size_t(direction)].begin(), upper[size_t(direction)].end(), -1);
        for (int direction : {1, 3, 5, 7}) std::fill(lower[size_t(direction)].begin(), lower[size_t(direction)].end(), -1);
    }
    progress.report(1.0);
    return mesh;
}

namespace {


// Outgoing neighbours of every vertex of a closed mesh, in compressed rows.
struct Neighbours {
    std::vector<int> offset, target;

    explicit Neighbours(const Mesh& mesh) {
        const size_t nv = mesh.positions.size();
        offset.assign(nv + 1, 0);
        for (const Face& t : mesh.faces)
            for (int v : t) ++offset[size_t(v) + 1];
        for (size_t v = 0; v < nv; ++v) offset[v + 1] += offset[v];
        target.resize(size_t(offset[nv]));
        std::vector<int> fill(offset.begin(), offset.end() - 1);
        // On a closed manifold mesh each neighbour is the head of exactly one outgoing half-edge.
        for (const Face& t : mesh.faces)
            for (int k = 0; k < 3; ++k) target[size_t(fill[size_t(t[size_t(k)])]++)] = t[size_t((k + 1) % 3)];
    }
};

// Jacobi steps towards the one-ring centroid within the tangent plane, each followed by a
// projection; `normals` holds the field gradient at every vertex and is kept up to date.
void smooth_tangentially(Mesh& mesh, const ScalarField& field, int steps, double step, std::vector<Vec3>& normals) {
    const Neighbours ring(mesh);
    const size_t nv = mesh.positions.size();
    std::vector<Vec3> moved(nv);
    for (int s = 0; s < steps; ++s) {
        const auto& P = mesh.positions;
        for (size_t v = 0; v < nv; ++v) {
            const int begin = ring.offset[v], end = ring.offset[v + 1];
            if (begin == end) {
                moved[v] = P[v];
                continue;
            }
            Vec3 centroid = Vec3::Zero();
            for (int i = begin; i < end; ++i) centroid += P[size_t(ring.target[size_t(i)])];
            centroid /= double(end - begin);
            const Vec3 normal = normals[v].normalized();
            Vec3 delta = centroid - P[v];
            delta -= normal.dot(delta) * normal;
            // A tangential step leaves the surface only to second order: two Newton steps suffice.
            moved[v] = project_to_surface(field, P[v] + step * delta, 2, &normals[v]);
        }
        mesh.positions.swap(moved);
    }
}

enum class FlipRule { Valence, Delaunay };

double angle_at(const Vec3& apex, const Vec3& p, const Vec3& q) {
    const Vec3 u = p - apex, v = q - apex;
    return std::atan2(u.cross(v).norm(), u.dot(v));
}

// Edge flips on a closed mesh, either towards vertex valence 6 (the regular triangulation) or
// towards the Delaunay condition (opposite angles summing to at most pi). Flips that would fold
// the surface, duplicate an edge or leave a vertex of valence below 4 are refused. The
// half-edge adjacency is built once and kept up to date across passes.
class EdgeFlipper {
public:
    explicit EdgeFlipper(Mesh& mesh) : mesh_(mesh) {
        const Connectivity connectivity(mesh);
        const int nh = connectivity.halfedge_count();
        opposite_.resize(size_t(nh));
        for (int h = 0; h < nh; ++h) {
            opposite_[size_t(h)] = connectivity.opposite(h);
            if (opposite_[size_t(h)] < 0)
                fail(SMAP_ERROR_WRONG_TOPOLOGY, "relax_on_surface needs a closed mesh; edge (" +
                                                    std::to_string(connectivity.from(h)) + ", " +
                                                    std::to_string(connectivity.to(h)) + ") of face " +
                                                    std::to_string(h / 3) + " is on a boundary");
        }
        valence_.assign(mesh.positions.size(), 0);
        for (const Face& t : mesh.faces)
            for (int v : t) ++valence_[size_t(v)];
    }

    int pass(FlipRule rule) {
        int flips = 0;
        const int nh = int(opposite_.size());
        for (int h = 0; h < nh; ++h)
            if (opposite_[size_t(h)] > h && wanted(h, rule) && allowed(h)) {
                flip(h);
                ++flips;
            }
        return flips;
    }

private:
    int from(int h) const { return mesh_.faces[size_t(h / 3)][size_t(h % 3)]; }
    int to(int h) const { return mesh_.faces[size_t(h / 3)][size_t((h % 3 + 1) % 3)]; }
    const Vec3& point(int v) const { return mesh_.positions[size_t(v)]; }
    Vec3 unit_normal(int a, int b, int c) const { return (point(b) - point(a)).cross(point(c) - point(a)).normalized(); }

    // Edge h runs a -> b in face (a, b, c); its twin runs b -> a in face (b, a, d).
    bool wanted(int h, FlipRule rule) const {
        const int o = opposite_[size_t(h)];
        const int a = from(h), b = to(h), c = to(Connectivity::next(h)), d = to(Connectivity::next(o));
        if (c == d || valence_[size_t(a)] <= 4 || valence_[size_t(b)] <= 4) return false;
        if (rule == FlipRule::Delaunay)
            return angle_at(point(c), point(a), point(b)) + angle_at(point(d), point(a), point(b)) > kPi + 1e-9;
        auto deviation = [](int v) { return (v - 6) * (v - 6); };
        const int va = valence_[size_t(a)], vb = valence_[size_t(b)], vc = valence_[size_t(c)], vd = valence_[size_t(d)];
        return deviation(va - 1) + deviation(vb - 1) + deviation(vc + 1) + deviation(vd + 1) <
               deviation(va) + deviation(vb) + deviation(vc) + deviation(vd);
    }

    bool allowed(int h) const {
        const int o = opposite_[size_t(h)];
        const int a = from(h), b = to(h), c = to(Connectivity::next(h)), d = to(Connectivity::next(o));
        const int start = Connectivity::prev(h);  // c -> a, an outgoing half-edge of c
        for (int out = start;;) {
            if (to(out) == d) return false;  // edge (c, d) exists: the flip would duplicate it
            out = opposite_[size_t(Connectivity::prev(out))];
            if (out == start) break;
        }
        const Vec3 old_normal = unit_normal(a, b, c) + unit_normal(b, a, d);
        const Vec3 n0 = unit_normal(a, d, c), n1 = unit_normal(d, b, c);
        return n0.dot(n1) > 0.5 && n0.dot(old_normal) > 0.0 && n1.dot(old_normal) > 0.0;
    }

    void flip(int h) {
        const int o = opposite_[size_t(h)];
        const int a = from(h), b = to(h), c = to(Connectivity::next(h)), d = to(Connectivity::next(o));
        const int f0 = h / 3, f1 = o / 3;
        const int out_bc = opposite_[size_t(Connectivity::next(h))], out_ca = opposite_[size_t(Connectivity::prev(h))];
        const int out_ad = opposite_[size_t(Connectivity::next(o))], out_db = opposite_[size_t(Connectivity::prev(o))];
        mesh_.faces[size_t(f0)] = {a, d, c};
        mesh_.faces[size_t(f1)] = {d, b, c};
        link(3 * f0 + 0, out_ad);
        link(3 * f0 + 1, 3 * f1 + 2);
        link(3 * f0 + 2, out_ca);
        link(3 * f1 + 0, out_db);
        link(3 * f1 + 1, out_bc);
        --valence_[size_t(a)];
        --valence_[size_t(b)];
        ++valence_[size_t(c)];
        ++valence_[size_t(d)];
    }

    void link(int x, int y) {
        opposite_[size_t(x)] = y;
        opposite_[size_t(y)] = x;
    }

    Mesh& mesh_;
    std::vector<int> opposite_;
    std::vector<int> valence_;
};

}  // namespace

void relax_on_surface(Mesh& mesh, const ScalarField& field, const RelaxOptions& options, const Progress& progress) {
    // Built even without flips: it rejects an open or non-manifold mesh before any change.
    EdgeFlipper flipper(mesh);
    std::vector<Vec3> normals(mesh.positions.size());
    for (size_t v = 0; v < mesh.positions.size(); ++v)
        mesh.positions[v] = project_to_surface(field, mesh.positions[v], 3, &normals[v]);
    for (int round = 0; round < options.rounds; ++round) {
        progress.report(double(round) / double(options.rounds + 1));
        if (options.flip_edges) flipper.pass(FlipRule::Valence);
        smooth_tangentially(mesh, field, options.smoothing_steps, options.step, normals);
    }
    // Valence flips and smoothing leave a few obtuse pairs; Delaunay flips remove them.
    if (options.flip_edges) {
        flipper.pass(FlipRule::Delaunay);
        smooth_tangentially(mesh, field, options.smoothing_steps, options.step, normals);
    }
    progress.report(1.0);
}

}  // namespace smap
