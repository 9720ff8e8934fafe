#include "surfacemap/pants_map.h"

#include "conformal/harmonic_map.h"
#include "core/error.h"
#include "core/numbers.h"
#include "location/periodic_locator.h"
#include "mesh/connectivity.h"
#include "mesh/editing.h"
#include "mesh/topology_summary.h"
#include "surfacemap/fold_refinement.h"
#include "surfacemap/layout_overlay.h"
#include "surfacemap/map_json.h"
#include "topology/shortest_paths.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <initializer_list>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace smap::surfacemap {

namespace {

using Cell = location::PeriodicLocator::Triangle;
using pants::CycleKind;
using pants::PantsDecomposition;

constexpr double kOnCycleEdge = 1e-12;  // a barycentric weight this small puts a point on the opposite edge

// The regular hexagon of circumradius 1 inside the locator's unit cell, away from its copies.
Vec2 in_cell(const Vec2& p) { return (p + Vec2(1.5, 1.5)) / 3.0; }

// One surface: its decomposition, seams, the two arcs of every cycle and the hexagon layouts.
class PantsSurface {
public:
    PantsSurface(PantsDecomposition decomposition, const char* which)
        : d_(std::move(decomposition)), mesh_(std::make_shared<const Mesh>(d_.mesh)), c_(*mesh_), which_(which) {
        on_cycle_.assign(size_t(mesh_->vertex_count()), -1);
        cycle_position_.assign(size_t(mesh_->vertex_count()), -1);
        for (size_t k = 0; k < d_.cycles.size(); ++k)
            for (size_t i = 0; i < d_.cycles[k].vertices.size(); ++i) {
                on_cycle_[size_t(d_.cycles[k].vertices[i])] = int(k);
                cycle_position_[size_t(d_.cycles[k].vertices[i])] = int(i);
            }
        trace_seams();
        split_cycles_into_arcs();
        cut_into_hexagons();
    }

    // Per hexagon (2k + label) its six sides' lengths, in layout order from the arc on its
    // pants's first cycle.
    std::vector<std::array<double, 6>> side_lengths() const {
        std::vector<std::array<double, 6>> all;
        for (const Hexagon& h : hexagons_) all.push_back(h.sides);
        return all;
    }

    // Lays every hexagon out onto its polygon (six corners, convex, counter-clockwise): the same
    // polygons on both surfaces make the hexagons' maps agree along every side.
    void lay_out(const std::vector<std::array<Vec2, 6>>& polygons) {
        face_patch_.assign(mesh_->faces.size(), -1);
        corners_.assign(mesh_->faces.size(), Cell{});
        locators_.assign(hexagons_.size(), location::PeriodicLocator());
        hexagon_faces_.assign(hexagons_.size(), {});
        for (size_t f = 0; f < mesh_->faces.size(); ++f)
            if (d_.face_pants[f] < 0) face_patch_[f] = d_.face_pants[f];  // -1 - marker: a cap
        for (size_t patch = 0; patch < hexagons_.size(); ++patch) {
            const Hexagon& hexagon = hexagons_[patch];
            const Connectivity hc(hexagon.mesh);
            conformal::HarmonicMapOptions o;
            o.corners.assign(hexagon.corners.begin(), hexagon.corners.end());
            o.corner_positions.assign(polygons[patch].begin(), polygons[patch].end());
            const conformal::HarmonicMapResult layout = conformal::harmonic_map(hexagon.mesh, hc, o);
            if (conformal::count_flips(hexagon.mesh, layout.uv) != 0)
                fail(SMAP_ERROR_BAD_GEOMETRY, "pants map: the layout of hexagon " + std::to_string(patch % 2) + " of " +
                                                  pants_name(int(patch / 2)) + " folds");
            (layout.weights == "cotangent" ? cotangent_ : mean_value_) += 1;
            std::vector<Cell> cells;
            for (size_t f = 0; f < hexagon.mesh.faces.size(); ++f) {
                const int g = hexagon.face_to_global[f];
                Cell cell;
                for (int i = 0; i < 3; ++i)
                    cell[size_t(i)] = in_cell(layout.uv[size_t(hexagon.mesh.faces[f][size_t(i)])]);
                face_patch_[size_t(g)] = int(patch);
                corners_[size_t(g)] = cell;
                cells.push_back(cell);
                hexagon_faces_[patch].push_back(g);
            }
            locators_[patch] = location::PeriodicLocator(std::move(cells));
        }
    }

    const PantsDecomposition& decomposition() const { return d_; }
    const std::shared_ptr<const Mesh>& mesh() const { return mesh_; }
    const std::vector<std::array<std::vector<int>, 3>>& seams() const { return seams_; }
    int cotangent_hexagons() const { return cotangent_; }
    int mean_value_hexagons() const { return mean_value_; }

