#include "surfacemap/curve_patch_map.h"

#include "conformal/annulus_map.h"
#include "conformal/harmonic_map.h"
#include "core/error.h"
#include "core/numbers.h"
#include "core/timing.h"
#include "location/periodic_locator.h"
#include "mesh/connectivity.h"
#include "mesh/editing.h"
#include "mesh/geometry.h"
#include "mesh/intrinsic_triangulation.h"
#include "mesh/predicates.h"
#include "mesh/topology_summary.h"
#include "signature/curve_matching.h"
#include "signature/curve_signature.h"
#include "surfacemap/fold_refinement.h"
#include "surfacemap/layout_overlay.h"
#include "surfacemap/refinement_link.h"
#include "topology/shortest_paths.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>

namespace smap::surfacemap {

namespace {

using Point2 = Eigen::Vector2d;

// Layouts are placed inside the unit cell of the periodic locator: a disk of this radius about
// (1/2, 1/2), and the cylinder's height [0, 1] onto [1/4, 3/4] (only x wraps).
constexpr double kDiskRadius = 0.45;
constexpr double kCylinderBottom = 0.25, kCylinderHeight = 0.5;
// Barycentric coordinates within this of 0 or 1 put a point on an edge or at a vertex.
constexpr double kOnCurve = 1e-12;

// One boundary loop of a patch: a curve, run with the patch on its left, from the curve's first
// vertex; u is the arc-length fraction (u[n] = 1 closes it), segment_face[j] the patch's face on
// the edge from vertices[j] to vertices[j + 1].
struct PatchLoop {
    int curve = -1;
    bool along_curve = true;  // the loop runs the curve's own direction
    std::vector<int> vertices;
    std::vector<double> u;
    std::vector<int> segment_face;
};

struct PatchLayout {
    bool disk = true;
    SubMesh sub;
    std::vector<PatchLoop> loops;                              // disk: one; annulus: y = 0, then y = 1
    std::vector<location::PeriodicLocator::Triangle> corners;  // per patch face, in the locator's cell
    location::PeriodicLocator locator;
    double boundary_gap = 0.0;  // disk: the widest gap between the circle and a boundary chord
    std::string weights;
    int flips = 0;
    double twist = 0.0;
    double area_error = 0.0;  // overlap: (covered area - enclosed area) / enclosed area
};

// One surface cut by its curves.
struct Segmentation {
    std::string name;  // "source" or "target"
    std::shared_ptr<const Mesh> mesh;
    Connectivity connectivity;
    std::vector<std::vector<int>> curves;
    std::vector<int> patch_of_face, local_face;
    std::vector<std::vector<int>> patch_faces;
    std::vector<std::vector<int>> curves_of_patch;  // ascending
    std::vector<int> left, right;                   // per curve, its patches
    std::vector<int> curve_of_vertex, position_on_curve;
    std::vector<PatchLayout> layouts;  // per patch
    std::vector<int> partner;          // per patch, the other surface's patch
};

std::string curve_label(const Segmentation& s, int c) { return s.name + " curve " + std::to_string(c); }

std::string patch_label(const Segmentation& s, int p) {
    std::string text = s.name + " patch bounded by curve";
    const std::vector<int>& curves = s.curves_of_patch[size_t(p)];
    text += curves.size() == 1 ? " " : "s ";
    for (size_t i = 0; i < curves.size(); ++i) text += (i ? ", " : "") + std::to_string(curves[i]);
    return text;
}

void require_closed_genus0(const Mesh& mesh, const Connectivity& connectivity, const std::string& name) {
    const TopologySummary t = summarize_topology(mesh, connectivity);
    if (t.component_count != 1 || t.boundary_loop_count != 0 || t.genus != 0)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, name + ": the map by feature curves needs one closed genus-0 surface, found " +
                                            std::to_string(t.component_count) + " components, " +
                                            std::to_string(t.boundary_loop_count) + " boundary loops, genus " +
                                            std::to_string(t.genus));
}

// The surface and its curves as map_by_curves needs them (errors in the header).
void check_feature_curves(const std::string& name, const Mesh& mesh, const Connectivity& connectivity,
                          const std::vector<std::vector<int>>& curves) {
    require_closed_genus0(mesh, connectivity, name);
    std::vector<int> curve_of(size_t(mesh.vertex_count()), -1);
    for (size_t c = 0; c < curves.size(); ++c) {
        const std::string label = name + " curve " + std::to_string(c);
        try {
            signature::check_curve(mesh, connectivity, curves[c]);
        } catch (const Error& e) {
            fail(e.status(), label + ": " + e.what());
        }
        for (int v : curves[c]) {
            if (curve_of[size_t(v)] >= 0)
                fail(SMAP_ERROR_INVALID_ARGUMENT, label + " shares vertex " + std::to_string(v) + " with " + name +
                                                      " curve " + std::to_string(curve_of[size_t(v)]) +
                                                      ": feature curves must be disjoint");
            curve_of[size_t(v)] = int(c);
        }
    }
}

Segmentation segment(const std::string& name, std::shared_ptr<const Mesh> mesh, std::vector<std::vector<int>> curves) {
    Segmentation s;
    s.name = name;
    s.mesh = std::move(mesh);
    s.connectivity = Connectivity(*s.mesh);
    s.curves = std::move(curves);
    const int n = s.mesh->vertex_count();
    s.curve_of_vertex.assign(size_t(n), -1);
    s.position_on_curve.assign(size_t(n), -1);
    std::vector<char> cut(size_t(s.connectivity.edge_count()), 0);
    for (size_t c = 0; c < s.curves.size(); ++c) {
        const std::vector<int>& curve = s.curves[c];
        for (size_t i = 0; i < curve.size(); ++i) {
            s.curve_of_vertex[size_t(curve[i])] = int(c);
            s.position_on_curve[size_t(curve[i])] = int(i);
            cut[size_t(find_edge(s.connectivity, curve[i], curve[(i + 1) % curve.size()]))] = 1;
        }
    }
    // Patches: faces joined across edges that no curve runs along.
    const int faces = s.mesh->face_count();
    s.patch_of_face.assign(size_t(faces), -1);
    s.local_face.assign(size_t(faces), -1);
    for (int seed = 0; seed < faces; ++seed) {
        if (s.patch_of_face[size_t(seed)] >= 0) continue;
        const int patch = int(s.patch_faces.size());
        s.patch_faces.emplace_back();
        std::vector<int> stack{seed};
        s.patch_of_face[size_t(seed)] = patch;
        while (!stack.empty()) {
            const int f = stack.back();
            stack.pop_back();
            s.local_face[size_t(f)] = int(s.patch_faces[size_t(patch)].size());
            s.patch_faces[size_t(patch)].push_back(f);
            for (int k = 0; k < 3; ++k) {
                const int h = 3 * f + k, o = s.connectivity.opposite(h);
                if (o < 0 || cut[size_t(s.connectivity.edge_of(h))]) continue;
                const int g = Connectivity::face_of(o);
                if (s.patch_of_face[size_t(g)] >= 0) continue;
                s.patch_of_face[size_t(g)] = patch;
                stack.push_back(g);
            }
        }
    }
    // Faces of the patches come out in flood order; keep them in mesh order, as extract_faces does.
    for (std::vector<int>& list : s.patch_faces) std::sort(list.begin(), list.end());
    for (const std::vector<int>& list : s.patch_faces)
        for (size_t i = 0; i < list.size(); ++i) s.local_face[size_t(list[i])] = int(i);
    s.curves_of_patch.assign(s.patch_faces.size(), {});
    s.left.assign(s.curves.size(), -1);
    s.right.assign(s.curves.size(), -1);
    for (size_t c = 0; c < s.curves.size(); ++c) {
        const std::vector<int>& curve = s.curves[c];
        const int h = find_halfedge(s.connectivity, curve[0], curve[1]);
        s.left[c] = s.patch_of_face[size_t(Connectivity::face_of(h))];
        s.right[c] = s.patch_of_face[size_t(Connectivity::face_of(s.connectivity.opposite(h)))];
        // On a closed genus-0 surface every simple closed curve separates.
        for (int p : {s.left[c], s.right[c]}) s.curves_of_patch[size_t(p)].push_back(int(c));
    }
    return s;
}

// The patches of the two surfaces that correspond through the pairing, and which target curves
// run the other way; empty with `why` set if the curves' sides cannot correspond.
struct PatchCorrespondence {
    std::vector<int> target_of_source;
    std::vector<char> reversed;
    std::string why;
};

PatchCorrespondence correspond_patches(const Segmentation& s, const Segmentation& t, const std::vector<int>& pairing,
                                       bool first_reversed) {
    PatchCorrespondence r;
    r.target_of_source.assign(s.patch_faces.size(), -1);
    std::vector<int> source_of_target(t.patch_faces.size(), -1);
    std::vector<int> orientation(s.curves.size(), -1);
    std::deque<int> queue;
    auto pair_up = [&](int p, int q) {
        if (r.target_of_source[size_t(p)] < 0 && source_of_target[size_t(q)] < 0) {
            r.target_of_source[size_t(p)] = q;
            source_of_target[size_t(q)] = p;
            queue.push_back(p);
            return true;
        }
        return r.target_of_source[size_t(p)] == q;
    };
    auto sides_onto = [&](int c, bool reversed) {
        const int j = pairing[size_t(c)];
        orientation[size_t(c)] = reversed ? 1 : 0;
        return pair_up(s.left[size_t(c)], reversed ? t.right[size_t(j)] : t.left[size_t(j)]) &&
               pair_up(s.right[size_t(c)], reversed ? t.left[size_t(j)] : t.right[size_t(j)]);
    };
    if (!sides_onto(0, first_reversed)) {
        r.why = "curve 0's sides";
        return r;
    }
    while (!queue.empty()) {
        const int p = queue.front(), q = r.target_of_source[size_t(p)];
        queue.pop_front();
        if (s.curves_of_patch[size_t(p)].size() != t.curves_of_patch[size_t(q)].size()) {
            r.why = patch_label(s, p) + " would go onto the " + patch_label(t, q);
            return r;
        }
        for (int c : s.curves_of_patch[size_t(p)]) {
            const int j = pairing[size_t(c)];
            const bool on_left = s.left[size_t(c)] == p;
            bool reversed;
            if (t.left[size_t(j)] == q)
                reversed = !on_left;
            else if (t.right[size_t(j)] == q)
                reversed = on_left;
            else {
                r.why = curve_label(s, c) + " bounds the " + patch_label(s, p) + " but its partner, " +
                        curve_label(t, j) + ", does not bound the " + patch_label(t, q);
                return r;
            }
            if (orientation[size_t(c)] >= 0 && orientation[size_t(c)] != (reversed ? 1 : 0)) {
                r.why = curve_label(s, c) + "'s sides";
                return r;
            }
            if (!sides_onto(c, reversed)) {
                r.why = curve_label(s, c) + "'s sides";
                return r;
            }
        }
    }
    r.reversed.resize(s.curves.size());
    for (size_t c = 0; c < s.curves.size(); ++c) r.reversed[c] = char(orientation[c] == 1);
    return r;
}

PatchLoop patch_loop(const Segmentation& s, int patch, int curve) {
    PatchLoop loop;
    loop.curve = curve;
    loop.along_curve = s.left[size_t(curve)] == patch;
    const std::vector<int>& vertices = s.curves[size_t(curve)];
    const size_t n = vertices.size();
    for (size_t i = 0; i < n; ++i) loop.vertices.push_back(vertices[loop.along_curve ? i : (n - i) % n]);
    loop.u.assign(n + 1, 0.0);
    for (size_t i = 0; i < n; ++i) {
        const int a = loop.vertices[i], b = loop.vertices[(i + 1) % n];
        loop.u[i + 1] = loop.u[i] + (s.mesh->positions[size_t(b)] - s.mesh->positions[size_t(a)]).norm();
        loop.segment_face.push_back(Connectivity::face_of(find_halfedge(s.connectivity, a, b)));
    }
    const double total = loop.u[n];
    if (!(total > 0.0)) fail(SMAP_ERROR_BAD_GEOMETRY, curve_label(s, curve) + " has zero length");
    for (double& u : loop.u) u /= total;
    loop.u[n] = 1.0;
    return loop;
}

double fraction_of_loop_vertex(const PatchLoop& loop, int index_on_curve) {
    const int n = int(loop.vertices.size());
    return loop.u[size_t(loop.along_curve ? index_on_curve : (n - index_on_curve) % n)];
}

int loop_index(const PatchLoop& loop, int index_on_curve) {
    const int n = int(loop.vertices.size());
    return loop.along_curve ? index_on_curve : (n - index_on_curve) % n;
}

std::vector<int> sub_index_of_parent(const SubMesh& sub, int parent_vertices) {
    std::vector<int> index(size_t(parent_vertices), -1);
    for (size_t v = 0; v < sub.vertex_to_parent.size(); ++v) index[size_t(sub.vertex_to_parent[v])] = int(v);
    return index;
}

// The layout's overlap: the area its triangles cover beyond the area they enclose (their signed
// sum), relative; 0 exactly for an embedding, whatever the boundary polygon.
void finish_layout(PatchLayout& layout, const Mesh& laid_out, const std::vector<Point2>& cell_uv) {
    layout.corners.resize(laid_out.faces.size());
    double signed_area = 0.0, covered = 0.0;
    for (size_t f = 0; f < laid_out.faces.size(); ++f) {
        for (int k = 0; k < 3; ++k) layout.corners[f][size_t(k)] = cell_uv[size_t(laid_out.faces[f][size_t(k)])];
        const Point2 e1 = layout.corners[f][1] - layout.corners[f][0], e2 = layout.corners[f][2] - layout.corners[f][0];
        const double area = 0.5 * (e1.x() * e2.y() - e1.y() * e2.x());
        signed_area += area;
        covered += std::abs(area);
    }
    layout.area_error = signed_area > 0.0 ? (covered - signed_area) / signed_area : 1.0;
    layout.locator = location::PeriodicLocator(layout.corners);
}

void lay_out_disk(const Segmentation& s, int patch, PatchLayout& layout) {
    const int curve = s.curves_of_patch[size_t(patch)][0];
    layout.loops.push_back(patch_loop(s, patch, curve));
    const Connectivity connectivity(layout.sub.mesh);
    const std::vector<int> sub_of = sub_index_of_parent(layout.sub, s.mesh->vertex_count());
    conformal::HarmonicMapOptions options;
    options.start_vertex = sub_of[size_t(layout.loops[0].vertices[0])];
    const conformal::HarmonicMapResult r = conformal::harmonic_map(layout.sub.mesh, connectivity, options);
    layout.weights = r.weights;
    layout.flips = conformal::count_flips(layout.sub.mesh, r.uv);
    std::vector<Point2> cell(r.uv.size());
    for (size_t v = 0; v < r.uv.size(); ++v) cell[v] = Point2(0.5, 0.5) + kDiskRadius * r.uv[v];
    const PatchLoop& loop = layout.loops[0];
    for (size_t j = 0; j + 1 < loop.u.size(); ++j)
        layout.boundary_gap =
            std::max(layout.boundary_gap, kDiskRadius * (1.0 - std::cos(kPi * (loop.u[j + 1] - loop.u[j]))));
    layout.boundary_gap = 1.01 * layout.boundary_gap + 1e-12;
    finish_layout(layout, layout.sub.mesh, cell);
}

// The shortest edge path through an annulus patch from its first loop to its second, off the
// loops in between (vertices of `sub`).
std::vector<int> patch_seam(const Segmentation& s, int patch, const SubMesh& sub, const Connectivity& connectivity,
                            const std::vector<PatchLoop>& loops) {
    const std::vector<int> sub_of = sub_index_of_parent(sub, s.mesh->vertex_count());
    std::array<std::vector<int>, 2> ends;
    std::vector<char> blocked(size_t(sub.mesh.vertex_count()), 0);
    for (int side = 0; side < 2; ++side)
        for (int v : loops[size_t(side)].vertices) {
            ends[size_t(side)].push_back(sub_of[size_t(v)]);
            blocked[size_t(sub_of[size_t(v)])] = 1;
        }
    std::vector<int> seam = topology::shortest_path(connectivity, topology::edge_lengths(sub.mesh, connectivity),
                                                    ends[0], ends[1], blocked);
    if (seam.size() < 2)
        fail(SMAP_ERROR_BAD_GEOMETRY, "no edge path joins the two curves of the " + patch_label(s, patch));
    return seam;
}

// The top curve's lift b at the seam's end, within half a period of the bottom one's, a: the
// cylinder layout's corners are (a, 0) and (b, 1).
double top_lift(double a, double top_fraction) {
    const double b0 = -top_fraction;
    return b0 + std::round(a - b0);
}

// The conformal angle, in turns, of every vertex of an annulus patch's two loops (in the loops'
// order): the patch mapped onto the canonical annulus (conformal/annulus_map.h), its first loop
// inside. Empty where that map fails.
std::array<std::vector<double>, 2> conformal_turns(const Segmentation& s, int patch,
                                                   const std::vector<PatchLoop>& loops) {
    const SubMesh sub = extract_faces(*s.mesh, s.connectivity, s.patch_faces[size_t(patch)]);
    const std::vector<int> sub_of = sub_index_of_parent(sub, s.mesh->vertex_count());
    std::array<std::vector<double>, 2> turns;
    conformal::AnnulusMapOptions options;
    options.inner_vertex = sub_of[size_t(loops[0].vertices[0])];
    conformal::AnnulusMapResult map;
    try {
        map = conformal::annulus_map(sub.mesh, Connectivity(sub.mesh), options);
    } catch (const Error&) {
        return turns;
    }
    for (int side = 0; side < 2; ++side)
        for (int v : loops[size_t(side)].vertices) {
            const Vec2& z = map.uv[size_t(sub_of[size_t(v)])];
            turns[size_t(side)].push_back(std::atan2(z.y(), z.x()) / (2.0 * kPi));
        }
    return turns;
}

double circular_gap(double a, double b) { return std::abs(a - b - std::round(a - b)); }

// Where the target's curves start, chosen so that every annulus goes onto its partner without
// twist: the conformal angle from the start of its first curve to the start of its second is the
// source's (to the nearest vertex). From target curve pairing[0], which keeps the caller's
// start, outwards through the annuli; returns the curves it could not turn (an annulus whose
// conformal map failed keeps the caller's start).
int turn_target_curves(const Segmentation& s, Segmentation& t, const std::vector<int>& pairing) {
    std::vector<char> settled(t.curves.size(), 0);
    settled[size_t(pairing[0])] = 1;
    int unturned = 0;
    for (bool progress = true; progress;) {
        progress = false;
        for (size_t p = 0; p < s.patch_faces.size(); ++p) {
            const std::vector<int>& curves = s.curves_of_patch[p];
            if (curves.size() != 2) continue;
            const std::array<int, 2> theirs{pairing[size_t(curves[0])], pairing[size_t(curves[1])]};
            const bool first = settled[size_t(theirs[0])] != 0, second = settled[size_t(theirs[1])] != 0;
            if (first == second) continue;
            settled[size_t(theirs[first ? 1 : 0])] = 1;
            progress = true;
            const int q = s.partner[p];
            const std::vector<PatchLoop> mine{patch_loop(s, int(p), curves[0]), patch_loop(s, int(p), curves[1])};
            const std::vector<PatchLoop> loops{patch_loop(t, q, theirs[0]), patch_loop(t, q, theirs[1])};
            const std::array<std::vector<double>, 2> a = conformal_turns(s, int(p), mine),
                                                     b = conformal_turns(t, q, loops);
            if (a[0].empty() || b[0].empty()) {
                ++unturned;
                continue;
            }
            const double twist = a[1][0] - a[0][0];
            const int free_side = first ? 1 : 0;
            size_t best = 0;
            double nearest = 2.0;
            for (size_t i = 0; i < b[size_t(free_side)].size(); ++i) {
                const double candidate = first ? b[1][i] - b[0][0] : b[1][0] - b[0][i];
                const double gap = circular_gap(candidate, twist);
                if (gap < nearest) nearest = gap, best = i;
            }
            std::vector<int>& curve = t.curves[size_t(theirs[size_t(free_side)])];
            std::rotate(curve.begin(), std::find(curve.begin(), curve.end(), loops[size_t(free_side)].vertices[best]),
                        curve.end());
            for (size_t i = 0; i < curve.size(); ++i) t.position_on_curve[size_t(curve[i])] = int(i);
        }
    }
    return unturned;
}

// `curves`: the patch's two curves, the one at y = 0 first.
void lay_out_annulus(const Segmentation& s, int patch, const std::array<int, 2>& curves, PatchLayout& layout) {
    layout.disk = false;
    for (int c : curves) layout.loops.push_back(patch_loop(s, patch, c));
    const Connectivity connectivity(layout.sub.mesh);
    const TopologySummary topology = summarize_topology(layout.sub.mesh, connectivity);
    if (topology.component_count != 1 || topology.boundary_loop_count != 2 || topology.genus != 0)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "the " + patch_label(s, patch) + " is not an annulus (" +
                                            std::to_string(topology.boundary_loop_count) + " boundary loops, genus " +
                                            std::to_string(topology.genus) + ")");
    const std::vector<int> seam = patch_seam(s, patch, layout.sub, connectivity, layout.loops);
    std::array<std::vector<int>, 2> ends;
    const std::vector<int> sub_of = sub_index_of_parent(layout.sub, s.mesh->vertex_count());
    for (int side = 0; side < 2; ++side)
        for (int v : layout.loops[size_t(side)].vertices) ends[size_t(side)].push_back(sub_of[size_t(v)]);
    const MeshEdit opened = cut_along_path(layout.sub.mesh, connectivity, seam, false);
    const Connectivity opened_connectivity(opened.mesh);
    const std::vector<std::vector<int>> boundary = opened_connectivity.boundary_vertex_loops();
    if (boundary.size() != 1)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "the " + patch_label(s, patch) + " did not open into a disk along its seam");
    const std::vector<int>& loop = boundary[0];
    const int start = seam.front(), end = seam.back();
    std::vector<char> on_bottom(size_t(layout.sub.mesh.vertex_count()), 0);
    for (int v : ends[0]) on_bottom[size_t(v)] = 1;
    const auto original = [&](int v) { return opened.vertex_to_original[size_t(v)]; };
    // Walking the opened disk's boundary counter-clockwise from the seam's start where the bottom
    // curve follows: bottom curve, the other copy of the start, up the seam, a copy of the end,
    // the top curve, the other copy of the end, down the seam.
    const size_t n = loop.size();
    size_t first = n;
    for (size_t i = 0; i < n && first == n; ++i)
        if (original(loop[i]) == start && original(loop[(i + 1) % n]) != end &&
            on_bottom[size_t(original(loop[(i + 1) % n]))])
            first = i;
    // The corners (a, 0), (a + 1, 0), (b + 1, 1), (b, 1) as positions along the loop from `first`.
    std::vector<size_t> corner;
    for (size_t step = 0; step < n && first < n && corner.size() < 4; ++step)
        if (original(loop[(first + step) % n]) == (corner.size() < 2 ? start : end)) corner.push_back(step);
    if (corner.size() != 4)
        fail(SMAP_ERROR_BAD_GEOMETRY, "the " + patch_label(s, patch) + "'s seam did not open into a disk");
    const int start_index = s.position_on_curve[size_t(layout.sub.vertex_to_parent[size_t(start)])];
    const int end_index = s.position_on_curve[size_t(layout.sub.vertex_to_parent[size_t(end)])];
    const double a = fraction_of_loop_vertex(layout.loops[0], start_index);
    const double b = top_lift(a, fraction_of_loop_vertex(layout.loops[1], end_index));
    layout.twist = b - a;
    // Both curves fixed by arc length (bottom: x from a to a + 1; top: from b + 1 back to b); the
    // seam is free, its copy on the right the translate by (1, 0) of its copy on the left.
    const int opened_vertices = opened.mesh.vertex_count();
    std::vector<char> fixed(size_t(opened_vertices), 0);
    std::vector<Vec2> values(size_t(opened_vertices), Vec2::Zero());
    std::vector<int> translate_of(size_t(opened_vertices), -1);
    const auto along = [&](size_t from, size_t to, const Vec2& p, const Vec2& q) {
        std::vector<double> length{0.0};
        for (size_t step = from; step < to; ++step)
            length.push_back(length.back() + (opened.mesh.positions[size_t(loop[(first + step + 1) % n])] -
                                              opened.mesh.positions[size_t(loop[(first + step) % n])])
                                                 .norm());
        for (size_t step = from; step <= to; ++step) {
            const int v = loop[(first + step) % n];
            fixed[size_t(v)] = 1;
            values[size_t(v)] = p + (q - p) * (length[step - from] / length.back());
        }
    };
    along(0, corner[1], Vec2(a, 0.0), Vec2(a + 1.0, 0.0));
    along(corner[2], corner[3], Vec2(b + 1.0, 1.0), Vec2(b, 1.0));
    std::vector<int> left_copy(size_t(layout.sub.mesh.vertex_count()), -1);
    for (size_t step = corner[3] + 1; step < n; ++step)
        left_copy[size_t(original(loop[(first + step) % n]))] = loop[(first + step) % n];
    for (size_t step = corner[1] + 1; step < corner[2]; ++step) {
        const int v = loop[(first + step) % n];
        translate_of[size_t(v)] = left_copy[size_t(original(v))];
    }
    const conformal::HarmonicMapResult r =
        conformal::periodic_harmonic_map(opened.mesh, fixed, values, translate_of, Vec2(1.0, 0.0));
    layout.weights = r.weights;
    layout.flips = conformal::count_flips(opened.mesh, r.uv);
    std::vector<Point2> cell(r.uv.size());
    for (size_t v = 0; v < r.uv.size(); ++v)
        cell[v] = Point2(r.uv[v].x(), kCylinderBottom + kCylinderHeight * r.uv[v].y());
    finish_layout(layout, opened.mesh, cell);
}

