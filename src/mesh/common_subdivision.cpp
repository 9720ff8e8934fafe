// The common subdivision of a mesh and an intrinsic triangulation of it (see
// intrinsic_triangulation.h).
#include "core/error.h"
#include "mesh/intrinsic_triangulation.h"

#include <algorithm>
#include <map>
#include <string>

namespace smap {

namespace {

// A point of the refined mesh as a combination of at most three vertices (of one intrinsic
// triangle, or of one input face).
struct Combination {
    std::array<int, 3> vertex = {0, 0, 0};
    std::array<double, 3> weight = {1.0, 0.0, 0.0};
};

// The mean of several combinations that all lie in one triangle (so at most three vertices).
Combination mean_of(const std::vector<Combination>& parts, const char* what) {
    std::map<int, double> sum;
    for (const Combination& c : parts)
        for (int k = 0; k < 3; ++k)
            if (c.weight[size_t(k)] != 0.0) sum[c.vertex[size_t(k)]] += c.weight[size_t(k)] / double(parts.size());
    if (sum.size() > 3) fail(SMAP_ERROR_NUMERICAL, std::string("common subdivision: a cell spans more than one ") + what);
    Combination out;
    out.weight = {0.0, 0.0, 0.0};
    int k = 0;
    for (const auto& [v, w] : sum) {
        out.vertex[size_t(k)] = v;
        out.weight[size_t(k)] = w;
        ++k;
    }
    for (; k < 3; ++k) out.vertex[size_t(k)] = out.vertex[0];
    return out;
}

// Channels of the refined mesh: vertex channels by the input combinations, corner channels by
// the weights of each refined corner over its parent face's corners; texture and name shared.
void carry_channels(const Mesh& input, const std::vector<Combination>& at_input, CommonSubdivision& out) {
    const size_t nv = out.mesh.positions.size();
    for (const Channel& ch : input.vertex_attributes.channels()) {
        Channel& dst = out.mesh.vertex_attributes.add(ch.name, ch.dimension, nv);
        for (size_t v = 0; v < nv; ++v)
            for (int d = 0; d < ch.dimension; ++d) {
                double value = 0.0;
                for (int k = 0; k < 3; ++k)
                    value += at_input[v].weight[size_t(k)] * double(ch.at(size_t(at_input[v].vertex[size_t(k)]))[d]);
                dst.at(v)[d] = float(value);
            }
    }
    const size_t nc = 3 * out.mesh.faces.size();
    for (const Channel& ch : input.corner_attributes.channels()) {
        Channel& dst = out.mesh.corner_attributes.add(ch.name, ch.dimension, nc);
        for (size_t rf = 0; rf < out.mesh.faces.size(); ++rf) {
            const int f = out.parent_face[rf];
            const Face& parent = input.faces[size_t(f)];
            for (int k = 0; k < 3; ++k) {
                const Combination& c = at_input[size_t(out.mesh.faces[rf][size_t(k)])];
                for (int d = 0; d < ch.dimension; ++d) {
                    double value = 0.0;
                    for (int j = 0; j < 3; ++j) {
                        if (c.weight[size_t(j)] == 0.0) continue;
                        const auto corner = std::find(parent.begin(), parent.end(), c.vertex[size_t(j)]);
                        if (corner == parent.end())
                            fail(SMAP_ERROR_NUMERICAL,
                                 "common subdivision: a refined corner is outside its face " + std::to_string(f));
                        value += c.weight[size_t(j)] * double(ch.at(3 * size_t(f) + size_t(corner - parent.begin()))[d]);
                    }
                    dst.at(3 * rf + size_t(k))[d] = float(value);
                }
            }
        }
    }
    out.mesh.base_color_texture = input.base_color_texture;
    out.mesh.name = input.name;
}

// A traced edge's piece inside one input face, between two points of the face's boundary, with
// the intrinsic faces on its left and right (seen from `from` towards `to`).
struct Chord {
    int from, to, left_face, right_face;
};

class Builder {
public:
    Builder(const Mesh& input, const std::vector<TracedEdge>& edges, const std::vector<int>& uncut_face_in)
        : input_(input), edges_(edges), uncut_face_in_(uncut_face_in), mc_(input) {
        if (uncut_face_in.size() != input.faces.size())
            fail(SMAP_ERROR_INVALID_ARGUMENT, "common subdivision: one intrinsic face per uncut input face is needed");
        const int n = input.vertex_count();
        out_.input_vertices = n;
        out_.mesh.positions = input.positions;
        for (int v = 0; v < n; ++v) {
            Combination c;
            c.vertex = {v, v, v};
            at_intrinsic_.push_back(c);
            at_input_.push_back(c);
        }
        edge_points_.resize(size_t(mc_.edge_count()));
        chords_.resize(input.faces.size());
    }

