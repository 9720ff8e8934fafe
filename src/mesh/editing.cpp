#include "mesh/editing.h"

#include "core/error.h"

#include <algorithm>
#include <map>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>

namespace smap {

namespace {

std::string pair_name(int a, int b) { return "(" + std::to_string(a) + ", " + std::to_string(b) + ")"; }

void require_matching(const Mesh& mesh, const Connectivity& c, const char* operation) {
    if (c.vertex_count() != mesh.vertex_count() || c.faces() != mesh.faces)
        fail(SMAP_ERROR_SIZE_MISMATCH, std::string(operation) + ": the connectivity (" +
                                           std::to_string(c.vertex_count()) + " vertices, " +
                                           std::to_string(c.face_count()) + " faces) was not built from this mesh (" +
                                           std::to_string(mesh.vertex_count()) + " vertices, " +
                                           std::to_string(mesh.face_count()) + " faces)");
}

void require_vertex(const Mesh& mesh, int v, const char* operation) {
    if (v < 0 || v >= mesh.vertex_count())
        fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(operation) + ": vertex " + std::to_string(v) + " outside [0, " +
                                              std::to_string(mesh.vertex_count()) + ")");
}

void require_face(const Mesh& mesh, int f, const char* operation) {
    if (f < 0 || f >= mesh.face_count())
        fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(operation) + ": face " + std::to_string(f) + " outside [0, " +
                                              std::to_string(mesh.face_count()) + ")");
}

// A mesh with the input's name and texture and no elements yet.
Mesh shell_of(const Mesh& mesh) {
    Mesh out;
    out.name = mesh.name;
    out.base_color_texture = mesh.base_color_texture;
    return out;
}

// Appends to every channel one element that blends existing elements with the given weights.
void append_blend(Attributes& attributes, std::initializer_list<std::pair<int, double>> sources) {
    for (Channel& ch : attributes.channels()) {
        const size_t d = size_t(ch.dimension);
        std::vector<double> value(d, 0.0);
        for (const auto& [element, weight] : sources)
            for (size_t i = 0; i < d; ++i) value[i] += weight * double(ch.values[size_t(element) * d + i]);
        for (size_t i = 0; i < d; ++i) ch.values.push_back(float(value[i]));
    }
}

// Overwrites element `target` of every channel with a blend of elements.
void assign_blend(Attributes& attributes, int target, std::initializer_list<std::pair<int, double>> sources) {
    for (Channel& ch : attributes.channels()) {
        const size_t d = size_t(ch.dimension);
        std::vector<double> value(d, 0.0);
        for (const auto& [element, weight] : sources)
            for (size_t i = 0; i < d; ++i) value[i] += weight * double(ch.values[size_t(element) * d + i]);
        for (size_t i = 0; i < d; ++i) ch.values[size_t(target) * d + i] = float(value[i]);
    }
}

// Splitting the fan of faces around each vertex into wedges: maximal runs of consecutive kept
// faces not separated by a cut edge. Each wedge becomes one vertex of the result. This single
// routine serves cutting (every face kept, some edges cut) and removing or extracting faces
// (no edge cut, some faces dropped), so all of them produce manifold results the same way.
struct WedgeSpec {
    const std::vector<char>* keep_face = nullptr;      // null: every face kept
    const std::vector<char>* cut_edge = nullptr;       // null: no edge cut
    const std::vector<int>* preferred_corner = nullptr;  // per vertex: corner whose wedge keeps the index, or -1
    bool keep_isolated = true;  // keep vertices that had no face in the input
};

MeshEdit rebuild_by_wedges(const Mesh& mesh, const Connectivity& c, const WedgeSpec& spec) {
    const int nv = mesh.vertex_count();
    const int nf = mesh.face_count();
    auto kept = [&](int f) { return !spec.keep_face || (*spec.keep_face)[size_t(f)] != 0; };
    auto cut = [&](int h) { return spec.cut_edge && (*spec.cut_edge)[size_t(c.edge_of(h))] != 0; };

    // corner_wedge is indexed by corner, which is also the id of the half-edge leaving that corner.
    std::vector<int> corner_wedge(size_t(3 * nf), -1);
    std::vector<int> wedge_count(size_t(nv), 0);
    std::vector<int> fan;
    for (int v = 0; v < nv; ++v) {
        const int start_h = c.vertex_halfedge(v);
        if (start_h < 0) continue;
        fan.clear();
        c.for_each_outgoing(v, [&](int h) { fan.push_back(h); });
        const int m = int(fan.size());
        // Crossing from fan[i] to fan[i + 1] passes the edge of prev(fan[i]).
        auto breaks_after = [&](int i) {
            return !kept(fan[size_t(i)] / 3) || !kept(fan[size_t((i + 1) % m)] / 3) || cut(Connectivity::prev(fan[size_t(i)]));
        };
        int first = 0;
        if (!c.is_boundary_halfedge(start_h))
            for (int i = 0; i < m; ++i)
                if (breaks_after(i)) {
                    first = (i + 1) % m;
                    break;
                }
        int count = 0;
        int wedge = -1;
        bool open = false;
        for (int s = 0; s < m; ++s) {
            const int h = fan[size_t((first + s) % m)];
            if (!kept(h / 3)) {
                open = false;
                continue;
            }
            if (!open) {
                wedge = count++;
                open = true;
            }
            corner_wedge[size_t(h)] = wedge;
            if (cut(Connectivity::prev(h))) open = false;
        }
        wedge_count[size_t(v)] = count;
        if (spec.preferred_corner) {
            const int pc = (*spec.preferred_corner)[size_t(v)];
            const int w = pc >= 0 ? corner_wedge[size_t(pc)] : -1;
            if (w > 0)
                for (int h : fan) {
                    int& cw = corner_wedge[size_t(h)];
                    if (cw == w) cw = 0;
                    else if (cw == 0) cw = w;
                }
        }
    }

    MeshEdit out;
    out.mesh = shell_of(mesh);
    std::vector<int> first_id(size_t(nv), -1), extra_id(size_t(nv), -1);
    for (int v = 0; v < nv; ++v)
        if (wedge_count[size_t(v)] > 0 || (spec.keep_isolated && c.is_isolated(v))) {
            first_id[size_t(v)] = int(out.vertex_to_original.size());
            out.vertex_to_original.push_back(v);
        }
    for (int v = 0; v < nv; ++v)
        if (wedge_count[size_t(v)] > 1) {
            extra_id[size_t(v)] = int(out.vertex_to_original.size());
            out.vertex_to_original.insert(out.vertex_to_original.end(), size_t(wedge_count[size_t(v)] - 1), v);
        }
    out.mesh.positions.reserve(out.vertex_to_original.size());
    for (int v : out.vertex_to_original) out.mesh.positions.push_back(mesh.positions[size_t(v)]);
    out.mesh.vertex_attributes = mesh.vertex_attributes.gathered(out.vertex_to_original);

    std::vector<int> kept_corners;
    for (int f = 0; f < nf; ++f) {
        if (!kept(f)) continue;
        Face t;
        for (int k = 0; k < 3; ++k) {
            const int h = 3 * f + k;
            const int v = mesh.faces[size_t(f)][size_t(k)];
            const int w = corner_wedge[size_t(h)];
            t[size_t(k)] = w == 0 ? first_id[size_t(v)] : extra_id[size_t(v)] + w - 1;
            kept_corners.push_back(h);
        }
        out.mesh.faces.push_back(t);
        out.face_to_original.push_back(f);
    }
    out.mesh.corner_attributes = mesh.corner_attributes.gathered(kept_corners);
    return out;
}

