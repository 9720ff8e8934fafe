#include "surfacemap/homotopy_class.h"

#include "core/error.h"
#include "location/cover_location.h"
#include "topology/shortest_paths.h"
#include "topology/intersection_number.h"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <set>

namespace smap::surfacemap {

using topology::IntegerMatrix;
using topology::IntegerVector;

namespace {

// The combinatorial twist of twist_lift multiplies by gamma^kTwistSign; with it, power +1 is the
// transvection w -> w + (w . c) c (tests/surfacemap/test_homotopy_class.cpp measures it).
constexpr int kTwistSign = 1;

// a / b rounded to the nearest integer (b != 0).
long long nearest_quotient(long long a, long long b) {
    const long long q = a / b, r = a % b;
    if (2 * std::llabs(r) > std::llabs(b)) return q + ((r < 0) == (b < 0) ? 1 : -1);
    return q;
}

// omega(x, y) of the basis h_1..h_g, t_1..t_g: h_i . t_j = delta_ij.
long long omega(const IntegerVector& x, const IntegerVector& y) {
    const long g = x.size() / 2;
    long long sum = 0;
    for (long j = 0; j < g; ++j) sum += x(j) * y(g + j) - x(g + j) * y(j);
    return sum;
}

IntegerMatrix standard_form(int genus) {
    const long n = 2 * genus;
    IntegerMatrix j = IntegerMatrix::Zero(n, n);
    for (long i = 0; i < genus; ++i) j(i, genus + i) = 1, j(genus + i, i) = -1;
    return j;
}

int halfedge_between(const Connectivity& c, int from, int to) {
    int found = -1;
    c.for_each_outgoing(from, [&](int h) {
        if (c.to(h) == to) found = h;
    });
    if (found < 0)
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "loop: vertices " + std::to_string(from) + " and " + std::to_string(to) + " are not joined by an edge");
    return found;
}

Moebius power_of(const Moebius& m, int power) {
    Moebius result = Moebius::identity();
    const Moebius step = power >= 0 ? m : m.inverse();
    for (int k = 0; k < std::abs(power); ++k) result = result * step;
    return result;
}

// The image of a closed source vertex path as a closed vertex walk on the target's input mesh
// (see the top of the header).
std::vector<int> image_walk(const Connectivity& source, const HyperbolicLift& lift, const HyperbolicSurface& target,
                            const std::vector<int>& loop) {
    const int start_face = lift.face[size_t(loop.front())];
    std::vector<int> faces{start_face};
    int face = start_face;
    // The walk's frame and the loop's copy grow with the loop (far copies crowd the disk's rim,
    // where their entries reach 1e3 for genus 4), so only the copy relative to the current frame
    // is carried, leg by leg: there each leg's end is near, and the product stays small.
    Moebius relative = Moebius::identity();
    auto walk = [&](Complex z) {
        const location::WalkResult r =
            location::walk_to(target.tiling(), relative(z), face, Moebius::identity(), 100000, &faces);
        if (!r.found) fail(SMAP_ERROR_INTERNAL, "homotopy class: an image point was not reached in the cover");
        face = r.face;
        relative = r.frame.inverse() * relative;
    };
    for (size_t k = 0; k + 1 < loop.size(); ++k) {
        relative = relative * lift.g[size_t(halfedge_between(source, loop[k], loop[k + 1]))];
        walk(lift.z[size_t(loop[k + 1])]);
    }
    // Close through the start face's centre in the copy the loop ends in (an interior point, so
    // the walk ends in that face and copy exactly): the copy left is the identity, which moves no
    // point (any other deck element moves every point by at least the shortest loop).
    const Complex centre = location::domain_point(target.domain(), start_face, {1.0 / 3, 1.0 / 3, 1.0 / 3});
    walk(centre);
    const double off = uniformization::disk_distance(centre, relative(centre));
    if (face != start_face || !(off < 1e-5))
        fail(SMAP_ERROR_INTERNAL, "homotopy class: the image of a loop did not close in the cover (face " +
                                      std::to_string(face) + " for " + std::to_string(start_face) +
                                      ", copy moves its centre by " + std::to_string(off) + " hyperbolic units)");

    const Mesh& input = *target.input();
    std::vector<int> input_faces;
    for (int f : faces) {
        const int parent = target.refinement() ? target.refinement()->parent_face[size_t(f)] : f;
        if (input_faces.empty() || input_faces.back() != parent) input_faces.push_back(parent);
    }
    // Along the face chain, a vertex of the current face, stepping to a vertex shared with the next.
    int u = input.faces[size_t(input_faces.front())][0];
    std::vector<int> walk_vertices{u};
    for (size_t k = 0; k + 1 < input_faces.size(); ++k) {
        const Face& next = input.faces[size_t(input_faces[k + 1])];
        if (std::find(next.begin(), next.end(), u) != next.end()) continue;
        const Face& here = input.faces[size_t(input_faces[k])];
        int shared = -1;
        for (int v : here)
            if (v != u && std::find(next.begin(), next.end(), v) != next.end()) shared = v;
        if (shared < 0) fail(SMAP_ERROR_INTERNAL, "homotopy class: consecutive image faces share no edge");
        walk_vertices.push_back(u = shared);
    }
    if (u != walk_vertices.front()) walk_vertices.push_back(walk_vertices.front());
    return walk_vertices;
}

// Carries the columns of `b` onto the identity's by transvections applied on the left (recorded
// in `steps`); see transvection_factors. Pair by pair: column e_k is reduced by Euclid's algorithm
// inside each pair (powers of T_e: a -= p c, and of T_f: c += p a), then across pairs (along
// f_j - e_l, which takes g_j's multiples off g_l), and moved onto e_k; column f_k then needs two
// more. Every step only uses vectors of the pairs not yet fixed, so fixed columns stay. The column
// being reduced shrinks (nearest quotients), but the columns after it can grow: on products of a
// few random transvections of genus 4 they outgrow 64 bits, which is reported, never wrapped;
// pairings and the classes of real maps have small entries.
struct Reduction {
    IntegerMatrix b;
    std::vector<Transvection> steps;
    long g = 0;

