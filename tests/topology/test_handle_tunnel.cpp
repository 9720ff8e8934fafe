// Handle and tunnel loops: dual bases checked by an independent linking routine (signed
// crossings in a generic projection, not the solid-angle Gauss integral under test).
#include "io/io.h"
#include "core/numbers.h"
#include "mesh/editing.h"
#include "mesh/geometry.h"
#include "mesh/primitives.h"
#include "topology/handle_tunnel_loops.h"
#include "topology/homologous_cycles.h"
#include "topology/intersection_number.h"
#include "topology/refinement.h"
#include "topology/shortest_paths.h"
#include "topology/tree_cotree.h"
#include "topology_fixtures.h"

#include "test_support.h"

#include <doctest.h>

#include <algorithm>
#include <cmath>
#include <queue>
#include <string>

using namespace smap;
using namespace smap::topology;
using smap::test::crossing_linking_number;

namespace {


std::vector<Vec3> circle(const Vec3& centre, const Vec3& u, const Vec3& v, double radius, int n) {
    std::vector<Vec3> points;
    for (int k = 0; k < n; ++k) {
        const double t = 2.0 * kPi * k / n;
        points.push_back(centre + radius * (std::cos(t) * u + std::sin(t) * v));
    }
    return points;
}

// Push-offs of the test's own: outward normals times a twentieth of each vertex's shortest edge
// (the library pushes by a tenth), so the check does not reuse the library's curves.
struct PushOffs {
    const Mesh& mesh;
    std::vector<Vec3> offset;
    explicit PushOffs(const Mesh& m) : mesh(m), offset(vertex_normals(m)) {
        double volume = 0.0;
        for (const Face& f : m.faces)
            volume += m.positions[size_t(f[0])].dot(m.positions[size_t(f[1])].cross(m.positions[size_t(f[2])]));
        std::vector<double> shortest(size_t(m.vertex_count()), 1e300);
        for (const Face& f : m.faces)
            for (int k = 0; k < 3; ++k) {
                const int a = f[size_t(k)], b = f[size_t((k + 1) % 3)];
                const double l = (m.positions[size_t(a)] - m.positions[size_t(b)]).norm();
                shortest[size_t(a)] = std::min(shortest[size_t(a)], l);
                shortest[size_t(b)] = std::min(shortest[size_t(b)], l);
            }
        for (size_t v = 0; v < offset.size(); ++v) offset[v] *= (volume < 0 ? -0.05 : 0.05) * shortest[v];
    }
    std::vector<Vec3> operator()(const std::vector<int>& loop, double side) const {
        std::vector<Vec3> points;
        for (size_t k = 0; k + 1 < loop.size(); ++k) points.push_back(mesh.positions[size_t(loop[k])] + side * offset[size_t(loop[k])]);
        return points;
    }
};

void check_simple_closed_curve(const Mesh& m, const Connectivity& c, const std::vector<int>& loop) {
    REQUIRE(loop.size() >= 4);
    CHECK(loop.front() == loop.back());
    std::vector<char> seen(size_t(m.vertex_count()), 0);
    int repeats = 0, missing_edges = 0;
    for (size_t k = 0; k + 1 < loop.size(); ++k) {
        repeats += seen[size_t(loop[k])];
        seen[size_t(loop[k])] = 1;
        missing_edges += find_edge(c, loop[k], loop[k + 1]) < 0;
    }
    CHECK(repeats == 0);
    CHECK(missing_edges == 0);
}

// g handles and g tunnels, simple; handles link nothing outside, tunnels nothing inside; the
// tunnel-by-handle linking matrix is unimodular and the library reports it (up to the sign
// convention of the two linking routines); h_i . t_j = delta_ij.
void check_dual_bases(const Mesh& m, const HandleTunnelLoops& loops, int genus) {
    REQUIRE(loops.genus == genus);
    REQUIRE(int(loops.handles.size()) == genus);
    REQUIRE(int(loops.tunnels.size()) == genus);
    const Connectivity c(m);
    for (const auto* family : {&loops.handles, &loops.tunnels})
        for (const auto& loop : *family) check_simple_closed_curve(m, c, loop);
    CHECK(loops.simple);
    const PushOffs push(m);
    std::vector<std::vector<int>> all = loops.handles;
    all.insert(all.end(), loops.tunnels.begin(), loops.tunnels.end());
    int handle_outside = 0, tunnel_inside = 0;
    for (const auto& loop : all)
        for (int i = 0; i < genus; ++i) {
            handle_outside += std::abs(crossing_linking_number(push(loops.handles[size_t(i)], -1.0), push(loop, +1.0)));
            tunnel_inside += std::abs(crossing_linking_number(push(loop, -1.0), push(loops.tunnels[size_t(i)], +1.0)));
        }
    CHECK(handle_outside == 0);
    CHECK(tunnel_inside == 0);
    std::vector<std::vector<int>> linking(static_cast<size_t>(genus), std::vector<int>(static_cast<size_t>(genus)));
    for (int i = 0; i < genus; ++i)
        for (int j = 0; j < genus; ++j)
            linking[size_t(i)][size_t(j)] = crossing_linking_number(push(loops.tunnels[size_t(i)], -1.0), push(loops.handles[size_t(j)], +1.0));
    const long det = smap::test::integer_determinant(linking);
    CAPTURE(det);
    CHECK(std::abs(det) == 1);
    CHECK(std::llabs(loops.linking_determinant) == 1);
    REQUIRE(loops.tunnel_handle_linking.size() == size_t(genus));
    const int sign = loops.tunnel_handle_linking[0][0] == linking[0][0] ? 1 : -1;
    int disagreements = 0;
    for (int i = 0; i < genus; ++i)
        for (int j = 0; j < genus; ++j) disagreements += loops.tunnel_handle_linking[size_t(i)][size_t(j)] != sign * linking[size_t(i)][size_t(j)];
    CHECK(disagreements == 0);
    CHECK(loops.paired);
    int pairing_errors = 0;
    for (int i = 0; i < genus; ++i)
        for (int j = 0; j < genus; ++j)
            pairing_errors += intersection_number(c, loops.handles[size_t(i)], loops.tunnels[size_t(j)]) != (i == j ? 1 : 0);
    CHECK(pairing_errors == 0);
}

double relative_error(double value, double expected) { return std::abs(value / expected - 1.0); }

// Length of a torus of revolution's inner equator ring (its vertices at radius `inner` from the
// axis, in angular order): a closed edge loop, and no loop around the hole is shorter.
double inner_equator_length(const Mesh& torus, double inner) {
    std::vector<Vec3> ring;
    for (const Vec3& p : torus.positions)
        if (p.head<2>().norm() < inner + 1e-9) ring.push_back(p);
    std::sort(ring.begin(), ring.end(),
              [](const Vec3& a, const Vec3& b) { return std::atan2(a.y(), a.x()) < std::atan2(b.y(), b.x()); });
    double length = 0.0;
    for (size_t i = 0; i < ring.size(); ++i) length += (ring[(i + 1) % ring.size()] - ring[i]).norm();
    return length;
}

// The discrete optimum of a torus of revolution's meridian class, by brute force: the shortest
// closed edge path whose angle around the tube's core circle (radius `major`) turns once, found
// by Dijkstra on the cyclic cover of that angle. Every loop of the class crosses the outer
// equator ring, and edge paths cross only at vertices, so starting from that ring's vertices
// suffices. A path that also winds around the axis is longer than 2 pi (R - r), which the
// caller checks the result against, so the cover's optimum lies in the class.
double shortest_meridian_length(const Mesh& torus, double major) {
    const int n = torus.vertex_count();
    std::vector<double> angle(static_cast<size_t>(n));
    double outer = 0.0;
    for (int v = 0; v < n; ++v) {
        const Vec3& p = torus.positions[size_t(v)];
        angle[size_t(v)] = std::atan2(p.z(), p.head<2>().norm() - major);
        outer = std::max(outer, p.head<2>().norm());
    }
    std::vector<std::vector<std::pair<int, double>>> adjacent(static_cast<size_t>(n));
    for (const Face& f : torus.faces)
        for (int k = 0; k < 3; ++k) {
            const int a = f[size_t(k)], b = f[size_t((k + 1) % 3)];
            const double l = (torus.positions[size_t(a)] - torus.positions[size_t(b)]).norm();
            adjacent[size_t(a)].push_back({b, l});
            adjacent[size_t(b)].push_back({a, l});
        }
    // Sheet of the cover reached by stepping from a to b: +1 or -1 where the step crosses the
    // angle's branch cut at pi.
    auto sheet_step = [&](int a, int b) {
        const double turn = angle[size_t(b)] - angle[size_t(a)];
        return turn > kPi ? -1 : (turn < -kPi ? 1 : 0);
    };
    constexpr int kSheets = 5;  // sheets -2 .. 2; a shortest path to sheet 1 never needs more
    double best = 1e300;
    for (int s = 0; s < n; ++s) {
        const Vec3& p = torus.positions[size_t(s)];
        if (std::abs(p.z()) > 1e-12 || p.head<2>().norm() < outer - 1e-9) continue;
        std::vector<double> distance(static_cast<size_t>(n * kSheets), 1e300);
        using Entry = std::pair<double, int>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
        const int start = s * kSheets + 2, goal = s * kSheets + 3;
        distance[size_t(start)] = 0.0;
        queue.push({0.0, start});
        while (!queue.empty()) {
            const auto [d, state] = queue.top();
            queue.pop();
            if (d > distance[size_t(state)] || d >= best) continue;
            if (state == goal) {
                best = d;
                break;
            }
            const int v = state / kSheets, sheet = state % kSheets;
            for (const auto& [w, l] : adjacent[size_t(v)]) {
                const int next_sheet = sheet + sheet_step(v, w);
                if (next_sheet < 0 || next_sheet >= kSheets) continue;
                const int next = w * kSheets + next_sheet;
                if (d + l < distance[size_t(next)]) {
                    distance[size_t(next)] = d + l;
                    queue.push({d + l, next});
                }
            }
        }
    }
    return best;
}

// Splits edges near one end: each split leaves a needle triangle (an edge 1/50 of its neighbours).
Mesh with_needles(Mesh m, int count) {
    for (int k = 0; k < count; ++k) {
        const Face f = m.faces[size_t((k * 7919) % m.face_count())];
        m = split_edge(m, f[0], f[1], 0.02).mesh;
    }
    return m;
}

// Half the surface (x > 0) refined twice by midpoint splits: edges 4x shorter there.
Mesh with_uneven_resolution(const Mesh& m) {
    RefinableMesh refined(m);
    for (int round = 0; round < 2; ++round) {
        std::vector<std::pair<int, int>> edges;
        const Connectivity& c = refined.connectivity();
        for (int e = 0; e < c.edge_count(); ++e) {
            const int h = c.edge_halfedge(e), a = c.from(h), b = c.to(h);
            if (refined.positions()[size_t(a)].x() > 0.0 && refined.positions()[size_t(b)].x() > 0.0) edges.push_back({a, b});
        }
        refined.split_edges(edges);
    }
    return refined.to_mesh();
}

}  // namespace

