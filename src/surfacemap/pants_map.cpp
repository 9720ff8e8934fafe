#include "surfacemap/pants_map.h"

#include "conformal/distortion_relaxation.h"
#include "conformal/harmonic_map.h"
#include "core/error.h"
#include "core/numbers.h"
#include "core/parallel.h"
#include "core/timing.h"
#include "location/periodic_locator.h"
#include "mesh/connectivity.h"
#include "mesh/editing.h"
#include "mesh/geometry.h"
#include "mesh/surface_point.h"
#include "mesh/topology_summary.h"
#include "signature/assignment.h"
#include "surfacemap/fold_refinement.h"
#include "surfacemap/homotopy_class.h"
#include "surfacemap/layout_overlay.h"
#include "surfacemap/map_json.h"
#include "surfacemap/map_quality.h"
#include "surfacemap/spatial_alignment.h"
#include "topology/intersection_number.h"
#include "topology/shortest_paths.h"
#include "topology/slice.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace smap::surfacemap {

namespace {

using Cell = location::PeriodicLocator::Triangle;
using pants::CycleKind;
using pants::PantsDecomposition;

constexpr double kOnCycleEdge = 1e-12;  // a barycentric weight this small puts a point on the opposite edge
constexpr int kAcrossStarts = 12;       // points of a handle cycle tried for the seam across it
constexpr int kCrossingStarts = 24;     // and for the seams from the waist to its two sides
// How much cheaper the target's edges are at its partner's cycle (the source's, aligned in space)
// when its waists and handle cycles are traced: a pull that settles near ties the source's way
// (the two sides of a symmetric handle differ by a few percent), not one that bends a cycle
// across the surface.
constexpr double kPartnerPull = 0.3;

// The regular hexagon of circumradius 1 inside the locator's unit cell, away from its copies.
Vec2 in_cell(const Vec2& p) { return (p + Vec2(1.5, 1.5)) / 3.0; }

// A decomposition of genus >= 1 sliced along its handle cycles: each handle's pants then has
// three distinct boundaries (its waist and the two sides of its handle cycle), as a genus-0
// decomposition's pants have. The slice keeps every face (so a surface point names the same face
// and weights on both meshes) and the first vertices; each handle cycle keeps its vertices on the
// side where its pants is on its left, and its other side, the copies in the same order, is a
// new cycle at the end.
struct SlicedDecomposition {
    PantsDecomposition decomposition;
    std::shared_ptr<const Mesh> unsliced;  // the decomposition's own mesh
    std::vector<int> to_unsliced;          // per vertex of the sliced mesh, the decomposition mesh's vertex
    std::vector<int> twin_cycle;           // per cycle, the other side of a sliced handle cycle, or -1
    std::vector<int> twin_vertex;          // per vertex, its copy across a sliced handle cycle, or -1
    // Per handle, the orientation its cycle's first side must have against the handle's
    // tunnel-class loop (b . cycle, +-1), or 0 where the seams choose (handle_pants_seams).
    std::vector<int> required_sides;
    // Per cycle, where the partner surface's seam ends on its partner cycle lie, in this
    // surface's space (or NaN, or empty): the free ends are taken nearest to them.
    std::vector<std::array<Vec3, 2>> partner_pins;
    // Per pants (or empty): nonzero where its third cycle takes its seam ends nearest in space to
    // its second cycle's (a surgery pair's two holes, which the map glues along the partner's
    // handle cycle: so they are glued straight across, not turned against each other).
    std::vector<char> mirrored_pants;
};

SlicedDecomposition slice_handle_cycles(const PantsDecomposition& d) {
    SlicedDecomposition s;
    s.decomposition = d;
    if (d.genus > 0) s.unsliced = std::make_shared<const Mesh>(d.mesh);
    PantsDecomposition& out = s.decomposition;
    s.to_unsliced.resize(size_t(d.mesh.vertex_count()));
    for (size_t v = 0; v < s.to_unsliced.size(); ++v) s.to_unsliced[v] = int(v);
    s.twin_cycle.assign(d.cycles.size(), -1);
    for (size_t k = 0; k < d.cycles.size(); ++k) {
        if (d.cycles[k].kind != CycleKind::Handle) continue;
        const topology::Slice slice = topology::slice_along_path(out.mesh, d.cycles[k].vertices, true);
        std::vector<int> composed(size_t(slice.mesh.vertex_count()));
        for (size_t v = 0; v < composed.size(); ++v) composed[v] = s.to_unsliced[size_t(slice.vertex_to_original[v])];
        s.to_unsliced = std::move(composed);
        out.mesh = slice.mesh;
        pants::Cycle other = d.cycles[k];
        other.vertices = slice.right;
        out.cycles.push_back(std::move(other));
        const int twin = int(out.cycles.size()) - 1;
        s.twin_cycle[k] = twin;
        s.twin_cycle.push_back(int(k));
        for (pants::Pants& pants : out.pants)
            if (pants.cycles[1] == int(k) && pants.cycles[2] == int(k)) pants.cycles[2] = twin;
        s.twin_vertex.resize(size_t(out.mesh.vertex_count()), -1);
        for (size_t i = 0; i < slice.left.size(); ++i) {
            s.twin_vertex[size_t(slice.left[i])] = slice.right[i];
            s.twin_vertex[size_t(slice.right[i])] = slice.left[i];
        }
    }
    s.twin_vertex.resize(size_t(out.mesh.vertex_count()), -1);
    return s;
}

// One surface: its decomposition, seams, the two arcs of every cycle and the hexagon layouts.
class PantsSurface {
public:
    // `sliced`: a decomposition whose handle cycles are sliced (slice_handle_cycles), or one of
    // genus 0 (its twins empty).
    PantsSurface(SlicedDecomposition sliced, const char* which)
        : d_(std::move(sliced.decomposition)),
          mesh_(std::make_shared<const Mesh>(d_.mesh)),
          c_(*mesh_),
          which_(which),
          twin_cycle_(std::move(sliced.twin_cycle)),
          twin_vertex_(std::move(sliced.twin_vertex)),
          to_unsliced_(std::move(sliced.to_unsliced)),
          required_sides_(std::move(sliced.required_sides)),
          partner_pins_(std::move(sliced.partner_pins)),
          mirrored_pants_(std::move(sliced.mirrored_pants)),
          unsliced_(sliced.unsliced ? std::make_shared<const Connectivity>(*sliced.unsliced) : nullptr) {
        twin_cycle_.resize(d_.cycles.size(), -1);
        twin_vertex_.resize(size_t(mesh_->vertex_count()), -1);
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
        layout_uv_.assign(hexagons_.size(), {});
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
            std::vector<Vec2> uv(layout.uv.size());
            for (size_t v = 0; v < uv.size(); ++v) uv[v] = in_cell(layout.uv[v]);
            for (const int g : hexagon.face_to_global) face_patch_[size_t(g)] = int(patch);
            hexagon_faces_[patch] = hexagon.face_to_global;
            set_layout(patch, std::move(uv));
        }
    }

    // This surface at a point of hexagon `patch`'s layout: the point, the linear map from the
    // layout triangle there onto its triangle in space, and that triangle's normal.
    conformal::LayoutPoint embed(int patch, const Vec2& cell_point, int* hint) const {
        const Location found = locate(patch, cell_point, hint);
        const int g = found.point.face;
        const Cell& t = corners_[size_t(g)];
        const Face& f = mesh_->faces[size_t(g)];
        Eigen::Matrix2d layout;
        layout.col(0) = t[1] - t[0];
        layout.col(1) = t[2] - t[0];
        Eigen::Matrix<double, 3, 2> space;
        space.col(0) = mesh_->positions[size_t(f[1])] - mesh_->positions[size_t(f[0])];
        space.col(1) = mesh_->positions[size_t(f[2])] - mesh_->positions[size_t(f[0])];
        const Vec3 normal = space.col(0).cross(space.col(1));
        return {position_of(*mesh_, found.point), space * layout.inverse(),
                normal.norm() > 0.0 ? Vec3(normal.normalized()) : Vec3::Zero()};
    }