    IntegerVector unit(long i) const { return IntegerVector::Unit(2 * g, i); }
    long long e(long column, long pair) const { return b(pair, column); }
    long long f(long column, long pair) const { return b(g + pair, column); }
    void apply(const IntegerVector& v, long long power) {
        if (power == 0) return;
        if (std::llabs(power) > (1LL << 30)) fail(SMAP_ERROR_INTERNAL, "homotopy class: a twist power overflows");
        b = transvection_matrix({v, int(power)}) * b;
        steps.push_back({v, int(power)});
    }

    // Column `column`'s coordinates in pair j become (gcd, 0), gcd >= 0.
    void pair_euclid(long column, long j) {
        const IntegerVector ej = unit(j), fj = unit(g + j);
        // Nearest quotients (remainders at most half the divisor) keep the other columns small.
        while (f(column, j) != 0 && e(column, j) != 0) {
            if (std::llabs(e(column, j)) >= std::llabs(f(column, j)))
                apply(ej, nearest_quotient(e(column, j), f(column, j)));
            else
                apply(fj, -nearest_quotient(f(column, j), e(column, j)));
        }
        if (f(column, j) != 0) {  // (0, c) -> (|c|, c) -> (|c|, 0)
            const long long sign = f(column, j) > 0 ? 1 : -1;
            apply(ej, -sign);
            apply(fj, -sign);
        }
        if (e(column, j) < 0) {  // (-a, 0) -> (-a, -a) -> (a, -a) -> (a, 0)
            apply(fj, 1);
            apply(ej, 2);
            apply(fj, 1);
        }
    }

    void carry_to_e(long k) {
        for (long j = k; j < g; ++j) pair_euclid(k, j);
        for (;;) {
            long small = -1, other = -1;
            for (long j = k; j < g; ++j)
                if (e(k, j) != 0 && (small < 0 || e(k, j) < e(k, small))) small = j;
            for (long j = k; j < g; ++j)
                if (j != small && e(k, j) != 0) other = j;
            if (other < 0) break;
            // e_other becomes |e_other - q g_small| <= g_small / 2 (its sign restored by pair_euclid).
            const long long q = nearest_quotient(e(k, other), e(k, small));
            apply(unit(g + small) - unit(other), q);  // e_other -= q g_small, f_small += q g_small
            apply(unit(g + small), -q);               // f_small back to 0
            pair_euclid(k, other);
        }
        long j = -1;
        for (long i = k; i < g; ++i)
            if (e(k, i) != 0) j = i;
        if (j < 0 || e(k, j) != 1) fail(SMAP_ERROR_INTERNAL, "homotopy class: a column is not primitive");
        if (j != k) {  // e_j -> f_j - f_k -> e_k
            const IntegerVector z = unit(g + j) - unit(g + k);
            apply(unit(j) - z, 1);
            apply(z - unit(k), 1);
        }
    }