    CommonSubdivision build() {
        trace_edges();
        for (int f = 0; f < input_.face_count(); ++f) split_face(f);
        finish();
        return std::move(out_);
    }

private:
    void trace_edges() {
        for (const TracedEdge& edge : edges_) {
            const std::vector<IntrinsicTriangulation::Crossing>& crossings = edge.crossings;
            if (crossings.empty()) continue;
            int previous = edge.from;
            for (const IntrinsicTriangulation::Crossing& c : crossings) {
                const int x = c.mesh_halfedge;
                const int id = out_.mesh.vertex_count();
                const Vec3& p = input_.positions[size_t(mc_.from(x))];
                const Vec3& q = input_.positions[size_t(mc_.to(x))];
                out_.mesh.positions.push_back((1.0 - c.t) * p + c.t * q);
                Combination on_intrinsic;
                on_intrinsic.vertex = {edge.from, edge.to, edge.from};
                on_intrinsic.weight = {1.0 - c.s, c.s, 0.0};
                at_intrinsic_.push_back(on_intrinsic);
                Combination on_input;
                on_input.vertex = {mc_.from(x), mc_.to(x), mc_.from(x)};
                on_input.weight = {1.0 - c.t, c.t, 0.0};
                at_input_.push_back(on_input);
                const int e = mc_.edge_of(x);
                const double along_edge = mc_.edge_halfedge(e) == x ? c.t : 1.0 - c.t;
                edge_points_[size_t(e)].push_back({along_edge, id});
                chords_[size_t(x / 3)].push_back({previous, id, edge.left_face, edge.right_face});
                previous = id;
            }
            const int last = mc_.opposite(crossings.back().mesh_halfedge);
            if (last < 0) fail(SMAP_ERROR_NUMERICAL, "common subdivision: a traced edge leaves the surface across its boundary");
            chords_[size_t(last / 3)].push_back({previous, edge.to, edge.left_face, edge.right_face});
        }
    }

    // The face's boundary, counter-clockwise: each corner followed by the points on its edge.
    std::vector<int> boundary_of(int f) const {
        std::vector<int> ring;
        for (int k = 0; k < 3; ++k) {
            const int x = 3 * f + k;
            ring.push_back(mc_.from(x));
            const int e = mc_.edge_of(x);
            std::vector<std::pair<double, int>> pts = edge_points_[size_t(e)];
            if (mc_.edge_halfedge(e) != x)
                for (auto& p : pts) p.first = 1.0 - p.first;
            std::sort(pts.begin(), pts.end());
            for (const auto& p : pts) ring.push_back(p.second);
        }
        return ring;
    }