std::vector<char> face_mask(const Mesh& mesh, const std::vector<int>& faces, const char* operation) {
    std::vector<char> mask(mesh.faces.size(), 0);
    for (int f : faces) {
        require_face(mesh, f, operation);
        mask[size_t(f)] = 1;
    }
    return mask;
}

// Direction of a vertex loop along the boundary: +1 if its consecutive pairs are boundary
// half-edges (the surface on their left), -1 if they run against them.
int boundary_loop_direction(const Connectivity& c, const std::vector<int>& loop, const char* which) {
    const size_t n = loop.size();
    int direction = 0;
    for (size_t i = 0; i < n; ++i) {
        const int u = loop[i], w = loop[(i + 1) % n];
        int d = 0;
        const int forward = find_halfedge(c, u, w);
        if (forward >= 0 && c.is_boundary_halfedge(forward)) d = 1;
        const int backward = d == 0 ? find_halfedge(c, w, u) : -1;
        if (backward >= 0 && c.is_boundary_halfedge(backward)) d = -1;
        if (d == 0)
            fail(SMAP_ERROR_INVALID_ARGUMENT, std::string("glue: vertices ") + std::to_string(u) + " and " +
                                                  std::to_string(w) + " (positions " + std::to_string(i) + " and " +
                                                  std::to_string((i + 1) % n) + " of " + which +
                                                  ") are not joined by a boundary edge");
        if (direction != 0 && d != direction)
            fail(SMAP_ERROR_INVALID_ARGUMENT, std::string("glue: ") + which + " turns back along the boundary at vertex " +
                                                  std::to_string(u) + " (position " + std::to_string(i) + ")");
        direction = d;
    }
    return direction;
}

}  // namespace

void require_face_indices(const Mesh& mesh, const char* operation) {
    const int nv = mesh.vertex_count();
    for (int f = 0; f < mesh.face_count(); ++f)
        for (int v : mesh.faces[size_t(f)])
            if (v < 0 || v >= nv)
                fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, std::string(operation) + ": face " + std::to_string(f) +
                                                        " has vertex index " + std::to_string(v) + " outside [0, " +
                                                        std::to_string(nv) + ")");
}

void require_channel_sizes(const Mesh& mesh, const char* operation) {
    auto check = [&](const Attributes& attributes, size_t count, const char* kind) {
        for (const Channel& ch : attributes.channels())
            if (ch.dimension < 1 || ch.values.size() != count * size_t(ch.dimension))
                fail(SMAP_ERROR_SIZE_MISMATCH, std::string(operation) + ": " + kind + " channel '" + ch.name + "' has " +
                                                   std::to_string(ch.values.size()) + " values for " +
                                                   std::to_string(count) + " elements of dimension " +
                                                   std::to_string(ch.dimension));
    };
    check(mesh.vertex_attributes, mesh.positions.size(), "vertex");
    check(mesh.corner_attributes, 3 * mesh.faces.size(), "corner");
}

int find_halfedge(const Connectivity& c, int a, int b) {
    if (a < 0 || a >= c.vertex_count()) return -1;
    int found = -1;
    c.for_each_outgoing(a, [&](int h) {
        if (found < 0 && c.to(h) == b) found = h;
    });
    return found;
}

int find_edge(const Connectivity& c, int a, int b) {
    int h = find_halfedge(c, a, b);
    if (h < 0) h = find_halfedge(c, b, a);
    return h < 0 ? -1 : c.edge_of(h);
}


namespace {

MeshEdit cut_with_mask(const Mesh& mesh, const Connectivity& c, const std::vector<char>& cut_edge,
                       const std::vector<int>* preferred_corner, const char* operation) {
    WedgeSpec spec;
    spec.cut_edge = &cut_edge;
    spec.preferred_corner = preferred_corner;
    MeshEdit out = rebuild_by_wedges(mesh, c, spec);
    // The two sides of a cut edge stay joined when neither endpoint was split, which happens
    // exactly for an edge whose endpoints are interior and on no other cut edge.
    const auto& faces = out.mesh.faces;
    auto from = [&](int h) { return faces[size_t(h / 3)][size_t(h % 3)]; };
    auto to = [&](int h) { return faces[size_t(h / 3)][size_t((h % 3 + 1) % 3)]; };
    for (int e = 0; e < c.edge_count(); ++e) {
        if (!cut_edge[size_t(e)] || c.is_boundary_edge(e)) continue;
        const int h = c.edge_halfedge(e), o = c.opposite(h);
        if (from(h) == to(o) && to(h) == from(o))
            fail(SMAP_ERROR_INVALID_ARGUMENT,
                 std::string(operation) + ": cut edge " + pair_name(c.from(h), c.to(h)) +
                     " cannot be opened: both endpoints are interior vertices on no other cut edge, and a mesh "
                     "cannot hold two edges between the same vertices (extend the cut to the boundary or to "
                     "another cut edge)");
    }
    return out;
}

}  // namespace

MeshEdit cut_along_edges(const Mesh& mesh, const Connectivity& c, const std::vector<int>& edges) {
    require_matching(mesh, c, "cut_along_edges");
    require_channel_sizes(mesh, "cut_along_edges");
    std::vector<char> cut_edge(size_t(c.edge_count()), 0);
    for (int e : edges) {
        if (e < 0 || e >= c.edge_count())
            fail(SMAP_ERROR_INVALID_ARGUMENT, "cut_along_edges: edge " + std::to_string(e) + " outside [0, " +
                                                  std::to_string(c.edge_count()) + ")");
        cut_edge[size_t(e)] = 1;
    }
    return cut_with_mask(mesh, c, cut_edge, nullptr, "cut_along_edges");
}

MeshEdit cut_along_path(const Mesh& mesh, const Connectivity& c, const std::vector<int>& path, bool closed) {
    const char* op = "cut_along_path";
    require_matching(mesh, c, op);
    require_channel_sizes(mesh, op);
    const int n = int(path.size());
    if (n < 2 || (closed && n < 3))
        fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(op) + ": " + (closed ? "a closed path needs at least 3" : "a path needs at least 2") +
                                              " vertices, got " + std::to_string(n));
    std::vector<int> position(size_t(mesh.vertex_count()), -1);
    for (int i = 0; i < n; ++i) {
        const int v = path[size_t(i)];
        require_vertex(mesh, v, op);
        if (position[size_t(v)] >= 0)
            fail(SMAP_ERROR_INVALID_ARGUMENT,
                 std::string(op) + ": vertex " + std::to_string(v) + " appears twice in the path (positions " +
                     std::to_string(position[size_t(v)]) + " and " + std::to_string(i) + ")" +
                     (closed && i == n - 1 && v == path[0] ? "; a closed path must not repeat its first vertex" : ""));
        position[size_t(v)] = i;
    }
    std::vector<char> cut_edge(size_t(c.edge_count()), 0);
    const int segments = closed ? n : n - 1;
    for (int i = 0; i < segments; ++i) {
        const int a = path[size_t(i)], b = path[size_t((i + 1) % n)];
        const int e = find_edge(c, a, b);
        if (e < 0)
            fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(op) + ": path vertices " + std::to_string(a) + " and " +
                                                  std::to_string(b) + " (positions " + std::to_string(i) + " and " +
                                                  std::to_string((i + 1) % n) + ") are not joined by an edge");
        cut_edge[size_t(e)] = 1;
    }
    // The left side of the path keeps the original indices: at each path vertex, the corner of
    // the face left of the outgoing path edge, or else of the incoming one.
    std::vector<int> preferred(size_t(mesh.vertex_count()), -1);
    for (int i = 0; i < n; ++i) {
        const int v = path[size_t(i)];
        if (i + 1 < n || closed) {
            const int g = find_halfedge(c, v, path[size_t((i + 1) % n)]);
            if (g >= 0) {
                preferred[size_t(v)] = g;
                continue;
            }
        }
        if (i > 0 || closed) {
            const int g = find_halfedge(c, path[size_t((i + n - 1) % n)], v);
            if (g >= 0) preferred[size_t(v)] = Connectivity::next(g);
        }
    }
    return cut_with_mask(mesh, c, cut_edge, &preferred, op);
}