    // Column f_k (with e_k fixed: its f_k coordinate is 1): its e_k coordinate set to the gcd r
    // of its other pairs' coordinates by T_{e_k}, then x - f_k = r u with omega(x, u) = -1.
    void carry_to_f(long k) {
        const long c = g + k;
        long long r = 0;
        for (long i = 0; i < 2 * g; ++i)
            if (i != k && i != c) r = std::gcd(r, std::llabs(b(i, c)));
        apply(unit(k), e(c, k) - r);  // e_k coordinate a -> a - (a - r) = r
        if (r == 0) return;
        const IntegerVector u = (IntegerVector(b.col(c)) - unit(c)) / r;
        apply(u, r);
    }
};

}  // namespace

IntegerVector HomologyBasis::coordinates(const Connectivity& connectivity, const std::vector<int>& walk) const {
    const std::vector<int> n = cocycles.numbers(connectivity, walk);
    // n = Omega c with Omega the standard form, so c = -Omega n.
    IntegerVector c(2 * genus);
    for (int j = 0; j < genus; ++j) c(j) = -n[size_t(genus + j)], c(genus + j) = n[size_t(j)];
    return c;
}

IntegerVector HomologyBasis::intersections(const IntegerVector& x) const {
    IntegerVector n(2 * genus);
    for (int j = 0; j < genus; ++j) n(j) = x(genus + j), n(genus + j) = -x(j);
    return n;
}

HomologyBasis homology_basis(const Mesh& surface, const Connectivity& connectivity, const Progress& progress) {
    HomologyBasis basis;
    // Short loops, not the shortest: the class needs only a basis, and the band search keeps the
    // cost to about a third of the map's on 15k vertices (the whole-mesh search would double it).
    topology::HandleTunnelOptions options;
    options.global_search_max_vertices = 0;
    basis.loops = topology::handle_tunnel_loops(surface, options, progress);
    basis.genus = basis.loops.genus;
    basis.loop_paths = basis.loops.handles;
    basis.loop_paths.insert(basis.loop_paths.end(), basis.loops.tunnels.begin(), basis.loops.tunnels.end());
    const std::vector<std::vector<int>> form = topology::intersection_matrix(connectivity, basis.loop_paths);
    const IntegerMatrix standard = standard_form(basis.genus);
    for (int i = 0; i < 2 * basis.genus; ++i)
        for (int j = 0; j < 2 * basis.genus; ++j)
            if (form[size_t(i)][size_t(j)] != standard(i, j))
                fail(SMAP_ERROR_BAD_GEOMETRY,
                     "homotopy class: the handle and tunnel loops are not a symplectic basis "
                     "(intersection of loops " +
                         std::to_string(i) + " and " + std::to_string(j) + " is " +
                         std::to_string(form[size_t(i)][size_t(j)]) + ")");
    basis.cocycles = topology::IntersectionCocycles(connectivity, basis.loop_paths);
    return basis;
}

IntegerMatrix homology_action(const Connectivity& source, const HomologyBasis& source_basis, const HyperbolicLift& lift,
                              const HyperbolicSurface& target, const Connectivity& target_input,
                              const HomologyBasis& target_basis) {
    const long n = 2 * source_basis.genus;
    if (target_basis.genus != source_basis.genus)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "homotopy class: the surfaces' genera differ");
    IntegerMatrix m(n, n);
    for (long j = 0; j < n; ++j)
        m.col(j) = target_basis.coordinates(target_input,
                                            image_walk(source, lift, target, source_basis.loop_paths[size_t(j)]));
    return m;
}

IntegerMatrix pairing_action(const HandlePairing& pairing) {
    const long g = long(pairing.handle.size()), n = 2 * g;
    IntegerMatrix m = IntegerMatrix::Zero(n, n);
    for (long i = 0; i < g; ++i) {
        const long j = pairing.handle[size_t(i)];
        m(j, i) = pairing.sign[size_t(i)];
        m(g + j, g + i) = pairing.sign[size_t(i)];
    }
    return m;
}

bool action_pairing(const IntegerMatrix& action, HandlePairing& pairing) {
    const long g = action.cols() / 2;
    HandlePairing p;
    for (long i = 0; i < g; ++i) {
        long found = -1;
        for (long j = 0; j < g; ++j)
            if (action(j, i) != 0) found = found < 0 ? j : -2;
        if (found < 0 || std::llabs(action(found, i)) != 1) return false;
        p.handle.push_back(int(found));
        p.sign.push_back(int(action(found, i)));
    }
    if (pairing_action(p) != action) return false;
    pairing = std::move(p);
    return true;
}