TEST_SUITE("topology") {

TEST_CASE("topology_linking_number_of_hopf_link_is_one_and_of_separate_circles_zero") {
    const auto a = circle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), 1.0, 40);
    const auto b = circle(Vec3(1, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 1), 1.0, 37);
    CHECK(std::abs(std::abs(linking_number(a, b)) - 1.0) < 1e-9);
    CHECK(std::abs(crossing_linking_number(a, b)) == 1);
    CHECK(linking_number(a, b) == doctest::Approx(linking_number(b, a)).epsilon(1e-9));
    const auto far = circle(Vec3(5, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 1), 1.0, 37);
    CHECK(std::abs(linking_number(a, far)) < 1e-9);
    CHECK(crossing_linking_number(a, far) == 0);
    // Reversing one curve flips the sign.
    std::vector<Vec3> reversed(b.rbegin(), b.rend());
    CHECK(linking_number(a, reversed) == doctest::Approx(-linking_number(a, b)).epsilon(1e-9));
    CHECK(crossing_linking_number(a, reversed) == -crossing_linking_number(a, b));
}

TEST_CASE("topology_intersection_cocycles_sum_to_intersection_numbers") {
    // Tree-cotree cycles are not simple (their two tree paths share a stem): the cocycle of
    // each, summed along every other, must give the half-crossing count of intersection_number.
    const Mesh m = make_genus_surface(2, 32);
    const Connectivity c(m);
    const HomologyBasis basis = homology_basis(m);
    REQUIRE(basis.cycles.size() == 4);
    const IntersectionCocycles cocycles(c, basis.cycles);
    int mismatches = 0;
    std::vector<std::vector<int>> form;
    for (const auto& walk : basis.cycles) {
        const std::vector<int> numbers = cocycles.numbers(c, walk);
        for (size_t j = 0; j < basis.cycles.size(); ++j)
            mismatches += numbers[j] != intersection_number(c, basis.cycles[j], walk);
        form.push_back(numbers);
    }
    CHECK(mismatches == 0);
    // A basis of H1: the intersection form is unimodular (antisymmetric, determinant 1).
    for (size_t i = 0; i < form.size(); ++i)
        for (size_t j = 0; j < form.size(); ++j) CHECK(form[i][j] == -form[j][i]);
    CHECK(smap::test::integer_determinant(form) == 1);
}