SplitResult split_edge(const Mesh& mesh, int a, int b, double t) {
    const char* op = "split_edge";
    require_channel_sizes(mesh, op);
    require_vertex(mesh, a, op);
    require_vertex(mesh, b, op);
    if (!(t > 0.0 && t < 1.0))
        fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(op) + ": t = " + std::to_string(t) + " is not inside (0, 1)");
    // (face, corner k) where the face runs from corner k to corner k + 1 along the edge.
    std::vector<std::pair<int, int>> sides;
    for (int f = 0; f < mesh.face_count(); ++f)
        for (int k = 0; k < 3; ++k) {
            const int x = mesh.faces[size_t(f)][size_t(k)], y = mesh.faces[size_t(f)][size_t((k + 1) % 3)];
            if ((x == a && y == b) || (x == b && y == a)) sides.emplace_back(f, k);
        }
    if (sides.empty())
        fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(op) + ": no edge " + pair_name(a, b) + " in the mesh");
    if (sides.size() > 2)
        fail(SMAP_ERROR_NON_MANIFOLD_EDGE, std::string(op) + ": edge " + pair_name(a, b) + " is shared by " +
                                               std::to_string(sides.size()) + " faces");

    SplitResult out;
    out.mesh = mesh;
    Mesh& m = out.mesh;
    const int mid = mesh.vertex_count();
    out.new_vertex = mid;
    m.positions.push_back((1.0 - t) * mesh.positions[size_t(a)] + t * mesh.positions[size_t(b)]);
    append_blend(m.vertex_attributes, {{a, 1.0 - t}, {b, t}});
    out.vertex_to_original.resize(size_t(mid));
    for (int v = 0; v < mid; ++v) out.vertex_to_original[size_t(v)] = v;
    out.vertex_to_original.push_back(-1);
    out.face_to_original.resize(mesh.faces.size());
    for (int f = 0; f < mesh.face_count(); ++f) out.face_to_original[size_t(f)] = f;

    for (const auto& [f, k] : sides) {
        const int kx = k, ky = (k + 1) % 3;
        const int x = mesh.faces[size_t(f)][size_t(kx)];
        const double s = x == a ? t : 1.0 - t;  // parameter from x towards y
        const int g = m.face_count();
        Face upper = mesh.faces[size_t(f)];
        upper[size_t(kx)] = mid;
        m.faces.push_back(upper);
        m.faces[size_t(f)][size_t(ky)] = mid;
        out.face_to_original.push_back(f);
        // The appended face copies f's corners, then both get the blended corner at mid.
        for (int j = 0; j < 3; ++j) m.corner_attributes.append_copy(3 * f + j);
        assign_blend(m.corner_attributes, 3 * g + kx, {{3 * f + kx, 1.0 - s}, {3 * f + ky, s}});
        assign_blend(m.corner_attributes, 3 * f + ky, {{3 * f + kx, 1.0 - s}, {3 * f + ky, s}});
    }
    return out;
}

SplitResult split_face(const Mesh& mesh, int face, const Vec3& barycentric) {
    const char* op = "split_face";
    require_channel_sizes(mesh, op);
    require_face(mesh, face, op);
    const double sum = barycentric.sum();
    if (!(barycentric.minCoeff() > 0.0) || !barycentric.allFinite() || !(std::abs(sum - 1.0) <= 1e-9))
        fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(op) + ": barycentric coordinates (" +
                                              std::to_string(barycentric.x()) + ", " + std::to_string(barycentric.y()) +
                                              ", " + std::to_string(barycentric.z()) +
                                              ") must be positive and sum to 1");
    const Vec3 w = barycentric / sum;
    const Face t = mesh.faces[size_t(face)];
    for (int v : t) require_vertex(mesh, v, op);

    SplitResult out;
    out.mesh = mesh;
    Mesh& m = out.mesh;
    const int mid = mesh.vertex_count();
    out.new_vertex = mid;
    m.positions.push_back(w[0] * mesh.positions[size_t(t[0])] + w[1] * mesh.positions[size_t(t[1])] +
                          w[2] * mesh.positions[size_t(t[2])]);
    append_blend(m.vertex_attributes, {{t[0], w[0]}, {t[1], w[1]}, {t[2], w[2]}});
    out.vertex_to_original.resize(size_t(mid));
    for (int v = 0; v < mid; ++v) out.vertex_to_original[size_t(v)] = v;
    out.vertex_to_original.push_back(-1);
    out.face_to_original.resize(mesh.faces.size());
    for (int f = 0; f < mesh.face_count(); ++f) out.face_to_original[size_t(f)] = f;

    const int c0 = 3 * face;
    const int g1 = m.face_count(), g2 = g1 + 1;
    m.faces[size_t(face)] = {t[0], t[1], mid};
    m.faces.push_back({t[1], t[2], mid});
    m.faces.push_back({t[2], t[0], mid});
    out.face_to_original.push_back(face);
    out.face_to_original.push_back(face);
    for (int src : {c0 + 1, c0 + 2, c0 + 2, c0 + 2, c0, c0 + 2}) m.corner_attributes.append_copy(src);
    const std::initializer_list<std::pair<int, double>> centre = {{c0, w[0]}, {c0 + 1, w[1]}, {c0 + 2, w[2]}};
    assign_blend(m.corner_attributes, 3 * g1 + 2, centre);
    assign_blend(m.corner_attributes, 3 * g2 + 2, centre);
    assign_blend(m.corner_attributes, c0 + 2, centre);
    return out;
}

// --- split_along_path ---------------------------------------------------------------------------

std::string describe_path_point(size_t index, const PathPoint& point) {
    const std::string head = "point " + std::to_string(index) + " (";
    if (point.b == -1) return head + "vertex " + std::to_string(point.a) + ")";
    char t[40];
    std::snprintf(t, sizeof t, "%.9g", point.t);
    return head + "edge " + pair_name(point.a, point.b) + " at t = " + t + ")";
}