    // The point on a cycle a surface point lies at, if it lies on one: (cycle, arc, fraction).
    bool on_arc(const SurfacePoint& p, int& cycle, int& arc, double& fraction) const {
        const Face& f = mesh_->faces[size_t(p.face)];
        int zero = -1, zeros = 0;
        for (int k = 0; k < 3; ++k)
            if (p.bary[k] <= kOnCycleEdge) {
                zero = k;
                ++zeros;
            }
        double position = -1.0;        // along the cycle in vertex steps from its first vertex
        if (zeros == 3) return false;  // not a point of the face
        if (zeros == 2) {
            int k = 0;
            while (k < 3 && p.bary[k] <= kOnCycleEdge) ++k;
            const int v = f[size_t(k)];
            if (on_cycle_[size_t(v)] < 0) return false;
            cycle = on_cycle_[size_t(v)];
            position = cycle_position_[size_t(v)];
        } else if (zeros == 1) {
            const int u = f[size_t((zero + 1) % 3)], w = f[size_t((zero + 2) % 3)];
            const int cu = on_cycle_[size_t(u)];
            if (cu < 0 || on_cycle_[size_t(w)] != cu) return false;
            const int n = int(d_.cycles[size_t(cu)].vertices.size());
            const int iu = cycle_position_[size_t(u)], iw = cycle_position_[size_t(w)];
            const double s = p.bary[(zero + 2) % 3] / (p.bary[(zero + 1) % 3] + p.bary[(zero + 2) % 3]);
            if ((iu + 1) % n == iw)
                position = iu + s;
            else if ((iw + 1) % n == iu)
                position = iw + (1.0 - s);
            else
                return false;  // a chord between two vertices of one cycle
            cycle = cu;
        } else {
            return false;
        }
        const Arcs& a = arcs_[size_t(cycle)];
        const double length = length_at(a, position);
        if (length <= a.at_q) {
            arc = 0;
            fraction = a.at_q > 0.0 ? length / a.at_q : 0.0;
        } else {
            arc = 1;
            fraction = (length - a.at_q) / (a.total - a.at_q);
        }
        return true;
    }

    // The point at a fraction of an arc's length, on a face holding the edge it lies on.
    SurfacePoint point_on_arc(int cycle, int arc, double fraction) const {
        int u = -1, w = -1;
        double s = 0.0;
        arc_edge(cycle, arc, fraction, u, w, s);
        int h = find_halfedge(c_, u, w);
        if (h < 0) h = find_halfedge(c_, w, u);
        return on_face(Connectivity::face_of(h), {{u, 1.0 - s}, {w, s}});
    }
    int patch_of(int face) const { return face_patch_[size_t(face)]; }
    Vec2 layout_point(const SurfacePoint& p) const {
        const Cell& c = corners_[size_t(p.face)];
        return p.bary[0] * c[0] + p.bary[1] * c[1] + p.bary[2] * c[2];
    }
    Location locate(int hexagon, const Vec2& cell_point) const {
        Location found = locators_[size_t(hexagon)].locate(cell_point);
        if (!found.inside) {
            // Within rounding of the hexagon's straight sides, which both layouts share exactly.
            const Cell& t = locators_[size_t(hexagon)].face(found.point.face);
            const Vec2 clamped = found.point.bary[0] * t[0] + found.point.bary[1] * t[1] + found.point.bary[2] * t[2];
            found.inside = (clamped - cell_point).norm() <= 1e-10;
        }
        found.point.face = hexagon_faces_[size_t(hexagon)][size_t(found.point.face)];
        return found;
    }

    // Face g's triangle in its hexagon's layout, with its corners and sides on the hexagon's
    // boundary loop (layout_overlay.h); a chord between two boundary vertices is not along it.
    LayoutTriangle layout_triangle(int g) const {
        const Hexagon& hexagon = hexagons_[size_t(face_patch_[size_t(g)])];
        LayoutTriangle t;
        t.corner = corners_[size_t(g)];
        std::array<int, 3> position{};
        for (int k = 0; k < 3; ++k) {
            t.vertex[size_t(k)] = mesh_->faces[size_t(g)][size_t(k)];
            const auto found = hexagon.boundary_position.find(t.vertex[size_t(k)]);
            position[size_t(k)] = found == hexagon.boundary_position.end() ? -1 : found->second;
            t.loop[size_t(k)] = position[size_t(k)] < 0 ? -1 : 0;
            if (position[size_t(k)] >= 0) t.u[size_t(k)] = hexagon.boundary_u[size_t(position[size_t(k)])];
        }
        const int n = int(hexagon.boundary.size());
        for (int k = 0; k < 3; ++k) {
            const int p = position[size_t(k)], q = position[size_t((k + 1) % 3)];
            t.edge_loop[size_t(k)] = p >= 0 && q == (p + 1) % n ? 0 : -1;
            if (t.edge_loop[size_t(k)] < 0) continue;
            t.edge_from[size_t(k)] = hexagon.boundary_u[size_t(p)];
            t.edge_to[size_t(k)] = hexagon.boundary_u[size_t(p) + 1];
        }
        return t;
    }
    const Connectivity& connectivity() const { return c_; }