    // 4.5's relaxation: each hexagon's layout here, its boundary fixed, moved to lower the
    // conformal distortion of the composed map onto the partner's hexagon
    // (conformal/distortion_relaxation.h). Hexagons are independent, so they relax in parallel.
    // Returns per hexagon the energy (per unit area; 2 is conformal) before and after and why it
    // stopped.
    nlohmann::ordered_json relax_onto(const PantsSurface& partner, int max_iterations, double tolerance) {
        std::vector<conformal::DistortionRelaxation> relaxed(hexagons_.size());
        parallel_for(std::ptrdiff_t(hexagons_.size()), resolve_threads(0), 1, [&](std::ptrdiff_t b, std::ptrdiff_t e) {
            for (std::ptrdiff_t patch = b; patch < e; ++patch) {
                const Mesh& mesh = hexagons_[size_t(patch)].mesh;
                std::vector<int> hints(size_t(mesh.vertex_count()) + mesh.faces.size(), -1);
                const Connectivity hc(mesh);
                std::vector<char> fixed(size_t(mesh.vertex_count()));
                for (int v = 0; v < mesh.vertex_count(); ++v) fixed[size_t(v)] = hc.is_boundary_vertex(v);
                relaxed[size_t(patch)] = conformal::relax_distortion(
                    mesh, layout_uv_[size_t(patch)], fixed,
                    [&](const Vec2& u, int query) { return partner.embed(int(patch), u, &hints[size_t(query)]); },
                    max_iterations, tolerance);
            }
        });
        nlohmann::ordered_json rows = nlohmann::ordered_json::array();
        for (size_t patch = 0; patch < hexagons_.size(); ++patch) {
            const conformal::DistortionRelaxation& r = relaxed[patch];
            rows.push_back({{"hexagon", patch},
                            {"energy_before", r.energies.front()},
                            {"energy_after", r.energies.back()},
                            {"iterations", r.iterations},
                            {"converged", r.converged},
                            {"stopped_by", r.stopped_by}});
            if (r.iterations == 0) continue;
            unrelaxed_uv_.resize(hexagons_.size());
            relaxed_uv_.resize(hexagons_.size());
            unrelaxed_uv_[patch] = layout_uv_[patch];
            relaxed_uv_[patch] = r.uv;
            set_layout(patch, r.uv);
        }
        return rows;
    }
    bool relaxed() const { return !relaxed_uv_.empty(); }
    // The layouts relax_onto moved, as it left them or as they were laid out before.
    void use_relaxation(bool on) {
        for (size_t patch = 0; patch < relaxed_uv_.size(); ++patch)
            if (!relaxed_uv_[patch].empty()) set_layout(patch, on ? relaxed_uv_[patch] : unrelaxed_uv_[patch]);
    }