namespace {

// A path point on an edge: s runs from the edge's lower-numbered end.
struct PathEdgePoint {
    double s = 0.0;
    int point = -1;   // path index
    int vertex = -1;  // result vertex
};

// A corner of the polygon a re-triangulated face becomes, in the face's winding.
struct PathRingCorner {
    int vertex = -1;  // result vertex
    Vec3 bary;        // in the input face
    Vec3 position;
    int point = -1;  // path index, -1 if the corner is no path point
};

double path_area2(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& normal) {
    return (q - p).cross(r - p).dot(normal);
}

// Triangulates a convex polygon (ring: corner indices in winding order; sides may hold collinear
// corners) by ears: each step cuts off the ear of best shape (area over squared edge lengths)
// among those of positive area that leave a polygon of positive area, so no triangle of zero
// area is cut off a side holding several points. Where rounding leaves no such ear (a degenerate
// input face), the largest ear goes.
void path_triangulate_convex(std::vector<int> ring, const std::vector<PathRingCorner>& corners, const Vec3& normal,
                             std::vector<std::array<int, 3>>& out) {
    const auto at = [&](int k) -> const Vec3& { return corners[size_t(k)].position; };
    double total = 0.0;
    for (size_t k = 1; k + 1 < ring.size(); ++k) total += path_area2(at(ring[0]), at(ring[k]), at(ring[k + 1]), normal);
    const double floor = 1e-12 * std::abs(total);
    while (ring.size() > 3) {
        const size_t count = ring.size();
        size_t best = count, largest = 0;
        double best_shape = -1.0, largest_area = -std::numeric_limits<double>::infinity(), best_area = 0.0;
        for (size_t k = 0; k < count; ++k) {
            const Vec3& p = at(ring[(k + count - 1) % count]);
            const Vec3& v = at(ring[k]);
            const Vec3& q = at(ring[(k + 1) % count]);
            const double area = path_area2(p, v, q, normal);
            if (area > largest_area) {
                largest_area = area;
                largest = k;
            }
            if (!(area > floor) || !(total - area > floor)) continue;
            const double shape = area / ((v - p).squaredNorm() + (q - v).squaredNorm() + (p - q).squaredNorm());
            if (shape > best_shape) {
                best_shape = shape;
                best = k;
                best_area = area;
            }
        }
        if (best == count) {
            best = largest;
            best_area = largest_area;
        }
        out.push_back({ring[(best + count - 1) % count], ring[best], ring[(best + 1) % count]});
        if (std::isfinite(best_area)) total -= best_area;
        ring.erase(ring.begin() + std::ptrdiff_t(best));
    }
    out.push_back({ring[0], ring[1], ring[2]});
}

// Triangulates the polygon `corners` (a face with the path's points on its sides) so that every
// chord (pairs of corner indices, diagonals that do not cross) is an edge: the chords cut it into
// convex pieces, each triangulated by ears.
std::vector<std::array<int, 3>> path_triangulate_face(const std::vector<PathRingCorner>& corners,
                                                      const std::vector<std::pair<int, int>>& chords,
                                                      const Vec3& normal) {
    std::vector<std::array<int, 3>> triangles;
    struct Piece {
        std::vector<int> ring;
        std::vector<std::pair<int, int>> chords;
    };
    std::vector<Piece> pieces(1);
    for (int k = 0; k < int(corners.size()); ++k) pieces[0].ring.push_back(k);
    pieces[0].chords = chords;
    while (!pieces.empty()) {
        Piece piece = std::move(pieces.back());
        pieces.pop_back();
        if (piece.chords.empty()) {
            path_triangulate_convex(std::move(piece.ring), corners, normal, triangles);
            continue;
        }
        const auto [i, j] = piece.chords.back();
        piece.chords.pop_back();
        const auto where = [&](int k) {
            return size_t(std::find(piece.ring.begin(), piece.ring.end(), k) - piece.ring.begin());
        };
        const size_t pi = where(i), pj = where(j), count = piece.ring.size();
        Piece first, second;
        for (size_t k = pi;; k = (k + 1) % count) {
            first.ring.push_back(piece.ring[k]);
            if (k == pj) break;
        }
        for (size_t k = pj;; k = (k + 1) % count) {
            second.ring.push_back(piece.ring[k]);
            if (k == pi) break;
        }
        for (const auto& chord : piece.chords) {
            const auto in = [&](const Piece& p, int k) {
                return std::find(p.ring.begin(), p.ring.end(), k) != p.ring.end();
            };
            (in(first, chord.first) && in(first, chord.second) ? first : second).chords.push_back(chord);
        }
        pieces.push_back(std::move(first));
        pieces.push_back(std::move(second));
    }
    return triangles;
}

// Overwrites corner `target` of every channel of `out` with the blend of face f's corners in `in`
// by barycentric coordinates (out's channels are in's, gathered).
void path_blend_corner(Attributes& out, const Attributes& in, int target, int f, const Vec3& bary) {
    for (size_t c = 0; c < in.channels().size(); ++c) {
        const Channel& source = in.channels()[c];
        Channel& channel = out.channels()[c];
        for (int d = 0; d < source.dimension; ++d) {
            double value = 0.0;
            for (int k = 0; k < 3; ++k) value += bary[k] * double(source.at(size_t(3 * f + k))[d]);
            channel.at(size_t(target))[d] = float(value);
        }
    }
}

}  // namespace