    // Non-crossing chords cut the face's boundary polygon into convex cells: taken innermost
    // first (shortest span along the ring), each chord cuts off the ring's points between its
    // ends. A cell lies in the intrinsic face on its side of any of its chords.
    void split_face(int f) {
        const std::vector<int> ring = boundary_of(f);
        const int m = int(ring.size());
        std::map<int, int> slot;
        for (int i = 0; i < m; ++i) slot[ring[size_t(i)]] = i;
        struct Cut {
            int first, last;       // ring positions, first < last
            int inside, outside;   // intrinsic faces of the cell cut off (first..last) and of the rest
        };
        std::vector<Cut> cuts;
        for (const Chord& chord : chords_[size_t(f)]) {
            auto a = slot.find(chord.from), b = slot.find(chord.to);
            if (a == slot.end() || b == slot.end())
                fail(SMAP_ERROR_NUMERICAL, "common subdivision: a traced edge leaves face " + std::to_string(f) + " off its boundary");
            // The cell first..last runs counter-clockwise along the ring and closes along the
            // chord from last to first, so it lies to the chord's left when the chord runs that way.
            if (a->second > b->second) cuts.push_back({b->second, a->second, chord.left_face, chord.right_face});
            else cuts.push_back({a->second, b->second, chord.right_face, chord.left_face});
        }
        std::sort(cuts.begin(), cuts.end(),
                  [](const Cut& x, const Cut& y) { return x.last - x.first < y.last - y.first; });
        std::vector<int> after(static_cast<size_t>(m));
        for (int i = 0; i < m; ++i) after[size_t(i)] = (i + 1) % m;
        std::vector<char> removed(size_t(m), 0);
        int rest_face = cuts.empty() ? uncut_face_in_[size_t(f)] : -1;
        for (const Cut& cut : cuts) {
            if (removed[size_t(cut.first)] || removed[size_t(cut.last)])
                fail(SMAP_ERROR_NUMERICAL, "common subdivision: traced edges cross in face " + std::to_string(f));
            std::vector<int> cell = {ring[size_t(cut.first)]};
            int i = after[size_t(cut.first)];
            for (; i != cut.last; i = after[size_t(i)]) {
                cell.push_back(ring[size_t(i)]);
                removed[size_t(i)] = 1;
            }
            cell.push_back(ring[size_t(cut.last)]);
            after[size_t(cut.first)] = cut.last;
            emit_cell(f, cell, cut.inside);
            rest_face = cut.outside;  // the last chord taken is outermost: it borders the rest
        }
        std::vector<int> rest;
        int i = 0;
        do {
            rest.push_back(ring[size_t(i)]);
            i = after[size_t(i)];
        } while (i != 0);
        emit_cell(f, rest, rest_face);
    }

    // Triangulates a convex cell: a fan from a vertex that sees every other edge at a positive
    // angle, or from an added centroid when collinear points on the cell's sides leave none.
    void emit_cell(int f, const std::vector<int>& cell, int intrinsic_face) {
        const int m = int(cell.size());
        if (m < 3) fail(SMAP_ERROR_NUMERICAL, "common subdivision: a cell of face " + std::to_string(f) + " has fewer than 3 corners");
        const Vec3 normal = face_normal(f);
        const double scale = (position(cell[1]) - position(cell[0])).squaredNorm();
        auto proper = [&](int a, int b, int c) {
            const double area2 = (position(b) - position(a)).cross(position(c) - position(a)).dot(normal);
            return area2 > 1e-12 * scale;
        };
        for (int apex = 0; apex < m; ++apex) {
            bool ok = true;
            for (int k = 1; k + 1 < m && ok; ++k)
                ok = proper(cell[size_t(apex)], cell[size_t((apex + k) % m)], cell[size_t((apex + k + 1) % m)]);
            if (!ok) continue;
            for (int k = 1; k + 1 < m; ++k)
                add_face(f, intrinsic_face, {cell[size_t(apex)], cell[size_t((apex + k) % m)], cell[size_t((apex + k + 1) % m)]});
            return;
        }
        const int centre = out_.mesh.vertex_count();
        Vec3 p = Vec3::Zero();
        std::vector<Combination> on_intrinsic, on_input;
        for (int v : cell) {
            p += position(v) / double(m);
            on_intrinsic.push_back(at_intrinsic_[size_t(v)]);
            on_input.push_back(at_input_[size_t(v)]);
        }
        out_.mesh.positions.push_back(p);
        at_intrinsic_.push_back(mean_of(on_intrinsic, "intrinsic triangle"));
        at_input_.push_back(mean_of(on_input, "input face"));
        for (int k = 0; k < m; ++k) add_face(f, intrinsic_face, {centre, cell[size_t(k)], cell[size_t((k + 1) % m)]});
    }

    const Vec3& position(int v) const { return out_.mesh.positions[size_t(v)]; }
    Vec3 face_normal(int f) const {
        const Face& t = input_.faces[size_t(f)];
        const Vec3& a = input_.positions[size_t(t[0])];
        return (input_.positions[size_t(t[1])] - a).cross(input_.positions[size_t(t[2])] - a).normalized();
    }
    void add_face(int f, int intrinsic_face, const Face& face) {
        out_.mesh.faces.push_back(face);
        out_.parent_face.push_back(f);
        out_.intrinsic_face.push_back(intrinsic_face);
    }