// A point at a vertex of a curve or on one of its edges: the curve, the loop of `patch` that
// runs along it and the arc-length fraction there.
bool on_curve(const Segmentation& s, int patch, const SurfacePoint& p, int& loop_number, double& u) {
    const Face& f = s.mesh->faces[size_t(p.face)];
    const PatchLayout& layout = s.layouts[size_t(patch)];
    auto loop_of = [&](int curve) {
        for (size_t l = 0; l < layout.loops.size(); ++l)
            if (layout.loops[l].curve == curve) return int(l);
        return -1;
    };
    for (int k = 0; k < 3; ++k) {
        const int v = f[size_t(k)], c = s.curve_of_vertex[size_t(v)];
        if (p.bary[k] >= 1.0 - kOnCurve && c >= 0 && (loop_number = loop_of(c)) >= 0) {
            u = fraction_of_loop_vertex(layout.loops[size_t(loop_number)], s.position_on_curve[size_t(v)]);
            return true;
        }
    }
    for (int k = 0; k < 3; ++k) {
        if (p.bary[k] > kOnCurve) continue;
        const int v = f[size_t((k + 1) % 3)], w = f[size_t((k + 2) % 3)];
        const int c = s.curve_of_vertex[size_t(v)];
        if (c < 0 || s.curve_of_vertex[size_t(w)] != c || (loop_number = loop_of(c)) < 0) continue;
        const PatchLoop& loop = layout.loops[size_t(loop_number)];
        const int n = int(loop.vertices.size());
        const int i = loop_index(loop, s.position_on_curve[size_t(v)]),
                  j = loop_index(loop, s.position_on_curve[size_t(w)]);
        const double wv = p.bary[(k + 1) % 3], ww = p.bary[(k + 2) % 3], total = wv + ww;
        if ((i + 1) % n == j) {
            u = loop.u[size_t(i)] + (ww / total) * (loop.u[size_t(i) + 1] - loop.u[size_t(i)]);
            return true;
        }
        if ((j + 1) % n == i) {
            u = loop.u[size_t(j)] + (wv / total) * (loop.u[size_t(j) + 1] - loop.u[size_t(j)]);
            return true;
        }
    }
    return false;
}