PathSplit split_along_path(const Mesh& mesh, const Connectivity& c, const std::vector<PathPoint>& path, bool closed) {
    const char* op = "split_along_path";
    require_channel_sizes(mesh, op);
    require_matching(mesh, c, op);
    const size_t m = path.size();
    if (m < (closed ? 3u : 2u))
        fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(op) + ": a" + (closed ? " closed" : "n open") +
                                              " path needs at least " + (closed ? "3" : "2") + " points, got " +
                                              std::to_string(m));
    const int n = mesh.vertex_count();
    const auto name = [&](size_t i) { return describe_path_point(i, path[i]); };

    // The points: vertices stay, each point on an edge becomes a vertex, appended in path order.
    std::vector<int> vertex_of(m, -1), edge_of_point(m, -1), point_at_vertex(size_t(n), -1);
    std::unordered_map<int, std::vector<PathEdgePoint>> on_edge;
    std::vector<int> edges_with_points;  // in order of first appearance
    int next_vertex = n;
    for (size_t i = 0; i < m; ++i) {
        const PathPoint& p = path[i];
        if (p.b == -1) {
            if (p.a < 0 || p.a >= n)
                fail(SMAP_ERROR_INDEX_OUT_OF_RANGE,
                     name(i) + " is outside the mesh's " + std::to_string(n) + " vertices");
            if (point_at_vertex[size_t(p.a)] >= 0)
                fail(SMAP_ERROR_INVALID_ARGUMENT,
                     name(i) + " repeats " + name(size_t(point_at_vertex[size_t(p.a)])) + ": the path must be simple");
            point_at_vertex[size_t(p.a)] = int(i);
            vertex_of[i] = p.a;
            continue;
        }
        for (int v : {p.a, p.b})
            if (v < 0 || v >= n)
                fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, name(i) + ": vertex " + std::to_string(v) +
                                                        " is outside the mesh's " + std::to_string(n) + " vertices");
        if (!(p.t > 0.0 && p.t < 1.0))
            fail(SMAP_ERROR_INVALID_ARGUMENT,
                 name(i) + ": t must lie inside (0, 1) (a point at an end is that vertex)");
        const int e = p.a == p.b ? -1 : find_edge(c, p.a, p.b);
        if (e < 0)
            fail(SMAP_ERROR_INVALID_ARGUMENT, name(i) + " is on no edge: vertices " + std::to_string(p.a) + " and " +
                                                  std::to_string(p.b) + " are not joined by an edge");
        edge_of_point[i] = e;
        vertex_of[i] = next_vertex++;
        std::vector<PathEdgePoint>& list = on_edge[e];
        if (list.empty()) edges_with_points.push_back(e);
        list.push_back({p.a < p.b ? p.t : 1.0 - p.t, int(i), vertex_of[i]});
    }
    for (int e : edges_with_points) {
        std::vector<PathEdgePoint>& list = on_edge[e];
        std::stable_sort(list.begin(), list.end(),
                         [](const PathEdgePoint& x, const PathEdgePoint& y) { return x.s < y.s; });
        for (size_t k = 1; k < list.size(); ++k)
            if (list[k].s == list[k - 1].s) {
                const size_t a = size_t(std::min(list[k].point, list[k - 1].point));
                const size_t b = size_t(std::max(list[k].point, list[k - 1].point));
                fail(SMAP_ERROR_INVALID_ARGUMENT, name(b) + " repeats " + name(a) + ": the path must be simple");
            }
    }

    // The segments: along an edge (nothing to do but check that no other point lies on it), or a
    // chord of the one face both ends lie in.
    const auto faces_of = [&](size_t i) {
        std::vector<int> faces;
        if (edge_of_point[i] >= 0) {
            const int h = c.edge_halfedge(edge_of_point[i]);
            faces.push_back(Connectivity::face_of(h));
            if (c.opposite(h) >= 0) faces.push_back(Connectivity::face_of(c.opposite(h)));
        } else {
            c.for_each_outgoing(vertex_of[i], [&](int h) { faces.push_back(Connectivity::face_of(h)); });
        }
        return faces;
    };
    // The edge both points lie on (ends included), or -1.
    const auto common_edge = [&](size_t i, size_t j) {
        const bool vi = edge_of_point[i] < 0, vj = edge_of_point[j] < 0;
        if (vi && vj) return find_edge(c, path[i].a, path[j].a);
        if (vi || vj) {
            const size_t v = vi ? i : j, e = vi ? j : i;
            return path[v].a == path[e].a || path[v].a == path[e].b ? edge_of_point[e] : -1;
        }
        return edge_of_point[i] == edge_of_point[j] ? edge_of_point[i] : -1;
    };
    // Where point i is along edge e (0 at its lower-numbered end, 1 at the other).
    const auto along = [&](size_t i, int e) {
        if (edge_of_point[i] >= 0) return path[i].a < path[i].b ? path[i].t : 1.0 - path[i].t;
        const int h = c.edge_halfedge(e);
        return path[i].a == std::min(c.from(h), c.to(h)) ? 0.0 : 1.0;
    };
    std::unordered_map<int, std::vector<std::pair<int, int>>> chords;  // face -> pairs of path indices
    std::vector<int> chord_faces;
    const size_t segments = closed ? m : m - 1;
    for (size_t i = 0; i < segments; ++i) {
        const size_t j = (i + 1) % m;
        const int e = common_edge(i, j);
        if (e >= 0) {
            const double si = along(i, e), sj = along(j, e);
            const auto it = on_edge.find(e);
            if (it != on_edge.end())
                for (const PathEdgePoint& q : it->second)
                    if (q.s > std::min(si, sj) && q.s < std::max(si, sj))
                        fail(SMAP_ERROR_INVALID_ARGUMENT, "the segment from " + name(i) + " to " + name(j) +
                                                              " runs along their edge over " + name(size_t(q.point)) +
                                                              ": the path must be simple");
            continue;
        }
        const std::vector<int> fi = faces_of(i), fj = faces_of(j);
        std::vector<int> common;
        for (int f : fi)
            if (std::find(fj.begin(), fj.end(), f) != fj.end()) common.push_back(f);
        if (common.empty())
            fail(SMAP_ERROR_INVALID_ARGUMENT,
                 name(i) + " and " + name(j) + " share no face: consecutive points must lie in a common face");
        if (common.size() > 1)
            fail(SMAP_ERROR_INVALID_ARGUMENT, name(i) + " and " + name(j) + " share faces " +
                                                  std::to_string(common[0]) + " and " + std::to_string(common[1]) +
                                                  ": the segment between them is ambiguous");
        std::vector<std::pair<int, int>>& list = chords[common[0]];
        if (list.empty()) chord_faces.push_back(common[0]);
        list.push_back({int(i), int(j)});
    }

    // The faces to re-triangulate: those around an edge with points, and those chords cross.
    const int face_count = mesh.face_count();
    std::vector<char> affected(size_t(face_count), 0);
    for (int e : edges_with_points) {
        const int h = c.edge_halfedge(e);
        affected[size_t(Connectivity::face_of(h))] = 1;
        if (c.opposite(h) >= 0) affected[size_t(Connectivity::face_of(c.opposite(h)))] = 1;
    }
    for (int f : chord_faces) affected[size_t(f)] = 1;

    PathSplit out;
    Mesh& r = out.mesh;
    r = shell_of(mesh);
    r.positions = mesh.positions;
    r.vertex_attributes = mesh.vertex_attributes;
    for (size_t i = 0; i < m; ++i) {
        if (edge_of_point[i] < 0) continue;
        const PathPoint& p = path[i];
        r.positions.push_back((1.0 - p.t) * mesh.positions[size_t(p.a)] + p.t * mesh.positions[size_t(p.b)]);
        append_blend(r.vertex_attributes, {{p.a, 1.0 - p.t}, {p.b, p.t}});
    }
    out.added_vertices = next_vertex - n;
    out.path_vertices = vertex_of;
    out.vertex_to_original.resize(size_t(next_vertex), -1);
    for (int v = 0; v < n; ++v) out.vertex_to_original[size_t(v)] = v;

    r.faces = mesh.faces;
    out.face_to_original.resize(size_t(face_count));
    for (int f = 0; f < face_count; ++f) out.face_to_original[size_t(f)] = f;
    struct NewCorner {
        int corner, face;
        Vec3 bary;
    };
    std::vector<NewCorner> blended;
    std::vector<Face> appended;
    std::vector<int> appended_parent;
    std::vector<std::array<Vec3, 3>> appended_bary;
    const Vec3 unit[3] = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
    for (int f = 0; f < face_count; ++f) {
        if (!affected[size_t(f)]) continue;
        const Face& t = mesh.faces[size_t(f)];
        std::vector<PathRingCorner> ring;
        for (int k = 0; k < 3; ++k) {
            const int x = t[size_t(k)];
            ring.push_back({x, unit[k], mesh.positions[size_t(x)], point_at_vertex[size_t(x)]});
            const auto it = on_edge.find(c.edge_of(3 * f + k));
            if (it == on_edge.end()) continue;
            const std::vector<PathEdgePoint>& list = it->second;
            const bool forward = x < t[size_t((k + 1) % 3)];
            for (size_t q = 0; q < list.size(); ++q) {
                const PathEdgePoint& point = list[forward ? q : list.size() - 1 - q];
                const double u = forward ? point.s : 1.0 - point.s;
                ring.push_back({point.vertex, (1.0 - u) * unit[k] + u * unit[(k + 1) % 3],
                                r.positions[size_t(point.vertex)], point.point});
            }
        }
        std::vector<std::pair<int, int>> face_chords;
        const auto slot = [&](int point) {
            for (size_t k = 0; k < ring.size(); ++k)
                if (ring[k].point == point) return int(k);
            fail(SMAP_ERROR_INTERNAL,
                 std::string(op) + ": " + name(size_t(point)) + " is not on face " + std::to_string(f));
        };
        const auto it = chords.find(f);
        if (it != chords.end())
            for (const auto& [i, j] : it->second) {
                const int a = slot(i), b = slot(j);
                for (size_t q = 0; q < face_chords.size(); ++q) {
                    const int x = std::min(face_chords[q].first, face_chords[q].second);
                    const int y = std::max(face_chords[q].first, face_chords[q].second);
                    if (a == x || a == y || b == x || b == y) continue;
                    const bool a_inside = a > x && a<y, b_inside = b> x && b < y;
                    if (a_inside != b_inside) {
                        const auto& other = it->second[q];
                        fail(SMAP_ERROR_INVALID_ARGUMENT, "the segment from " + name(size_t(i)) + " to " +
                                                              name(size_t(j)) + " crosses the segment from " +
                                                              name(size_t(other.first)) + " to " +
                                                              name(size_t(other.second)) + " inside face " +
                                                              std::to_string(f) + ": the path must be simple");
                    }
                }
                face_chords.push_back({a, b});
            }
        const Vec3& p0 = mesh.positions[size_t(t[0])];
        const Vec3 normal = (mesh.positions[size_t(t[1])] - p0).cross(mesh.positions[size_t(t[2])] - p0);
        const std::vector<std::array<int, 3>> triangles = path_triangulate_face(ring, face_chords, normal);
        for (size_t q = 0; q < triangles.size(); ++q) {
            const std::array<int, 3>& tri = triangles[q];
            const Face face = {ring[size_t(tri[0])].vertex, ring[size_t(tri[1])].vertex, ring[size_t(tri[2])].vertex};
            const std::array<Vec3, 3> bary = {ring[size_t(tri[0])].bary, ring[size_t(tri[1])].bary,
                                              ring[size_t(tri[2])].bary};
            if (q == 0) {
                r.faces[size_t(f)] = face;
                for (int k = 0; k < 3; ++k) blended.push_back({3 * f + k, f, bary[size_t(k)]});
            } else {
                appended.push_back(face);
                appended_parent.push_back(f);
                appended_bary.push_back(bary);
            }
        }
    }
    std::vector<int> corner_source(3 * (size_t(face_count) + appended.size()), -1);
    for (size_t k = 0; k < 3 * size_t(face_count); ++k) corner_source[k] = int(k);
    for (size_t q = 0; q < appended.size(); ++q) {
        const int g = face_count + int(q);
        r.faces.push_back(appended[q]);
        out.face_to_original.push_back(appended_parent[q]);
        for (int k = 0; k < 3; ++k) blended.push_back({3 * g + k, appended_parent[q], appended_bary[q][size_t(k)]});
    }
    r.corner_attributes = mesh.corner_attributes.gathered(corner_source);
    if (!mesh.corner_attributes.empty())
        for (const NewCorner& b : blended)
            path_blend_corner(r.corner_attributes, mesh.corner_attributes, b.corner, b.face, b.bary);
    return out;
}