    const PantsDecomposition& decomposition() const { return d_; }
    const std::shared_ptr<const Mesh>& mesh() const { return mesh_; }
    // Per handle, the orientation of its cycle's first side against its tunnel-class loop.
    const std::vector<int>& sides() const { return sides_; }
    // Per cycle, where its two seam ends are (towards its pants's lower- and higher-numbered
    // other cycle, as pins_), by position; NaN where it has none.
    std::vector<std::array<Vec3, 2>> pin_positions() const {
        std::vector<std::array<Vec3, 2>> out(pins_.size());
        for (size_t k = 0; k < pins_.size(); ++k)
            for (int i = 0; i < 2; ++i)
                out[k][size_t(i)] = pins_[k][size_t(i)] >= 0 ? mesh_->positions[size_t(pins_[k][size_t(i)])]
                                                             : Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
        return out;
    }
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
    // `hint`: where the same moving point was last found in this hexagon's locator (-1: nowhere
    // yet), updated.
    Location locate(int hexagon, const Vec2& cell_point, int* hint = nullptr) const {
        Location found =
            hint ? locators_[size_t(hexagon)].locate(cell_point, *hint) : locators_[size_t(hexagon)].locate(cell_point);
        if (hint) *hint = found.point.face;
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

    // The seams of a handle's pants k: its waist w, then the two sides of its handle cycle. The
    // seam between the sides joins one point's two copies x+ and x- (a loop across the handle
    // cycle), and the seams from w to one side and from the other back to w end at another
    // point's copies r+ and r- (one path from w across the cycle and back), so both sides are
    // split at the same two points. The handle's tunnel-class loop b (pants/handle_patches.h)
    // names the twist: a loop across the cycle is b plus a multiple of the cycle, and the one b
    // does not cross algebraically is the same on both surfaces; so for the loop through w.
    // Which side comes first: the orientation the partner's requires through the pairing's sign
    // (required_sides), else the one that makes the three seams shortest. The two orientations
    // of a handle cycle differ by a half turn of the handle against the waist's seam ends, which
    // another pants chose; the sides are swapped (and reversed, so the pants stays on the left of
    // the first) to keep the rule that the first side follows w.
    // Construction: the seam across first (the shortest of a spread of points, what is left an
    // annulus), then of a spread of points r the pair of seams through w shortest together (the
    // last seam cuts a disk and leaves no later seam to pinch); where that finds no way, the seam
    // from w first and the seam across from the point furthest round from its end.
    template <class Ends, class Trace, class Commit>
    void handle_pants_seams(const std::array<int, 3>& cycles, std::vector<char>& blocked, std::vector<int>& used,
                            const std::vector<double>& weights, const Ends& ends, const Trace& trace,
                            const Commit& commit) {
        const int w = cycles[0];
        std::vector<int> reference = d_.handles[size_t(d_.cycles[size_t(cycles[1])].origin)].b;
        reference.push_back(reference.front());
        const auto twist = [&](const std::vector<int>& sliced_loop) {
            std::vector<int> loop;
            for (const int v : sliced_loop) loop.push_back(to_unsliced_[size_t(v)]);
            if (loop.front() != loop.back()) loop.push_back(loop.front());
            return topology::intersection_number(*unsliced_, reference, loop);
        };
        const auto length_of = [&](const std::vector<int>& path) { return topology::path_length(*mesh_, path); };
        // Blocks a seam's interior and takes its ends, for the seams traced after it.
        const auto take = [&](const std::vector<int>& seam) {
            for (size_t i = 1; i + 1 < seam.size(); ++i) blocked[size_t(seam[i])] = 1;
            used.push_back(seam.front());
            used.push_back(seam.back());
        };
        using Seams = std::array<std::vector<int>, 3>;  // w to A, A to B, B to w
        // The seams with side A first (its vertex list as given) and B second; the waist's ends
        // as for cycles[1] and cycles[2], whichever side A is.
        const auto seams_with = [&](int A, int B, Seams& out) {
            const std::vector<int>& side = d_.cycles[size_t(A)].vertices;
            const std::vector<char> blocked_before = blocked;
            const std::vector<int> used_before = used;
            const auto restore = [&] {
                blocked = blocked_before;
                used = used_before;
            };
            const auto through_w = [&](const std::vector<int>& first, const std::vector<int>& last) {
                std::vector<int> loop = first;
                loop.insert(loop.end(), last.begin() + 1, last.end());
                const std::vector<int>& wv = d_.cycles[size_t(w)].vertices;
                for (int i = cycle_position_[size_t(last.back())]; wv[size_t(i)] != first.front();
                     i = (i + 1) % int(wv.size()))
                    loop.push_back(wv[size_t((i + 1) % int(wv.size()))]);
                return twist(loop) == 0;
            };
            // Across first.
            {
                std::vector<int> across;
                double across_length = std::numeric_limits<double>::infinity();
                const int spread = std::min<int>(int(side.size()), kAcrossStarts);
                for (int t = 0; t < spread; ++t) {
                    const int x = side[size_t(t * int(side.size()) / spread)];
                    const std::vector<int> path = trace(A, B, w, {x}, {twin_vertex_[size_t(x)]}, true);
                    if (path.empty() || twist(path) != 0 || length_of(path) >= across_length) continue;
                    across = path;
                    across_length = length_of(path);
                }
                if (!across.empty()) {
                    take(across);
                    const std::vector<int> from_w = ends(w, cycles[1]);
                    topology::DijkstraOptions o;
                    o.blocked = blocked;
                    o.targets = side;
                    const topology::ShortestPathTree near_w = topology::dijkstra(c_, weights, from_w, o);
                    std::vector<std::pair<double, int>> candidates;
                    for (const int v : side)
                        if (std::find(used.begin(), used.end(), v) == used.end() && near_w.reached(v))
                            candidates.push_back({near_w.distance[size_t(v)], v});
                    std::sort(candidates.begin(), candidates.end());
                    double best = std::numeric_limits<double>::infinity();
                    const size_t stride = std::max<size_t>(1, candidates.size() / kCrossingStarts);
                    for (size_t c = 0; c < candidates.size(); c += stride) {
                        const int r = candidates[c].second;
                        std::vector<int> first = trace(w, A, B, from_w, {r}, false);
                        if (first.empty()) continue;
                        const std::vector<char> before = blocked;
                        take(first);
                        std::vector<int> last = trace(B, w, A, {twin_vertex_[size_t(r)]}, ends(w, cycles[2]), false);
                        blocked = before;
                        used.resize(used.size() - 2);
                        if (last.empty() || !through_w(first, last)) continue;
                        const double length = length_of(first) + length_of(last);
                        if (length >= best) continue;
                        best = length;
                        out = {first, across, last};
                    }
                    restore();
                    if (best < std::numeric_limits<double>::infinity()) return true;
                }
                restore();
            }
            // The seam from w first.
            const std::vector<int> first = trace(w, A, B, ends(w, cycles[1]), ends(A, w), false);
            if (first.empty()) return false;
            take(first);
            const int r = first.back();
            std::vector<double> along(side.size() + 1, 0.0);
            for (size_t i = 1; i <= side.size(); ++i)
                along[i] =
                    along[i - 1] +
                    (mesh_->positions[size_t(side[i % side.size()])] - mesh_->positions[size_t(side[i - 1])]).norm();
            std::vector<std::pair<double, int>> order;
            for (size_t i = 0; i < side.size(); ++i) {
                const double d = std::abs(along[i] - along[size_t(cycle_position_[size_t(r)])]);
                if (side[i] != r) order.push_back({-std::min(d, along.back() - d), side[i]});
            }
            std::sort(order.begin(), order.end());
            for (const auto& [gap, x] : order) {
                const std::vector<int> across = trace(A, B, w, {x}, {twin_vertex_[size_t(x)]}, true);
                if (across.empty() || twist(across) != 0) continue;
                const std::vector<char> before = blocked;
                take(across);
                const std::vector<int> last = trace(B, w, A, {twin_vertex_[size_t(r)]}, ends(w, cycles[2]), false);
                blocked = before;
                used.resize(used.size() - 2);
                if (last.empty()) continue;
                out = {first, across, last};
                restore();
                return true;
            }
            restore();
            return false;
        };
        const auto total = [&](const Seams& seams) {
            return length_of(seams[0]) + length_of(seams[1]) + length_of(seams[2]);
        };
        const int handle = d_.cycles[size_t(cycles[1])].origin;
        const auto side_sign = [&](int cycle) {
            std::vector<int> loop = d_.cycles[size_t(cycle)].vertices;
            for (int& v : loop) v = to_unsliced_[size_t(v)];
            loop.push_back(loop.front());
            return topology::intersection_number(*unsliced_, reference, loop);
        };
        const int as_given_sign = side_sign(cycles[1]);
        const int required = size_t(handle) < required_sides_.size() ? required_sides_[size_t(handle)] : 0;
        Seams kept, swapped;
        // A required orientation (the partner's, through the pairing's sign) leaves one choice.
        const bool as_given = (required == 0 || required == as_given_sign) && seams_with(cycles[1], cycles[2], kept);
        const bool other_way =
            (required == 0 || required == -as_given_sign) && seams_with(cycles[2], cycles[1], swapped);
        int sign = as_given_sign;
        if (other_way && (!as_given || total(swapped) < total(kept))) {
            swap_sides(cycles[1], cycles[2]);
            kept = swapped;
            sign = -as_given_sign;
        } else if (!as_given) {
            commit(1, {});
        }
        sides_.resize(std::max<size_t>(sides_.size(), size_t(handle) + 1), 0);
        sides_[size_t(handle)] = sign;
        for (int j = 0; j < 3; ++j) commit(j, kept[size_t(j)]);
    }

    // Exchanges the two sides of a sliced handle cycle: the first gets the second's vertices and
    // the second the first's, each reversed (its pants stays on the first's left), so that copies
    // keep matching positions.
    void swap_sides(int first, int second) {
        std::vector<int> a = d_.cycles[size_t(first)].vertices, b = d_.cycles[size_t(second)].vertices;
        std::reverse(a.begin(), a.end());
        std::reverse(b.begin(), b.end());
        d_.cycles[size_t(first)].vertices = b;
        d_.cycles[size_t(second)].vertices = a;
        for (const int cycle : {first, second}) {
            const std::vector<int>& v = d_.cycles[size_t(cycle)].vertices;
            for (size_t i = 0; i < v.size(); ++i) {
                on_cycle_[size_t(v[i])] = cycle;
                cycle_position_[size_t(v[i])] = int(i);
            }
        }
    }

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
                const int which = others(cycle)[0] == towards ? 0 : 1;
                if (pin[0] >= 0) return std::vector<int>{pin[size_t(which)]};
                // The partner's end there, aligned in space: its nearest free vertex.
                if (size_t(cycle) < partner_pins_.size() && partner_pins_[size_t(cycle)][size_t(which)].allFinite()) {
                    const Vec3& at = partner_pins_[size_t(cycle)][size_t(which)];
                    int nearest = -1;
                    for (const int v : d_.cycles[size_t(cycle)].vertices)
                        if (std::find(used.begin(), used.end(), v) == used.end() &&
                            (nearest < 0 || (mesh_->positions[size_t(v)] - at).squaredNorm() <
                                                (mesh_->positions[size_t(nearest)] - at).squaredNorm()))
                            nearest = v;
                    if (nearest >= 0) return std::vector<int>{nearest};
                }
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
            // Seam j, from cycles[j] to cycles[j + 1], between the given ends: kept off the third
            // cycle and the seams so far where it can be (a seam beside them would leave later
            // seams no free vertex to pass by), and, with `own_sides`, off its own two cycles but
            // where it leaves and arrives. Empty if no path joins them.
            const auto trace = [&](int x, int y, int third, const std::vector<int>& from, const std::vector<int>& to,
                                   bool own_sides) {
                std::vector<char> off = blocked;
                for (size_t v = 0; v < off.size(); ++v)
                    if (!blocked[v] && (near_cycle(int(v), third) || near_seams(int(v), k))) off[v] = 1;
                std::vector<int> seam;
                if (own_sides) {
                    std::vector<char> clear = off, at_end(off.size(), 0);
                    for (const std::vector<int>* ends_of : {&from, &to})
                        for (const int e : *ends_of) c_.for_each_neighbor(e, [&](int u) { at_end[size_t(u)] = 1; });
                    for (size_t v = 0; v < clear.size(); ++v)
                        if (!off[v] && !at_end[v] && (near_cycle(int(v), x) || near_cycle(int(v), y))) clear[v] = 1;
                    seam = topology::shortest_interior_path(c_, weights, from, to, clear);
                }
                if (seam.empty()) seam = topology::shortest_interior_path(c_, weights, from, to, off);
                if (seam.empty()) seam = topology::shortest_interior_path(c_, weights, from, to, blocked);
                return seam;
            };
            const auto commit = [&](int j, const std::vector<int>& seam) {
                if (seam.empty())
                    fail(SMAP_ERROR_BAD_GEOMETRY,
                         "pants map: no seam joins cycles " + std::to_string(cycles[size_t(j)]) + " and " +
                             std::to_string(cycles[size_t((j + 1) % 3)]) + " inside " + pants_name(k));
                for (size_t i = 1; i + 1 < seam.size(); ++i) blocked[size_t(seam[i])] = 1;
                used.push_back(seam.front());
                used.push_back(seam.back());
                seams_[size_t(k)][size_t(j)] = seam;
            };
            // The free vertex of cycle y nearest in space to vertex v.
            const auto nearest_on = [&](int y, int v) {
                int best = -1;
                for (const int u : d_.cycles[size_t(y)].vertices)
                    if (std::find(used.begin(), used.end(), u) == used.end() &&
                        (best < 0 || (mesh_->positions[size_t(u)] - mesh_->positions[size_t(v)]).squaredNorm() <
                                         (mesh_->positions[size_t(best)] - mesh_->positions[size_t(v)]).squaredNorm()))
                        best = u;
                return best < 0 ? std::vector<int>{} : std::vector<int>{best};
            };
            const bool mirrored = size_t(k) < mirrored_pants_.size() && mirrored_pants_[size_t(k)];
            if (twin_cycle_[size_t(cycles[1])] == cycles[2]) {
                handle_pants_seams(cycles, blocked, used, weights, ends, trace, commit);
            } else {
                for (int j = 0; j < 3; ++j) {
                    const int x = cycles[size_t(j)], y = cycles[size_t((j + 1) % 3)],
                              third = cycles[size_t((j + 2) % 3)];
                    std::vector<int> seam;
                    if (mirrored && j == 2 && !seams_[size_t(k)][0].empty())
                        seam = trace(x, y, third, nearest_on(x, seams_[size_t(k)][0].back()), ends(y, x), false);
                    if (seam.empty()) seam = trace(x, y, third, ends(x, y), ends(y, x), false);
                    if (mirrored && j == 1 && !seam.empty()) {
                        const std::vector<int> across =
                            trace(x, y, third, {seam.front()}, nearest_on(y, seam.front()), false);
                        if (!across.empty()) seam = across;
                    }
                    commit(j, seam);
                }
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
                if (cycle.kind != CycleKind::Cut && cycle.kind != CycleKind::Waist) continue;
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

    // Hexagon `patch`'s layout, by its own mesh's vertices, in the locator's unit cell.
    void set_layout(size_t patch, std::vector<Vec2> uv) {
        const Hexagon& hexagon = hexagons_[patch];
        std::vector<Cell> cells;
        cells.reserve(hexagon.mesh.faces.size());
        for (size_t f = 0; f < hexagon.mesh.faces.size(); ++f) {
            Cell cell;
            for (int i = 0; i < 3; ++i) cell[size_t(i)] = uv[size_t(hexagon.mesh.faces[f][size_t(i)])];
            corners_[size_t(hexagon.face_to_global[f])] = cell;
            cells.push_back(cell);
        }
        locators_[patch] = location::PeriodicLocator(std::move(cells));
        layout_uv_[patch] = std::move(uv);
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
    std::vector<int> twin_cycle_, twin_vertex_, to_unsliced_;
    std::vector<int> required_sides_, sides_;
    std::vector<std::array<Vec3, 2>> partner_pins_;
    std::vector<char> mirrored_pants_;
    std::shared_ptr<const Connectivity> unsliced_;
    std::vector<int> on_cycle_, cycle_position_;
    std::vector<std::array<std::vector<int>, 3>> seams_;
    std::vector<std::array<int, 2>> pins_;
    std::vector<Arcs> arcs_;
    std::vector<Hexagon> hexagons_;
    std::vector<int> face_patch_;
    std::vector<Cell> corners_;
    std::vector<std::vector<int>> hexagon_faces_;
    std::vector<location::PeriodicLocator> locators_;
    std::vector<std::vector<Vec2>> layout_uv_;  // per hexagon, by its own mesh's vertices
    // Likewise, where relax_onto moved them: as laid out, and as relaxed.
    std::vector<std::vector<Vec2>> unrelaxed_uv_, relaxed_uv_;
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

// The pants map between the decompositions' own meshes when they were sliced along their handle
// cycles: a surface point names the same face and weights on a mesh and its slice, so points
// pass through unchanged; the overlay cells' keys name the slices' vertices and go back to the
// meshes' (the two copies of a handle cycle's vertex, or edge, are one).
class UnslicedLink : public MapLink {
public:
    UnslicedLink(std::shared_ptr<const MapLink> sliced, std::shared_ptr<const Mesh> a, std::shared_ptr<const Mesh> b,
                 std::vector<int> a_back, std::vector<int> b_back)
        : sliced_(std::move(sliced)),
          a_(std::move(a)),
          b_(std::move(b)),
          a_back_(std::move(a_back)),
          b_back_(std::move(b_back)) {}
    const std::shared_ptr<const Mesh>& mesh_a() const override { return a_; }
    const std::shared_ptr<const Mesh>& mesh_b() const override { return b_; }
    Location a_to_b(const SurfacePoint& p) const override { return sliced_->a_to_b(p); }
    Location b_to_a(const SurfacePoint& p) const override { return sliced_->b_to_a(p); }
    DomainDiagnostics diagnostics() const override { return sliced_->diagnostics(); }
    OverlayCells overlay_cells(bool b_side) const override {
        OverlayCells cells = sliced_->overlay_cells(b_side);
        if (!cells) return {};
        const std::vector<int>* own = b_side ? &b_back_ : &a_back_;
        const std::vector<int>* other = b_side ? &a_back_ : &b_back_;
        return [cells, own, other](int face, std::vector<std::vector<OverlayPoint>>& out) {
            if (!cells(face, out)) return false;
            const auto back = [](const std::vector<int>& to, int v) {
                return v >= 0 && v < int(to.size()) ? to[size_t(v)] : v;
            };
            for (std::vector<OverlayPoint>& cell : out)
                for (OverlayPoint& point : cell) {
                    OverlayKey& k = point.key;
                    if (k[0] == 0) k[1] = back(*own, k[1]);
                    if (k[0] == 1) k[1] = back(*other, k[1]);
                    if (k[0] != 2) continue;
                    k[1] = back(*own, k[1]);
                    k[2] = back(*own, k[2]);
                    k[3] = back(*other, k[3]);
                    k[4] = back(*other, k[4]);
                    if (k[1] > k[2]) std::swap(k[1], k[2]);
                    if (k[3] > k[4]) std::swap(k[3], k[4]);
                }
            return true;
        };
    }

private:
    std::shared_ptr<const MapLink> sliced_;
    std::shared_ptr<const Mesh> a_, b_;
    std::vector<int> a_back_, b_back_;
};

double cycle_length_of(const Mesh& mesh, std::vector<int> cycle) {
    cycle.push_back(cycle.front());
    return topology::path_length(mesh, cycle);
}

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

// The surface the handle and tunnel loops are found on: the mesh, or with its boundaries closed
// by cones (what pants_decomposition.h traces a surface of genus >= 1 with boundaries on).
Mesh closed_for_loops(const Mesh& mesh, const Connectivity& c, const TopologySummary& t) {
    return t.boundary_loop_count > 0 ? cone_boundaries(mesh, c).mesh : mesh;
}

// The map and its report, from the two laid-out surfaces: the seams by the decompositions' own
// vertices (through `source_back` and `target_back`), the hexagon and seam figures, the fold
// refinement.
PantsMap assembled(SurfaceMap map, PantsDecomposition ds, PantsDecomposition dt, const PantsSurface& a,
                   const PantsSurface& b, const std::vector<int>& source_back, const std::vector<int>& target_back,
                   const FoldRefinement& refinement) {
    const auto back = [](std::vector<std::array<std::vector<int>, 3>> seams, const std::vector<int>& to) {
        for (auto& three : seams)
            for (std::vector<int>& seam : three)
                for (int& v : seam) v = to[size_t(v)];
        return seams;
    };
    PantsMap result{std::move(map),
                    std::move(ds),
                    std::move(dt),
                    back(a.seams(), source_back),
                    back(b.seams(), target_back),
                    a.cotangent_hexagons() + b.cotangent_hexagons(),
                    a.mean_value_hexagons() + b.mean_value_hexagons(),
                    std::string(),
                    std::string(),
                    nlohmann::ordered_json::object(),
                    {},
                    {},
                    {},
                    {}};
    // The laid-out surfaces' faces are the map's (the slices keep every face); the fold
    // refinement cuts the source's into cells, each inside one.
    const std::vector<int>& laid_out = a.decomposition().face_pants;
    result.source_face_pants = laid_out;
    if (!refinement.parent_face.empty()) {
        result.source_face_pants.resize(refinement.parent_face.size());
        for (size_t f = 0; f < refinement.parent_face.size(); ++f)
            result.source_face_pants[f] = laid_out[size_t(refinement.parent_face[f])];
    }
    result.target_face_pants = b.decomposition().face_pants;
    result.report["decompositions"] = {{"source", pants::decomposition_json(result.source)},
                                       {"target", pants::decomposition_json(result.target)}};
    result.report["hexagons"] = {{"count", 2 * result.source.pants.size()},
                                 {"cotangent_layouts", result.cotangent_hexagons},
                                 {"mean_value_layouts", result.mean_value_hexagons}};
    result.report["seams"] = {{"source", seam_lengths(result.source.mesh, result.source_seams)},
                              {"target", seam_lengths(result.target.mesh, result.target_seams)}};
    result.report["fold_refinement"] = fold_refinement_json(refinement);
    return result;
}

// Mean (area-weighted) and largest D' of the source's vertices carried onto the target, each
// face as the straight triangle of its corners' images: the map before any fold refinement.
std::array<double, 2> vertex_map_dilatation(const PantsSurface& a, const PantsSurface& b) {
    const Mesh& mesh = *a.mesh();
    const std::vector<SurfacePoint> at = vertex_points(mesh);
    std::vector<Vec3> image(at.size());
    for (size_t v = 0; v < at.size(); ++v)
        image[v] = at[v].face < 0 ? mesh.positions[v] : position_of(*b.mesh(), carry(a, b, at[v]).point);
    const std::vector<double> d = face_dilatations(mesh, image), area = face_areas(mesh);
    double weighted = 0.0, total = 0.0, largest = 1.0;
    for (size_t f = 0; f < d.size(); ++f) {
        weighted += area[f] * d[f];
        total += area[f];
        largest = std::max(largest, d[f]);
    }
    return {total > 0.0 ? weighted / total : 1.0, largest};
}

// The target surface, its free seam ends taken nearest to the source's (aligned in space), and
// both laid out onto the polygons they share; then the source's hexagons relaxed into the
// target's (PantsSurface::relax_onto), which `relaxation` reports.
std::shared_ptr<PantsSurface> laid_out_with(PantsSurface& a, SlicedDecomposition sliced_target,
                                            const SpatialAlignment* alignment, const PantsMapOptions& options,
                                            nlohmann::ordered_json& relaxation) {
    if (alignment)
        for (std::array<Vec3, 2> ends : a.pin_positions()) {
            for (Vec3& p : ends)
                if (p.allFinite()) p = alignment->apply(p);
            sliced_target.partner_pins.push_back(ends);
        }
    auto b = std::make_shared<PantsSurface>(std::move(sliced_target), "target");
    const std::vector<std::array<Vec2, 6>> polygons = shared_polygons(a.side_lengths(), b->side_lengths());
    a.lay_out(polygons);
    b->lay_out(polygons);
    relaxation = {{"max_iterations", options.relaxation_iterations}, {"tolerance", options.relaxation_tolerance}};
    if (options.relaxation_iterations <= 0) return b;
    const Clock::time_point start = Clock::now();
    const std::array<double, 2> before = vertex_map_dilatation(a, *b);
    relaxation["hexagons"] = a.relax_onto(*b, options.relaxation_iterations, options.relaxation_tolerance);
    const std::array<double, 2> after = vertex_map_dilatation(a, *b);
    relaxation["mean_dilatation_before"] = before[0];
    relaxation["mean_dilatation_after"] = after[0];
    relaxation["max_dilatation_before"] = before[1];
    relaxation["max_dilatation_after"] = after[1];
    relaxation["seconds"] = seconds_since(start);
    return b;
}

// The map refined where its straight image triangles fold (fold_refinement.h). Where the relaxed
// layout leaves folds the refinement cannot mend, the map laid out without the relaxation is
// refined too, and kept if it leaves fewer (which `relaxation` reports); on a tie the relaxed one
// stays, its distortion the lower.
SurfaceMap refined_pants_map(PantsSurface& a, const std::shared_ptr<const MapLink>& link, int rounds,
                             FoldRefinement& refinement, nlohmann::ordered_json& relaxation) {
    SurfaceMap map = refine_where_folded(SurfaceMap(link), rounds, &refinement);
    if (rounds == 0 || refinement.folded_after == 0 || !a.relaxed()) return map;
    a.use_relaxation(false);
    FoldRefinement unrelaxed_refinement;
    SurfaceMap unrelaxed = refine_where_folded(SurfaceMap(link), rounds, &unrelaxed_refinement);
    relaxation["folded_after_refinement"] = {{"relaxed", refinement.folded_after},
                                             {"unrelaxed", unrelaxed_refinement.folded_after}};
    if (unrelaxed_refinement.folded_after < refinement.folded_after) {
        relaxation["undone"] = "the relaxed layout left " + std::to_string(refinement.folded_after) +
                               " folded image triangles after fold refinement, the one without it " +
                               std::to_string(unrelaxed_refinement.folded_after) + ": the map is the one without it";
        refinement = unrelaxed_refinement;
        return unrelaxed;
    }
    a.use_relaxation(true);  // the relaxed map's link lays points out through these layouts
    return map;
}

PantsDecomposition decompose_named(const Mesh& mesh, const pants::DecompositionOptions& o, const char* which,
                                   const Progress& part) {
    try {
        return pants::decompose_into_pants(mesh, o, part);
    } catch (const Error& e) {
        fail(e.status(), std::string("the ") + which + ": " + e.what());
    }
}

// Surgery (4.4.4): the source (genus 0) was decomposed with its surgery pairs punched after the
// caller's markers and each pair joined first, so the pants of pair s is bounded by its two
// punches and a third cycle, as handle s's pants on the target is by the two sides of its handle
// cycle and its waist (or the boundary its patch has). Here the source's cycles and pants are
// renumbered as the target's sliced decomposition's (punch p_s as the handle cycle's first side,
// q_s as its second, the third cycle as the handle's boundary, the other cuts in order), and the
// pairs' caps are taken off: the map's source is the surface without them, whose two holes per
// pair go onto the two sides of the partner handle cycle. `to_decomposition`: per vertex of that
// surface, the decomposition mesh's vertex.
SlicedDecomposition surgery_source(const PantsDecomposition& ds, const SlicedDecomposition& target, int user_markers,
                                   std::vector<int>& to_decomposition) {
    const PantsDecomposition& t = target.decomposition;
    const int B = ds.boundary_count, K = user_markers, S = (int(ds.markers.size()) - K) / 2;
    const auto mismatch = [](const std::string& what) {
        fail(SMAP_ERROR_INTERNAL, "pants map with surgery: the two decompositions differ in " + what);
    };
    std::vector<int> cycle_to(ds.cycles.size(), -1);
    for (int i = 0; i < B + K; ++i) cycle_to[size_t(i)] = i;
    std::vector<char> surgery_pants(ds.pants.size(), 0);
    for (int pair = 0; pair < S; ++pair) {
        int first = -1;
        for (size_t k = 0; k < t.cycles.size(); ++k)
            if (t.cycles[k].kind == CycleKind::Handle && t.cycles[k].origin == pair && target.twin_cycle[k] > int(k))
                first = int(k);
        if (first < 0) mismatch("the handle cycle of handle " + std::to_string(pair));
        const int p = B + K + 2 * pair, q = p + 1;
        cycle_to[size_t(p)] = first;
        cycle_to[size_t(q)] = target.twin_cycle[size_t(first)];
        int third = -1;
        for (size_t k = 0; k < ds.pants.size(); ++k) {
            const std::array<int, 3>& c = ds.pants[k].cycles;
            if (std::count(c.begin(), c.end(), p) && std::count(c.begin(), c.end(), q)) {
                surgery_pants[k] = 1;
                for (const int x : c)
                    if (x != p && x != q) third = x;
            }
        }
        if (third < 0) mismatch("the pants of surgery pair " + std::to_string(pair));
        const int boundary = t.handle_boundary[size_t(pair)];
        if (cycle_to[size_t(third)] >= 0 && cycle_to[size_t(third)] != boundary)
            mismatch("the boundary of handle " + std::to_string(pair) + "'s patch");
        cycle_to[size_t(third)] = boundary;
    }
    // The other cuts in the order they were made, on both.
    std::vector<int> target_cuts;
    for (size_t k = 0; k < t.cycles.size(); ++k)
        if (t.cycles[k].kind == CycleKind::Cut) target_cuts.push_back(int(k));
    size_t next_cut = 0;
    for (size_t k = 0; k < ds.cycles.size(); ++k) {
        if (cycle_to[k] >= 0) continue;
        if (ds.cycles[k].kind != CycleKind::Cut || next_cut == target_cuts.size()) mismatch("their cuts");
        cycle_to[k] = target_cuts[next_cut++];
    }
    if (next_cut != target_cuts.size() || ds.cycles.size() != t.cycles.size()) mismatch("their cycles");
    std::vector<int> pants_to(ds.pants.size(), -1);
    for (size_t k = 0; k < ds.pants.size(); ++k) {
        std::array<int, 3> mine{};
        for (int i = 0; i < 3; ++i) mine[size_t(i)] = cycle_to[size_t(ds.pants[k].cycles[size_t(i)])];
        std::sort(mine.begin(), mine.end());
        for (size_t j = 0; j < t.pants.size(); ++j) {
            std::array<int, 3> theirs = t.pants[j].cycles;
            std::sort(theirs.begin(), theirs.end());
            if (theirs == mine) pants_to[k] = int(j);
        }
        if (pants_to[k] < 0) mismatch("pants " + std::to_string(k));
    }

    // The source without the pairs' caps.
    std::vector<int> kept;
    for (size_t f = 0; f < ds.face_pants.size(); ++f)
        if (ds.face_pants[f] >= 0 || -1 - ds.face_pants[f] < K) kept.push_back(int(f));
    SubMesh opened = extract_faces(ds.mesh, kept);
    to_decomposition = opened.vertex_to_parent;
    std::vector<int> from_decomposition(size_t(ds.mesh.vertex_count()), -1);
    for (size_t v = 0; v < opened.vertex_to_parent.size(); ++v)
        from_decomposition[size_t(opened.vertex_to_parent[v])] = int(v);
    const auto pants_label = [&](int label) { return label >= 0 ? pants_to[size_t(label)] : label; };

    SlicedDecomposition out;
    PantsDecomposition& d = out.decomposition;
    d.mesh = std::move(opened.mesh);
    d.input_vertex_count = ds.input_vertex_count;
    d.boundary_count = B;
    for (int k = 0; k < K; ++k) d.markers.push_back(from_decomposition[size_t(ds.markers[size_t(k)])]);
    d.cycles.resize(t.cycles.size());
    for (size_t k = 0; k < ds.cycles.size(); ++k) {
        pants::Cycle cycle = ds.cycles[k];
        for (int& v : cycle.vertices) v = from_decomposition[size_t(v)];
        cycle.left = pants_label(cycle.left);
        // A pair's punch has no cap left on its right: it is a hole of the opened surface.
        cycle.right = cycle.kind == CycleKind::Punch && cycle.origin >= K ? -1 : pants_label(cycle.right);
        // The second side of a sliced handle cycle runs as the first, so its pants is on its
        // right: so must the second punch's be, or its arcs would run against its partner's.
        if (cycle.kind == CycleKind::Punch && cycle.origin >= K && (cycle.origin - K) % 2 == 1) {
            std::reverse(cycle.vertices.begin(), cycle.vertices.end());
            std::swap(cycle.left, cycle.right);
        }
        d.cycles[size_t(cycle_to[k])] = std::move(cycle);
    }
    d.pants.resize(t.pants.size());
    for (size_t k = 0; k < ds.pants.size(); ++k) {
        d.pants[size_t(pants_to[k])] = ds.pants[k];
        d.pants[size_t(pants_to[k])].cycles = t.pants[size_t(pants_to[k])].cycles;
    }
    for (const int f : opened.face_to_parent) d.face_pants.push_back(pants_label(ds.face_pants[size_t(f)]));
    out.to_unsliced.resize(size_t(d.mesh.vertex_count()));
    for (size_t v = 0; v < out.to_unsliced.size(); ++v) out.to_unsliced[v] = int(v);
    out.twin_cycle.assign(d.cycles.size(), -1);
    out.twin_vertex.assign(size_t(d.mesh.vertex_count()), -1);
    out.mirrored_pants.assign(d.pants.size(), 0);
    for (size_t k = 0; k < ds.pants.size(); ++k)
        if (surgery_pants[k]) out.mirrored_pants[size_t(pants_to[k])] = 1;
    return out;
}

// Which target handle each surgery pair stands for: the caller's (pairing, 1-based, its sign
// ignored), else by position: the assignment of pairs to handles of least total distance from a
// pair's midpoint, aligned in space, to the handle's loops (signature/assignment.h).
std::vector<int> surgery_handles(const Mesh& source, const std::vector<std::pair<int, int>>& pairs,
                                 const Mesh& closed_target, const HomologyBasis& tb, const SpatialAlignment& alignment,
                                 const std::vector<int>& given) {
    const int S = int(pairs.size());
    std::vector<int> handle(size_t(S), -1);
    if (!given.empty()) {
        if (int(given.size()) != S)
            fail(SMAP_ERROR_INVALID_ARGUMENT, "pants map with surgery: the pairing names " +
                                                  std::to_string(given.size()) + " handles for " + std::to_string(S) +
                                                  " surgery pairs");
        std::vector<char> seen(size_t(S), 0);
        for (int s = 0; s < S; ++s) {
            const int h = std::abs(given[size_t(s)]) - 1;
            if (h < 0 || h >= S || seen[size_t(h)])
                fail(SMAP_ERROR_INVALID_ARGUMENT, "pants map with surgery: the pairing must name each of the " +
                                                      std::to_string(S) + " target handles once (1-based)");
            seen[size_t(h)] = 1;
            handle[size_t(s)] = h;
        }
        return handle;
    }
    std::vector<double> distance(size_t(S) * size_t(S), 0.0);  // row: pair, column: handle
    for (int s = 0; s < S; ++s) {
        const Vec3 mid = alignment.apply(0.5 * (source.positions[size_t(pairs[size_t(s)].first)] +
                                                source.positions[size_t(pairs[size_t(s)].second)]));
        for (int h = 0; h < S; ++h) {
            double nearest = std::numeric_limits<double>::infinity();
            for (const std::vector<int>* loop : {&tb.loops.handles[size_t(h)], &tb.loops.tunnels[size_t(h)]})
                for (const int v : *loop)
                    nearest = std::min(nearest, (closed_target.positions[size_t(v)] - mid).norm());
            distance[size_t(s) * size_t(S) + size_t(h)] = nearest;
        }
    }
    return signature::solve_assignment(distance, S, S).column_of_row;
}

PantsMap map_with_surgery(const Mesh& source, const Mesh& target, const PantsMapOptions& options,
                          const Progress& progress) {
    const Connectivity sc(source), tc(target);
    const TopologySummary st = summarize_topology(source, sc), tt = summarize_topology(target, tc);
    const int S = int(options.surgery.size());
    if (st.component_count != 1 || tt.component_count != 1)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "pants map with surgery: both surfaces must be one connected piece");
    if (st.genus != 0)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "pants map with surgery: the source must have genus 0 (it has genus " +
                                            std::to_string(st.genus) +
                                            "); surgery pairs stand for handles the source lacks");
    if (tt.genus != S)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "pants map with surgery: " + std::to_string(S) + " surgery pair" +
                                            (S == 1 ? "" : "s") + " for a target of genus " + std::to_string(tt.genus) +
                                            "; give one pair per target handle");
    if (st.boundary_loop_count != tt.boundary_loop_count)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "the source has " + std::to_string(st.boundary_loop_count) +
                                            " boundaries and the target " + std::to_string(tt.boundary_loop_count) +
                                            ": the pants map needs the same on both");
    if (!options.order.empty())
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "pants map with surgery: the queue order is the surgery pairs' first, then the boundaries and markers; "
             "a given order is not taken");
    const int B = st.boundary_loop_count, K = int(options.markers.size());
    pants::DecompositionOptions so, to;
    for (const auto& [s, t] : options.markers) {
        so.markers.push_back(s);
        to.markers.push_back(t);
    }
    for (int s = 0; s < S; ++s) {
        const auto& [p, q] = options.surgery[size_t(s)];
        for (const int v : {p, q})
            if (v < 0 || v >= source.vertex_count())
                fail(SMAP_ERROR_INDEX_OUT_OF_RANGE, "pants map: surgery pair " + std::to_string(s) + " names vertex " +
                                                        std::to_string(v) + ", outside the source's " +
                                                        std::to_string(source.vertex_count()) + " vertices");
        so.markers.push_back(p);
        so.markers.push_back(q);
    }
    for (int i = 0; i < 2 * S; ++i) so.order.push_back(B + K + i);
    for (int i = 0; i < B + K; ++i) so.order.push_back(i);
    so.guides = options.source_guides;
    to.guides = options.target_guides;
    PantsDecomposition ds;
    try {
        ds = pants::decompose_into_pants(source, so, progress.sub(0.0, 0.2));
    } catch (const Error& e) {
        // Name the surgery points as the caller gave them, not as the markers they became.
        std::string message = e.what();
        for (int s = 0; s < S; ++s)
            for (int i = 0; i < 2; ++i) {
                const std::string as_marker = "marker " + std::to_string(K + 2 * s + i) + " ";
                const std::string as_point =
                    "surgery point " + std::to_string(i) + " of pair " + std::to_string(s) + " ";
                for (size_t at = message.find(as_marker); at != std::string::npos;
                     at = message.find(as_marker, at + as_point.size()))
                    message.replace(at, as_marker.size(), as_point);
            }
        fail(e.status(), "the source: " + message);
    }

    const Mesh closed_target = closed_for_loops(target, tc, tt);
    const HomologyBasis tb = homology_basis(closed_target, Connectivity(closed_target), progress.sub(0.2, 0.35));
    const SpatialAlignment alignment = align_in_space(source, target);
    const std::vector<int> handles =
        surgery_handles(source, options.surgery, closed_target, tb, alignment, options.pairing);
    to.loops = std::make_shared<const topology::HandleTunnelLoops>(tb.loops);
    to.handle_order = handles;
    PantsDecomposition dt = decompose_named(target, to, "target", progress.sub(0.35, 0.5));
    SlicedDecomposition sliced_target = slice_handle_cycles(dt);
    const std::vector<int> target_back = sliced_target.to_unsliced;
    std::vector<int> opened_to_source;
    auto a = std::make_shared<PantsSurface>(surgery_source(ds, sliced_target, K, opened_to_source), "source");
    nlohmann::ordered_json relaxation;
    auto b = laid_out_with(*a, std::move(sliced_target), &alignment, options, relaxation);
    progress.report(0.8);
    std::vector<int> identity(size_t(a->mesh()->vertex_count()));
    for (size_t v = 0; v < identity.size(); ++v) identity[v] = int(v);
    std::shared_ptr<const MapLink> link = std::make_shared<UnslicedLink>(
        std::make_shared<PantsLink>(a, b), a->mesh(), std::make_shared<const Mesh>(dt.mesh), identity, target_back);
    FoldRefinement refinement;
    SurfaceMap map = refined_pants_map(*a, link, options.fold_refinement_rounds, refinement, relaxation);
    progress.report(0.9);
    PantsMap result =
        assembled(std::move(map), std::move(ds), std::move(dt), *a, *b, opened_to_source, target_back, refinement);
    result.report["relaxation"] = std::move(relaxation);
    nlohmann::ordered_json pairs = nlohmann::ordered_json::array();
    for (int s = 0; s < S; ++s)
        pairs.push_back({{"source_vertices", {options.surgery[size_t(s)].first, options.surgery[size_t(s)].second}},
                         {"target_handle", handles[size_t(s)]}});
    result.report["surgery"] = {
        {"pairs", pairs},
        {"handles_origin", options.pairing.empty() ? "positional" : "caller"},
        {"source_vertices_removed", result.source.mesh.vertex_count() - result.map.source().vertex_count()},
        {"note",
         "the map's source is the source without the surgery points' one-rings; the two holes of a pair go "
         "onto the two sides of its target handle cycle, so the map is bijective away from those cycles"}};
    for (const pants::Cycle& c : a->decomposition().cycles) result.source_cycles.push_back(c.vertices);
    // The target's as sliced (a handle cycle once per side), by the unsliced mesh's vertices.
    for (const pants::Cycle& c : b->decomposition().cycles) {
        result.target_cycles.push_back(c.vertices);
        for (int& v : result.target_cycles.back()) v = target_back[size_t(v)];
    }
    progress.report(1.0);
    return result;
}

}  // namespace