SurfacePoint point_at_fraction(const Segmentation& s, const PatchLoop& loop, double u) {
    const size_t n = loop.vertices.size();
    size_t j = size_t(std::upper_bound(loop.u.begin(), loop.u.end(), u) - loop.u.begin());
    j = std::min(std::max<size_t>(j, 1), n) - 1;
    const double span = loop.u[j + 1] - loop.u[j];
    const double t = span > 0.0 ? std::clamp((u - loop.u[j]) / span, 0.0, 1.0) : 0.0;
    SurfacePoint p;
    p.face = loop.segment_face[j];
    p.bary = Vec3::Zero();
    const Face& f = s.mesh->faces[size_t(p.face)];
    for (int k = 0; k < 3; ++k) {
        if (f[size_t(k)] == loop.vertices[j]) p.bary[k] += 1.0 - t;
        if (f[size_t(k)] == loop.vertices[(j + 1) % n]) p.bary[k] += t;
    }
    return p;
}

Location carry(const Segmentation& from, const Segmentation& to, const SurfacePoint& p) {
    const int patch = from.patch_of_face[size_t(p.face)];
    const int partner = from.partner[size_t(patch)];
    const PatchLayout& source = from.layouts[size_t(patch)];
    const PatchLayout& target = to.layouts[size_t(partner)];
    int loop_number = -1;
    double u = 0.0;
    if (on_curve(from, patch, p, loop_number, u))
        return Location{point_at_fraction(to, target.loops[size_t(loop_number)], u), true};
    const location::PeriodicLocator::Triangle& c = source.corners[size_t(from.local_face[size_t(p.face)])];
    const Point2 q = p.bary[0] * c[0] + p.bary[1] * c[1] + p.bary[2] * c[2];
    Location found = target.locator.locate(q);
    if (!found.inside && target.disk) {
        // A point near the circle may fall between it and the partner's boundary chords.
        const location::PeriodicLocator::Triangle& d = target.locator.face(found.point.face);
        const Point2 clamped = found.point.bary[0] * d[0] + found.point.bary[1] * d[1] + found.point.bary[2] * d[2];
        found.inside = (clamped - q).norm() <= target.boundary_gap;
    }
    found.point.face = to.patch_faces[size_t(partner)][size_t(found.point.face)];
    return found;
}