MeshEdit remove_faces(const Mesh& mesh, const Connectivity& c, const std::vector<int>& faces) {
    require_matching(mesh, c, "remove_faces");
    require_channel_sizes(mesh, "remove_faces");
    std::vector<char> keep = face_mask(mesh, faces, "remove_faces");
    for (char& k : keep) k = !k;
    WedgeSpec spec;
    spec.keep_face = &keep;
    spec.keep_isolated = true;
    return rebuild_by_wedges(mesh, c, spec);
}

MeshEdit remove_faces(const Mesh& mesh, const std::vector<int>& faces) {
    return remove_faces(mesh, Connectivity(mesh), faces);
}

ConedMesh cone_boundaries(const Mesh& mesh, const Connectivity& c) {
    require_matching(mesh, c, "cone_boundaries");
    require_channel_sizes(mesh, "cone_boundaries");
    ConedMesh coned;
    coned.mesh = mesh;
    Mesh& out = coned.mesh;
    for (const std::vector<int>& loop : c.boundary_loops()) {
        Vec3 centroid = Vec3::Zero();
        for (const int h : loop) centroid += mesh.positions[size_t(c.from(h))];
        centroid /= double(loop.size());
        const int apex = out.vertex_count();
        out.positions.push_back(centroid);
        out.vertex_attributes.append_copy(c.from(loop.front()));
        coned.apexes.push_back(apex);
        // A boundary half-edge has the surface on its left: the cone's face runs it backwards.
        const int corner = 3 * Connectivity::face_of(loop.front());
        for (const int h : loop) {
            out.faces.push_back({c.to(h), c.from(h), apex});
            for (int k = 0; k < 3; ++k) out.corner_attributes.append_copy(corner + k);
        }
    }
    return coned;
}

SubMesh extract_faces(const Mesh& mesh, const Connectivity& c, const std::vector<int>& faces) {
    require_matching(mesh, c, "extract_faces");
    require_channel_sizes(mesh, "extract_faces");
    const std::vector<char> keep = face_mask(mesh, faces, "extract_faces");
    WedgeSpec spec;
    spec.keep_face = &keep;
    spec.keep_isolated = false;
    MeshEdit edit = rebuild_by_wedges(mesh, c, spec);
    return SubMesh{std::move(edit.mesh), std::move(edit.vertex_to_original), std::move(edit.face_to_original)};
}

SubMesh extract_faces(const Mesh& mesh, const std::vector<int>& faces) {
    return extract_faces(mesh, Connectivity(mesh), faces);
}

GlueResult glue_boundary_loops(const Mesh& mesh, const std::vector<int>& loop1, const std::vector<int>& loop2) {
    require_channel_sizes(mesh, "glue");
    if (loop1.size() != loop2.size())
        fail(SMAP_ERROR_SIZE_MISMATCH, "glue: the loops have different lengths (" + std::to_string(loop1.size()) +
                                           " and " + std::to_string(loop2.size()) + " vertices)");
    if (loop1.size() < 3)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "glue: a boundary loop has at least 3 vertices, got " + std::to_string(loop1.size()));
    const Connectivity c(mesh);
    const int nv = mesh.vertex_count();
    std::vector<int> partner(size_t(nv), -1);  // loop2 vertex -> loop1 vertex
    std::vector<char> used(size_t(nv), 0);
    for (const std::vector<int>* loop : {&loop1, &loop2})
        for (int v : *loop) {
            require_vertex(mesh, v, "glue");
            if (used[size_t(v)])
                fail(SMAP_ERROR_INVALID_ARGUMENT, "glue: vertex " + std::to_string(v) + " appears more than once in the loops");
            used[size_t(v)] = 1;
        }
    const int d1 = boundary_loop_direction(c, loop1, "loop1");
    const int d2 = boundary_loop_direction(c, loop2, "loop2");
    if (d1 == d2)
        fail(SMAP_ERROR_INCONSISTENT_ORIENTATION,
             "glue: both loops run " + std::string(d1 > 0 ? "along" : "against") +
                 " their boundaries, so gluing vertex " + std::to_string(loop2[0]) + " to " + std::to_string(loop1[0]) +
                 " and onwards would give inconsistent orientation; reverse one loop");
    for (size_t i = 0; i < loop1.size(); ++i) partner[size_t(loop2[i])] = loop1[i];

    GlueResult out;
    out.original_to_vertex.assign(size_t(nv), -1);
    for (int v = 0; v < nv; ++v)
        if (partner[size_t(v)] < 0) {
            out.original_to_vertex[size_t(v)] = int(out.vertex_to_original.size());
            out.vertex_to_original.push_back(v);
        }
    for (int v = 0; v < nv; ++v)
        if (partner[size_t(v)] >= 0) out.original_to_vertex[size_t(v)] = out.original_to_vertex[size_t(partner[size_t(v)])];
    out.mesh = shell_of(mesh);
    for (int v : out.vertex_to_original) out.mesh.positions.push_back(mesh.positions[size_t(v)]);
    out.mesh.vertex_attributes = mesh.vertex_attributes.gathered(out.vertex_to_original);
    out.mesh.faces = mesh.faces;
    for (Face& t : out.mesh.faces)
        for (int& v : t) v = out.original_to_vertex[size_t(v)];
    out.mesh.corner_attributes = mesh.corner_attributes;
    try {
        Connectivity check(out.mesh);
    } catch (const Error& e) {
        fail(e.status(), std::string("glue: the glued mesh would be invalid: ") + e.what());
    }
    return out;
}

