#include "mesh/geometry.h"
#include "mesh/primitives.h"
#include "topology/handle_tunnel_loops.h"
#include "topology/intersection_number.h"

#include <doctest.h>

#include <cmath>

using namespace smap;
using namespace smap::topology;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<Vec3> circle(const Vec3& centre, const Vec3& u, const Vec3& v, double radius, int n) {
    std::vector<Vec3> points;
    for (int k = 0; k < n; ++k) {
        const double t = 2.0 * kPi * k / n;
        points.push_back(centre + radius * (std::cos(t) * u + std::sin(t) * v));
    }
    return points;
}

std::vector<Vec3> pushed(const Mesh& m, const std::vector<Vec3>& normals, const std::vector<int>& loop, double offset) {
    std::vector<Vec3> points;
    for (size_t k = 0; k + 1 < loop.size(); ++k)
        points.push_back(m.positions[size_t(loop[k])] + offset * normals[size_t(loop[k])]);
    return points;
}

// Handles link nothing outside, tunnels nothing inside; a tunnel pushed in links its own
// handle pushed out once and no other.
void check_classification(const Mesh& m, const HandleTunnelLoops& loops) {
    const std::vector<Vec3> normals = vertex_normals(m);
    const double eps = 0.01;
    const int g = loops.genus;
    for (int i = 0; i < g; ++i)
        for (int j = 0; j < g; ++j) {
            CAPTURE(i);
            CAPTURE(j);
            const auto h_in = pushed(m, normals, loops.handles[size_t(i)], -eps);
            const auto t_in = pushed(m, normals, loops.tunnels[size_t(i)], -eps);
            const auto h_out = pushed(m, normals, loops.handles[size_t(j)], eps);
            const auto t_out = pushed(m, normals, loops.tunnels[size_t(j)], eps);
            CHECK(std::abs(linking_number(h_in, h_out)) < 0.1);
            CHECK(std::abs(linking_number(h_in, t_out)) < 0.1);
            CHECK(std::abs(linking_number(t_in, t_out)) < 0.1);
            CHECK(std::abs(std::abs(linking_number(t_in, h_out)) - (i == j ? 1.0 : 0.0)) < 0.1);
        }
}

}  // namespace

TEST_SUITE("topology") {

TEST_CASE("topology_linking_number_of_hopf_link_is_one_and_of_separate_circles_zero") {
    const auto a = circle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), 1.0, 40);
    const auto b = circle(Vec3(1, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 1), 1.0, 37);
    CHECK(std::abs(std::abs(linking_number(a, b)) - 1.0) < 1e-9);
    CHECK(linking_number(a, b) == doctest::Approx(linking_number(b, a)).epsilon(1e-9));
    const auto far = circle(Vec3(5, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 1), 1.0, 37);
    CHECK(std::abs(linking_number(a, far)) < 1e-9);
    // Reversing one curve flips the sign.
    std::vector<Vec3> reversed(b.rbegin(), b.rend());
    CHECK(linking_number(a, reversed) == doctest::Approx(-linking_number(a, b)).epsilon(1e-9));
}

TEST_CASE("topology_handle_and_tunnel_loops_of_torus_are_meridian_and_inner_equator") {
    const double R = 2.0, r = 0.7;
    const Mesh torus = make_torus(R, r, 96);
    const HandleTunnelLoops loops = handle_tunnel_loops(torus);
    REQUIRE(loops.genus == 1);
    REQUIRE(loops.handles.size() == 1);
    REQUIRE(loops.tunnels.size() == 1);
    CAPTURE(loops.handle_lengths[0]);
    CAPTURE(loops.tunnel_lengths[0]);
    CHECK(std::abs(loops.handle_lengths[0] / (2.0 * kPi * r) - 1.0) < 0.05);
    CHECK(std::abs(loops.tunnel_lengths[0] / (2.0 * kPi * (R - r)) - 1.0) < 0.05);
    // The handle goes around the tube (stays near one angle about the z axis); the tunnel goes
    // around the hole (stays near the inner equator, distance R - r from the axis).
    for (int v : loops.tunnels[0]) CHECK(torus.positions[size_t(v)].head<2>().norm() < R - r + 0.15);
    CHECK(loops.paired);
    const Connectivity c(torus);
    CHECK(intersection_number(c, loops.handles[0], loops.tunnels[0]) == 1);
    check_classification(torus, loops);
}

TEST_CASE("topology_handle_and_tunnel_loops_of_genus_surfaces_are_classified_by_linking") {
    for (int genus : {2, 3}) {
        CAPTURE(genus);
        const Mesh m = make_genus_surface(genus, 48);
        const HandleTunnelLoops loops = handle_tunnel_loops(m);
        REQUIRE(int(loops.handles.size()) == genus);
        REQUIRE(int(loops.tunnels.size()) == genus);
        CHECK(loops.paired);
        check_classification(m, loops);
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

TEST_CASE("topology_handle_and_tunnel_loops_of_sphere_are_empty_and_of_open_surfaces_an_error") {
    const HandleTunnelLoops sphere = handle_tunnel_loops(make_icosphere(1.0, 2));
    CHECK(sphere.genus == 0);
    CHECK(sphere.handles.empty());
    CHECK_THROWS_AS(handle_tunnel_loops(make_cylinder(1.0, 2.0, 16)), Error);
}

}  // TEST_SUITE