// One patch's conformal representation per vertex of its layout (header): log lambda from the
// one-ring areas within the patch (a curve vertex's ring is cut there on both sides alike), H,
// and the layout one-ring areas (the quadrature weights).
struct PatchValues {
    std::vector<double> log_lambda, mean_curvature, weight;
};

PatchValues patch_values(const Segmentation& g, const PatchLayout& layout, const std::vector<double>& h,
                         double to_4pi) {
    const Mesh& mesh = *g.mesh;
    const size_t n = layout.sub.mesh.positions.size();
    const double scale = layout.disk ? 1.0 / (kDiskRadius * kDiskRadius) : 1.0 / kCylinderHeight;
    PatchValues r;
    std::vector<double> surface(n, 0.0);
    r.weight.assign(n, 0.0);
    for (size_t f = 0; f < layout.sub.mesh.faces.size(); ++f) {
        const auto& q = layout.corners[f];
        const Point2 e1 = q[1] - q[0], e2 = q[2] - q[0];
        const double flat = 0.5 * std::abs(e1.x() * e2.y() - e1.y() * e2.x()) * scale;
        const Face& parent = mesh.faces[size_t(layout.sub.face_to_parent[f])];
        const Vec3& a = mesh.positions[size_t(parent[0])];
        const double curved =
            0.5 * (mesh.positions[size_t(parent[1])] - a).cross(mesh.positions[size_t(parent[2])] - a).norm() * to_4pi;
        for (const int v : layout.sub.mesh.faces[f]) {
            surface[size_t(v)] += curved / 3.0;
            r.weight[size_t(v)] += flat / 3.0;
        }
    }
    r.log_lambda.resize(n);
    r.mean_curvature.resize(n);
    for (size_t v = 0; v < n; ++v) {
        r.log_lambda[v] = std::log(std::max(surface[v], 1e-300) / std::max(r.weight[v], 1e-300));
        r.mean_curvature[v] = h[size_t(layout.sub.vertex_to_parent[v])];
    }
    return r;
}