std::string pairing_text(const HandlePairing& pairing) {
    std::string text;
    for (size_t i = 0; i < pairing.handle.size(); ++i) {
        if (i > 0) text += ",";
        text += (pairing.sign[i] < 0 ? "-" : "") + std::to_string(pairing.handle[i] + 1);
    }
    return text;
}

std::vector<int> signed_handles_of(const std::string& text) {
    std::vector<int> handles;
    for (size_t from = 0; from <= text.size();) {
        const size_t comma = std::min(text.find(',', from), text.size());
        const std::string entry = text.substr(from, comma - from);
        size_t used = 0;
        int value = 0;
        try {
            value = std::stoi(entry, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (entry.empty() || used != entry.size())
            fail(SMAP_ERROR_INVALID_ARGUMENT, "pairing: entry " + std::to_string(handles.size() + 1) + " '" + entry +
                                                  "' of '" + text + "' is not a signed handle number");
        handles.push_back(value);
        from = comma + 1;
    }
    return handles;
}

HandlePairing pairing_from_signed(const std::vector<int>& signed_handles, int genus) {
    if (int(signed_handles.size()) != genus)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "pairing: " + std::to_string(signed_handles.size()) +
                                              " handles given for a surface of genus " + std::to_string(genus));
    HandlePairing p;
    std::vector<char> used(size_t(genus), 0);
    for (size_t i = 0; i < signed_handles.size(); ++i) {
        const int v = signed_handles[i], j = std::abs(v) - 1;
        if (j < 0 || j >= genus)
            fail(SMAP_ERROR_INVALID_ARGUMENT, "pairing: entry " + std::to_string(i + 1) + " is " + std::to_string(v) +
                                                  ", not a signed target handle 1 .. " + std::to_string(genus));
        if (used[size_t(j)]++)
            fail(SMAP_ERROR_INVALID_ARGUMENT, "pairing: target handle " + std::to_string(j + 1) + " is named twice");
        p.handle.push_back(j);
        p.sign.push_back(v < 0 ? -1 : 1);
    }
    return p;
}

std::vector<int> nearest_handles(const Mesh& surface, const Connectivity& connectivity, const HomologyBasis& basis,
                                 const std::vector<int>& vertices) {
    const std::vector<double> lengths = topology::edge_lengths(surface, connectivity);
    std::vector<std::vector<double>> distance;  // per handle, per asked vertex
    for (int i = 0; i < basis.genus; ++i) {
        std::vector<int> loop_vertices = basis.loop_paths[size_t(i)];
        const std::vector<int>& tunnel = basis.loop_paths[size_t(basis.genus + i)];
        loop_vertices.insert(loop_vertices.end(), tunnel.begin(), tunnel.end());
        topology::DijkstraOptions options;
        options.targets = vertices;
        const topology::ShortestPathTree tree = topology::dijkstra(connectivity, lengths, loop_vertices, options);
        distance.emplace_back();
        for (int v : vertices) distance.back().push_back(tree.distance[size_t(v)]);
    }
    std::vector<int> handle(vertices.size(), -1);
    for (size_t k = 0; k < vertices.size(); ++k) {
        int nearest = -1;
        double best = topology::kUnreachable, second = topology::kUnreachable;
        for (int i = 0; i < basis.genus; ++i) {
            const double d = distance[size_t(i)][k];
            if (d < best) {
                second = best;
                best = d;
                nearest = i;
            } else if (d < second) {
                second = d;
            }
        }
        if (nearest >= 0 && 2.0 * best <= second) handle[k] = nearest;
    }
    return handle;
}

void check_landmark_handles(const std::vector<Landmark>& landmarks, const std::vector<int>& source_handles,
                            const std::vector<int>& target_handles, const HandlePairing& pairing,
                            const std::string& origin) {
    for (size_t k = 0; k < landmarks.size(); ++k) {
        const int from = source_handles[k], to = target_handles[k];
        if (from < 0 || to < 0 || pairing.handle[size_t(from)] == to) continue;
        const Landmark& l = landmarks[k];
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "landmark pair " + std::to_string(k) + " (" + std::to_string(l.source_vertex) + ", " +
                 std::to_string(l.target_vertex) + ") puts source handle " + std::to_string(from + 1) +
                 " on target handle " + std::to_string(to + 1) + ", but the " + origin + " pairing " +
                 pairing_text(pairing) + " sends it to target handle " +
                 std::to_string(pairing.handle[size_t(from)] + 1) + "; ask for a pairing that sends handle " +
                 std::to_string(from + 1) + " to " + std::to_string(to + 1));
    }
}

