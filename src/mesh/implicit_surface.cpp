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

// The grid points of polygonize, nx + 1 by ny + 1 by nz + 1 from lo; a slice holds the points
// of one x index.
struct ContourLattice {
    Vec3 lo;
    double cell_size = 0.0;
    int nx = 0, ny = 0, nz = 0;

    size_t slice_size() const { return size_t(ny + 1) * size_t(nz + 1); }
    size_t slice_index(int j, int k) const { return size_t(j) * size_t(nz + 1) + size_t(k); }
    Vec3 point(int i, int j, int k) const { return Vec3(lo + cell_size * Vec3(i, j, k)); }
};

ContourLattice contour_lattice(const Vec3& lo, const Vec3& hi, double cell_size) {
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
    ContourLattice lattice;
    lattice.lo = lo;
    lattice.cell_size = cell_size;
    lattice.nx = int(cells[0]);
    lattice.ny = int(cells[1]);
    lattice.nz = int(cells[2]);
    return lattice;
}

// The field on slice i. On the box's faces it is at least 1, outside, so that the surface
// closes inside the box wherever the solid reaches it.
void sample_slice(const ScalarField& field, const ContourLattice& lattice, int i, std::vector<double>& values) {
    for (int j = 0; j <= lattice.ny; ++j)
        for (int k = 0; k <= lattice.nz; ++k) {
            double f = field.value(lattice.point(i, j, k));
            if (!std::isfinite(f))
                fail(SMAP_ERROR_NUMERICAL, "polygonize: the field is not finite at grid point (" + std::to_string(i) +
                                               ", " + std::to_string(j) + ", " + std::to_string(k) + ")");
            const bool on_box = i == 0 || i == lattice.nx || j == 0 || j == lattice.ny || k == 0 || k == lattice.nz;
            if (on_box) f = std::max(f, 1.0);
            values[lattice.slice_index(j, k)] = f;
        }
}

// Marching tetrahedra one slab of cubes (between slices i and i + 1) at a time, so that only
// two slices of field values and crossing vertex ids are held.
class SlabContourer {
public:
    SlabContourer(const ScalarField& field, const ContourLattice& lattice)
        : field_(field), lattice_(lattice), f_lower_(lattice.slice_size()), f_upper_(lattice.slice_size()) {
        for (auto* ids : {&lower_, &upper_})
            for (auto& v : *ids) v.assign(lattice.slice_size(), -1);
        sample_slice(field_, lattice_, 0, f_lower_);
    }

    // The triangles of the cubes between slices i and i + 1. Slabs come in order from i = 0:
    // each reuses the values and edge vertices of the one before.
    void contour_slab(int i) {
        slice_i_ = i;
        sample_slice(field_, lattice_, i + 1, f_upper_);
        for (int j = 0; j < lattice_.ny; ++j)
            for (int k = 0; k < lattice_.nz; ++k) {
                const Cube cube = load_cube(j, k);
                if (cube.inside == 0 || cube.inside == 255) continue;
                for (const auto& tet : tetrahedra_.corners) contour_tetrahedron(cube, tet);
            }
        advance_slab();
    }

    Mesh take_mesh() { return std::move(mesh_); }

private:
    // The cube at (slice_i_, j, k): field values and inside mask by corner mask.
    struct Cube {
        int j = 0, k = 0;
        std::array<double, 8> f{};
        int inside = 0;
    };

    Cube load_cube(int j, int k) const {
        Cube cube;
        cube.j = j;
        cube.k = k;
        for (int c = 0; c < 8; ++c) {
            const size_t index = lattice_.slice_index(j + ((c >> 1) & 1), k + ((c >> 2) & 1));
            cube.f[size_t(c)] = (c & 1) ? f_upper_[index] : f_lower_[index];
            if (cube.f[size_t(c)] < 0.0) cube.inside |= 1 << c;
        }
        return cube;
    }

    void contour_tetrahedron(const Cube& cube, const std::array<int, 4>& tet) {
        int in_count = 0;
        for (int q = 0; q < 4; ++q) in_count += (cube.inside >> tet[size_t(q)]) & 1;
        if (in_count == 0 || in_count == 4) return;
        if (in_count == 1 || in_count == 3)
            add_lone_corner_triangle(cube, tet, in_count == 1);
        else
            add_split_quad(cube, tet);
    }