GlueTwoResult glue_along_boundaries(const Mesh& a, const std::vector<int>& loop_a, const Mesh& b,
                                    const std::vector<int>& loop_b) {
    for (int v : loop_b) require_vertex(b, v, "glue (mesh b)");
    for (int v : loop_a) require_vertex(a, v, "glue (mesh a)");
    Mesh both = a;
    append_mesh(both, b);
    const int na = a.vertex_count();
    std::vector<int> shifted = loop_b;
    for (int& v : shifted) v += na;
    GlueResult glued = glue_boundary_loops(both, loop_a, shifted);

    GlueTwoResult out;
    out.mesh = std::move(glued.mesh);
    const size_t nv = glued.vertex_to_original.size();
    out.vertex_to_a.assign(nv, -1);
    out.vertex_to_b.assign(nv, -1);
    for (size_t r = 0; r < nv; ++r) {
        const int v = glued.vertex_to_original[r];
        if (v < na) out.vertex_to_a[r] = v;
        else out.vertex_to_b[r] = v - na;
    }
    for (size_t i = 0; i < loop_a.size(); ++i)
        out.vertex_to_b[size_t(glued.original_to_vertex[size_t(loop_a[i])])] = loop_b[i];
    for (int f = 0; f < a.face_count(); ++f) {
        out.face_to_a.push_back(f);
        out.face_to_b.push_back(-1);
    }
    for (int f = 0; f < b.face_count(); ++f) {
        out.face_to_a.push_back(-1);
        out.face_to_b.push_back(f);
    }
    return out;
}

namespace {

struct Cell {
    int64_t x, y, z;
    bool operator==(const Cell& o) const { return x == o.x && y == o.y && z == o.z; }
};

// Cells of a surface are strongly correlated (a plane has constant z), and linear probing
// needs well-mixed low bits: combine, then apply the splitmix64 finalizer.
uint64_t hash_cell(const Cell& c) {
    uint64_t h = uint64_t(c.x) * 0x9E3779B97F4A7C15ull ^ uint64_t(c.y) * 0xC2B2AE3D27D4EB4Full ^
                 uint64_t(c.z) * 0x165667B19E3779F9ull;
    h ^= h >> 30;
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 27;
    h *= 0x94D049BB133111EBull;
    return h ^ (h >> 31);
}

// Open-addressing table from a cell to the latest representative in it (earlier ones are
// chained by the caller). A slot holds 32 bits of the cell's hash and the vertex, so probing
// seldom reads positions; the table grows with the representatives rather than the input, so
// it stays small, and in cache, when most vertices weld.
template <class CellOfVertex>
class CellTable {
public:
    explicit CellTable(CellOfVertex cell_of_vertex) : cell_of_vertex_(std::move(cell_of_vertex)) {
        slots_.assign(1024, Slot{});
    }

    int head(const Cell& cell) const { return slots_[find(cell, hash_cell(cell))].head; }

    // Makes v the head of its cell; returns the previous head (-1 if the cell was empty).
    int push(const Cell& cell, int v) {
        const uint64_t h = hash_cell(cell);
        Slot& slot = slots_[find(cell, h)];
        const int previous = slot.head;
        slot.head = v;
        slot.tag = uint32_t(h >> 32);
        if (previous < 0 && 2 * ++used_ > slots_.size()) grow();
        return previous;
    }

private:
    struct Slot {
        uint32_t tag = 0;
        int head = -1;
    };

    size_t find(const Cell& cell, uint64_t h) const {
        const size_t mask = slots_.size() - 1;
        const uint32_t tag = uint32_t(h >> 32);
        for (size_t i = size_t(h) & mask;; i = (i + 1) & mask) {
            const Slot& s = slots_[i];
            if (s.head < 0 || (s.tag == tag && cell_of_vertex_(s.head) == cell)) return i;
        }
    }

    void grow() {
        std::vector<Slot> old(2 * slots_.size());
        old.swap(slots_);
        const size_t mask = slots_.size() - 1;
        for (const Slot& s : old) {
            if (s.head < 0) continue;
            const uint64_t h = hash_cell(cell_of_vertex_(s.head));
            size_t i = size_t(h) & mask;
            while (slots_[i].head >= 0) i = (i + 1) & mask;
            slots_[i] = s;
        }
    }

    CellOfVertex cell_of_vertex_;
    std::vector<Slot> slots_;
    size_t used_ = 0;
};

}  // namespace

WeldResult weld_vertices(const Mesh& mesh, double tolerance) {
    const char* op = "weld_vertices";
    if (!(tolerance >= 0.0) || !std::isfinite(tolerance))
        fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(op) + ": tolerance " + std::to_string(tolerance) +
                                              " must be finite and >= 0");
    require_channel_sizes(mesh, op);
    require_face_indices(mesh, op);
    const int nv = mesh.vertex_count();

    // Cell size: at least 2.5 tolerances, so the tolerance ball of a point reaches at most one
    // neighbouring cell per axis, on the side of the nearer wall; up to 20 tolerances when
    // points are sparse (the typical spacing of n points on a surface of this extent is about
    // extent / sqrt(n)), so that most balls stay inside their own cell and one lookup suffices.
    // A floor relative to the extent keeps cell coordinates below 2^40, so they fit 64-bit
    // integers and their rounding error (about 2^-12 cell) stays far below the margin used.
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const Vec3& p : mesh.positions)
        if (p.allFinite()) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
    const double extent = nv > 0 && lo.allFinite() ? (hi - lo).maxCoeff() : 0.0;
    const double spacing = nv > 0 ? extent / std::sqrt(double(nv)) : 0.0;
    const double cell_size = std::max({2.5 * tolerance, std::min(20.0 * tolerance, spacing),
                                       extent * std::ldexp(1.0, -40), std::numeric_limits<double>::min()});
    const double reach = tolerance / cell_size + 0.01;  // ball radius in cells, plus margin (< 0.5)
    auto scaled = [&](const Vec3& p) -> Vec3 { return (p - lo) / cell_size; };
    auto cell_of = [&](const Vec3& q) {
        return Cell{int64_t(std::floor(q.x())), int64_t(std::floor(q.y())), int64_t(std::floor(q.z()))};
    };
    CellTable table([&](int v) { return cell_of(scaled(mesh.positions[size_t(v)])); });

    WeldResult out;
    out.old_to_new.assign(size_t(nv), -1);
    std::vector<int> representatives;
    std::vector<int> next_in_cell(size_t(nv), -1);
    const double tolerance2 = tolerance * tolerance;
    for (int v = 0; v < nv; ++v) {
        const Vec3& p = mesh.positions[size_t(v)];
        if (!p.allFinite()) {  // never merged; validation reports it
            out.old_to_new[size_t(v)] = int(representatives.size());
            representatives.push_back(v);
            continue;
        }
        const Vec3 q = scaled(p);
        const Cell cell = cell_of(q);
        // Per axis: 0 if the ball stays in the cell, else the direction of the neighbour it reaches.
        int64_t step[3];
        for (int k = 0; k < 3; ++k) {
            const double f = q[k] - std::floor(q[k]);
            step[k] = f < reach ? -1 : f > 1.0 - reach ? 1 : 0;
        }
        int best = -1;
        for (int corner = 0; corner < 8; ++corner) {
            if (((corner & 1) && !step[0]) || ((corner & 2) && !step[1]) || ((corner & 4) && !step[2])) continue;
            const Cell near{cell.x + (corner & 1 ? step[0] : 0), cell.y + (corner & 2 ? step[1] : 0),
                            cell.z + (corner & 4 ? step[2] : 0)};
            for (int r = table.head(near); r >= 0; r = next_in_cell[size_t(r)])
                if ((best < 0 || r < best) && (mesh.positions[size_t(r)] - p).squaredNorm() <= tolerance2) best = r;
        }
        if (best >= 0) {
            out.old_to_new[size_t(v)] = out.old_to_new[size_t(best)];
            continue;
        }
        out.old_to_new[size_t(v)] = int(representatives.size());
        representatives.push_back(v);
        next_in_cell[size_t(v)] = table.push(cell, v);
    }
    out.welded_count = nv - int(representatives.size());
    out.mesh = shell_of(mesh);
    out.mesh.positions.reserve(representatives.size());
    for (int v : representatives) out.mesh.positions.push_back(mesh.positions[size_t(v)]);
    out.mesh.vertex_attributes = mesh.vertex_attributes.gathered(representatives);
    out.mesh.faces = mesh.faces;
    for (Face& t : out.mesh.faces)
        for (int& v : t) v = out.old_to_new[size_t(v)];
    out.mesh.corner_attributes = mesh.corner_attributes;
    return out;
}