    // A cap point as (b_m, cycle arc, fraction): its weight at the marker and where the spoke
    // through it meets the punch cycle. At the marker itself the arc is -1.
    void cap_coordinates(const SurfacePoint& p, int marker, double& b_m, int& cycle, int& arc, double& fraction) const {
        const Face& f = mesh_->faces[size_t(p.face)];
        const int m = d_.markers[size_t(marker)];
        int k = 0;
        while (k < 3 && f[size_t(k)] != m) ++k;
        if (k == 3)
            fail(SMAP_ERROR_INTERNAL, std::string("pants map: a cap face of the ") + which_ + " misses its marker");
        b_m = p.bary[k];
        cycle = d_.boundary_count + marker;
        if (1.0 - b_m <= kOnCycleEdge) {
            arc = -1;
            return;
        }
        SurfacePoint rim;
        rim.face = p.face;
        rim.bary = p.bary;
        rim.bary[k] = 0.0;
        rim.bary /= rim.bary.sum();
        if (!on_arc(rim, cycle, arc, fraction))
            fail(SMAP_ERROR_INTERNAL,
                 std::string("pants map: a cap face of the ") + which_ + " leaves its punch cycle");
    }

    // The point of marker `marker`'s cap at weight b_m towards the marker on the spoke through the
    // arc point (arc -1: the marker).
    SurfacePoint cap_point(int marker, double b_m, int cycle, int arc, double fraction) const {
        const int m = d_.markers[size_t(marker)];
        if (arc < 0) return on_face(Connectivity::face_of(c_.vertex_halfedge(m)), {{m, 1.0}, {m, 0.0}});
        int u = -1, w = -1;
        double s = 0.0;
        arc_edge(cycle, arc, fraction, u, w, s);
        // The cap face (m, u, w): of the edge's two faces, the one at the marker.
        int h = find_halfedge(c_, u, w);
        if (h < 0 || c_.apex(h) != m) h = find_halfedge(c_, w, u);
        if (h < 0 || c_.apex(h) != m)
            fail(SMAP_ERROR_INTERNAL,
                 std::string("pants map: a punch cycle edge of the ") + which_ + " is off its cap");
        SurfacePoint q = on_face(Connectivity::face_of(h), {{u, (1.0 - b_m) * (1.0 - s)}, {w, (1.0 - b_m) * s}});
        const Face& f = mesh_->faces[size_t(q.face)];
        for (int k = 0; k < 3; ++k)
            if (f[size_t(k)] == m) q.bary[k] = b_m;
        return q;
    }

private:
    struct Arcs {
        int p = -1, q = -1;          // the seams' ends: arc 0 runs from p to q along the cycle, arc 1 back
        int p_position = 0;          // p's index in the cycle
        std::vector<double> length;  // from p to the i-th vertex after it, i = 0..n
        double at_q = 0.0, total = 0.0;
    };

    // The point of `face` with the given weights at its vertices (the others 0).
    SurfacePoint on_face(int face, std::initializer_list<std::pair<int, double>> weights) const {
        SurfacePoint q;
        q.face = face;
        q.bary = Vec3::Zero();
        const Face& f = mesh_->faces[size_t(face)];
        for (const auto& [v, weight] : weights)
            for (int k = 0; k < 3; ++k)
                if (f[size_t(k)] == v) q.bary[k] += weight;
        return q;
    }

    // The cycle edge (u, w) holding the point at a fraction of an arc, and its parameter s from u.
    void arc_edge(int cycle, int arc, double fraction, int& u, int& w, double& s) const {
        const Arcs& a = arcs_[size_t(cycle)];
        const double length = arc == 0 ? fraction * a.at_q : a.at_q + fraction * (a.total - a.at_q);
        const std::vector<int>& vertices = d_.cycles[size_t(cycle)].vertices;
        const int n = int(vertices.size());
        // a.length[i]: from p to the i-th vertex after p (i = n: back at p).
        int i = int(std::upper_bound(a.length.begin(), a.length.end(), length) - a.length.begin()) - 1;
        i = std::clamp(i, 0, n - 1);
        const double span = a.length[size_t(i + 1)] - a.length[size_t(i)];
        s = span > 0.0 ? std::clamp((length - a.length[size_t(i)]) / span, 0.0, 1.0) : 0.0;
        u = vertices[size_t((a.p_position + i) % n)];
        w = vertices[size_t((a.p_position + i + 1) % n)];
    }

    double length_at(const Arcs& a, double position) const {
        const int n = int(a.length.size()) - 1;
        double steps = position - a.p_position;
        if (steps < 0.0) steps += n;
        const int i = std::clamp(int(std::floor(steps)), 0, n - 1);
        return a.length[size_t(i)] + (steps - i) * (a.length[size_t(i + 1)] - a.length[size_t(i)]);
    }

