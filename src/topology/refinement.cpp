// smap topology: batched midpoint edge splits.
#include "topology/refinement.h"

#include "core/error.h"
#include "mesh/editing.h"

#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <unordered_map>

namespace smap::topology {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace


RefinableMesh::RefinableMesh(const Mesh& input)
    : input_vertex_attributes_(input.vertex_attributes),
      input_corner_attributes_(input.corner_attributes),
      texture_(input.base_color_texture),
      name_(input.name),
      input_vertex_count_(input.vertex_count()),
      positions_(input.positions),
      faces_(input.faces),
      face_origin_(input.faces.size()),
      face_barycentric_(input.faces.size()),
      connectivity_(input) {
    for (size_t f = 0; f < faces_.size(); ++f) {
        face_origin_[f] = int(f);
        face_barycentric_[f] = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
    }
}

std::vector<double> RefinableMesh::edge_lengths() const {
    std::vector<double> lengths(size_t(connectivity_.edge_count()));
    for (int e = 0; e < connectivity_.edge_count(); ++e) {
        const int h = connectivity_.edge_halfedge(e);
        lengths[size_t(e)] = (positions_[size_t(connectivity_.from(h))] - positions_[size_t(connectivity_.to(h))]).norm();
    }
    return lengths;
}

std::vector<int> RefinableMesh::split_edges(const std::vector<std::pair<int, int>>& edges) {
    std::unordered_map<uint64_t, int> midpoint;
    std::vector<int> result;
    result.reserve(edges.size());
    for (const auto& ab : edges) {
        const int a = ab.first, b = ab.second;
        const uint64_t key = edge_key(a, b);
        auto it = midpoint.find(key);
        if (it == midpoint.end()) {
            if (a < 0 || b < 0 || a >= vertex_count() || b >= vertex_count() ||
                (find_halfedge(connectivity_, a, b) < 0 && find_halfedge(connectivity_, b, a) < 0))
                fail(SMAP_ERROR_INVALID_ARGUMENT,
                     "split: (" + std::to_string(a) + ", " + std::to_string(b) + ") is not an edge");
            const int m = vertex_count();
            positions_.push_back(0.5 * (positions_[size_t(a)] + positions_[size_t(b)]));
            vertex_origin_.push_back({a, b});
            it = midpoint.emplace(key, m).first;
        }
        result.push_back(it->second);
    }
    if (midpoint.empty()) return result;

    const size_t face_count = faces_.size();
    auto add_face = [&](size_t parent, const Face& face, const std::array<Vec3, 3>& bary, bool reuse) {
        if (reuse) {
            faces_[parent] = face;
            face_barycentric_[parent] = bary;
        } else {
            faces_.push_back(face);
            face_origin_.push_back(face_origin_[parent]);
            face_barycentric_.push_back(bary);
        }
    };
    for (size_t f = 0; f < face_count; ++f) {
        const Face c = faces_[f];
        const std::array<Vec3, 3> cb = face_barycentric_[f];
        int mid[3];
        Vec3 mid_bary[3];
        int split_count = 0;
        for (int k = 0; k < 3; ++k) {
            auto it = midpoint.find(edge_key(c[size_t(k)], c[size_t((k + 1) % 3)]));
            mid[k] = it == midpoint.end() ? -1 : it->second;
            if (mid[k] >= 0) {
                ++split_count;
                mid_bary[k] = 0.5 * (cb[size_t(k)] + cb[size_t((k + 1) % 3)]);
            }
        }
        if (split_count == 0) continue;
        if (split_count == 1) {
            int k = 0;
            while (mid[k] < 0) ++k;
            const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
            add_face(f, {c[size_t(k)], mid[k], c[size_t(k2)]}, {cb[size_t(k)], mid_bary[k], cb[size_t(k2)]}, true);
            add_face(f, {mid[k], c[size_t(k1)], c[size_t(k2)]}, {mid_bary[k], cb[size_t(k1)], cb[size_t(k2)]}, false);
        } else if (split_count == 2) {
            // Rotate so that edges k and k + 1 are split and edge k + 2 is not.
            int k = 0;
            while (!(mid[k] >= 0 && mid[(k + 1) % 3] >= 0)) ++k;
            const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
            const int a = c[size_t(k)], b = c[size_t(k1)], d = c[size_t(k2)];
            const int m1 = mid[k], m2 = mid[k1];
            add_face(f, {m1, b, m2}, {mid_bary[k], cb[size_t(k1)], mid_bary[k1]}, true);
            // The quad (a, m1, m2, d): cut along its shorter diagonal.
            const double am2 = (positions_[size_t(a)] - positions_[size_t(m2)]).squaredNorm();
            const double m1d = (positions_[size_t(m1)] - positions_[size_t(d)]).squaredNorm();
            if (am2 <= m1d) {
                add_face(f, {a, m1, m2}, {cb[size_t(k)], mid_bary[k], mid_bary[k1]}, false);
                add_face(f, {a, m2, d}, {cb[size_t(k)], mid_bary[k1], cb[size_t(k2)]}, false);
            } else {
                add_face(f, {a, m1, d}, {cb[size_t(k)], mid_bary[k], cb[size_t(k2)]}, false);
                add_face(f, {m1, m2, d}, {mid_bary[k], mid_bary[k1], cb[size_t(k2)]}, false);
            }
        } else {
            add_face(f, {mid[0], mid[1], mid[2]}, {mid_bary[0], mid_bary[1], mid_bary[2]}, true);
            for (int k = 0; k < 3; ++k) {
                const int kp = (k + 2) % 3;
                add_face(f, {c[size_t(k)], mid[k], mid[kp]}, {cb[size_t(k)], mid_bary[k], mid_bary[kp]}, false);
            }
        }
    }
    connectivity_ = Connectivity(faces_, vertex_count());
    return result;
}

Mesh RefinableMesh::to_mesh() const {
    Mesh mesh;
    mesh.name = name_;
    mesh.base_color_texture = texture_;
    mesh.positions = positions_;
    mesh.faces = faces_;
    const size_t n = positions_.size();
    for (const Channel& channel : input_vertex_attributes_.channels()) {
        Channel& out = mesh.vertex_attributes.add(channel.name, channel.dimension, n);
        std::copy(channel.values.begin(), channel.values.end(), out.values.begin());
        for (size_t v = size_t(input_vertex_count_); v < n; ++v) {
            const Origin& o = vertex_origin_[v - size_t(input_vertex_count_)];
            for (int d = 0; d < channel.dimension; ++d)
                out.at(v)[d] = 0.5f * (out.at(size_t(o.a))[d] + out.at(size_t(o.b))[d]);
        }
    }
    for (const Channel& channel : input_corner_attributes_.channels()) {
        Channel& out = mesh.corner_attributes.add(channel.name, channel.dimension, 3 * faces_.size());
        for (size_t f = 0; f < faces_.size(); ++f) {
            const size_t source_face = size_t(face_origin_[f]);
            for (int k = 0; k < 3; ++k) {
                const Vec3& w = face_barycentric_[f][size_t(k)];
                for (int d = 0; d < channel.dimension; ++d) {
                    double value = 0.0;
                    for (int j = 0; j < 3; ++j) value += w[j] * double(channel.at(3 * source_face + size_t(j))[d]);
                    out.at(3 * f + size_t(k))[d] = float(value);
                }
            }
        }
    }
    return mesh;
}

std::vector<std::pair<int, int>> edges_to_open(const RefinableMesh& mesh, const std::vector<char>& blocked, int source,
                                               const std::vector<int>& target_vertices,
                                               const std::vector<std::pair<int, int>>& target_edges,
                                               const std::unordered_set<uint64_t>& kept, bool& found) {
    const Connectivity& c = mesh.connectivity();
    const int n = c.vertex_count();
    const auto& positions = mesh.positions();
    auto is_blocked = [&](int v) { return v == source || (size_t(v) < blocked.size() && blocked[size_t(v)]); };
    auto dangerous = [&](int h) {
        const int a = c.from(h), b = c.to(h);
        return is_blocked(a) && is_blocked(b) && !kept.count(edge_key(a, b));
    };
    // Nodes: vertex v is v, the midpoint of edge e is n + e.
    std::vector<char> is_target(size_t(n + c.edge_count()), 0);
    for (int t : target_vertices) is_target[size_t(t)] = 1;
    for (const auto& ab : target_edges) {
        const int h = find_halfedge(c, ab.first, ab.second) >= 0 ? find_halfedge(c, ab.first, ab.second)
                                                                  : find_halfedge(c, ab.second, ab.first);
        if (h >= 0 && dangerous(h)) is_target[size_t(n + c.edge_of(h))] = 1;
    }
    auto position = [&](int node) -> Vec3 {
        if (node < n) return positions[size_t(node)];
        const int h = c.edge_halfedge(node - n);
        return 0.5 * (positions[size_t(c.from(h))] + positions[size_t(c.to(h))]);
    };
    std::vector<double> distance(is_target.size(), kInfinity);
    std::vector<int> parent(is_target.size(), -1);
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    distance[size_t(source)] = 0.0;
    queue.push({0.0, source});
    int reached = -1;
    auto relax = [&](int from, int to) {
        const double d = distance[size_t(from)] + (position(from) - position(to)).norm();
        if (d < distance[size_t(to)]) {
            distance[size_t(to)] = d;
            parent[size_t(to)] = from;
            queue.push({d, to});
        }
    };
    // The faces around a midpoint node: its edge's one or two faces.
    auto visit_face = [&](int from, int h_in_face, int skip_vertex) {
        // Apex and the other two edges of the face of half-edge h_in_face.
        for (int k = 0; k < 3; ++k) {
            const int h = h_in_face - h_in_face % 3 + k;
            const int v = c.from(h);
            if (v != skip_vertex && (!is_blocked(v) || is_target[size_t(v)]) && from >= n) relax(from, v);
            if (n + c.edge_of(h) != from && dangerous(h)) relax(from, n + c.edge_of(h));
        }
    };
    while (!queue.empty()) {
        const Entry top = queue.top();
        queue.pop();
        const int node = top.second;
        if (top.first > distance[size_t(node)]) continue;
        if (is_target[size_t(node)]) {
            reached = node;
            break;
        }
        if (node < n) {
            if (node != source && is_blocked(node)) continue;
            c.for_each_outgoing(node, [&](int h) {
                const int b = c.to(h);
                if (!is_blocked(b) || is_target[size_t(b)]) relax(node, b);
                if (node == source && dangerous(h)) relax(node, n + c.edge_of(h));
                const int across = Connectivity::next(h);  // the edge opposite `node`
                if (dangerous(across)) relax(node, n + c.edge_of(across));
                if (c.is_boundary_halfedge(Connectivity::prev(h))) {
                    const int far = c.from(Connectivity::prev(h));
                    if (!is_blocked(far) || is_target[size_t(far)]) relax(node, far);
                }
            });
        } else {
            const int h = c.edge_halfedge(node - n);
            visit_face(node, h, -1);
            if (c.opposite(h) >= 0) visit_face(node, c.opposite(h), -1);
        }
    }
    found = reached >= 0;
    std::vector<std::pair<int, int>> edges;
    for (int node = reached; node >= 0; node = parent[size_t(node)])
        if (node >= n) {
            const int h = c.edge_halfedge(node - n);
            edges.push_back({c.from(h), c.to(h)});
        }
    return edges;
}

DangerousSplit split_dangerous_edges(const Mesh& mesh, const std::vector<char>& blocked,
                                     const std::vector<std::vector<int>>& kept_curves) {
    if (int(blocked.size()) != mesh.vertex_count())
        fail(SMAP_ERROR_SIZE_MISMATCH, "split_dangerous_edges: blocked mask has " + std::to_string(blocked.size()) +
                                           " entries for " + std::to_string(mesh.vertex_count()) + " vertices");
    RefinableMesh refined(mesh);
    const Connectivity& c = refined.connectivity();
    std::unordered_set<uint64_t> kept;
    for (const auto& curve : kept_curves)
        for (size_t k = 1; k < curve.size(); ++k) kept.insert(edge_key(curve[k - 1], curve[k]));
    std::vector<std::pair<int, int>> edges;
    for (int e = 0; e < c.edge_count(); ++e) {
        if (c.is_boundary_edge(e)) continue;
        const int h = c.edge_halfedge(e);
        const int a = c.from(h), b = c.to(h);
        if (blocked[size_t(a)] && blocked[size_t(b)] && !kept.count(edge_key(a, b))) edges.push_back({a, b});
    }
    refined.split_edges(edges);
    DangerousSplit result;
    result.mesh = refined.to_mesh();
    result.blocked = blocked;
    result.blocked.resize(size_t(result.mesh.vertex_count()), 0);
    result.split_count = int(edges.size());
    return result;
}

}  // namespace smap::topology