HandlePairing positional_pairing(const Mesh& source, const HomologyBasis& source_basis, const Mesh& target,
                                 const HomologyBasis& target_basis, const SpatialAlignment& alignment) {
    const int g = source_basis.genus;
    auto centre_and_area = [](const Mesh& mesh, const std::vector<int>& loop, const SpatialAlignment* moved) {
        std::vector<Vec3> points;
        for (size_t k = 0; k + 1 < loop.size(); ++k) {
            const Vec3& p = mesh.positions[size_t(loop[k])];
            points.push_back(moved ? moved->apply(p) : p);
        }
        Vec3 centre = Vec3::Zero();
        for (const Vec3& p : points) centre += p;
        centre /= double(points.size());
        Vec3 area = Vec3::Zero();
        for (size_t k = 0; k < points.size(); ++k)
            area += (points[k] - centre).cross(points[(k + 1) % points.size()] - centre);
        return std::make_pair(centre, area);
    };
    std::vector<std::pair<Vec3, Vec3>> a, b;
    for (int i = 0; i < g; ++i) {
        a.push_back(centre_and_area(source, source_basis.loops.tunnels[size_t(i)], &alignment));
        b.push_back(centre_and_area(target, target_basis.loops.tunnels[size_t(i)], nullptr));
    }
    std::vector<int> order(static_cast<size_t>(g)), best;
    std::iota(order.begin(), order.end(), 0);
    auto cost = [&](const std::vector<int>& o) {
        double sum = 0.0;
        for (int i = 0; i < g; ++i) sum += (a[size_t(i)].first - b[size_t(o[size_t(i)])].first).norm();
        return sum;
    };
    if (g <= 8) {
        double least = std::numeric_limits<double>::infinity();
        do {
            const double c = cost(order);
            if (c < least) least = c, best = order;
        } while (std::next_permutation(order.begin(), order.end()));
    } else {
        std::vector<char> taken(size_t(g), 0);
        for (int i = 0; i < g; ++i) {
            int pick = -1;
            for (int j = 0; j < g; ++j)
                if (!taken[size_t(j)] && (pick < 0 || (a[size_t(i)].first - b[size_t(j)].first).norm() <
                                                          (a[size_t(i)].first - b[size_t(pick)].first).norm()))
                    pick = j;
            taken[size_t(pick)] = 1;
            best.push_back(pick);
        }
    }
    HandlePairing p;
    p.handle = best;
    for (int i = 0; i < g; ++i)
        p.sign.push_back(a[size_t(i)].second.dot(b[size_t(best[size_t(i)])].second) < 0.0 ? -1 : 1);
    return p;
}

IntegerMatrix transvection_matrix(const Transvection& t) {
    const long n = t.v.size();
    // T w = w + power omega(w, v) v: columns T e_k.
    IntegerMatrix m = IntegerMatrix::Identity(n, n);
    for (long k = 0; k < n; ++k) {
        IntegerVector e = IntegerVector::Zero(n);
        e(k) = 1;
        m.col(k) += t.power * omega(e, t.v) * t.v;
    }
    return m;
}

std::vector<Transvection> transvection_factors(const IntegerMatrix& a, int first_pair) {
    const long n = a.rows();
    if (a.cols() != n || n % 2 != 0)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "transvection factors: the matrix is not square of even size");
    const long g = n / 2;
    const IntegerMatrix j = standard_form(int(g));
    if (a.transpose() * j * a != j)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "transvection factors: the matrix is not symplectic");
    // Reduced in the pair order asked for: P A P^-1 with P the symplectic permutation of pairs
    // that puts first_pair first, then each factor's vector moved back by P^-1.
    IntegerMatrix p = IntegerMatrix::Zero(n, n);
    for (long k = 0; k < g; ++k) {
        const long from = (k + first_pair) % g;
        p(k, from) = 1;
        p(g + k, g + from) = 1;
    }
    Reduction r;
    r.b = p * a * p.transpose();
    r.g = g;
    for (long k = 0; k < g; ++k) {
        r.carry_to_e(k);
        r.carry_to_f(k);
    }
    for (Transvection& t : r.steps) t.v = p.transpose() * t.v;
    if (r.b != IntegerMatrix::Identity(n, n))
        fail(SMAP_ERROR_INTERNAL, "transvection factors: the reduction did not reach the identity");
    // S_m ... S_1 A = I, so A = S_1^-1 ... S_m^-1.
    std::vector<Transvection> factors;
    for (const Transvection& t : r.steps) factors.push_back({t.v, -t.power});
    return factors;
}

