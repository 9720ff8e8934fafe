// Solids from their boundary: winding numbers, closest points and distances, the offset
// surface the sources live on, and the specific statuses for boundaries that do not bound a
// solid.
#include <doctest.h>

#include "volume_fixtures.h"

#include "core/numbers.h"
#include "mesh/geometry.h"
#include "volume/offset_surface.h"
#include "volume/solid.h"
#include "location/triangle_tree.h"

#include <cmath>
#include <functional>
#include <string>

using namespace smap;
using namespace smap::volume;
using namespace smap::location;
using namespace smap::test::volume;
using smap::test::status_of;

namespace {


}  // namespace

TEST_SUITE("volume") {

TEST_CASE("a triangle spanning an octant subtends an eighth of the sphere") {
    // Seen from the origin, the triangle (e_x, e_y, e_z) covers one octant: 4 pi / 8. Its normal
    // (1, 1, 1) points away from the origin, so the origin is behind it: positive.
    const double omega = triangle_solid_angle(Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3::Zero());
    CHECK(omega == doctest::Approx(kPi / 2).epsilon(1e-14));
    CHECK(triangle_solid_angle(Vec3(1, 0, 0), Vec3(0, 0, 1), Vec3(0, 1, 0), Vec3::Zero()) ==
          doctest::Approx(-kPi / 2).epsilon(1e-14));
}

TEST_CASE("closest points on triangles and through the tree agree with brute force") {
    const Mesh m = make_icosphere(1.0, 2);
    const TriangleTree tree(m.positions, m.faces);
    Random random(5);
    for (int i = 0; i < 200; ++i) {
        const Vec3 q = 3.0 * Vec3{random.uniform() - 0.5, random.uniform() - 0.5, random.uniform() - 0.5};
        double best = 1e300;
        for (const Face& f : m.faces)
            best = std::min(best, (closest_point_on_triangle(q, m.positions[size_t(f[0])], m.positions[size_t(f[1])],
                                                             m.positions[size_t(f[2])]) - q).norm());
        CHECK(tree.closest(q).distance == doctest::Approx(best).epsilon(1e-12));
    }
    // Vertex, edge and face regions of one triangle.
    const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    CHECK((closest_point_on_triangle(Vec3(-1, -1, 2), a, b, c) - a).norm() < 1e-15);
    CHECK((closest_point_on_triangle(Vec3(0.5, -2, 1), a, b, c) - Vec3(0.5, 0, 0)).norm() < 1e-15);
    CHECK((closest_point_on_triangle(Vec3(0.2, 0.3, 5), a, b, c) - Vec3(0.2, 0.3, 0)).norm() < 1e-15);
    CHECK(tree.closest(Vec3(5, 0, 0), 1.0).face == -1);  // nothing within the radius
}

TEST_CASE("winding numbers are one inside, zero outside, and survive a hole in the surface") {
    const Mesh m = make_icosphere(1.0, 3);
    const TriangleTree tree(m.positions, m.faces);
    Mesh holed = m;
    holed.faces.erase(holed.faces.begin() + 100, holed.faces.begin() + 104);  // a gap of four faces
    const TriangleTree holed_tree(holed.positions, holed.faces);
    Random random(3);
    for (int i = 0; i < 300; ++i) {
        const Vec3 q = 2.4 * Vec3{random.uniform() - 0.5, random.uniform() - 0.5, random.uniform() - 0.5};
        const double r = q.norm();
        if (std::abs(r - 1.0) < 0.05) continue;  // the polyhedron is not quite the sphere
        const double expected = r < 1.0 ? 1.0 : 0.0;
        CHECK(tree.winding_number_exact(q) == doctest::Approx(expected).epsilon(1e-12));
        // The dipole approximation: error well below the 1/2 threshold (at most 0.03 here).
        CHECK(std::abs(tree.winding_number(q) - expected) < 0.05);
        // Four missing faces change w by their solid angle only: far below 1/2 away from the hole.
        CHECK((holed_tree.winding_number(q) > 0.5) == (r < 1.0));
    }
}

TEST_CASE("a solid knows its volume, its inside and its signed distance") {
    const Solid ball(make_icosphere(1.0, 3));
    // The inscribed polyhedron's volume is slightly below the ball's.
    CHECK(ball.volume() < 4.0 * kPi / 3.0);
    CHECK(ball.volume() > 0.98 * 4.0 * kPi / 3.0);
    CHECK(ball.component_count() == 1);
    CHECK(ball.contains(Vec3(0.1, 0.2, 0.3)));
    CHECK_FALSE(ball.contains(Vec3(1.1, 0, 0)));
    CHECK(ball.signed_distance(Vec3(0, 0, 2)) == doctest::Approx(1.0).epsilon(1e-2));
    CHECK(ball.signed_distance(Vec3(0, 0, 0)) == doctest::Approx(-1.0).epsilon(1e-2));
    const Solid shell(hollow_sphere(1.0, 0.5, 3, 2));
    CHECK(shell.component_count() == 2);
    CHECK(shell.volume() == doctest::Approx(ball.volume() - Solid(make_icosphere(0.5, 2)).volume()).epsilon(1e-12));
    CHECK_FALSE(shell.contains(Vec3(0, 0, 0)));  // the cavity
    CHECK(shell.contains(Vec3(0.75, 0, 0)));
}

TEST_CASE("boundaries that do not bound a solid get specific statuses") {
    std::string message;
    Mesh open = make_icosphere(1.0, 2);
    open.faces.pop_back();
    CHECK(status_of([&] { Solid s(open); }, &message) == SMAP_ERROR_WRONG_TOPOLOGY);
    CHECK(message.find("not closed") != std::string::npos);

    Mesh one_flipped = make_icosphere(1.0, 2);
    std::swap(one_flipped.faces[7][1], one_flipped.faces[7][2]);
    CHECK(status_of([&] { Solid s(one_flipped); }) == SMAP_ERROR_INCONSISTENT_ORIENTATION);

    CHECK(status_of([&] { Solid s(flipped(make_icosphere(1.0, 2))); }, &message) ==
          SMAP_ERROR_INCONSISTENT_ORIENTATION);
    CHECK(message.find("inward") != std::string::npos);

    Mesh nested = make_icosphere(1.0, 2);
    append_mesh(nested, make_icosphere(0.5, 1));  // inner sphere not reversed
    CHECK(status_of([&] { Solid s(nested); }, &message) == SMAP_ERROR_INCONSISTENT_ORIENTATION);
    CHECK(message.find("component 1") != std::string::npos);

    Mesh empty;
    CHECK(status_of([&] { Solid s(empty); }) == SMAP_ERROR_EMPTY_MESH);
}

TEST_CASE("offset surface points lie outside the solid near the offset distance") {
    const Solid ball(make_icosphere(1.0, 2));
    const double d = 0.3;
    const OffsetSurface offset = offset_surface(ball, d);
    CHECK(offset.component_count == 1);
    REQUIRE(offset.mesh.vertex_count() > 100);
    for (const Vec3& p : offset.mesh.positions) {
        // Marching tetrahedra on cells of d / 2 with linear interpolation: the crossing can be off
        // by a fraction of a cell, never inside the solid (see offset_surface.h).
        const double distance = ball.tree().closest(p).distance;
        CHECK(distance > (1.0 - std::sqrt(3.0) / 2.0) * d);
        CHECK(distance < d + 0.5 * d);
        CHECK_FALSE(ball.contains(p));
    }
    // A hollow solid's offset has a second component inside the cavity.
    const Solid shell(hollow_sphere(1.0, 0.6, 2, 2));
    const OffsetSurface both = offset_surface(shell, 0.2);
    CHECK(both.component_count == 2);
    CHECK(status_of([&] { offset_surface(ball, 1e-4); }) == SMAP_ERROR_INVALID_ARGUMENT);
    CHECK(status_of([&] { offset_surface(ball, -1.0); }) == SMAP_ERROR_INVALID_ARGUMENT);
}

}  // TEST_SUITE