TEST_CASE("topology_shortest_homologous_cycle_of_torus_longitude_is_the_inner_equator") {
    const double R = 2.0, r = 0.7;
    const Mesh torus = make_torus(R, r, 64);
    const Connectivity c(torus);
    const HomologyBasis basis = homology_basis(torus);
    const IntersectionCocycles cocycles(c, basis.cycles);
    // The inner equator (the ring nearest the axis) names the longitude class.
    std::vector<int> equator;
    for (int v = 0; v < torus.vertex_count(); ++v)
        if (torus.positions[size_t(v)].head<2>().norm() < R - r + 1e-9) equator.push_back(v);
    std::sort(equator.begin(), equator.end(), [&](int a, int b) {
        return std::atan2(torus.positions[size_t(a)].y(), torus.positions[size_t(a)].x()) <
               std::atan2(torus.positions[size_t(b)].y(), torus.positions[size_t(b)].x());
    });
    REQUIRE(equator.size() >= 8);
    equator.push_back(equator.front());
    // Starts: a whole meridian-crossing set, the vertices of the basis cycle the equator meets.
    std::vector<int> starts;
    for (const auto& cycle : basis.cycles)
        if (intersection_number(c, cycle, equator) != 0) starts.assign(cycle.begin(), cycle.end() - 1);
    REQUIRE(!starts.empty());
    CycleSearch search;
    search.state_budget = 10000000;
    const HomologousCycle found =
        shortest_homologous_cycle(c, edge_lengths(torus, c), cocycles, cocycles.numbers(c, equator), starts, search);
    CHECK(found.shortest);
    CHECK(found.simple);
    CHECK(cocycles.numbers(c, found.cycle) == cocycles.numbers(c, equator));
    // No closed walk of the class is shorter than the inner equator (the shortest longitude).
    CHECK(std::abs(found.length / path_length(torus, equator) - 1.0) < 1e-12);
    // Bounded just above the equator's length it finds the equator; just below, nothing, and
    // says that the bound is the optimum.
    CycleSearch bounded_search = search;
    bounded_search.upper_bound = path_length(torus, equator) * (1.0 + 1e-9);
    const HomologousCycle bounded = shortest_homologous_cycle(c, edge_lengths(torus, c), cocycles, cocycles.numbers(c, equator), starts, bounded_search);
    CHECK(bounded.shortest);
    CHECK(std::abs(bounded.length / found.length - 1.0) < 1e-12);
    bounded_search.upper_bound = path_length(torus, equator) * (1.0 - 1e-9);
    const HomologousCycle none = shortest_homologous_cycle(c, edge_lengths(torus, c), cocycles, cocycles.numbers(c, equator), starts, bounded_search);
    CHECK(none.cycle.empty());
    CHECK(none.shortest);
    CHECK_THROWS_AS(shortest_homologous_cycle(c, edge_lengths(torus, c), cocycles, std::vector<int>(2, 0), starts, bounded_search), Error);
}