    bool near_cycle(int v, int cycle) const {
        bool near = false;
        c_.for_each_neighbor(v, [&](int u) { near = near || on_cycle_[size_t(u)] == cycle; });
        return near;
    }
    bool near_seams(int v, int pants) const {
        bool near = false;
        for (const std::vector<int>& seam : seams_[size_t(pants)])
            for (size_t i = 1; i + 1 < seam.size() && !near; ++i) {
                if (seam[i] == v) return true;
                c_.for_each_neighbor(v, [&](int u) { near = near || u == seam[i]; });
            }
        return near;
    }

    std::string pants_name(int k) const { return "pants " + std::to_string(k) + " of the " + which_; }

    // Seams pants by pants from pants 0 across the cuts; a cycle reached from one side keeps the
    // seam ends that side chose (header).
    void trace_seams() {
        const int P = int(d_.pants.size());
        seams_.assign(size_t(P), {});
        pins_.assign(d_.cycles.size(), {-1, -1});
        std::vector<double> weights(size_t(c_.edge_count()));
        for (int e = 0; e < c_.edge_count(); ++e) {
            const int h = c_.edge_halfedge(e);
            weights[size_t(e)] = (mesh_->positions[size_t(c_.from(h))] - mesh_->positions[size_t(c_.to(h))]).norm();
        }
        std::vector<char> visited(size_t(P), 0);
        std::deque<int> queue{0};
        visited[0] = 1;
        while (!queue.empty()) {
            const int k = queue.front();
            queue.pop_front();
            const std::array<int, 3>& cycles = d_.pants[size_t(k)].cycles;
            // Free: the pants's vertices on no cycle and no seam.
            std::vector<char> blocked(size_t(mesh_->vertex_count()), 1);
            for (size_t f = 0; f < mesh_->faces.size(); ++f)
                if (d_.face_pants[f] == k)
                    for (const int v : mesh_->faces[f])
                        if (on_cycle_[size_t(v)] < 0) blocked[size_t(v)] = 0;
            const auto others = [&](int cycle) {
                std::array<int, 2> o{};
                int n = 0;
                for (const int x : cycles)
                    if (x != cycle) o[size_t(n++)] = x;
                if (o[0] > o[1]) std::swap(o[0], o[1]);
                return o;
            };
            std::vector<int> used;  // seam ends taken in this pants
            const auto ends = [&](int cycle, int towards) {
                const std::array<int, 2>& pin = pins_[size_t(cycle)];
                if (pin[0] >= 0) return std::vector<int>{pin[others(cycle)[0] == towards ? 0 : 1]};
                // Away from the other seam's end on this cycle (a quarter of its length), so that
                // the two ends leave the pants beyond room for the seams that start there.
                const std::vector<int>& v = d_.cycles[size_t(cycle)].vertices;
                const int n = int(v.size());
                std::vector<double> along(size_t(n + 1), 0.0);
                for (int i = 1; i <= n; ++i)
                    along[size_t(i)] = along[size_t(i - 1)] + (mesh_->positions[size_t(v[size_t(i % n)])] -
                                                               mesh_->positions[size_t(v[size_t(i - 1)])])
                                                                  .norm();
                const double total = along[size_t(n)];
                std::vector<int> free, far;
                for (int i = 0; i < n; ++i) {
                    if (std::find(used.begin(), used.end(), v[size_t(i)]) != used.end()) continue;
                    free.push_back(v[size_t(i)]);
                    bool clear = true;
                    for (const int u : used)
                        if (on_cycle_[size_t(u)] == cycle) {
                            const double gap = std::abs(along[size_t(i)] - along[size_t(cycle_position_[size_t(u)])]);
                            clear = clear && std::min(gap, total - gap) >= 0.25 * total;
                        }
                    if (clear) far.push_back(v[size_t(i)]);
                }
                return far.empty() ? free : far;
            };
            for (int j = 0; j < 3; ++j) {
                const int x = cycles[size_t(j)], y = cycles[size_t((j + 1) % 3)];
                // Kept off the third cycle and the seams so far where it can be: a seam beside
                // them would leave later seams no free vertex to pass by.
                std::vector<char> off = blocked;
                const int third = cycles[size_t((j + 2) % 3)];
                for (size_t v = 0; v < off.size(); ++v)
                    if (!blocked[v] && (near_cycle(int(v), third) || near_seams(int(v), k))) off[v] = 1;
                const std::vector<int> from = ends(x, y), to = ends(y, x);
                std::vector<int> seam = topology::shortest_interior_path(c_, weights, from, to, off);
                if (seam.empty()) seam = topology::shortest_interior_path(c_, weights, from, to, blocked);
                if (seam.empty())
                    fail(SMAP_ERROR_BAD_GEOMETRY, "pants map: no seam joins cycles " + std::to_string(x) + " and " +
                                                      std::to_string(y) + " inside " + pants_name(k));
                for (size_t i = 1; i + 1 < seam.size(); ++i) blocked[size_t(seam[i])] = 1;
                used.push_back(seam.front());
                used.push_back(seam.back());
                seams_[size_t(k)][size_t(j)] = seam;
            }
            // Pin the cycles this pants reached first: p towards the lower-numbered other cycle.
            for (int j = 0; j < 3; ++j) {
                const int x = cycles[size_t(j)];
                if (pins_[size_t(x)][0] >= 0) continue;
                const std::array<int, 2> o = others(x);
                std::array<int, 2> pin{-1, -1};
                for (int s = 0; s < 3; ++s) {
                    const int a = cycles[size_t(s)], b = cycles[size_t((s + 1) % 3)];
                    const std::vector<int>& seam = seams_[size_t(k)][size_t(s)];
                    if (a == x) pin[b == o[0] ? 0 : 1] = seam.front();
                    if (b == x) pin[a == o[0] ? 0 : 1] = seam.back();
                }
                pins_[size_t(x)] = pin;
            }
            for (const int x : cycles) {
                const pants::Cycle& cycle = d_.cycles[size_t(x)];
                if (cycle.kind != CycleKind::Cut) continue;
                const int next = cycle.left == k ? cycle.right : cycle.left;
                if (next >= 0 && !visited[size_t(next)]) {
                    visited[size_t(next)] = 1;
                    queue.push_back(next);
                }
            }
        }
    }