    // One corner on its own side of the surface: one triangle across its three edges.
    void add_lone_corner_triangle(const Cube& cube, const std::array<int, 4>& tet, bool lone_inside) {
        int lone = 0;
        for (int q = 0; q < 4; ++q)
            if ((((cube.inside >> tet[size_t(q)]) & 1) != 0) == lone_inside) lone = q;
        const int* order = kSingletonFirst[lone];
        const int a = tet[size_t(order[0])];
        const int p1 = edge_vertex(cube, a, tet[size_t(order[1])]);
        const int p2 = edge_vertex(cube, a, tet[size_t(order[2])]);
        const int p3 = edge_vertex(cube, a, tet[size_t(order[3])]);
        // The triangle faces away from the lone corner: outward if it is inside.
        if (lone_inside)
            mesh_.faces.push_back({p1, p2, p3});
        else
            mesh_.faces.push_back({p1, p3, p2});
    }

    // Two corners inside, two outside: a quad across the four edges between them, split along
    // its shorter diagonal.
    void add_split_quad(const Cube& cube, const std::array<int, 4>& tet) {
        int pair[2], n = 0;
        for (int q = 0; q < 4; ++q)
            if ((cube.inside >> tet[size_t(q)]) & 1) pair[n++] = q;
        const int* order = kPairFirst[pair[0] * 4 + pair[1]];
        const int a = tet[size_t(order[0])], b = tet[size_t(order[1])];
        const int c = tet[size_t(order[2])], d = tet[size_t(order[3])];
        // The quad (ac, ad, bd, bc) faces from the inside edge ab to the outside edge cd.
        const int ac = edge_vertex(cube, a, c), ad = edge_vertex(cube, a, d);
        const int bd = edge_vertex(cube, b, d), bc = edge_vertex(cube, b, c);
        const auto& P = mesh_.positions;
        if ((P[size_t(ac)] - P[size_t(bd)]).squaredNorm() <= (P[size_t(ad)] - P[size_t(bc)]).squaredNorm()) {
            mesh_.faces.push_back({ac, ad, bd});
            mesh_.faces.push_back({ac, bd, bc});
        } else {
            mesh_.faces.push_back({ad, bd, bc});
            mesh_.faces.push_back({ad, bc, ac});
        }
    }

    // Where the surface crosses lattice edge (c0, c1) of the cube; made once and shared by
    // every tetrahedron and cube around the edge.
    int edge_vertex(const Cube& cube, int c0, int c1) {
        const int from = c0 & c1, to = c0 | c1;
        const int direction = from ^ to;
        const size_t index = lattice_.slice_index(cube.j + ((from >> 1) & 1), cube.k + ((from >> 2) & 1));
        int& id = ((from & 1) ? upper_ : lower_)[size_t(direction)][index];
        if (id < 0) {
            // Keeping the crossing off the grid points keeps every output triangle non-degenerate;
            // relax_on_surface moves the vertex onto the surface afterwards.
            const double t = std::clamp(cube.f[size_t(from)] / (cube.f[size_t(from)] - cube.f[size_t(to)]), 0.02, 0.98);
            const Vec3 a =
                lattice_.point(slice_i_, cube.j, cube.k) + lattice_.cell_size * Tetrahedra::corner_offset(from);
            const Vec3 b =
                lattice_.point(slice_i_, cube.j, cube.k) + lattice_.cell_size * Tetrahedra::corner_offset(to);
            id = mesh_.vertex_count();
            mesh_.positions.push_back(a + t * (b - a));
        }
        return id;
    }

    // The upper slice becomes the lower one: its values and its in-slice edge ids carry over.
    void advance_slab() {
        std::swap(f_lower_, f_upper_);
        for (int direction : {2, 4, 6}) std::swap(lower_[size_t(direction)], upper_[size_t(direction)]);
        for (int direction : {2, 4, 6})
            std::fill(upper_[size_t(direction)].begin(), upper_[size_t(direction)].end(), -1);
        for (int direction : {1, 3, 5, 7})
            std::fill(lower_[size_t(direction)].begin(), lower_[size_t(direction)].end(), -1);
    }

    const ScalarField& field_;
    const ContourLattice& lattice_;
    const Tetrahedra tetrahedra_;
    // Vertex ids of lattice edges by lower grid point and direction mask; `lower_` holds the
    // slice at i (all seven directions), `upper_` the slice at i + 1 (in-slice directions only).
    std::array<std::vector<int>, 8> lower_, upper_;
    std::vector<double> f_lower_, f_upper_;
    Mesh mesh_;
    int slice_i_ = 0;
};

}  // namespace

Mesh polygonize(const ScalarField& field, const Vec3& lo, const Vec3& hi, double cell_size, const Progress& progress) {
    const ContourLattice lattice = contour_lattice(lo, hi, cell_size);
    SlabContourer contourer(field, lattice);
    for (int i = 0; i < lattice.nx; ++i) {
        if ((i & 15) == 0) progress.report(double(i) / double(lattice.nx));
        contourer.contour_slab(i);
    }
    progress.report(1.0);
    return contourer.take_mesh();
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