TEST_CASE("topology_handle_and_tunnel_loops_of_torus_are_meridian_and_inner_equator") {
    const double R = 2.0, r = 0.7;
    const Mesh torus = make_torus(R, r, 96);
    const HandleTunnelLoops loops = handle_tunnel_loops(torus);
    check_dual_bases(torus, loops, 1);
    CAPTURE(loops.handle_lengths[0]);
    CAPTURE(loops.tunnel_lengths[0]);
    // The inner equator is a ring of the mesh (an inscribed polygon, shorter by under 0.1%);
    // a meridian crosses the staggered rings on a zigzag, at most 2 / sqrt(3) longer.
    CHECK(relative_error(loops.tunnel_lengths[0], 2.0 * kPi * (R - r)) < 0.01);
    // The discrete optimum of the tunnel class: the inner equator's ring of vertices.
    CHECK(relative_error(loops.tunnel_lengths[0], inner_equator_length(torus, R - r)) < 1e-3);
    CHECK(loops.handle_lengths[0] > 2.0 * kPi * r * 0.99);
    CHECK(loops.handle_lengths[0] < 2.0 * kPi * r * 2.0 / std::sqrt(3.0));
    // The discrete optimum of the handle class, by brute force over the cover.
    const double meridian = shortest_meridian_length(torus, R);
    CAPTURE(meridian);
    CHECK(meridian < 2.0 * kPi * (R - r));
    CHECK(relative_error(loops.handle_lengths[0], meridian) < 1e-3);
    for (int v : loops.tunnels[0]) CHECK(torus.positions[size_t(v)].head<2>().norm() < R - r + 0.05);
    CHECK(loops.shortest);
}