// The patches compared on their canonical domains (header): each term per patch, and its
// integrand per vertex of the source.
void compare_patches(const Segmentation& s, const Segmentation& t, CurvePatchMapStats& stats) {
    // Both surfaces scaled to area 4 pi: areas by to_4pi, lengths by its root, H by its inverse.
    const auto scaled_curvature = [](const Mesh& mesh, double& to_4pi) {
        const double area = total_area(mesh);
        to_4pi = area > 0.0 ? 4.0 * kPi / area : 1.0;
        std::vector<double> h = mean_curvature(mesh);
        for (double& x : h) x /= std::sqrt(to_4pi);
        return h;
    };
    double source_scale = 1.0, target_scale = 1.0;
    const std::vector<double> source_h = scaled_curvature(*s.mesh, source_scale);
    const std::vector<double> target_h = scaled_curvature(*t.mesh, target_scale);
    const size_t n = size_t(s.mesh->vertex_count());
    stats.lambda_difference.assign(n, 0.0);
    stats.curvature_difference.assign(n, 0.0);
    for (size_t p = 0; p < s.layouts.size(); ++p) {
        const PatchLayout& a = s.layouts[p];
        const PatchLayout& b = t.layouts[size_t(s.partner[p])];
        const PatchValues from = patch_values(s, a, source_h, source_scale);
        const PatchValues onto = patch_values(t, b, target_h, target_scale);
        std::vector<Point2> at(a.sub.mesh.positions.size());
        for (size_t f = 0; f < a.sub.mesh.faces.size(); ++f)
            for (int k = 0; k < 3; ++k) at[size_t(a.sub.mesh.faces[f][size_t(k)])] = a.corners[f][size_t(k)];
        CurvePatch& info = stats.patches[p];
        for (size_t v = 0; v < at.size(); ++v) {
            const Location found = b.locator.locate(at[v]);
            const Face& corners = b.sub.mesh.faces[size_t(found.point.face)];
            double f = 0.0, h = 0.0;
            for (int k = 0; k < 3; ++k) {
                f += found.point.bary[k] * onto.log_lambda[size_t(corners[size_t(k)])];
                h += found.point.bary[k] * onto.mean_curvature[size_t(corners[size_t(k)])];
            }
            const double dl = (from.log_lambda[v] - f) * (from.log_lambda[v] - f);
            const double dh = (from.mean_curvature[v] - h) * (from.mean_curvature[v] - h);
            info.lambda_energy += from.weight[v] * dl;
            info.curvature_energy += from.weight[v] * dh;
            // A curve vertex belongs to two patches; its field is the mean of the two sides'.
            const size_t u = size_t(a.sub.vertex_to_parent[v]);
            const double share = s.curve_of_vertex[u] >= 0 ? 0.5 : 1.0;
            stats.lambda_difference[u] += share * dl;
            stats.curvature_difference[u] += share * dh;
        }
    }
}