    void split_cycles_into_arcs() {
        arcs_.resize(d_.cycles.size());
        for (size_t k = 0; k < d_.cycles.size(); ++k) {
            const std::vector<int>& v = d_.cycles[k].vertices;
            const int n = int(v.size());
            Arcs& a = arcs_[k];
            a.p = pins_[k][0];
            a.q = pins_[k][1];
            if (a.p < 0 || a.q < 0)
                fail(SMAP_ERROR_INTERNAL, "pants map: cycle " + std::to_string(k) + " of the " + which_ +
                                              " got no seam ends (its pants was not reached)");
            a.p_position = cycle_position_[size_t(a.p)];
            const int q_steps = (cycle_position_[size_t(a.q)] - a.p_position + n) % n;
            a.length.assign(size_t(n + 1), 0.0);
            for (int i = 1; i <= n; ++i)
                a.length[size_t(i)] =
                    a.length[size_t(i - 1)] + (mesh_->positions[size_t(v[size_t((a.p_position + i) % n)])] -
                                               mesh_->positions[size_t(v[size_t((a.p_position + i - 1) % n)])])
                                                  .norm();
            a.at_q = a.length[size_t(q_steps)];
            a.total = a.length[size_t(n)];
        }
    }

    void cut_into_hexagons() {
        hexagons_.resize(2 * d_.pants.size());
        for (int k = 0; k < int(d_.pants.size()); ++k) cut_pants(k);
        for (size_t h = 0; h < hexagons_.size(); ++h)
            if (hexagons_[h].mesh.faces.empty())
                fail(SMAP_ERROR_INTERNAL,
                     "pants map: both hexagons of " + pants_name(int(h / 2)) + " got the same label");
    }