TEST_CASE("topology_handle_and_tunnel_loops_of_genus_surfaces_are_dual_bases") {
    for (int genus : {2, 3}) {
        CAPTURE(genus);
        const Mesh m = make_genus_surface(genus, 48);
        const HandleTunnelLoops loops = handle_tunnel_loops(m);
        check_dual_bases(m, loops, genus);
        // Tunnels go around the holes (radius 0.5): about 2 pi 0.5 long.
        for (double length : loops.tunnel_lengths) {
            CAPTURE(length);
            CHECK(length < 2.0 * kPi * 0.5 * 1.1);
        }
        // Reordering by the caller.
        HandleTunnelLoops reordered = loops;
        std::vector<int> order;
        for (int i = genus - 1; i >= 0; --i) order.push_back(i);
        reorder_pairs(reordered, order);
        CHECK(reordered.handles[0] == loops.handles[size_t(genus - 1)]);
        CHECK(reordered.tunnels[0] == loops.tunnels[size_t(genus - 1)]);
    }
}

TEST_CASE("topology_tunnel_of_trefoil_tube_is_the_seifert_longitude") {
    const Mesh tube = make_trefoil_tube(0.35, 160);
    const HandleTunnelLoops loops = handle_tunnel_loops(tube);
    check_dual_bases(tube, loops, 1);
    std::vector<Vec3> core;
    for (int k = 0; k < 720; ++k) core.push_back(trefoil_core_point(2.0 * kPi * k / 720));
    std::vector<Vec3> handle, tunnel;
    for (size_t k = 0; k + 1 < loops.handles[0].size(); ++k) handle.push_back(tube.positions[size_t(loops.handles[0][k])]);
    for (size_t k = 0; k + 1 < loops.tunnels[0].size(); ++k) tunnel.push_back(tube.positions[size_t(loops.tunnels[0][k])]);
    // The meridian links the core once; the Seifert longitude not at all.
    CHECK(std::abs(crossing_linking_number(handle, core)) == 1);
    CHECK(crossing_linking_number(tunnel, core) == 0);
    // The case this test exists for: no sampled loop has the Seifert longitude's class, so it
    // was built from the linking matrix.
    CHECK(loops.completed_classes == 1);
    MESSAGE("trefoil tube: meridian " << loops.handle_lengths[0] << ", Seifert longitude " << loops.tunnel_lengths[0]
                                      << ", classes completed algebraically " << loops.completed_classes);
    // The meridian is a circle of radius 0.35, drawn with the 12 vertices of a ring (an inscribed
    // 12-gon is 1.1% short) or as a zigzag across rings (at most 2 / sqrt(3) longer).
    CHECK(loops.handle_lengths[0] > 2.0 * kPi * 0.35 * 0.985);
    CHECK(loops.handle_lengths[0] < 2.0 * kPi * 0.35 * 1.16);
}