class CurvePatchLink : public MapLink {
public:
    CurvePatchLink(std::shared_ptr<const Segmentation> a, std::shared_ptr<const Segmentation> b)
        : a_(std::move(a)), b_(std::move(b)) {}
    const std::shared_ptr<const Mesh>& mesh_a() const override { return a_->mesh; }
    const std::shared_ptr<const Mesh>& mesh_b() const override { return b_->mesh; }
    Location a_to_b(const SurfacePoint& p) const override { return carry(*a_, *b_, p); }
    Location b_to_a(const SurfacePoint& p) const override { return carry(*b_, *a_, p); }
    DomainDiagnostics diagnostics() const override {
        DomainDiagnostics d;
        d.domain = "curve patches";
        for (const PatchLayout& l : a_->layouts) {
            d.a_flipped_triangles += l.flips;
            d.a_area_error = std::max(d.a_area_error, l.area_error);
        }
        for (const PatchLayout& l : b_->layouts) {
            d.b_flipped_triangles += l.flips;
            d.b_area_error = std::max(d.b_area_error, l.area_error);
        }
        return d;
    }

private:
    std::shared_ptr<const Segmentation> a_, b_;
};

// The overlay of a source face's layout triangle with the partner patch's layout triangles
// (fold_refinement.h's cells, layout_overlay.h's rules, each patch's loops its curves): the map is
// linear on each cell, so a face cut into them has straight image triangles inside one target
// face each. A face whose cells do not tile it is left whole.
class CurveOverlay {
public:
    CurveOverlay(std::shared_ptr<const Segmentation> s, std::shared_ptr<const Segmentation> t)
        : s_(std::move(s)), t_(std::move(t)) {}

    bool cells_of(int f, std::vector<std::vector<OverlayPoint>>& cells) const {
        const Segmentation& s = *s_;
        const Segmentation& t = *t_;
        const int patch = s.patch_of_face[size_t(f)], partner = s.partner[size_t(patch)];
        const PatchLayout& mine = s.layouts[size_t(patch)];
        const PatchLayout& theirs = t.layouts[size_t(partner)];
        LayoutTriangle a;
        if (!triangle_of(s, mine, f, mine.corners[size_t(s.local_face[size_t(f)])], a)) return false;
        const Point2 centre = (a.corner[0] + a.corner[1] + a.corner[2]) / 3.0;
        std::vector<int> queue;
        std::vector<char> seen(theirs.corners.size(), 0);
        const auto visit = [&](int local) {
            if (local >= 0 && !seen[size_t(local)]) {
                seen[size_t(local)] = 1;
                queue.push_back(local);
            }
        };
        const auto neighbours = [&](int local) {
            const int g = t.patch_faces[size_t(partner)][size_t(local)];
            for (int k = 0; k < 3; ++k) {
                const int o = t.connectivity.opposite(3 * g + k);
                if (o >= 0 && t.patch_of_face[size_t(Connectivity::face_of(o))] == partner)
                    visit(t.local_face[size_t(Connectivity::face_of(o))]);
            }
        };
        // From the target faces under the corners and their neighbours (a corner on a disk's
        // circle can lie just outside the partner's polygon).
        for (int k = 0; k < 3; ++k) {
            const int local = theirs.locator.locate(a.corner[size_t(k)]).point.face;
            visit(local);
            if (local >= 0) neighbours(local);
        }
        double area = 0.0;  // of the cells, in the face's barycentric plane, where the face has 1/2
        for (size_t next = 0; next < queue.size(); ++next) {
            const int local = queue[next];
            location::PeriodicLocator::Triangle corners = theirs.corners[size_t(local)];
            // Only x wraps: the copy of the target face nearest the source face.
            const Point2 mean = (corners[0] + corners[1] + corners[2]) / 3.0;
            const double shift = std::round(centre.x() - mean.x());
            for (Point2& c : corners) c.x() += shift;
            LayoutTriangle b;
            if (!triangle_of(t, theirs, t.patch_faces[size_t(partner)][size_t(local)], corners, b)) return false;
            std::vector<OverlayPoint> cell;
            if (!layout_cell(a, b, cell)) return false;
            if (cell.size() < 3) continue;
            neighbours(local);
            area += cell_area(cell);
            cells.push_back(std::move(cell));
        }
        return std::abs(area - 0.5) < 1e-9;
    }