    void finish() {
        out_.halfedge_points.resize(3 * input_.faces.size());
        for (int h = 0; h < 3 * input_.face_count(); ++h) {
            const int e = mc_.edge_of(h);
            std::vector<std::pair<double, int>> points = edge_points_[size_t(e)];
            if (mc_.edge_halfedge(e) != h)
                for (auto& p : points) p.first = 1.0 - p.first;
            std::sort(points.begin(), points.end());
            for (const auto& p : points) out_.halfedge_points[size_t(h)].push_back(p.second);
        }
        for (const Combination& c : at_intrinsic_) {
            out_.intrinsic_vertices.push_back(c.vertex);
            out_.intrinsic_weights.push_back(c.weight);
        }
        carry_channels(input_, at_input_, out_);
    }

    const Mesh& input_;
    const std::vector<TracedEdge>& edges_;
    const std::vector<int>& uncut_face_in_;
    Connectivity mc_;
    CommonSubdivision out_;
    std::vector<Combination> at_intrinsic_, at_input_;
    std::vector<std::vector<std::pair<double, int>>> edge_points_;
    std::vector<std::vector<Chord>> chords_;
};

}  // namespace

CommonSubdivision common_subdivision(const Mesh& input, const std::vector<TracedEdge>& edges,
                                     const std::vector<int>& uncut_face_in) {
    return Builder(input, edges, uncut_face_in).build();
}

CommonSubdivision common_subdivision(const Mesh& input, const IntrinsicTriangulation& intrinsic) {
    std::vector<TracedEdge> edges;
    std::vector<int> uncut_face_in(input.faces.size(), -1);
    for (int h = 0; h < 3 * intrinsic.face_count(); ++h) {
        const int x = intrinsic.mesh_halfedge(h);
        if (x >= 0) uncut_face_in[size_t(x / 3)] = h / 3;
        const int t = intrinsic.twin(h);
        if (t >= 0 && t < h) continue;
        edges.push_back({intrinsic.from(h), intrinsic.to(h), intrinsic.trace(h), h / 3, t >= 0 ? t / 3 : -1});
    }
    return common_subdivision(input, edges, uncut_face_in);
}

CommonSubdivision identity_refinement(const Mesh& input) {
    CommonSubdivision out;
    out.input_vertices = input.vertex_count();
    out.mesh = input;
    out.parent_face.resize(input.faces.size());
    for (size_t f = 0; f < input.faces.size(); ++f) out.parent_face[f] = int(f);
    for (int v = 0; v < input.vertex_count(); ++v) {
        out.intrinsic_vertices.push_back({v, v, v});
        out.intrinsic_weights.push_back({1.0, 0.0, 0.0});
    }
    return out;
}

CommonSubdivision refinement_of_faces(const Mesh& input, const std::vector<FacePoint>& added, std::vector<Face> faces,
                                      std::vector<int> parent_faces) {
    const int n = input.vertex_count(), total = n + int(added.size());
    if (faces.size() != parent_faces.size())
        fail(SMAP_ERROR_SIZE_MISMATCH, "refinement: " + std::to_string(faces.size()) + " faces but " +
                                           std::to_string(parent_faces.size()) + " parent faces");
    CommonSubdivision out;
    out.input_vertices = n;
    out.mesh.positions = input.positions;
    std::vector<Combination> at_input(static_cast<size_t>(n));
    for (int v = 0; v < n; ++v) at_input[size_t(v)] = Combination{{v, v, v}, {1.0, 0.0, 0.0}};
    for (size_t i = 0; i < added.size(); ++i) {
        const FacePoint& p = added[i];
        if (p.face < 0 || p.face >= input.face_count())
            fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, "refinement: added vertex " + std::to_string(n + int(i)) + " names face " +
                                                    std::to_string(p.face) + " of " + std::to_string(input.face_count()));
        const Face& t = input.faces[size_t(p.face)];
        Combination c{{t[0], t[1], t[2]}, p.weight};
        out.mesh.positions.push_back(p.weight[0] * input.positions[size_t(t[0])] + p.weight[1] * input.positions[size_t(t[1])] +
                                     p.weight[2] * input.positions[size_t(t[2])]);
        at_input.push_back(c);
    }
    for (size_t f = 0; f < faces.size(); ++f) {
        for (int v : faces[f])
            if (v < 0 || v >= total)
                fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, "refinement: face " + std::to_string(f) + " names vertex " +
                                                        std::to_string(v) + " of " + std::to_string(total));
        if (parent_faces[f] < 0 || parent_faces[f] >= input.face_count())
            fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, "refinement: face " + std::to_string(f) + " has parent " +
                                                    std::to_string(parent_faces[f]) + " of " + std::to_string(input.face_count()));
    }
    out.mesh.faces = std::move(faces);
    out.parent_face = std::move(parent_faces);
    for (const Combination& c : at_input) {
        out.intrinsic_vertices.push_back(c.vertex);
        out.intrinsic_weights.push_back(c.weight);
    }
    carry_channels(input, at_input, out);
    return out;
}