TEST_CASE("topology_handle_and_tunnel_loops_of_long_thin_handle") {
    const double R = 3.0, r = 0.12;
    const Mesh torus = make_torus(R, r, 300);
    const HandleTunnelLoops loops = handle_tunnel_loops(torus);
    check_dual_bases(torus, loops, 1);
    CHECK(relative_error(loops.tunnel_lengths[0], 2.0 * kPi * (R - r)) < 0.01);
    // The discrete optimum of the tunnel class: the inner equator's ring of vertices.
    CHECK(relative_error(loops.tunnel_lengths[0], inner_equator_length(torus, R - r)) < 1e-3);
    CHECK(loops.handle_lengths[0] < 2.0 * kPi * r * 1.16);
}

TEST_CASE("topology_handle_and_tunnel_loops_survive_uneven_resolution_and_needles") {
    const double R = 2.0, r = 0.7;
    SUBCASE("uneven") {
        const Mesh m = with_uneven_resolution(make_torus(R, r, 48));
        const HandleTunnelLoops loops = handle_tunnel_loops(m);
        check_dual_bases(m, loops, 1);
        CHECK(relative_error(loops.tunnel_lengths[0], 2.0 * kPi * (R - r)) < 0.02);
    }
    SUBCASE("needles") {
        const Mesh m = with_needles(make_torus(R, r, 64), 150);
        const HandleTunnelLoops loops = handle_tunnel_loops(m);
        check_dual_bases(m, loops, 1);
        CHECK(relative_error(loops.tunnel_lengths[0], 2.0 * kPi * (R - r)) < 0.02);
    }
    SUBCASE("genus 2 with needles") {
        const Mesh m = with_needles(make_genus_surface(2, 32), 200);
        check_dual_bases(m, handle_tunnel_loops(m), 2);
    }
}

TEST_CASE("topology_handle_and_tunnel_loops_of_corpus_meshes_are_dual_bases") {
    // No structured binding: CAPTURE is a lambda, and clang 14 (Emscripten) cannot capture one.
    for (const std::pair<std::string, int>& item :
         {std::pair<std::string, int>{"rocker-arm.obj", 1}, {"3holes.off", 3}, {"fertility.off", 4}}) {
        const std::string& name = item.first;
        const int genus = item.second;
        CAPTURE(name);
        const std::string path = smap::test::corpus_path(name);
        if (path.empty()) {
            MESSAGE("skipped: ../shared/meshes/" << name << " is absent");
            continue;
        }
        const Mesh m = io::load_mesh(path);
        const HandleTunnelLoops loops = handle_tunnel_loops(m);
        check_dual_bases(m, loops, genus);
    }
}

TEST_CASE("topology_handle_and_tunnel_loops_of_sphere_are_empty_and_of_open_surfaces_an_error") {
    const HandleTunnelLoops sphere = handle_tunnel_loops(make_icosphere(1.0, 2));
    CHECK(sphere.genus == 0);
    CHECK(sphere.handles.empty());
    CHECK(sphere.linking_determinant == 1);  // of the empty 0 x 0 matrix
    CHECK_THROWS_AS(handle_tunnel_loops(make_cylinder(1.0, 2.0, 16)), Error);
    HandleTunnelOptions bad;
    bad.push_fraction = 0.0;
    CHECK_THROWS_AS(handle_tunnel_loops(make_torus(2.0, 0.7, 24), bad), Error);
}

}  // TEST_SUITE