    // Face f has a side along a curve with vertices of the partner curve between its ends: its
    // straight image would cut across where the partner curve bends.
    bool bent_side(int f) const {
        const Segmentation& s = *s_;
        const int patch = s.patch_of_face[size_t(f)];
        const PatchLayout& mine = s.layouts[size_t(patch)];
        const PatchLayout& theirs = t_->layouts[size_t(s.partner[size_t(patch)])];
        LayoutTriangle a;
        if (!triangle_of(s, mine, f, mine.corners[size_t(s.local_face[size_t(f)])], a)) return false;
        for (int k = 0; k < 3; ++k) {
            const int l = a.edge_loop[size_t(k)];
            if (l < 0) continue;
            const std::vector<double>& u = theirs.loops[size_t(l)].u;
            const double from = a.edge_from[size_t(k)], to = a.edge_to[size_t(k)];
            const auto j = std::upper_bound(u.begin(), u.end() - 1, from + kSameLoopFraction);
            if (j != u.end() - 1 && *j < to - kSameLoopFraction) return true;
        }
        return false;
    }

private:
    static bool triangle_of(const Segmentation& s, const PatchLayout& layout, int f,
                            const location::PeriodicLocator::Triangle& corners, LayoutTriangle& side) {
        side.corner = corners;
        const Face& face = s.mesh->faces[size_t(f)];
        const auto loop_of = [&](int v) {
            const int c = s.curve_of_vertex[size_t(v)];
            for (size_t l = 0; l < layout.loops.size(); ++l)
                if (c >= 0 && layout.loops[l].curve == c) return int(l);
            return -1;
        };
        for (int k = 0; k < 3; ++k) {
            side.vertex[size_t(k)] = face[size_t(k)];
            side.loop[size_t(k)] = loop_of(face[size_t(k)]);
            if (side.loop[size_t(k)] >= 0)
                side.u[size_t(k)] = fraction_of_loop_vertex(layout.loops[size_t(side.loop[size_t(k)])],
                                                            s.position_on_curve[size_t(face[size_t(k)])]);
        }
        for (int k = 0; k < 3; ++k) {
            const int l = side.loop[size_t(k)];
            side.edge_loop[size_t(k)] = -1;
            if (l < 0 || side.loop[size_t((k + 1) % 3)] != l) continue;
            // Both corners on one curve: the side runs along it (dividing edges were split), in
            // the loop's direction (the patch on its left).
            const PatchLoop& loop = layout.loops[size_t(l)];
            const int n = int(loop.vertices.size());
            const int i = loop_index(loop, s.position_on_curve[size_t(face[size_t(k)])]);
            if (loop.vertices[size_t((i + 1) % n)] != face[size_t((k + 1) % 3)]) return false;
            side.edge_loop[size_t(k)] = l;
            side.edge_from[size_t(k)] = loop.u[size_t(i)];
            side.edge_to[size_t(k)] = loop.u[size_t(i) + 1];
        }
        return true;
    }

    std::shared_ptr<const Segmentation> s_, t_;
};

// Splits, at its midpoint, every edge that joins two vertices of one curve without running along
// it. On the cylinder a curve is a straight side, and such an edge (the third side of a face
// whose other two run along the curve, say) would lay a triangle flat on it; the layout is a
// bijection only once none is left (Floater's condition on a convex boundary). The midpoints are
// off every curve and add no such edge. Nothing when there is none; else the refinement, the
// input's vertices first.
std::shared_ptr<const CommonSubdivision> split_dividing_edges(const Mesh& mesh,
                                                              const std::vector<std::vector<int>>& curves,
                                                              int& split_count) {
    std::vector<int> curve_of(size_t(mesh.vertex_count()), -1);
    for (size_t c = 0; c < curves.size(); ++c)
        for (int v : curves[c]) curve_of[size_t(v)] = int(c);
    const auto along_curve = [&](int u, int v) {
        const std::vector<int>& curve = curves[size_t(curve_of[size_t(u)])];
        const auto at = std::find(curve.begin(), curve.end(), u) - curve.begin();
        const size_t n = curve.size();
        return curve[(size_t(at) + 1) % n] == v || curve[(size_t(at) + n - 1) % n] == v;
    };
    std::vector<std::array<int, 2>> dividing;
    const Connectivity connectivity(mesh);
    for (int e = 0; e < connectivity.edge_count(); ++e) {
        const int h = connectivity.edge_halfedge(e), u = connectivity.from(h), v = connectivity.to(h);
        if (curve_of[size_t(u)] >= 0 && curve_of[size_t(u)] == curve_of[size_t(v)] && !along_curve(u, v))
            dividing.push_back({u, v});
    }
    split_count = int(dividing.size());
    if (dividing.empty()) return nullptr;
    auto refined = std::make_shared<CommonSubdivision>();
    refined->mesh = mesh;
    refined->input_vertices = mesh.vertex_count();
    refined->parent_face.resize(mesh.faces.size());
    for (size_t f = 0; f < mesh.faces.size(); ++f) refined->parent_face[f] = int(f);
    for (const std::array<int, 2>& edge : dividing) {
        SplitResult split = split_edge(refined->mesh, edge[0], edge[1], 0.5);
        std::vector<int> parents(split.mesh.faces.size());
        for (size_t f = 0; f < parents.size(); ++f)
            parents[f] = refined->parent_face[size_t(split.face_to_original[f])];
        refined->mesh = std::move(split.mesh);
        refined->parent_face = std::move(parents);
    }
    return refined;
}

std::vector<int> reversed_curve(const std::vector<int>& curve) {
    std::vector<int> r{curve[0]};
    r.insert(r.end(), curve.rbegin(), curve.rend() - 1);
    return r;
}

}  // namespace