void twist_lift(const Connectivity& source, const std::vector<int>& cycle, int power, HyperbolicLift& lift) {
    if (cycle.size() < 4 || cycle.front() != cycle.back())
        fail(SMAP_ERROR_INVALID_ARGUMENT, "twist: the cycle is not a closed path of at least 3 vertices");
    const size_t m = cycle.size() - 1;
    std::set<int> seen(cycle.begin(), cycle.end() - 1);
    if (seen.size() != m) fail(SMAP_ERROR_INVALID_ARGUMENT, "twist: the cycle is not simple");
    std::vector<int> along(m);
    for (size_t k = 0; k < m; ++k) along[k] = halfedge_between(source, cycle[k], cycle[k + 1]);
    for (size_t k = 0; k < m; ++k) {
        // gamma: the deck element of the image of the cycle from its k-th vertex round to it.
        Moebius gamma = Moebius::identity();
        for (size_t s = 0; s < m; ++s) gamma = gamma * lift.g[size_t(along[(k + s) % m])];
        const Moebius left = power_of(gamma, kTwistSign * power), right = left.inverse();
        const int in = source.opposite(along[(k + m - 1) % m]);  // cycle[k] -> previous vertex
        const int out = along[k];
        // The edges between the way back and the way on, counterclockwise: those to the right.
        for (int h = source.rotate_ccw(in); h != out; h = source.rotate_ccw(h)) {
            if (h < 0) fail(SMAP_ERROR_INVALID_ARGUMENT, "twist: the cycle runs along a boundary");
            lift.g[size_t(h)] = left * lift.g[size_t(h)];
            const int back = source.opposite(h);
            lift.g[size_t(back)] = lift.g[size_t(back)] * right;
        }
    }
}

int twist_into_class(const Mesh& source, const Connectivity& source_connectivity, const HomologyBasis& source_basis,
                     const IntegerMatrix& current, const IntegerMatrix& wanted, HyperbolicLift& lift,
                     const std::function<void(HyperbolicLift&)>& settle, int first_pair) {
    if (current == wanted) return 0;
    const std::vector<Transvection> factors =
        transvection_factors(topology::unimodular_inverse(current) * wanted, first_pair);
    const std::vector<double> lengths = topology::edge_lengths(source, source_connectivity);
    const int g = source_basis.genus;
    for (const Transvection& t : factors) {
        std::vector<int> cycle;
        for (int k = 0; k < 2 * g && cycle.empty(); ++k)
            if (std::llabs(t.v(k)) == 1 && t.v.cwiseAbs().sum() == 1) cycle = source_basis.loop_paths[size_t(k)];
        if (cycle.empty()) {
            const IntegerVector numbers = source_basis.intersections(t.v);
            std::vector<int> wanted_numbers(numbers.data(), numbers.data() + numbers.size());
            std::set<int> starts;
            for (int k = 0; k < 2 * g; ++k)
                if (numbers(k) != 0)
                    starts.insert(source_basis.loop_paths[size_t(k)].begin(), source_basis.loop_paths[size_t(k)].end());
            topology::CycleSearch search;
            search.state_budget = 400L * source.vertex_count();
            const topology::HomologousCycle found =
                topology::shortest_homologous_cycle(source_connectivity, lengths, source_basis.cocycles, wanted_numbers,
                                                    std::vector<int>(starts.begin(), starts.end()), search);
            if (found.cycle.empty() || !found.simple)
                fail(SMAP_ERROR_INTERNAL, "homotopy class: no simple loop found for a twist");
            cycle = found.cycle;
        }
        // One twist at a time: a k-fold twist's deck elements reach k times as far.
        for (int k = 0; k < std::abs(t.power); ++k) {
            twist_lift(source_connectivity, cycle, t.power > 0 ? 1 : -1, lift);
            settle(lift);
        }
    }
    int twists = 0;
    for (const Transvection& t : factors) twists += std::abs(t.power);
    return twists;
}

}  // namespace smap::surfacemap
