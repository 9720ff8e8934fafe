#include "surfacemap/polygon_initial_map.h"

#include "core/error.h"
#include "location/cover_location.h"
#include "mesh/connectivity.h"
#include "mesh/editing.h"
#include "mesh/geometry.h"
#include "topology/canonical_loops.h"
#include "topology/cut_to_disk.h"
#include "topology/system_of_loops.h"
#include "uniformization/ricci_flow.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <deque>
#include <cmath>
#include <string>

namespace smap::surfacemap {

using uniformization::Moebius;

uniformization::UniformizeOptions polygon_target_options(uniformization::UniformizeOptions base) {
    base.canonical_loops = true;
    return base;
}

namespace {

// The canonical side pattern of canonical_loops.h: a_i b_i a_i^-1 b_i^-1 from corner 0.
bool reads_canonical_word(const topology::DiskCut& cut) {
    const int sides = int(cut.side_partner.size());
    if (sides == 0 || sides % 4 != 0) return false;
    for (int s = 0; s < sides; ++s) {
        const int i = s / 4, k = s % 4;
        const int partner = k < 2 ? s + 2 : s - 2;
        if (cut.side_partner[size_t(s)] != partner || cut.side_loop[size_t(s)] != 2 * i + k % 2 ||
            cut.side_sign[size_t(s)] != (k < 2 ? +1 : -1))
            return false;
    }
    return true;
}

bool is_forward_side(int side) { return side % 4 < 2; }

// Boundary indices of side s, corners included (the last side ends at boundary[0]).
std::vector<int> side_vertices(const topology::DiskCut& cut, int side) {
    const int sides = int(cut.corners.size()), n = int(cut.boundary.size());
    const int begin = cut.corners[size_t(side)];
    const int end = side + 1 < sides ? cut.corners[size_t(side + 1)] : n;
    std::vector<int> out;
    for (int b = begin; b <= end; ++b) out.push_back(cut.boundary[size_t(b % n)]);
    return out;
}

// Cumulative lengths along a polyline, divided by the total (0 .. 1).
template <class Length>
std::vector<double> arc_fractions(size_t count, Length&& segment_length) {
    std::vector<double> t(count, 0.0);
    for (size_t k = 1; k < count; ++k) t[k] = t[k - 1] + segment_length(k - 1, k);
    const double total = t.back();
    if (!(total > 0.0)) fail(SMAP_ERROR_NUMERICAL, "polygon initial map: a polygon side has zero length");
    for (double& x : t) x /= total;
    return t;
}

// One side of the target polygon: its boundary positions in the disk and their arc fractions
// (Euclidean lengths in the disk coordinates).
struct TargetSide {
    std::vector<Complex> points;
    std::vector<double> fraction;