CurvePatchMap map_by_curves(std::shared_ptr<const Mesh> source, std::shared_ptr<const Mesh> target,
                            const CurvePatchMapOptions& options, const Progress& progress) {
    if (!source || !target) fail(SMAP_ERROR_INVALID_ARGUMENT, "map_by_curves: missing mesh");
    const size_t k = options.source_curves.size();
    if (k == 0) fail(SMAP_ERROR_INVALID_ARGUMENT, "the map by feature curves needs at least one curve on each surface");
    if (options.target_curves.size() != k)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "the source has " + std::to_string(k) + " feature curves and the target " +
                                              std::to_string(options.target_curves.size()) + ": they must correspond");
    // The curves are checked on the inputs, so that errors name the caller's vertices; the
    // patches are laid out on the inputs with their dividing edges split, if they have any. The
    // source's refinement stays the map's source: a face of the input with all three corners on
    // one curve would have a flat image.
    CurvePatchMapStats stats;
    const auto refine = [](const std::string& name, const std::shared_ptr<const Mesh>& mesh,
                           const std::vector<std::vector<int>>& curves, int& split_count) {
        check_feature_curves(name, *mesh, Connectivity(*mesh), curves);
        return split_dividing_edges(*mesh, curves, split_count);
    };
    const auto refined_source = refine("source", source, options.source_curves, stats.source_split_edges);
    const auto refined_target = refine("target", target, options.target_curves, stats.target_split_edges);
    // Only the target's refinement is composed back onto its input.
    const std::shared_ptr<const RefinementLink> target_refinement =
        refined_target ? std::make_shared<const RefinementLink>(target, refined_target) : nullptr;
    auto s = std::make_shared<Segmentation>(
        segment("source", refined_source ? std::shared_ptr<const Mesh>(refined_source, &refined_source->mesh) : source,
                options.source_curves));
    auto t = std::make_shared<Segmentation>(
        segment("target", target_refinement ? target_refinement->mesh_b() : target, options.target_curves));
    progress.report(0.05);

    std::vector<char> nearer_reversed(k, 0);
    const auto signature_start = Clock::now();
    if (options.pairing.empty()) {
        stats.pairing_origin = "signatures";
        std::vector<std::vector<double>> a, b, b_reversed;
        for (const std::vector<int>& curve : s->curves)
            a.push_back(signature::curve_signature(*s->mesh, curve).samples);
        for (const std::vector<int>& curve : t->curves) {
            b.push_back(signature::curve_signature(*t->mesh, curve).samples);
            b_reversed.push_back(signature::curve_signature(*t->mesh, reversed_curve(curve)).samples);
        }
        signature::SignatureDistanceOptions distance;
        distance.fit_rotation = true;  // the default direction vertices do not correspond across shapes
        const signature::CurveMatching forward = signature::match_curves(a, b, distance);
        const signature::CurveMatching backward = signature::match_curves(a, b_reversed, distance);
        stats.cost.resize(k * k);
        for (size_t i = 0; i < k * k; ++i) stats.cost[i] = std::min(forward.cost[i], backward.cost[i]);
        const signature::Assignment assignment = signature::solve_assignment(stats.cost, int(k), int(k));
        stats.pairing = assignment.column_of_row;
        for (size_t i = 0; i < k; ++i)
            nearer_reversed[i] =
                char(backward.cost[i * k + size_t(stats.pairing[i])] < forward.cost[i * k + size_t(stats.pairing[i])]);
    } else {
        stats.pairing_origin = "caller";
        stats.pairing = options.pairing;
        if (stats.pairing.size() != k)
            fail(SMAP_ERROR_INVALID_ARGUMENT, "the curve pairing has " + std::to_string(stats.pairing.size()) +
                                                  " entries for " + std::to_string(k) + " source curves");
        std::vector<char> used(k, 0);
        for (size_t i = 0; i < k; ++i) {
            const int j = stats.pairing[i];
            if (j < 0 || size_t(j) >= k || used[size_t(j)])
                fail(SMAP_ERROR_INVALID_ARGUMENT, "the curve pairing is not a permutation of the target's " +
                                                      std::to_string(k) + " curves: entry " + std::to_string(i) +
                                                      " is " + std::to_string(j));
            used[size_t(j)] = 1;
        }
    }
    stats.signature_seconds = seconds_since(signature_start);
    progress.report(0.4);

    PatchCorrespondence match = correspond_patches(*s, *t, stats.pairing, nearer_reversed[0] != 0);
    if (match.reversed.empty()) {
        const PatchCorrespondence other = correspond_patches(*s, *t, stats.pairing, nearer_reversed[0] == 0);
        if (other.reversed.empty())
            fail(SMAP_ERROR_INVALID_ARGUMENT, "the feature curves' patches do not correspond under the pairing: " +
                                                  match.why + " (either way round)");
        match = other;
    }
    stats.reversed = match.reversed;
    s->partner = match.target_of_source;
    t->partner.assign(t->patch_faces.size(), -1);
    for (size_t p = 0; p < s->partner.size(); ++p) t->partner[size_t(s->partner[p])] = int(p);
    if (options.turn_target_curves) stats.unturned_curves = turn_target_curves(*s, *t, stats.pairing);
    stats.target_curves = t->curves;
    const auto layout_start = Clock::now();
    s->layouts.resize(s->patch_faces.size());
    t->layouts.resize(t->patch_faces.size());
    for (size_t p = 0; p < s->patch_faces.size(); ++p) {
        const int q = s->partner[p];
        const std::vector<int>& curves = s->curves_of_patch[p];
        if (curves.size() > 2)
            fail(SMAP_ERROR_WRONG_TOPOLOGY, "the " + patch_label(*s, int(p)) + " is a sphere with " +
                                                std::to_string(curves.size()) +
                                                " holes: the map by feature curves handles disks and annuli");
        PatchLayout& a = s->layouts[p];
        PatchLayout& b = t->layouts[size_t(q)];
        a.sub = extract_faces(*s->mesh, s->connectivity, s->patch_faces[p]);
        b.sub = extract_faces(*t->mesh, t->connectivity, t->patch_faces[size_t(q)]);
        CurvePatch info;
        info.source_curves = curves;
        info.source_faces = int(s->patch_faces[p].size());
        info.target_faces = int(t->patch_faces[size_t(q)].size());
        if (curves.size() == 1) {
            info.kind = "disk";
            lay_out_disk(*s, int(p), a);
            lay_out_disk(*t, q, b);
        } else {
            info.kind = "annulus";
            lay_out_annulus(*s, int(p), {curves[0], curves[1]}, a);
            lay_out_annulus(*t, q, {stats.pairing[size_t(curves[0])], stats.pairing[size_t(curves[1])]}, b);
            info.twist = a.twist;
            info.target_twist = b.twist;
        }
        info.source_weights = a.weights;
        info.target_weights = b.weights;
        info.source_layout_flips = a.flips;
        info.target_layout_flips = b.flips;
        stats.patches.push_back(info);
        progress.report(0.4 + 0.4 * double(p + 1) / double(s->patch_faces.size()));
    }
    compare_patches(*s, *t, stats);
    stats.layout_seconds = seconds_since(layout_start);

    const auto table_start = Clock::now();
    std::vector<SurfaceMap::Step> steps{{std::make_shared<const CurvePatchLink>(s, t), false}};
    if (target_refinement) steps.push_back({target_refinement, true});
    SurfaceMap map = SurfaceMap::chain(std::move(steps));
    stats.table_seconds = seconds_since(table_start);
    progress.report(0.9);

    // Where straight image triangles fold (beside jagged curves, mostly), the source is cut into
    // its overlay cells with the partner layouts (fold_refinement.h).
    const auto fold_start = Clock::now();
    const CurveOverlay overlay(s, t);
    map = refine_where_folded(
        map, [&](int f, std::vector<std::vector<OverlayPoint>>& cells) { return overlay.cells_of(f, cells); },
        options.fold_refinement_rounds, &stats.fold_refinement, {}, [&](int f) { return overlay.bent_side(f); });
    stats.fold_refinement_seconds = seconds_since(fold_start);
    progress.report(1.0);
    return CurvePatchMap{std::move(map), std::move(stats)};
}

}  // namespace smap::surfacemap