CommonSubdivision split_faces(const Mesh& input, const CommonSubdivision& refinement, const std::vector<int>& faces) {
    const Mesh& m = refinement.mesh;
    if (refinement.input_vertices != input.vertex_count() || refinement.intrinsic_vertices.size() != m.positions.size() ||
        refinement.parent_face.size() != m.faces.size())
        fail(SMAP_ERROR_SIZE_MISMATCH, "split faces: the refinement is not one of this mesh's own triangles");
    std::vector<Combination> at_input(m.positions.size());
    for (size_t v = 0; v < at_input.size(); ++v)
        at_input[v] = Combination{refinement.intrinsic_vertices[v], refinement.intrinsic_weights[v]};

    CommonSubdivision out;
    out.input_vertices = refinement.input_vertices;
    out.mesh.positions = m.positions;
    std::map<std::pair<int, int>, int> midpoint;
    auto key = [](int a, int b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
    for (int f : faces) {
        if (f < 0 || f >= m.face_count())
            fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, "split faces: face " + std::to_string(f) + " is not one of the " +
                                                    std::to_string(m.face_count()) + " faces");
        const Face& t = m.faces[size_t(f)];
        for (int k = 0; k < 3; ++k) {
            const int a = t[size_t(k)], b = t[size_t((k + 1) % 3)];
            if (midpoint.count(key(a, b))) continue;
            const Combination c = mean_of({at_input[size_t(a)], at_input[size_t(b)]}, "input face");
            Vec3 position = Vec3::Zero();
            for (int j = 0; j < 3; ++j) position += c.weight[size_t(j)] * input.positions[size_t(c.vertex[size_t(j)])];
            midpoint[key(a, b)] = int(out.mesh.positions.size());
            out.mesh.positions.push_back(position);
            at_input.push_back(c);
        }
    }
    // Marked faces into four; a neighbour with one or two split edges into two or three, so no
    // vertex hangs on an edge.
    auto add = [&](int parent, int a, int b, int c) {
        out.mesh.faces.push_back({a, b, c});
        out.parent_face.push_back(parent);
    };
    for (int f = 0; f < m.face_count(); ++f) {
        const Face& t = m.faces[size_t(f)];
        const int parent = refinement.parent_face[size_t(f)];
        int mid[3], count = 0;
        for (int k = 0; k < 3; ++k) {
            const auto it = midpoint.find(key(t[size_t(k)], t[size_t((k + 1) % 3)]));
            mid[k] = it == midpoint.end() ? -1 : it->second;
            count += mid[k] >= 0;
        }
        if (count == 0) {
            add(parent, t[0], t[1], t[2]);
        } else if (count == 3) {
            add(parent, t[0], mid[0], mid[2]);
            add(parent, mid[0], t[1], mid[1]);
            add(parent, mid[2], mid[1], t[2]);
            add(parent, mid[0], mid[1], mid[2]);
        } else if (count == 1) {
            const int k = mid[0] >= 0 ? 0 : (mid[1] >= 0 ? 1 : 2);  // edge (x, y), apex z
            const int x = t[size_t(k)], y = t[size_t((k + 1) % 3)], z = t[size_t((k + 2) % 3)];
            add(parent, x, mid[k], z);
            add(parent, mid[k], y, z);
        } else {
            const int k = mid[0] < 0 ? 1 : (mid[1] < 0 ? 2 : 0);  // split edges (x, y) and (y, z)
            const int x = t[size_t(k)], y = t[size_t((k + 1) % 3)], z = t[size_t((k + 2) % 3)];
            const int p = mid[k], q = mid[(k + 1) % 3];
            add(parent, p, y, q);
            add(parent, x, p, q);
            add(parent, x, q, z);
        }
    }
    for (const Combination& c : at_input) {
        out.intrinsic_vertices.push_back(c.vertex);
        out.intrinsic_weights.push_back(c.weight);
    }
    carry_channels(input, at_input, out);
    return out;
}

}  // namespace smap
