// Half-edge connectivity: the invariants every later module relies on.
#include <doctest.h>

#include "hand_meshes.h"
#include "mesh/connectivity.h"

#include <algorithm>
#include <cmath>

using namespace smap;
using namespace smap::test;

namespace {

// The planar angle from a to b around p, in (-pi, pi].
double turn(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 u = a - p, w = b - p;
    return std::atan2(u.x() * w.y() - u.y() * w.x(), u.x() * w.x() + u.y() * w.y());
}

std::vector<int> neighbours(const Connectivity& c, int v) {
    std::vector<int> out;
    c.for_each_neighbor(v, [&](int u) { out.push_back(u); });
    return out;
}

void check_halfedge_invariants(const Mesh& mesh) {
    const Connectivity c(mesh);
    int boundary_halfedges = 0;
    std::vector<int> halfedges_per_edge(size_t(c.edge_count()), 0);
    for (int h = 0; h < c.halfedge_count(); ++h) {
        CHECK(Connectivity::next(Connectivity::prev(h)) == h);
        CHECK(Connectivity::prev(Connectivity::next(h)) == h);
        CHECK(Connectivity::next(Connectivity::next(Connectivity::next(h))) == h);
        CHECK(Connectivity::face_of(Connectivity::next(h)) == Connectivity::face_of(h));
        CHECK(c.to(h) == c.from(Connectivity::next(h)));
        CHECK(c.apex(h) == c.to(Connectivity::next(h)));
        const int o = c.opposite(h);
        const int e = c.edge_of(h);
        REQUIRE(e >= 0);
        REQUIRE(e < c.edge_count());
        ++halfedges_per_edge[size_t(e)];
        if (o < 0) {
            ++boundary_halfedges;
            CHECK(c.is_boundary_halfedge(h));
            CHECK(c.is_boundary_edge(e));
            CHECK(c.edge_halfedge(e) == h);
            CHECK(c.is_boundary_vertex(c.from(h)));
            CHECK(c.is_boundary_vertex(c.to(h)));
        } else {
            CHECK(c.opposite(o) == h);
            CHECK(c.from(o) == c.to(h));
            CHECK(c.to(o) == c.from(h));
            CHECK(Connectivity::face_of(o) != Connectivity::face_of(h));
            CHECK(c.edge_of(o) == e);
            CHECK((c.edge_halfedge(e) == h || c.edge_halfedge(e) == o));
        }
    }
    for (int n : halfedges_per_edge) CHECK((n == 1 || n == 2));
    // Every face has three half-edges and every interior edge two: 2E = 3F + B.
    CHECK(2 * c.edge_count() == 3 * c.face_count() + boundary_halfedges);
    for (int v = 0; v < c.vertex_count(); ++v) {
        const int h = c.vertex_halfedge(v);
        if (h < 0) continue;
        CHECK(c.from(h) == v);
        int outgoing = 0;
        c.for_each_outgoing(v, [&](int g) {
            CHECK(c.from(g) == v);
            ++outgoing;
        });
        // One outgoing half-edge per incident face; one more neighbour than faces on the boundary.
        CHECK(c.valence(v) == outgoing + (c.is_boundary_vertex(v) ? 1 : 0));
    }
}

}  // namespace

TEST_CASE("halfedge_next_prev_opposite_invariants_hold_on_every_halfedge") {
    check_halfedge_invariants(octahedron());
    check_halfedge_invariants(tetrahedron());
    check_halfedge_invariants(grid(5, 4, 0.2, 7));
    check_halfedge_invariants(grid_torus(6, 5));
    check_halfedge_invariants(grid_cylinder(7, 3));
    check_halfedge_invariants(fan(9));
    check_halfedge_invariants(subdivided_sphere(2));
}