    Complex at(double t) const {
        const auto upper = std::upper_bound(fraction.begin(), fraction.end(), t);
        if (upper == fraction.begin()) return points.front();
        if (upper == fraction.end()) return points.back();
        const size_t k = size_t(upper - fraction.begin());
        const double span = fraction[k] - fraction[k - 1];
        const double s = span > 0.0 ? (t - fraction[k - 1]) / span : 0.0;
        return points[k - 1] + s * (points[k] - points[k - 1]);
    }
};

// Deck element D_c with corner c of P at D_c(corner 0), from the gluing of the sides: corner k
// starts side k, which T_k glues to the end of side partner(k), i.e. corner partner(k) + 1, so
// D_{partner(k) + 1} = T_k^-1 D_k; following k -> partner(k) + 1 from corner 0 visits every
// corner once (one vertex class).
std::vector<Moebius> corner_decks(const uniformization::FundamentalDomain& domain) {
    const int sides = domain.side_count();
    std::vector<Moebius> deck(static_cast<size_t>(sides));
    std::vector<char> seen(size_t(sides), 0);
    int corner = 0;
    seen[0] = 1;
    for (int step = 1; step < sides; ++step) {
        const int next = (domain.cut.side_partner[size_t(corner)] + 1) % sides;
        if (seen[size_t(next)])
            fail(SMAP_ERROR_INTERNAL, "polygon initial map: the target's corners are not one vertex class (corner " +
                                          std::to_string(next) + " reached twice)");
        deck[size_t(next)] = domain.deck[size_t(corner)].inverse() * deck[size_t(corner)];
        seen[size_t(next)] = 1;
        corner = next;
    }
    return deck;
}

int side_shift(const std::vector<int>& pairing, int genus) {
    if (pairing.empty()) return 0;
    if (int(pairing.size()) != genus)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "polygon initial map: handle_pairing has " + std::to_string(pairing.size()) +
                                              " entries for genus " + std::to_string(genus));
    const int shift = pairing[0];
    for (int i = 0; i < genus; ++i)
        if (pairing[size_t(i)] != (shift + i) % genus || shift < 0 || shift >= genus)
            fail(SMAP_ERROR_INVALID_ARGUMENT,
                 "polygon initial map: handle_pairing is not a cyclic shift of the handles (entry " +
                     std::to_string(i) + " is " + std::to_string(pairing[size_t(i)]) +
                     "); other permutations tear the boundary map at the corners between handles");
    return 4 * shift;
}

// The fixed-boundary harmonic map of the disk with clamped cotangent weights, in place on the
// free entries of `w`, solved in the Klein model: its straight lines are the geodesics, so the
// interior stays in the geodesic convex hull of the boundary. (Solved in the Poincare disk's own
// coordinates, it spills into the Euclidean hull, which for a polygon whose corners come within
// 1e-4 of the rim, as canonical polygons of genus 3 and 4 do, reaches to within 1e-5 of it, out
// in far copies of the domain where the cover walk loses its way.)
void solve_harmonic(const Mesh& disk, const std::vector<char>& fixed, std::vector<Complex>& w) {
    const auto to_klein = [](Complex z) { return 2.0 * z / (1.0 + std::norm(z)); };
    const auto from_klein = [](Complex k) { return k / (1.0 + std::sqrt(std::max(0.0, 1.0 - std::norm(k)))); };
    const int n = disk.vertex_count();
    std::vector<int> unknown(size_t(n), -1);
    int free_count = 0;
    for (int v = 0; v < n; ++v)
        if (!fixed[size_t(v)]) unknown[size_t(v)] = free_count++;
    if (free_count == 0) return;
    const std::vector<std::array<double, 3>> cot = corner_cotangents(disk);
    // A small floor keeps every edge in the graph (a Tutte embedding needs a connected,
    // positively weighted graph); clamped weights are where the cotangent map would fold.
    constexpr double kFloor = 1e-3;
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(free_count, 2);
    for (int f = 0; f < disk.face_count(); ++f)
        for (int k = 0; k < 3; ++k) {
            const int a = disk.faces[size_t(f)][size_t((k + 1) % 3)], b = disk.faces[size_t(f)][size_t((k + 2) % 3)];
            const double weight = std::max(0.5 * cot[size_t(f)][size_t(k)], kFloor);
            for (const auto& [i, j] : {std::pair<int, int>{a, b}, std::pair<int, int>{b, a}}) {
                const int row = unknown[size_t(i)];
                if (row < 0) continue;
                entries.emplace_back(row, row, weight);
                if (unknown[size_t(j)] >= 0) {
                    entries.emplace_back(row, unknown[size_t(j)], -weight);
                } else {
                    const Complex k = to_klein(w[size_t(j)]);
                    rhs(row, 0) += weight * k.real();
                    rhs(row, 1) += weight * k.imag();
                }
            }
        }
    Eigen::SparseMatrix<double> matrix(free_count, free_count);
    matrix.setFromTriplets(entries.begin(), entries.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(matrix);
    if (solver.info() != Eigen::Success)
        fail(SMAP_ERROR_NUMERICAL, "polygon initial map: the harmonic map's Laplacian could not be factored");
    const Eigen::MatrixXd x = solver.solve(rhs);
    if (solver.info() != Eigen::Success || !x.allFinite())
        fail(SMAP_ERROR_NUMERICAL, "polygon initial map: the harmonic map's solve failed");
    for (int v = 0; v < n; ++v)
        if (unknown[size_t(v)] >= 0)
            w[size_t(v)] = from_klein(Complex(x(unknown[size_t(v)], 0), x(unknown[size_t(v)], 1)));
}

// The vertices of the loops' mesh from original vertex `from` to original vertex `to` along the
// original edge between them (the splits lie on it, in order).
std::vector<int> split_path(const Mesh& split, const Connectivity& c, int original_count, int from, int to) {
    std::vector<int> path = {from};
    const Vec3 a = split.positions[size_t(from)], b = split.positions[size_t(to)];
    const Vec3 along = b - a;
    const double length2 = along.squaredNorm();
    double reached = 0.0;
    while (path.back() != to) {
        const int at = path.back();
        int best = -1;
        double best_t = 2.0;
        c.for_each_outgoing(at, [&](int h) {
            const int u = c.to(h);
            if (u == to) {
                best = u;
                best_t = -1.0;  // the end itself, whenever it is adjacent
                return;
            }
            if (u < original_count || best_t < 0.0) return;
            const Vec3 p = split.positions[size_t(u)];
            const double t = (p - a).dot(along) / length2;
            const double off = (p - a - t * along).squaredNorm();
            if (t > reached && t < best_t && off <= 1e-12 * length2) {
                best = u;
                best_t = t;
            }
        });
        if (best < 0 || int(path.size()) > split.vertex_count())
            fail(SMAP_ERROR_INTERNAL, "polygon initial map: source edge " + std::to_string(from) + " - " +
                                          std::to_string(to) + " not found in the canonical loops' mesh");
        if (best_t > 0.0) reached = best_t;
        path.push_back(best);
    }
    return path;
}

// A walk that stalls among the sliver faces near a genus >= 3 polygon's corners can give one long
// edge the wrong copy; then exactly its two faces fail to close. Such an isolated edge takes the
// deck element its faces' other edges determine, where that closes both. Returns how many.
int close_isolated_edges(const Connectivity& c, HyperbolicLift& lift) {
    int repaired = 0;
    for (int round = 0; round < 3; ++round) {
        bool changed = false;
        for (int h = 0; h < c.halfedge_count(); ++h) {
            const int o = c.opposite(h);
            if (o < 0 || o < h) continue;
            const int f = h / 3, g = o / 3;
            if (face_closes(c, lift, f) || face_closes(c, lift, g)) continue;
            // Around f from h: g_h g_next g_previous = 1, so g_h = (g_next g_previous)^-1; the
            // same from the other face for g_o.
            const Moebius keep = lift.g[size_t(h)];
            for (const int e : {h, o}) {
                const int face = e / 3, next = 3 * face + (e + 1) % 3, previous = 3 * face + (e + 2) % 3;
                lift.g[size_t(e)] = (lift.g[size_t(next)] * lift.g[size_t(previous)]).inverse();
                lift.g[size_t(e == h ? o : h)] = lift.g[size_t(e)].inverse();
                if (face_closes(c, lift, f) && face_closes(c, lift, g)) break;
                lift.g[size_t(h)] = keep;
                lift.g[size_t(o)] = keep.inverse();
            }
            if (face_closes(c, lift, f) && face_closes(c, lift, g)) {
                ++repaired;
                changed = true;
            }
        }
        if (!changed) break;
    }
    return repaired;
}

// Where the wrong copies lie along a chain of edges (a walk that stalled at each of them the same
// way), the faces inside the chain close, since each has two wrong edges that cancel, and only
// its two end faces stay open. Starting at one of them, each face is closed in turn by giving
// the edge towards the next face of the shortest dual path the element its other two edges
// determine, which opens that next face instead; when the path reaches the other open face, that
// one closes too (the chain's defect has gone round). A lift so repaired may lie in another
// class than the walks meant, which the relaxation and the choice among the shifts then judge.
// Kept only where every face of the path closes; returns the edges changed.
int close_open_face_pairs(const Connectivity& c, HyperbolicLift& lift) {
    std::vector<int> open;
    for (int f = 0; f < c.face_count(); ++f)
        if (!face_closes(c, lift, f)) open.push_back(f);
    if (open.empty() || open.size() % 2 != 0) return 0;
    int changed = 0;
    std::vector<char> is_open(size_t(c.face_count()), 0);
    for (int f : open) is_open[size_t(f)] = 1;
    for (int start : open) {
        if (!is_open[size_t(start)]) continue;
        // Shortest dual path to another open face (through the halfedge entering each face).
        std::vector<int> entered_by(size_t(c.face_count()), -2);
        entered_by[size_t(start)] = -1;
        std::deque<int> queue{start};
        int end = -1;
        while (!queue.empty() && end < 0) {
            const int f = queue.front();
            queue.pop_front();
            for (int k = 0; k < 3 && end < 0; ++k) {
                const int o = c.opposite(3 * f + k);
                if (o < 0 || entered_by[size_t(o / 3)] != -2) continue;
                entered_by[size_t(o / 3)] = o;
                if (is_open[size_t(o / 3)]) end = o / 3;
                queue.push_back(o / 3);
            }
        }
        if (end < 0) return changed;
        std::vector<int> path;  // halfedges leaving each face of the path towards the next
        for (int f = end; f != start;) {
            const int o = entered_by[size_t(f)];
            path.push_back(c.opposite(o));
            f = c.opposite(o) / 3;
        }
        std::reverse(path.begin(), path.end());
        const HyperbolicLift before = lift;
        for (const int h : path) {
            const int f = h / 3, next = 3 * f + (h + 1) % 3, previous = 3 * f + (h + 2) % 3;
            lift.g[size_t(h)] = (lift.g[size_t(next)] * lift.g[size_t(previous)]).inverse();
            lift.g[size_t(c.opposite(h))] = lift.g[size_t(h)].inverse();
        }
        bool closed = face_closes(c, lift, end);
        for (const int h : path) closed = closed && face_closes(c, lift, h / 3);
        if (!closed) {
            lift = before;
            continue;
        }
        is_open[size_t(start)] = is_open[size_t(end)] = 0;
        changed += int(path.size());
    }
    return changed;
}

}  // namespace

HyperbolicLift polygon_initial_lift(const Mesh& source, const HyperbolicSurface& target,
                                    const std::vector<int>& handle_pairing, PolygonInitialMapStats* stats,
                                    const HyperbolicSurface* lift_on) {
    const uniformization::FundamentalDomain& domain = target.domain();
    if (!reads_canonical_word(domain.cut))
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "polygon initial map: the target's fundamental polygon does not read a1 b1 a1^-1 b1^-1 ...; "
             "uniformize it with polygon_target_options()");
    const int genus = uniformization::closed_surface_genus(source);
    if (genus != target.genus())
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "polygon initial map: the source has genus " + std::to_string(genus) +
                                            " and the target genus " + std::to_string(target.genus()));
    const int sides = 4 * genus;
    const int shift = side_shift(handle_pairing, genus);
    const auto sigma = [&](int side) { return (side + shift) % sides; };

    const topology::SystemOfLoops loops = topology::canonical_system_of_loops(topology::system_of_loops(source));
    const topology::DiskCut cut = topology::cut_to_disk(loops);
    if (!reads_canonical_word(cut))
        fail(SMAP_ERROR_INTERNAL, "polygon initial map: the source's canonical loops do not cut a canonical polygon");
    const Mesh& split = loops.mesh;
    const int disk_count = cut.disk.vertex_count();

    // The target's forward sides, by arc length, and where its corners are relative to corner 0.
    std::vector<TargetSide> target_side(static_cast<size_t>(sides));
    for (int t = 0; t < sides; ++t) {
        if (!is_forward_side(t)) continue;
        TargetSide& side = target_side[size_t(t)];
        for (int v : side_vertices(domain.cut, t)) side.points.push_back(domain.position[size_t(v)]);
        side.fraction = arc_fractions(side.points.size(),
                                      [&](size_t i, size_t j) { return std::abs(side.points[j] - side.points[i]); });
    }
    const std::vector<Moebius> corner_deck = corner_decks(domain);
    const Complex corner0 = domain.position[size_t(domain.cut.boundary[0])];

    // Per disk vertex: its image and the deck element taking the image of its surface vertex's
    // canonical copy (interior, forward side, or corner 0) to it.
    std::vector<Complex> w(size_t(disk_count), 0.0);
    std::vector<Moebius> copy_deck(static_cast<size_t>(disk_count));
    std::vector<char> fixed(size_t(disk_count), 0), canonical(size_t(disk_count), 1);
    const Moebius base_deck_inverse = corner_deck[size_t(sigma(0))].inverse();
    for (int k = 0; k < sides; ++k) {
        const int v = cut.boundary[size_t(cut.corners[size_t(k)])];
        w[size_t(v)] = corner_deck[size_t(sigma(k))](corner0);
        copy_deck[size_t(v)] = corner_deck[size_t(sigma(k))] * base_deck_inverse;
        fixed[size_t(v)] = 1;
        canonical[size_t(v)] = k == 0;
    }
    for (int s = 0; s < sides; ++s) {
        if (!is_forward_side(s)) continue;
        const std::vector<int> forward = side_vertices(cut, s), backward = side_vertices(cut, s + 2);
        if (forward.size() != backward.size())
            fail(SMAP_ERROR_INTERNAL, "polygon initial map: source sides " + std::to_string(s) + " and " +
                                          std::to_string(s + 2) + " have different lengths");
        const std::vector<double> t = arc_fractions(forward.size(), [&](size_t i, size_t j) {
            return (split.positions[size_t(cut.disk_to_surface[size_t(forward[j])])] -
                    split.positions[size_t(cut.disk_to_surface[size_t(forward[i])])])
                .norm();
        });
        const Moebius& glue = domain.deck[size_t(sigma(s + 2))];  // target side sigma(s) onto sigma(s + 2)
        for (size_t m = 1; m + 1 < forward.size(); ++m) {
            const int a = forward[m], b = backward[backward.size() - 1 - m];
            if (cut.disk_to_surface[size_t(a)] != cut.disk_to_surface[size_t(b)])
                fail(SMAP_ERROR_INTERNAL, "polygon initial map: source sides " + std::to_string(s) + " and " +
                                              std::to_string(s + 2) + " are not glued vertex by vertex");
            w[size_t(a)] = target_side[size_t(sigma(s))].at(t[m]);
            w[size_t(b)] = glue(w[size_t(a)]);
            copy_deck[size_t(b)] = glue;
            fixed[size_t(a)] = fixed[size_t(b)] = 1;
            canonical[size_t(b)] = 0;
        }
    }
    {
        Mesh disk = cut.disk;
        disk.positions.resize(size_t(disk_count));
        for (int v = 0; v < disk_count; ++v)
            disk.positions[size_t(v)] = split.positions[size_t(cut.disk_to_surface[size_t(v)])];
        solve_harmonic(disk, fixed, w);
    }

    // Each original vertex: its canonical copy located in the cover.
    const int n = source.vertex_count();
    std::vector<int> canonical_copy(size_t(split.vertex_count()), -1);
    for (int v = 0; v < disk_count; ++v)
        if (canonical[size_t(v)]) canonical_copy[size_t(cut.disk_to_surface[size_t(v)])] = v;
    // Each original vertex located in the cover (walking on from the previous one), and carried
    // into the cover of `on`.
    const HyperbolicSurface& on = lift_on ? *lift_on : target;
    CoverTransfer transfer(target, on);
    HyperbolicLift lift;
    lift.z.resize(size_t(n));
    lift.face.resize(size_t(n));
    lift.bary.resize(size_t(n));
    std::vector<Moebius> frame(static_cast<size_t>(n));
    std::vector<int> located_face(static_cast<size_t>(n));
    int walk_face = 0, unlocated = 0;
    Moebius walk_frame;
    for (int i = 0; i < n; ++i) {
        const int d = canonical_copy[size_t(i)];
        if (d < 0)
            fail(SMAP_ERROR_INTERNAL, "polygon initial map: source vertex " + std::to_string(i) + " has no copy");
        // From the previous vertex's face in P itself, so that a frame is a short product of side
        // transformations; near the corners of a genus >= 3 polygon, whose faces shrink to 1e-6,
        // such a walk can stall, and then it goes on from the previous vertex's copy.
        location::WalkResult r = target.locate(w[size_t(d)], walk_face, Moebius::identity());
        if (!r.found) r = target.locate(w[size_t(d)], walk_face, walk_frame);
        if (!r.found) ++unlocated;
        walk_face = r.face;
        walk_frame = r.frame;
        frame[size_t(i)] = r.frame;
        located_face[size_t(i)] = r.face;
        const SurfacePoint p =
            transfer.point(SurfacePoint{r.face, Vec3(r.barycentric[0], r.barycentric[1], r.barycentric[2])});
        lift.face[size_t(i)] = p.face;
        lift.bary[size_t(i)] = p.bary;
        lift.z[size_t(i)] = on.position(p);
    }

    // Deck elements. Source edge i -> j runs through the loops' mesh piece by piece; piece k, in
    // a disk face from copy a_k to copy b_k, is drawn from w[a_k] to w[b_k], and where the edge
    // crosses a loop (b_k and a_{k+1} are two copies of one split vertex) the drawing jumps by
    // the glue C_{b_k} C_{a_{k+1}}^-1 (C: copy_deck). So the head's image seen from the tail's
    // copy S = C_{a_0} F_i (F: the located frame) is S^-1 J (w[b_last]), J the product of the
    // jumps, and walking from the tail's face in frame S to J (w[b_last]) traces the edge's image
    // as a face path, which `transfer` follows into the cover of `on`. Multiplying the pieces'
    // matrices instead cancels entries of 1e4 near the corners of a genus-4 polygon, 1e-5 off.
    const Connectivity source_connectivity(source), split_connectivity(split);
    lift.g.assign(size_t(source_connectivity.halfedge_count()), Moebius::identity());
    std::vector<int> faces;
    for (int h = 0; h < source_connectivity.halfedge_count(); ++h) {
        const int o = source_connectivity.opposite(h);
        if (o >= 0 && o < h) {
            lift.g[size_t(h)] = lift.g[size_t(o)].inverse();
            continue;
        }
        const int i = source_connectivity.from(h), j = source_connectivity.to(h);
        const std::vector<int> path = split_path(split, split_connectivity, n, i, j);
        std::vector<std::pair<int, int>> pieces;  // (a_k, b_k)
        for (size_t k = 0; k + 1 < path.size(); ++k) {
            const int piece = find_halfedge(split_connectivity, path[k], path[k + 1]);
            const Face& corners = cut.disk.faces[size_t(piece / 3)];
            pieces.emplace_back(corners[size_t(piece % 3)], corners[size_t((piece % 3 + 1) % 3)]);
        }
        Complex head = w[size_t(pieces.back().second)];
        for (size_t k = pieces.size() - 1; k-- > 0;)
            head = copy_deck[size_t(pieces[k].second)](copy_deck[size_t(pieces[k + 1].first)].inverse()(head));
        const Moebius tail_copy = copy_deck[size_t(pieces.front().first)] * frame[size_t(i)];
        faces.assign(1, located_face[size_t(i)]);
        const location::WalkResult r =
            location::walk_to(target.tiling(), head, located_face[size_t(i)], tail_copy, 100000, &faces);
        // The frames' rounding can put the head a hair beyond the shared edge of two faces, which
        // stops the walk next to its face; the path is whole all the same.
        const bool reached = r.found || r.violation < 0.5;
        const std::optional<Moebius> g =
            reached ? transfer.follow(lift.face[size_t(i)], faces, lift.face[size_t(j)]) : std::nullopt;
        if (!g)
            fail(SMAP_ERROR_NOT_CONVERGED, "polygon initial map: the image of source edge " + std::to_string(i) +
                                               " - " + std::to_string(j) + " could not be followed through the cover");
        lift.g[size_t(h)] = *g;
    }
    snap_transitions(source_connectivity, on, lift);
    const int repaired =
        close_isolated_edges(source_connectivity, lift) + close_open_face_pairs(source_connectivity, lift);

    if (stats) {
        stats->repaired_edges = repaired;
        stats->source_split_vertices = split.vertex_count() - n;
        stats->unlocated_vertices = unlocated;
        stats->flipped_triangles = 0;
        for (int f = 0; f < source.face_count(); ++f) {
            const Face& t = source.faces[size_t(f)];
            const Moebius& g01 = lift.g[size_t(3 * f)];
            const Moebius g02 = g01 * lift.g[size_t(3 * f + 1)];
            if (uniformization::disk_triangle_signed_area(lift.z[size_t(t[0])], g01(lift.z[size_t(t[1])]),
                                                          g02(lift.z[size_t(t[2])])) < 0.0)
                ++stats->flipped_triangles;
        }
    }
    return lift;
}

}  // namespace smap::surfacemap