PathsSplit split_along_closed_paths(const Mesh& mesh, const std::vector<std::vector<PathPoint>>& paths) {
    PathsSplit r;
    r.mesh = mesh;
    r.face_to_original.resize(size_t(mesh.face_count()));
    for (int f = 0; f < mesh.face_count(); ++f) r.face_to_original[size_t(f)] = f;
    // Per input edge (smaller vertex first): the path vertices laid on it, at their parameter
    // from the smaller vertex, and which path each belongs to.
    struct OnEdge {
        double t;
        int vertex, path;
    };
    std::map<std::pair<int, int>, std::vector<OnEdge>> laid;
    std::vector<int> path_of_vertex(size_t(mesh.vertex_count()), -1);
    const int n = mesh.vertex_count();
    for (size_t k = 0; k < paths.size(); ++k) {
        const std::string curve = "curve " + std::to_string(k) + ": ";
        std::vector<PathPoint> path = paths[k];
        std::vector<std::pair<std::pair<int, int>, double>> edge_of_point(path.size(), {{-1, -1}, 0.0});
        for (size_t i = 0; i < path.size(); ++i) {
            PathPoint& p = path[i];
            if (p.a >= 0 && p.a < n && p.b < 0 && path_of_vertex[size_t(p.a)] >= 0)
                fail(SMAP_ERROR_INVALID_ARGUMENT, "curves " + std::to_string(path_of_vertex[size_t(p.a)]) + " and " +
                                                      std::to_string(k) + " share " + describe_path_point(i, p));
            if (p.b < 0 || p.a < 0 || p.b >= n || p.a >= n || !(p.t > 0.0 && p.t < 1.0)) continue;
            const std::pair<int, int> key{std::min(p.a, p.b), std::max(p.a, p.b)};
            const double t = p.a < p.b ? p.t : 1.0 - p.t;
            edge_of_point[i] = {key, t};
            const auto found = laid.find(key);
            if (found == laid.end()) continue;
            // The piece of the edge that holds t, between laid vertices (or the edge's ends).
            int from = key.first, to = key.second;
            double lo = 0.0, hi = 1.0;
            for (const OnEdge& e : found->second) {
                if (std::abs(e.t - t) < 1e-12)
                    fail(SMAP_ERROR_INVALID_ARGUMENT, "curves " + std::to_string(e.path) + " and " + std::to_string(k) +
                                                          " share " + describe_path_point(i, p));
                if (e.t < t && e.t > lo) lo = e.t, from = e.vertex;
                if (e.t > t && e.t < hi) hi = e.t, to = e.vertex;
            }
            p = PathPoint{from, to, (t - lo) / (hi - lo)};
        }
        PathSplit split;
        try {
            split = split_along_path(r.mesh, Connectivity(r.mesh), path, true);
        } catch (const Error& e) {
            throw Error(e.status(), curve + e.what());
        }
        for (size_t i = 0; i < path.size(); ++i) {
            const int v = split.path_vertices[i];
            if (size_t(v) >= path_of_vertex.size()) path_of_vertex.resize(size_t(v) + 1, -1);
            path_of_vertex[size_t(v)] = int(k);
            if (edge_of_point[i].first.first >= 0)
                laid[edge_of_point[i].first].push_back({edge_of_point[i].second, v, int(k)});
        }
        std::vector<int> faces(split.face_to_original.size());
        for (size_t f = 0; f < faces.size(); ++f) faces[f] = r.face_to_original[size_t(split.face_to_original[f])];
        r.face_to_original = std::move(faces);
        r.added_vertices += split.added_vertices;
        r.cycles.push_back(split.path_vertices);
        r.mesh = std::move(split.mesh);
    }
    return r;
}

Mesh subdivide_midpoints(const Mesh& mesh, const Connectivity& connectivity) {
    require_channel_sizes(mesh, "subdivide_midpoints");
    Mesh out = shell_of(mesh);
    out.positions = mesh.positions;
    out.vertex_attributes = mesh.vertex_attributes;
    std::vector<int> midpoint(size_t(connectivity.edge_count()), -1);
    out.faces.reserve(4 * mesh.faces.size());
    std::vector<int> corner_source;  // per output corner: input corner a, b (equal at a vertex)
    corner_source.reserve(24 * mesh.faces.size());
    for (int f = 0; f < mesh.face_count(); ++f) {
        const Face& t = mesh.faces[size_t(f)];
        int m[3];
        for (int k = 0; k < 3; ++k) {
            const int e = connectivity.edge_of(3 * f + k);  // halfedge t[k] -> t[k + 1]
            if (midpoint[size_t(e)] < 0) {
                const int a = t[size_t(k)], b = t[size_t((k + 1) % 3)];
                midpoint[size_t(e)] = int(out.positions.size());
                out.positions.push_back(0.5 * (mesh.positions[size_t(a)] + mesh.positions[size_t(b)]));
                append_blend(out.vertex_attributes, {{a, 0.5}, {b, 0.5}});
            }
            m[k] = midpoint[size_t(e)];
        }
        const int c = 3 * f;
        auto corner = [&](int a, int b) {
            corner_source.push_back(c + a);
            corner_source.push_back(c + b);
        };
        out.faces.push_back(Face{t[0], m[0], m[2]});
        corner(0, 0), corner(0, 1), corner(2, 0);
        out.faces.push_back(Face{t[1], m[1], m[0]});
        corner(1, 1), corner(1, 2), corner(0, 1);
        out.faces.push_back(Face{t[2], m[2], m[1]});
        corner(2, 2), corner(2, 0), corner(1, 2);
        out.faces.push_back(Face{m[0], m[1], m[2]});
        corner(0, 1), corner(1, 2), corner(2, 0);
    }
    for (const Channel& source : mesh.corner_attributes.channels()) {
        Channel& channel = out.corner_attributes.add(source.name, source.dimension, corner_source.size() / 2);
        const size_t d = size_t(source.dimension);
        for (size_t corner = 0; corner < corner_source.size() / 2; ++corner)
            for (size_t i = 0; i < d; ++i)
                channel.values[corner * d + i] =
                    float(0.5 * (double(source.values[size_t(corner_source[2 * corner]) * d + i]) +
                                 double(source.values[size_t(corner_source[2 * corner + 1]) * d + i])));
    }
    return out;
}

}  // namespace smap