TEST_CASE("one_ring_of_an_interior_vertex_is_visited_once_counter_clockwise") {
    const Mesh m = fan(7);
    const Connectivity c(m);
    const auto ring = neighbours(c, 0);
    REQUIRE(ring.size() == 7);
    CHECK(c.valence(0) == 7);
    CHECK_FALSE(c.is_boundary_vertex(0));
    // A cyclic rotation of 1..7, in increasing angle.
    const auto start = std::find(ring.begin(), ring.end(), 1) - ring.begin();
    for (int i = 0; i < 7; ++i) CHECK(ring[size_t((start + i) % 7)] == 1 + i);
    double total_turn = 0.0;
    for (size_t i = 0; i < ring.size(); ++i) {
        const double t = turn(m.positions[0], m.positions[size_t(ring[i])], m.positions[size_t(ring[(i + 1) % 7])]);
        CHECK(t > 0.0);
        total_turn += t;
    }
    CHECK(total_turn == doctest::Approx(2 * kPi).epsilon(1e-12));

    // Interior vertex of a jittered grid: 6 neighbours, once around counter-clockwise.
    const Mesh g = grid(4, 4, 0.2, 3);
    const Connectivity cg(g);
    const int v = 2 * 5 + 2;
    const auto ring_g = neighbours(cg, v);
    REQUIRE(ring_g.size() == 6);
    std::vector<int> sorted = ring_g;
    std::sort(sorted.begin(), sorted.end());
    // The diagonal runs from (i, j) to (i + 1, j + 1), so (i +- 1, j +- 1) along it are neighbours.
    CHECK(sorted == std::vector<int>{v - 6, v - 5, v - 1, v + 1, v + 5, v + 6});
    CHECK(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
    double turn_g = 0.0;
    for (size_t i = 0; i < 6; ++i)
        turn_g += turn(g.positions[size_t(v)], g.positions[size_t(ring_g[i])], g.positions[size_t(ring_g[(i + 1) % 6])]);
    CHECK(turn_g == doctest::Approx(2 * kPi).epsilon(1e-12));
}

TEST_CASE("one_ring_of_a_boundary_vertex_runs_from_one_boundary_neighbour_to_the_other") {
    const Mesh g = grid(4, 3);
    const Connectivity c(g);
    const int v = 2;  // middle of the bottom side
    REQUIRE(c.is_boundary_vertex(v));
    const auto ring = neighbours(c, v);
    // Neighbours of (2, 0): (3, 0), (3, 1), (2, 1), (1, 0); counter-clockwise from the right.
    CHECK(ring == std::vector<int>{3, 3 + 5, 2 + 5, 1});
    int faces = 0;
    c.for_each_outgoing(v, [&](int) { ++faces; });
    CHECK(faces == 3);
    double total = 0.0;
    for (size_t i = 0; i + 1 < ring.size(); ++i)
        total += turn(g.positions[size_t(v)], g.positions[size_t(ring[i])], g.positions[size_t(ring[i + 1])]);
    CHECK(total == doctest::Approx(kPi).epsilon(1e-12));
    // Corner (0, 0) has two faces (the diagonal starts there), corner (4, 0) one.
    CHECK(neighbours(c, 0) == std::vector<int>{1, 6, 5});
    CHECK(neighbours(c, 4) == std::vector<int>{9, 3});
}

TEST_CASE("boundary_loops_come_in_order_with_the_surface_on_their_left") {
    const int nx = 4, ny = 3;
    const Mesh g = grid(nx, ny, 0.2, 11);
    const Connectivity c(g);
    const auto loops = c.boundary_loops();
    REQUIRE(loops.size() == 1);
    const auto& loop = loops[0];
    REQUIRE(loop.size() == size_t(2 * (nx + ny)));
    for (size_t i = 0; i < loop.size(); ++i) {
        CHECK(c.is_boundary_halfedge(loop[i]));
        CHECK(c.to(loop[i]) == c.from(loop[(i + 1) % loop.size()]));
        CHECK(c.next_boundary(loop[i]) == loop[(i + 1) % loop.size()]);
    }
    // The perimeter counter-clockwise: shoelace area equals the grid's area (boundary not jittered).
    const auto vloops = c.boundary_vertex_loops();
    REQUIRE(vloops.size() == 1);
    double area2 = 0.0;
    for (size_t i = 0; i < vloops[0].size(); ++i) {
        const Vec3& p = g.positions[size_t(vloops[0][i])];
        const Vec3& q = g.positions[size_t(vloops[0][(i + 1) % vloops[0].size()])];
        area2 += p.x() * q.y() - p.y() * q.x();
    }
    CHECK(0.5 * area2 == doctest::Approx(nx * ny).epsilon(1e-12));
    // Vertex 1 follows vertex 0 along the bottom side.
    const auto& vl = vloops[0];
    const auto at0 = std::find(vl.begin(), vl.end(), 0) - vl.begin();
    CHECK(vl[size_t((at0 + 1) % long(vl.size()))] == 1);

    // A cylinder has two loops of n edges each, running in opposite senses around the axis.
    const int n = 7;
    const Mesh cyl = grid_cylinder(n, 2);
    const Connectivity cc(cyl);
    const auto cloops = cc.boundary_vertex_loops();
    REQUIRE(cloops.size() == 2);
    double winding[2] = {0.0, 0.0};
    for (int l = 0; l < 2; ++l) {
        CHECK(cloops[size_t(l)].size() == size_t(n));
        for (size_t i = 0; i < size_t(n); ++i)
            winding[l] += turn(Vec3::Zero(), cyl.positions[size_t(cloops[size_t(l)][i])],
                               cyl.positions[size_t(cloops[size_t(l)][(i + 1) % size_t(n)])]);
    }
    CHECK(std::abs(winding[0]) == doctest::Approx(2 * kPi).epsilon(1e-12));
    CHECK(winding[0] + winding[1] == doctest::Approx(0.0).epsilon(1e-12));
}

TEST_CASE("face_components_count_disjoint_pieces") {
    Mesh m = octahedron();
    append_mesh(m, tetrahedron());
    append_mesh(m, grid(3, 2));
    const Connectivity c(m);
    std::vector<int> component;
    CHECK(c.face_components(component) == 3);
    REQUIRE(component.size() == size_t(m.face_count()));
    for (int f = 0; f < 8; ++f) CHECK(component[size_t(f)] == component[0]);
    for (int f = 8; f < 12; ++f) CHECK(component[size_t(f)] == component[8]);
    for (int f = 12; f < m.face_count(); ++f) CHECK(component[size_t(f)] == component[12]);
    CHECK(component[0] != component[8]);
    CHECK(component[8] != component[12]);
    CHECK(component[0] != component[12]);
    const auto s = summarize_topology(m, c);
    CHECK(s.component_count == 3);
    CHECK(s.boundary_loop_count == 1);
    CHECK(s.euler_characteristic == 2 + 2 + 1);
    CHECK(s.genus == -1);
}

TEST_CASE("euler_characteristic_and_genus_of_hand_built_surfaces") {
    struct Case {
        Mesh mesh;
        long chi;
        long genus;
        int loops;
    };
    const Case cases[] = {{octahedron(), 2, 0, 0},        {tetrahedron(), 2, 0, 0}, {subdivided_sphere(2), 2, 0, 0},
                          {grid_torus(5, 4), 0, 1, 0},   {grid(3, 3), 1, 0, 1},    {fan(6), 1, 0, 1},
                          {grid_cylinder(6, 2), 0, 0, 2}};
    for (const Case& k : cases) {
        const auto s = topology_of(k.mesh);
        CHECK(s.euler_characteristic == k.chi);
        CHECK(s.genus == k.genus);
        CHECK(s.boundary_loop_count == k.loops);
        CHECK(s.component_count == 1);
    }
    // Closed triangle meshes: E = 3F / 2.
    const Connectivity t(grid_torus(5, 4));
    CHECK(t.edge_count() == 3 * 5 * 4);
}

TEST_CASE("isolated_vertices_have_no_halfedge_and_no_neighbours") {
    Mesh m = octahedron();
    m.positions.emplace_back(5, 5, 5);
    const Connectivity c(m);
    CHECK(c.is_isolated(6));
    CHECK(c.vertex_halfedge(6) == -1);
    CHECK(c.valence(6) == 0);
    CHECK_FALSE(c.is_boundary_vertex(6));
    const auto s = summarize_topology(m, c);
    CHECK(s.isolated_vertex_count == 1);
    CHECK(s.vertex_count == 6);
    CHECK(s.euler_characteristic == 2);
}