    void cut_pants(int k) {
        const std::array<int, 3>& cycles = d_.pants[size_t(k)].cycles;
        std::vector<int> faces;
        for (size_t f = 0; f < mesh_->faces.size(); ++f)
            if (d_.face_pants[f] == k) faces.push_back(int(f));
        const SubMesh part = extract_faces(*mesh_, c_, faces);
        std::vector<int> local(size_t(mesh_->vertex_count()), -1);
        for (size_t i = 0; i < part.vertex_to_parent.size(); ++i) local[size_t(part.vertex_to_parent[i])] = int(i);
        Mesh cut = part.mesh;
        std::vector<int> to_global = part.vertex_to_parent;
        // Seam ends, by global vertex: which seam and which end.
        std::vector<int> seam_of_end(size_t(mesh_->vertex_count()), -1);
        for (int j = 0; j < 3; ++j) {
            const std::vector<int>& seam = seams_[size_t(k)][size_t(j)];
            seam_of_end[size_t(seam.front())] = j;
            seam_of_end[size_t(seam.back())] = j;
            std::vector<int> path;
            for (const int v : seam) path.push_back(local[size_t(v)]);
            const MeshEdit opened = cut_along_path(cut, Connectivity(cut), path, false);
            std::vector<int> composed(opened.vertex_to_original.size());
            for (size_t i = 0; i < composed.size(); ++i) composed[i] = to_global[size_t(opened.vertex_to_original[i])];
            to_global = std::move(composed);
            cut = opened.mesh;
        }
        const Connectivity cc(cut);
        std::vector<int> component;
        if (cc.face_components(component) != 2)
            fail(SMAP_ERROR_BAD_GEOMETRY,
                 "pants map: the seams of " + pants_name(k) + " do not cut it into two hexagons");
        for (int h = 0; h < 2; ++h) {
            std::vector<int> hexagon_faces;
            for (int f = 0; f < cc.face_count(); ++f)
                if (component[size_t(f)] == h) hexagon_faces.push_back(f);
            const SubMesh hexagon = extract_faces(cut, cc, hexagon_faces);
            const Connectivity hc(hexagon.mesh);
            const std::vector<std::vector<int>> loops = hc.boundary_vertex_loops();
            if (loops.size() != 1)
                fail(SMAP_ERROR_BAD_GEOMETRY, "pants map: a hexagon of " + pants_name(k) + " is not a disk");
            const std::vector<int>& loop = loops[0];
            const auto global = [&](int v) { return to_global[size_t(hexagon.vertex_to_parent[size_t(v)])]; };
            std::vector<int> corner_at;  // positions in the loop
            for (size_t i = 0; i < loop.size(); ++i)
                if (seam_of_end[size_t(global(loop[i]))] >= 0) corner_at.push_back(int(i));
            if (corner_at.size() != 6)
                fail(SMAP_ERROR_BAD_GEOMETRY, "pants map: a hexagon of " + pants_name(k) + " has " +
                                                  std::to_string(corner_at.size()) + " corners, not 6");
            // The side from corner i to corner i + 1 is a seam if both are the ends of one seam.
            int first = -1, label = -1;
            for (int i = 0; i < 6 && first < 0; ++i) {
                const int a = global(loop[size_t(corner_at[size_t(i)])]),
                          b = global(loop[size_t(corner_at[size_t((i + 1) % 6)])]);
                const bool seam_side = seam_of_end[size_t(a)] == seam_of_end[size_t(b)];
                if (seam_side || on_cycle_[size_t(a)] != cycles[0]) continue;
                const int next = seam_of_end[size_t(b)];
                first = i;
                label = next == 0 ? 0 : 1;
            }
            if (first < 0)
                fail(SMAP_ERROR_INTERNAL,
                     "pants map: a hexagon of " + pants_name(k) + " has no side on its first cycle");
            Hexagon& out = hexagons_[size_t(2 * k + label)];
            for (int i = 0; i < 6; ++i) {
                const int from = corner_at[size_t((first + i) % 6)], to = corner_at[size_t((first + i + 1) % 6)];
                out.corners[size_t(i)] = loop[size_t(from)];
                double length = 0.0;
                for (int at = from; at != to; at = (at + 1) % int(loop.size()))
                    length += (hexagon.mesh.positions[size_t(loop[size_t(at)])] -
                               hexagon.mesh.positions[size_t(loop[size_t((at + 1) % int(loop.size()))])])
                                  .norm();
                out.sides[size_t(i)] = length;
            }
            // The boundary from corner 0, counter-clockwise, by global vertex, and each vertex's
            // place on it: side i plus its arc-length fraction of the side, as the layout puts it.
            const int n = int(loop.size());
            for (int i = 0; i < 6; ++i) {
                const int from = corner_at[size_t((first + i) % 6)], to = corner_at[size_t((first + i + 1) % 6)];
                double along = 0.0;
                for (int at = from; at != to; at = (at + 1) % n) {
                    out.boundary_position[global(loop[size_t(at)])] = int(out.boundary.size());
                    out.boundary.push_back(global(loop[size_t(at)]));
                    out.boundary_u.push_back(i + (out.sides[size_t(i)] > 0.0 ? along / out.sides[size_t(i)] : 0.0));
                    along += (hexagon.mesh.positions[size_t(loop[size_t(at)])] -
                              hexagon.mesh.positions[size_t(loop[size_t((at + 1) % n)])])
                                 .norm();
                }
            }
            out.boundary_u.push_back(6.0);
            for (const int f : hexagon.face_to_parent) out.face_to_global.push_back(part.face_to_parent[size_t(f)]);
            out.mesh = hexagon.mesh;
        }
    }

    struct Hexagon {
        Mesh mesh;                        // the hexagon cut out of its pants
        std::vector<int> face_to_global;  // per face, the face of mesh_ it is
        std::array<int, 6> corners{};     // boundary vertices, counter-clockwise from the first cycle's arc
        std::array<double, 6> sides{};    // from corner i to corner i + 1, along the boundary
        // The boundary loop by vertex of mesh_, from corner 0; per vertex its place in [0, 6)
        // (side index plus fraction), and 6 once more at the end, where the loop closes.
        std::vector<int> boundary;
        std::vector<double> boundary_u;
        std::unordered_map<int, int> boundary_position;
    };