PantsMap map_by_pants(const Mesh& source, const Mesh& target, const PantsMapOptions& options,
                      const Progress& progress) {
    if (!options.surgery.empty()) return map_with_surgery(source, target, options, progress);
    pants::DecompositionOptions so, to;
    for (const auto& [s, t] : options.markers) {
        so.markers.push_back(s);
        to.markers.push_back(t);
    }
    so.order = to.order = options.order;
    so.guides = options.source_guides;
    to.guides = options.target_guides;
    // Genus >= 1: which target handle each source handle's patch goes onto, by the caller's
    // pairing or by position (the handles' tunnel loops matched after aligning the shapes).
    std::string pairing_text_used, pairing_origin;
    std::vector<int> pairing_signs;
    std::optional<SpatialAlignment> alignment;
    {
        const Connectivity sc(source), tc(target);
        const TopologySummary st = summarize_topology(source, sc), tt = summarize_topology(target, tc);
        if (st.component_count == 1 && tt.component_count == 1 && st.genus >= 1 && st.genus == tt.genus &&
            st.boundary_loop_count == tt.boundary_loop_count) {
            const Mesh closed_source = closed_for_loops(source, sc, st);
            const Mesh closed_target = closed_for_loops(target, tc, tt);
            const HomologyBasis sb =
                homology_basis(closed_source, Connectivity(closed_source), progress.sub(0.0, 0.15));
            const HomologyBasis tb =
                homology_basis(closed_target, Connectivity(closed_target), progress.sub(0.15, 0.3));
            HandlePairing pairing;
            if (!options.pairing.empty()) {
                pairing = pairing_from_signed(options.pairing, int(st.genus));
                pairing_origin = "caller";
            }
            alignment = align_in_space(source, target);
            if (options.pairing.empty()) {
                pairing = positional_pairing(closed_source, sb, closed_target, tb, *alignment);
                pairing_origin = "positional";
            }
            pairing_text_used = pairing_text(pairing);
            pairing_signs = pairing.sign;
            so.loops = std::make_shared<const topology::HandleTunnelLoops>(sb.loops);
            to.loops = std::make_shared<const topology::HandleTunnelLoops>(tb.loops);
            to.handle_order = pairing.handle;
        }
    }
    const auto& decompose = decompose_named;
    PantsDecomposition ds = decompose(source, so, "source", progress.sub(0.3, 0.45));
    // Near ties (a ring's meridians, the two sides of a symmetric handle) are settled on the
    // target towards the source's waists and handle cycles, aligned in space: two meshes of one
    // shape break them alike, and the map does not turn a handle against its partner.
    if (alignment) {
        const auto partner = [&](const std::vector<int>& cycle) {
            pants::TieBreak tie;
            for (const int v : cycle) tie.curve.push_back(alignment->apply(ds.mesh.positions[size_t(v)]));
            tie.radius = 0.25 * alignment->scale * cycle_length_of(ds.mesh, cycle);
            tie.strength = kPartnerPull;
            return tie;
        };
        to.waist_ties.resize(size_t(ds.genus));
        to.handle_cycle_ties.resize(size_t(ds.genus));
        for (const pants::Cycle& cycle : ds.cycles) {
            if (cycle.kind != CycleKind::Waist && cycle.kind != CycleKind::Handle) continue;
            (cycle.kind == CycleKind::Waist ? to.waist_ties : to.handle_cycle_ties)[size_t(cycle.origin)] =
                partner(cycle.vertices);
        }
        for (const pants::HandlePair& pair : ds.handles) to.handle_loop_ties.push_back(partner(pair.a));
    }
    // A surface mapped onto itself through the same markers is decomposed once: its own cycles
    // are the partner's (the pull settles ties, but the shortest-cycle constructions block the
    // paths they join boundaries by, which the pull moves, so it need not give them back).
    const bool itself = source.positions == target.positions && source.faces == target.faces &&
                        so.markers == to.markers && so.handle_order.empty() && so.guides.empty() && to.guides.empty() &&
                        (to.handle_order.empty() || std::is_sorted(to.handle_order.begin(), to.handle_order.end()));
    PantsDecomposition dt = itself ? ds : decompose(target, to, "target", progress.sub(0.45, 0.6));
    if (ds.boundary_count != dt.boundary_count)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "the source has " + std::to_string(ds.boundary_count) +
                                            " boundaries and the target " + std::to_string(dt.boundary_count) +
                                            ": the pants map needs the same on both");
    if (ds.genus != dt.genus)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "the source has genus " + std::to_string(ds.genus) + " and the target " +
                                            std::to_string(dt.genus) +
                                            ": the pants map needs the same on both (surgery points are not in yet)");
    for (size_t k = 0; k < ds.pants.size(); ++k)
        if (ds.pants[k].cycles != dt.pants[k].cycles)
            fail(SMAP_ERROR_INTERNAL,
                 "pants map: pants " + std::to_string(k) + " has different cycles on the two surfaces");
    SlicedDecomposition sliced_source = slice_handle_cycles(ds), sliced_target = slice_handle_cycles(dt);
    const std::vector<int> source_back = sliced_source.to_unsliced, target_back = sliced_target.to_unsliced;
    auto a = std::make_shared<PantsSurface>(std::move(sliced_source), "source");
    // The target's handle cycles run as the source's do under the pairing: its sign times the
    // source's orientation, so that a handle is not mapped turned by half against its waist.
    for (size_t i = 0; i < pairing_signs.size() && i < a->sides().size(); ++i)
        sliced_target.required_sides.push_back(pairing_signs[i] * a->sides()[i]);
    nlohmann::ordered_json relaxation;
    auto b = laid_out_with(*a, std::move(sliced_target), alignment ? &*alignment : nullptr, options, relaxation);
    progress.report(0.8);
    FoldRefinement refinement;
    std::shared_ptr<const MapLink> link = std::make_shared<PantsLink>(a, b);
    if (ds.genus > 0)
        link = std::make_shared<UnslicedLink>(link, std::make_shared<const Mesh>(ds.mesh),
                                              std::make_shared<const Mesh>(dt.mesh), source_back, target_back);
    SurfaceMap map = refined_pants_map(*a, link, options.fold_refinement_rounds, refinement, relaxation);
    // The seams by the decompositions' own vertices.
    progress.report(0.9);
    PantsMap result =
        assembled(std::move(map), std::move(ds), std::move(dt), *a, *b, source_back, target_back, refinement);
    result.report["relaxation"] = std::move(relaxation);
    result.pairing = pairing_text_used;
    result.pairing_origin = pairing_origin;
    for (const PantsDecomposition* d : {&result.source, &result.target})
        for (const pants::Cycle& c : d->cycles)
            (d == &result.source ? result.source_cycles : result.target_cycles).push_back(c.vertices);
    if (!pairing_text_used.empty())
        result.report["pairing"] = {{"pairing", pairing_text_used}, {"origin", pairing_origin}};
    progress.report(1.0);
    return result;
}

}  // namespace smap::surfacemap