    PantsDecomposition d_;
    std::shared_ptr<const Mesh> mesh_;
    Connectivity c_;
    const char* which_;
    std::vector<int> on_cycle_, cycle_position_;
    std::vector<std::array<std::vector<int>, 3>> seams_;
    std::vector<std::array<int, 2>> pins_;
    std::vector<Arcs> arcs_;
    std::vector<Hexagon> hexagons_;
    std::vector<int> face_patch_;
    std::vector<Cell> corners_;
    std::vector<std::vector<int>> hexagon_faces_;
    std::vector<location::PeriodicLocator> locators_;
    int cotangent_ = 0, mean_value_ = 0;
};

Location carry(const PantsSurface& from, const PantsSurface& to, const SurfacePoint& p) {
    int cycle = -1, arc = -1;
    double fraction = 0.0;
    if (from.on_arc(p, cycle, arc, fraction)) return Location{to.point_on_arc(cycle, arc, fraction), true};
    const int patch = from.patch_of(p.face);
    if (patch < 0) {
        const int marker = -1 - patch;
        double b_m = 0.0;
        from.cap_coordinates(p, marker, b_m, cycle, arc, fraction);
        return Location{to.cap_point(marker, b_m, cycle, arc, fraction), true};
    }
    return to.locate(patch, from.layout_point(p));
}

// The overlay of a source face's hexagon layout triangle with the partner hexagon's layout
// triangles (fold_refinement.h's cells, layout_overlay.h's rules, the hexagon's boundary its one
// loop): the map is linear on each cell, so a face cut into them has straight image triangles
// inside one target face each. A cap face is left whole (its radial map is not linear on layout
// cells), and so is a face whose cells do not tile it.
class PantsOverlay {
public:
    PantsOverlay(const PantsSurface& from, const PantsSurface& to) : from_(from), to_(to) {}

    bool cells_of(int f, std::vector<std::vector<OverlayPoint>>& cells) const {
        const int patch = from_.patch_of(f);
        if (patch < 0) return false;
        const LayoutTriangle a = from_.layout_triangle(f);
        std::vector<int> queue;
        std::unordered_set<int> seen;
        const auto visit = [&](int g) {
            if (g >= 0 && to_.patch_of(g) == patch && seen.insert(g).second) queue.push_back(g);
        };
        const auto neighbours = [&](int g) {
            for (int k = 0; k < 3; ++k) {
                const int o = to_.connectivity().opposite(3 * g + k);
                if (o >= 0) visit(Connectivity::face_of(o));
            }
        };
        // From the target faces under the corners and their neighbours (a corner on the
        // hexagon's boundary can lie just outside the partner's layout).
        for (int k = 0; k < 3; ++k) {
            const int g = to_.locate(patch, a.corner[size_t(k)]).point.face;
            visit(g);
            if (g >= 0) neighbours(g);
        }
        double area = 0.0;  // of the cells, in the face's barycentric plane, where the face has 1/2
        for (size_t next = 0; next < queue.size(); ++next) {
            const int g = queue[next];
            std::vector<OverlayPoint> cell;
            if (!layout_cell(a, to_.layout_triangle(g), cell)) return false;
            if (cell.size() < 3) continue;
            neighbours(g);
            area += cell_area(cell);
            cells.push_back(std::move(cell));
        }
        return std::abs(area - 0.5) < 1e-9;
    }

private:
    const PantsSurface& from_;
    const PantsSurface& to_;
};

class PantsLink : public MapLink {
public:
    PantsLink(std::shared_ptr<const PantsSurface> a, std::shared_ptr<const PantsSurface> b)
        : a_(std::move(a)), b_(std::move(b)) {}
    const std::shared_ptr<const Mesh>& mesh_a() const override { return a_->mesh(); }
    const std::shared_ptr<const Mesh>& mesh_b() const override { return b_->mesh(); }
    Location a_to_b(const SurfacePoint& p) const override { return carry(*a_, *b_, p); }
    Location b_to_a(const SurfacePoint& p) const override { return carry(*b_, *a_, p); }
    DomainDiagnostics diagnostics() const override {
        DomainDiagnostics d;
        d.domain = "pants hexagons";  // every hexagon layout is checked unfolded when it is made
        return d;
    }
    OverlayCells overlay_cells(bool b_side) const override {
        auto overlay = std::make_shared<const PantsOverlay>(b_side ? *b_ : *a_, b_side ? *a_ : *b_);
        return [overlay](int face, std::vector<std::vector<OverlayPoint>>& cells) {
            return overlay->cells_of(face, cells);
        };
    }

private:
    std::shared_ptr<const PantsSurface> a_, b_;
};

// The polygon both surfaces lay a hexagon onto: its corners on the unit circle, each side's
// share of the turn its mean length's share of the perimeter (a cyclic hexagon, convex, its sides
// in the surfaces' proportions, so that neither surface's short sides are stretched to a
// regular hexagon's). A share is kept between 1/24 and 1/3 of the turn.
std::vector<std::array<Vec2, 6>> shared_polygons(const std::vector<std::array<double, 6>>& a,
                                                 const std::vector<std::array<double, 6>>& b) {
    std::vector<std::array<Vec2, 6>> polygons(a.size());
    for (size_t h = 0; h < a.size(); ++h) {
        std::array<double, 6> share{};
        double total = 0.0;
        for (int i = 0; i < 6; ++i) {
            share[size_t(i)] =
                0.5 * (a[h][size_t(i)] / std::max(1e-300, a[h][0] + a[h][1] + a[h][2] + a[h][3] + a[h][4] + a[h][5]) +
                       b[h][size_t(i)] / std::max(1e-300, b[h][0] + b[h][1] + b[h][2] + b[h][3] + b[h][4] + b[h][5]));
            share[size_t(i)] = std::clamp(share[size_t(i)], 1.0 / 24.0, 1.0 / 3.0);
            total += share[size_t(i)];
        }
        double angle = 0.0;
        for (int i = 0; i < 6; ++i) {
            polygons[h][size_t(i)] = Vec2(std::cos(angle), std::sin(angle));
            angle += kTwoPi * share[size_t(i)] / total;
        }
    }
    return polygons;
}

nlohmann::ordered_json seam_lengths(const Mesh& mesh, const std::vector<std::array<std::vector<int>, 3>>& seams) {
    nlohmann::ordered_json all = nlohmann::ordered_json::array();
    for (const auto& three : seams) {
        nlohmann::ordered_json row = nlohmann::ordered_json::array();
        for (const std::vector<int>& seam : three) row.push_back(topology::path_length(mesh, seam));
        all.push_back(row);
    }
    return all;
}

}  // namespace

PantsMap map_by_pants(const Mesh& source, const Mesh& target, const PantsMapOptions& options,
                      const Progress& progress) {
    pants::DecompositionOptions so, to;
    for (const auto& [s, t] : options.markers) {
        so.markers.push_back(s);
        to.markers.push_back(t);
    }
    so.order = to.order = options.order;
    for (const Mesh* mesh : {&source, &target}) {
        const Connectivity c(*mesh);
        const TopologySummary t = summarize_topology(*mesh, c);
        if (t.component_count == 1 && t.genus > 0)
            fail(SMAP_ERROR_WRONG_TOPOLOGY,
                 std::string("the pants map of genus >= 1 surfaces is not in yet (the ") +
                     (mesh == &source ? "source" : "target") + " has genus " + std::to_string(t.genus) +
                     "; `smap decompose` cuts it into pants, and the uniformization maps of genus >= 1 map it)");
    }
    const auto decompose = [&](const Mesh& mesh, const pants::DecompositionOptions& o, const char* which,
                               const Progress& part) {
        try {
            return pants::decompose_into_pants(mesh, o, part);
        } catch (const Error& e) {
            fail(e.status(), std::string("the ") + which + ": " + e.what());
        }
    };
    PantsDecomposition ds = decompose(source, so, "source", progress.sub(0.0, 0.3));
    PantsDecomposition dt = decompose(target, to, "target", progress.sub(0.3, 0.6));
    if (ds.boundary_count != dt.boundary_count)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "the source has " + std::to_string(ds.boundary_count) +
                                            " boundaries and the target " + std::to_string(dt.boundary_count) +
                                            ": the pants map needs the same on both");
    auto a = std::make_shared<PantsSurface>(std::move(ds), "source");
    auto b = std::make_shared<PantsSurface>(std::move(dt), "target");
    const std::vector<std::array<Vec2, 6>> polygons = shared_polygons(a->side_lengths(), b->side_lengths());
    a->lay_out(polygons);
    b->lay_out(polygons);
    progress.report(0.8);
    FoldRefinement refinement;
    SurfaceMap map =
        refine_where_folded(SurfaceMap(std::make_shared<PantsLink>(a, b)), options.fold_refinement_rounds, &refinement);
    progress.report(0.9);
    PantsMap result{std::move(map),
                    a->decomposition(),
                    b->decomposition(),
                    a->seams(),
                    b->seams(),
                    a->cotangent_hexagons() + b->cotangent_hexagons(),
                    a->mean_value_hexagons() + b->mean_value_hexagons(),
                    nlohmann::ordered_json::object()};
    result.report["decompositions"] = {{"source", pants::decomposition_json(result.source)},
                                       {"target", pants::decomposition_json(result.target)}};
    result.report["hexagons"] = {{"count", 2 * result.source.pants.size()},
                                 {"cotangent_layouts", result.cotangent_hexagons},
                                 {"mean_value_layouts", result.mean_value_hexagons}};
    result.report["seams"] = {{"source", seam_lengths(result.source.mesh, result.source_seams)},
                              {"target", seam_lengths(result.target.mesh, result.target_seams)}};
    result.report["fold_refinement"] = fold_refinement_json(refinement);
    progress.report(1.0);
    return result;
}

}  // namespace smap::surfacemap
