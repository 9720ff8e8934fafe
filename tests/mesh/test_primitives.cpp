// Primitives: topology at several resolutions, validity, geometry against closed forms, triangle
// shape, orientation, and freedom from self-intersection of the genus-g surfaces.
#include <doctest.h>

#include "core/error.h"
#include "core/numbers.h"
#include "mesh/connectivity.h"
#include "mesh/geometry.h"
#include "mesh/primitives.h"
#include "mesh/topology_summary.h"
#include "mesh/validation.h"
#include "test_support.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

namespace {

using namespace smap;
using smap::test::signed_volume;


TopologySummary checked_topology(const Mesh& mesh) {
    const auto problems = validate(mesh);
    CHECK_MESSAGE(problems.empty(), mesh.name << ": " << (problems.empty() ? "" : problems[0].message));
    return summarize_topology(mesh, Connectivity(mesh));
}

double area(const Mesh& mesh) {
    double sum = 0.0;
    for (const Face& f : mesh.faces) {
        const Vec3& a = mesh.positions[size_t(f[0])];
        sum += 0.5 * (mesh.positions[size_t(f[1])] - a).cross(mesh.positions[size_t(f[2])] - a).norm();
    }
    return sum;
}

Vec3 face_normal(const Mesh& mesh, int f) {
    const Face& t = mesh.faces[size_t(f)];
    const Vec3& a = mesh.positions[size_t(t[0])];
    return (mesh.positions[size_t(t[1])] - a).cross(mesh.positions[size_t(t[2])] - a);
}

struct AngleRange {
    double min = 180.0, max = 0.0;  // degrees
};

AngleRange angle_range(const Mesh& mesh) {
    AngleRange r;
    for (const Face& f : mesh.faces)
        for (int k = 0; k < 3; ++k) {
            const Vec3& p = mesh.positions[size_t(f[size_t(k)])];
            const Vec3 u = mesh.positions[size_t(f[size_t((k + 1) % 3)])] - p;
            const Vec3 v = mesh.positions[size_t(f[size_t((k + 2) % 3)])] - p;
            const double angle = std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / kPi;
            r.min = std::min(r.min, angle);
            r.max = std::max(r.max, angle);
        }
    return r;
}

double relative_error(double value, double exact) { return std::abs(value - exact) / exact; }

struct Expected {
    long chi;
    int boundary_loops;
};

void check_topology(const Mesh& mesh, Expected expected) {
    INFO(mesh.name << " with " << mesh.vertex_count() << " vertices");
    const TopologySummary s = checked_topology(mesh);
    CHECK(s.component_count == 1);
    CHECK(s.isolated_vertex_count == 0);
    CHECK(s.euler_characteristic == expected.chi);
    CHECK(s.boundary_loop_count == expected.boundary_loops);
    CHECK(s.genus == (2 - expected.chi - expected.boundary_loops) / 2);
}

// --- exact-enough triangle/triangle intersection for the self-intersection test -------------

double orient(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) { return (b - a).dot((c - a).cross(d - a)); }

bool segment_crosses_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
    const double sp = orient(a, b, c, p), sq = orient(a, b, c, q);
    if ((sp > 0) == (sq > 0) || sp == 0.0 || sq == 0.0) return false;
    const double s1 = orient(p, q, a, b), s2 = orient(p, q, b, c), s3 = orient(p, q, c, a);
    return (s1 > 0 && s2 > 0 && s3 > 0) || (s1 < 0 && s2 < 0 && s3 < 0);
}

// Two triangles in general position intersect exactly when an edge of one crosses the other.
bool triangles_intersect(const Mesh& mesh, const Face& s, const Face& t) {
    auto P = [&](int v) -> const Vec3& { return mesh.positions[size_t(v)]; };
    for (int k = 0; k < 3; ++k) {
        if (segment_crosses_triangle(P(s[size_t(k)]), P(s[size_t((k + 1) % 3)]), P(t[0]), P(t[1]), P(t[2]))) return true;
        if (segment_crosses_triangle(P(t[size_t(k)]), P(t[size_t((k + 1) % 3)]), P(s[0]), P(s[1]), P(s[2]))) return true;
    }
    return false;
}

// Pairs of faces sharing no vertex that intersect, found through a uniform grid of cells as
// large as the largest face, so each face overlaps at most 8 cells.
int count_self_intersections(const Mesh& mesh) {
    std::vector<Eigen::AlignedBox3d> boxes;
    double cell = 0.0;
    for (const Face& f : mesh.faces) {
        Eigen::AlignedBox3d box;
        for (int v : f) box.extend(mesh.positions[size_t(v)]);
        cell = std::max(cell, box.sizes().maxCoeff());
        boxes.push_back(box);
    }
    // 64-bit arithmetic throughout: `long` is 32 bits under WebAssembly.
    auto key = [](int64_t i, int64_t j, int64_t k) {
        return (uint64_t(i) * 73856093u) ^ (uint64_t(j) * 19349663u) ^ (uint64_t(k) * 83492791u);
    };
    auto cell_of = [&](double x) { return int64_t(std::floor(x / cell)); };
    std::unordered_map<uint64_t, std::vector<int>> grid;
    for (int f = 0; f < mesh.face_count(); ++f) {
        const auto& b = boxes[size_t(f)];
        for (int64_t i = cell_of(b.min().x()); i <= cell_of(b.max().x()); ++i)
            for (int64_t j = cell_of(b.min().y()); j <= cell_of(b.max().y()); ++j)
                for (int64_t k = cell_of(b.min().z()); k <= cell_of(b.max().z()); ++k) grid[key(i, j, k)].push_back(f);
    }
    int hits = 0;
    std::vector<int> last_tested(mesh.faces.size(), -1);
    for (int f = 0; f < mesh.face_count(); ++f) {
        const auto& b = boxes[size_t(f)];
        const Face& s = mesh.faces[size_t(f)];
        for (int64_t i = cell_of(b.min().x()); i <= cell_of(b.max().x()); ++i)
            for (int64_t j = cell_of(b.min().y()); j <= cell_of(b.max().y()); ++j)
                for (int64_t k = cell_of(b.min().z()); k <= cell_of(b.max().z()); ++k)
                    for (int g : grid[key(i, j, k)]) {
                        if (g <= f || last_tested[size_t(g)] == f) continue;
                        last_tested[size_t(g)] = f;
                        const Face& t = mesh.faces[size_t(g)];
                        const bool share = std::any_of(s.begin(), s.end(), [&](int v) {
                            return v == t[0] || v == t[1] || v == t[2];
                        });
                        if (!share && boxes[size_t(g)].intersects(b) && triangles_intersect(mesh, s, t)) ++hits;
                    }
    }
    return hits;
}

// Largest angle (degrees) between the normals of two faces sharing an edge.
double largest_normal_turn(const Mesh& mesh) {
    const Connectivity c(mesh);
    double smallest_cos = 1.0;
    for (int h = 0; h < c.halfedge_count(); ++h) {
        const int o = c.opposite(h);
        if (o < h) continue;
        smallest_cos = std::min(smallest_cos, face_normal(mesh, h / 3).normalized().dot(face_normal(mesh, o / 3).normalized()));
    }
    return std::acos(smallest_cos) * 180.0 / kPi;
}

// `needle` is the start of the message that names the parameter ("radius must").
void check_invalid(const std::function<void()>& make, const std::string& needle) {
    INFO("expected an error containing '" << needle << "'");
    try {
        make();
        FAIL("no error thrown");
    } catch (const Error& e) {
        CHECK(e.status() == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(std::string(e.what()).find(needle) != std::string::npos);
    }
}

}  // namespace

TEST_SUITE("primitives") {

TEST_CASE("every_primitive_is_valid_with_the_euler_characteristic_of_its_shape_at_three_resolutions") {
    for (int n : {8, 16, 33}) {
        check_topology(make_uv_sphere(1.5, n), {2, 0});
        check_topology(make_disk(1.0, n), {1, 1});
        check_topology(make_annulus(0.25, 1.0, n), {0, 2});
        check_topology(make_rectangle(2.0, 1.0, n), {1, 1});
        check_topology(make_cylinder(0.5, 2.0, n), {0, 2});
        check_topology(make_torus(1.0, 0.3, n), {0, 0});
    }
    for (int s : {0, 2, 4}) check_topology(make_icosphere(1.0, s), {2, 0});
    // Coarser ellipsoids all use the coarsest grid that resolves the smallest semi-axis.
    for (int n : {40, 64, 100}) check_topology(make_ellipsoid(1.2, 1.0, 0.8, n), {2, 0});
    check_topology(make_ellipsoid(3.0, 1.0, 0.2, 3), {2, 0});
    // The smallest resolutions the constructions accept still give the right shape.
    check_topology(make_uv_sphere(1.0, 3), {2, 0});
    check_topology(make_disk(1.0, 3), {1, 1});
    check_topology(make_annulus(0.5, 1.0, 3), {0, 2});
    check_topology(make_annulus(0.95, 1.0, 8), {0, 2});
    check_topology(make_cylinder(1.0, 0.1, 3), {0, 2});
    check_topology(make_torus(1.0, 0.1, 3), {0, 0});
}

TEST_CASE("genus_surfaces_have_genus_g_at_three_resolutions") {
    for (int g = 2; g <= 5; ++g)
        for (int n : {30, 40, 52}) {
            const Mesh mesh = make_genus_surface(g, n);
            check_topology(mesh, {2 - 2 * long(g), 0});
        }
    check_topology(make_genus_surface(1, 30), {0, 0});
    check_topology(make_genus_surface(64, 3), {-126, 0});
}

TEST_CASE("ring_chains_have_the_genus_of_their_ring_count_and_reject_bad_rings") {
    // The demo samples' shapes (smap make-samples) and a one-ring chain, which is a torus.
    check_topology(make_ring_chain_surface({{0.0, 0.0, 1.0}}, 0.4, 30), {0, 0});
    check_topology(make_ring_chain_surface({{-0.9, 0.0, 1.0}, {0.85, 0.0, 0.8}}, 0.45, 40), {-2, 0});
    check_topology(make_ring_chain_surface({{-1.65, 0.25, 0.95}, {0.0, -0.05, 0.75}, {1.6, 0.2, 0.95}}, 0.42, 46),
                   {-4, 0});
    // Rings of other sizes make another shape, not a copy: the bounding boxes differ.
    const Mesh a = make_ring_chain_surface({{-0.9, 0.0, 1.0}, {0.85, 0.0, 0.8}}, 0.45, 40);
    const Mesh b = make_ring_chain_surface({{-0.85, -0.3, 0.75}, {0.85, 0.3, 1.15}}, 0.5, 46);
    const BoundingBox box_a = bounding_box(a), box_b = bounding_box(b);
    CHECK((box_a.max - box_b.max).norm() > 0.2);
    CHECK_THROWS_WITH_AS(make_ring_chain_surface({{0.0, 0.0, 0.3}}, 0.4, 30), doctest::Contains("tube_radius"), Error);
    CHECK_THROWS_WITH_AS(make_ring_chain_surface({}, 0.4, 30), doctest::Contains("rings"), Error);
    // Rings that do not meet give two pieces, not the promised genus.
    CHECK_THROWS_AS(make_ring_chain_surface({{-3.0, 0.0, 1.0}, {3.0, 0.0, 1.0}}, 0.4, 20), Error);
}

TEST_CASE("open_primitives_have_the_boundary_of_their_shape") {
    // Disk and rectangle: one loop; its vertices are exactly those on the rim or the sides.
    const Mesh disk = make_disk(2.0, 40);
    const Connectivity dc(disk);
    const auto disk_loops = dc.boundary_vertex_loops();
    REQUIRE(disk_loops.size() == 1);
    CHECK(disk_loops[0].size() == 40);
    for (int v : disk_loops[0]) CHECK(disk.positions[size_t(v)].norm() == doctest::Approx(2.0).epsilon(1e-12));
    for (int n : {32, 64, 65}) {  // an even and an odd number of rings
        const Mesh d = make_disk(2.0, n);
        const bool on_axis = std::any_of(d.positions.begin(), d.positions.end(),
                                         [](const Vec3& p) { return (p - Vec3(2.0, 0.0, 0.0)).norm() < 1e-12; });
        CHECK_MESSAGE(on_axis, "no boundary vertex at (radius, 0, 0) for resolution " << n);
        CHECK(d.positions[0].norm() == 0.0);
    }
    // Counter-clockwise seen from +z: positive shoelace area.
    double twice_area = 0.0;
    for (size_t i = 0; i < disk_loops[0].size(); ++i) {
        const Vec3& p = disk.positions[size_t(disk_loops[0][i])];
        const Vec3& q = disk.positions[size_t(disk_loops[0][(i + 1) % disk_loops[0].size()])];
        twice_area += p.x() * q.y() - p.y() * q.x();
    }
    CHECK(twice_area > 0.0);

    const Mesh annulus = make_annulus(0.5, 2.0, 24);
    const auto annulus_loops = Connectivity(annulus).boundary_vertex_loops();
    REQUIRE(annulus_loops.size() == 2);
    std::vector<double> radii;
    for (const auto& loop : annulus_loops) {
        const double r = annulus.positions[size_t(loop[0])].norm();
        for (int v : loop) CHECK(annulus.positions[size_t(v)].norm() == doctest::Approx(r).epsilon(1e-12));
        radii.push_back(r);
    }
    std::sort(radii.begin(), radii.end());
    CHECK(radii[0] == doctest::Approx(0.5).epsilon(1e-12).scale(0));
    CHECK(radii[1] == doctest::Approx(2.0).epsilon(1e-12));

    const Mesh cylinder = make_cylinder(1.0, 3.0, 20);
    const auto cylinder_loops = Connectivity(cylinder).boundary_vertex_loops();
    REQUIRE(cylinder_loops.size() == 2);
    for (const auto& loop : cylinder_loops) {
        CHECK(loop.size() == 20);
        const double z = cylinder.positions[size_t(loop[0])].z();
        CHECK((std::abs(z) < 1e-12 || std::abs(z - 3.0) < 1e-12));
        for (int v : loop) CHECK(cylinder.positions[size_t(v)].z() == doctest::Approx(z));
    }
}

TEST_CASE("planar_primitives_face_plus_z_and_tile_their_polygon_exactly") {
    // Every triangle of a planar primitive lies in the polygon with counter-clockwise order, so
    // the areas add up to the polygon's area up to rounding.
    for (int n : {3, 7, 40}) {
        const Mesh disk = make_disk(1.5, n);
        const Mesh annulus = make_annulus(0.3, 1.5, n);
        for (const Mesh* m : {&disk, &annulus})
            for (int f = 0; f < m->face_count(); ++f) CHECK(face_normal(*m, f).z() > 0.0);
        const double polygon = 0.5 * n * std::sin(2.0 * kPi / n);  // area of the regular n-gon of radius 1
        CHECK(area(disk) == doctest::Approx(polygon * 1.5 * 1.5).epsilon(1e-12));
        CHECK(area(annulus) == doctest::Approx(polygon * (1.5 * 1.5 - 0.3 * 0.3)).epsilon(1e-12));
    }
    const Mesh rectangle = make_rectangle(3.0, 1.0, 12);
    for (int f = 0; f < rectangle.face_count(); ++f) CHECK(face_normal(rectangle, f).z() > 0.0);
    CHECK(area(rectangle) == doctest::Approx(3.0).epsilon(1e-13));
    // Near-square cells: 12 columns over a width of 3 means 4 rows over a height of 1.
    CHECK(rectangle.vertex_count() == 13 * 5);
}

TEST_CASE("annulus_area_converges_to_pi_r2_squared_minus_r1_squared") {
    const double exact = kPi * (1.0 * 1.0 - 0.2 * 0.2);
    double previous = 1.0;
    for (int n : {16, 32, 64}) {
        const double error = relative_error(area(make_annulus(0.2, 1.0, n)), exact);
        // Inscribed n-gons lose 1 - sin(2 pi / n) / (2 pi / n) ~ (2 pi / n)^2 / 6 of the area.
        const double x = 2.0 * kPi / n;
        CHECK(error == doctest::Approx(1.0 - std::sin(x) / x).epsilon(1e-9));
        CHECK(error < previous);
        previous = error;
    }
}

TEST_CASE("annulus_ring_count_grows_with_the_log_of_the_radius_ratio") {
    // Rings are one equilateral height apart in log-radius, so bands ~ n ln(r2 / r1) / (sqrt(3) pi).
    const int n = 48;
    auto bands = [&](double ratio) { return make_annulus(1.0, ratio, n).vertex_count() / n - 1; };
    const double per_log = n / (std::sqrt(3.0) * kPi);
    for (double ratio : {2.0, 10.0, 1000.0}) CHECK(std::abs(bands(ratio) - per_log * std::log(ratio)) <= 0.5);
    CHECK(angle_range(make_annulus(1.0, 1000.0, n)).min > 50.0);
}

TEST_CASE("uv_sphere_and_icosphere_area_and_volume_converge_to_the_round_sphere") {
    const double r = 1.3;
    const double exact_area = 4.0 * kPi * r * r, exact_volume = 4.0 / 3.0 * kPi * r * r * r;
    double previous_area = 1.0, previous_volume = 1.0;
    for (int n : {16, 32, 64}) {
        const Mesh mesh = make_uv_sphere(r, n);
        const double ea = relative_error(area(mesh), exact_area), ev = relative_error(signed_volume(mesh), exact_volume);
        // An inscribed polyhedron with edges of angle about 2 pi / n falls short by O(n^-2).
        const double bound = 2.0 * std::pow(2.0 * kPi / n, 2);
        CHECK(signed_volume(mesh) > 0.0);
        CHECK(ea < bound);
        CHECK(ev < bound);
        CHECK(ea < 0.3 * previous_area);
        CHECK(ev < 0.3 * previous_volume);
        previous_area = ea;
        previous_volume = ev;
    }
    previous_area = previous_volume = 1.0;
    for (int s : {2, 3, 4}) {
        const Mesh mesh = make_icosphere(r, s);
        CHECK(mesh.vertex_count() == 10 * (1 << (2 * s)) + 2);
        for (const Vec3& p : mesh.positions) CHECK(p.norm() == doctest::Approx(r).epsilon(1e-12));
        const double ea = relative_error(area(mesh), exact_area), ev = relative_error(signed_volume(mesh), exact_volume);
        CHECK(signed_volume(mesh) > 0.0);
        CHECK(ea < 0.3 * previous_area);  // halving the edges quarters the error
        CHECK(ev < 0.3 * previous_volume);
        previous_area = ea;
        previous_volume = ev;
    }
    CHECK(previous_area < 2e-3);
}

TEST_CASE("ellipsoid_volume_and_spheroid_area_converge_to_closed_forms") {
    const double a = 2.0, b = 1.2, c = 0.7;
    double previous = 1.0;
    for (int n : {48, 96, 192}) {
        const Mesh mesh = make_ellipsoid(a, b, c, n);
        const double error = relative_error(signed_volume(mesh), 4.0 / 3.0 * kPi * a * b * c);
        CHECK(signed_volume(mesh) > 0.0);
        CHECK(error < 0.5 * previous);
        previous = error;
        // Vertices lie on the ellipsoid to Newton accuracy.
        for (const Vec3& p : mesh.positions) CHECK(std::abs(p.cwiseQuotient(Vec3(a, b, c)).norm() - 1.0) < 1e-9);
    }
    CHECK(previous < 5e-3);
    // Oblate spheroid (a = b = 2, c = 1): A = 2 pi a^2 (1 + (1 - e^2) atanh(e) / e).
    const double e = std::sqrt(1.0 - 0.25);
    const double exact = 2.0 * kPi * 4.0 * (1.0 + (1.0 - e * e) * std::atanh(e) / e);
    CHECK(relative_error(area(make_ellipsoid(2.0, 2.0, 1.0, 96)), exact) < 5e-3);
}

TEST_CASE("torus_area_and_volume_converge_to_pappus") {
    const double R = 2.0, r = 0.6;
    const double exact_area = 4.0 * kPi * kPi * R * r, exact_volume = 2.0 * kPi * kPi * R * r * r;
    double previous_area = 1.0, previous_volume = 1.0;
    for (int n : {16, 32, 64}) {
        const Mesh mesh = make_torus(R, r, n);
        const double ea = relative_error(area(mesh), exact_area), ev = relative_error(signed_volume(mesh), exact_volume);
        CHECK(signed_volume(mesh) > 0.0);
        CHECK(ea < 0.5 * previous_area);
        CHECK(ev < 0.5 * previous_volume);
        previous_area = ea;
        previous_volume = ev;
        for (const Vec3& p : mesh.positions) {
            const double q = std::hypot(p.x(), p.y()) - R;
            CHECK(std::hypot(q, p.z()) == doctest::Approx(r).epsilon(1e-12));
        }
    }
    CHECK(previous_area < 0.01);
}

TEST_CASE("torus_minor_ring_count_is_proportional_to_r_over_R") {
    // Doubling r doubles the minor rings; the vertices per ring average resolution either way.
    const Mesh thin = make_torus(1.0, 0.2, 60), thick = make_torus(1.0, 0.4, 60);
    CHECK(double(thick.vertex_count()) / thin.vertex_count() == doctest::Approx(2.0).epsilon(0.15));
    CHECK(angle_range(thin).min > 35.0);
    CHECK(angle_range(thick).min > 35.0);
}

TEST_CASE("cylinder_area_converges_to_two_pi_rho_h_and_faces_point_outward") {
    const double rho = 0.8, h = 2.5, exact = 2.0 * kPi * rho * h;
    double previous = 1.0;
    for (int n : {12, 24, 48}) {
        const Mesh mesh = make_cylinder(rho, h, n);
        const double error = relative_error(area(mesh), exact);
        CHECK(error < 0.5 * previous);
        previous = error;
        for (int f = 0; f < mesh.face_count(); ++f) {
            const Face& t = mesh.faces[size_t(f)];
            const Vec3 centre = (mesh.positions[size_t(t[0])] + mesh.positions[size_t(t[1])] + mesh.positions[size_t(t[2])]) / 3.0;
            CHECK(face_normal(mesh, f).dot(Vec3(centre.x(), centre.y(), 0.0)) > 0.0);
        }
        CHECK(angle_range(mesh).min > 50.0);
    }
    CHECK(previous < 0.01);
}

TEST_CASE("ring_based_primitives_have_near_equilateral_triangles") {
    // Measured minima: disk 39 (36 at 200), annulus 54, cylinder 59, torus 40, icosphere 54,
    // ellipsoid 27 degrees.
    CHECK(angle_range(make_disk(1.0, 32)).min > 35.0);
    CHECK(angle_range(make_disk(1.0, 200)).min > 30.0);
    CHECK(angle_range(make_annulus(0.3, 1.0, 32)).min > 50.0);
    CHECK(angle_range(make_cylinder(1.0, 2.0, 32)).min > 55.0);
    CHECK(angle_range(make_torus(1.0, 0.4, 32)).min > 35.0);
    CHECK(angle_range(make_icosphere(1.0, 4)).min > 50.0);
    CHECK(angle_range(make_ellipsoid(2.0, 1.0, 0.5, 48)).min > 20.0);
}

TEST_CASE("genus_surfaces_enclose_positive_volume_with_well_shaped_triangles") {
    std::vector<double> volumes;
    for (int g = 1; g <= 5; ++g) {
        const Mesh mesh = make_genus_surface(g, 40);
        INFO("genus " << g);
        const double volume = signed_volume(mesh);
        CHECK(volume > 0.0);
        volumes.push_back(volume);
        const AngleRange angles = angle_range(mesh);
        CHECK(angles.min > 20.0);   // measured 24-30 at resolutions 30-265
        CHECK(angles.max < 130.0);  // measured 100-116
    }
    // Genus 1 is a single torus (R = 1, r = 0.5): volume 2 pi^2 R r^2, less an inscribed
    // polyhedron's O(h^2) shortfall. The blend only adds material, at most a shell of k / 6
    // = 0.05 around each tube, so a surface of g tori encloses at most g 2 pi^2 (0.55)^2.
    CHECK(relative_error(volumes[0], 2.0 * kPi * kPi * 0.25) < 0.02);
    for (int g = 2; g <= 5; ++g) {
        CHECK(volumes[size_t(g - 1)] < g * 2.0 * kPi * kPi * 0.55 * 0.55);
        // Inner handles are translates of each other: every added handle adds the same volume.
        const double step = volumes[size_t(g - 1)] - volumes[size_t(g - 2)];
        CHECK(step == doctest::Approx(volumes[1] - volumes[0]).epsilon(0.02));
    }
}

TEST_CASE("genus_surface_has_no_self_intersection_and_no_folds") {
    for (int n : {30, 48}) {
        const Mesh mesh = make_genus_surface(3, n);
        INFO("resolution " << n << ", " << mesh.face_count() << " faces");
        CHECK(count_self_intersections(mesh) == 0);
        CHECK(largest_normal_turn(mesh) < 60.0);  // measured 49 at 30, 34 at 48
    }
}

TEST_CASE("self_intersection_check_finds_a_pushed_through_vertex") {
    // The check itself must be able to fail: push one vertex through the opposite wall.
    Mesh mesh = make_genus_surface(2, 30);
    int top = 0;
    for (int v = 0; v < mesh.vertex_count(); ++v)
        if (mesh.positions[size_t(v)].z() > mesh.positions[size_t(top)].z()) top = v;
    mesh.positions[size_t(top)].z() = -2.0;
    CHECK(count_self_intersections(mesh) > 0);
}

TEST_CASE("genus_surface_vertex_count_grows_with_the_square_of_resolution") {
    const int v1 = make_genus_surface(3, 48).vertex_count();
    const int v2 = make_genus_surface(3, 96).vertex_count();
    CHECK(double(v2) / v1 == doctest::Approx(4.0).epsilon(0.15));
    // The documented density: about 0.5 g resolution^2.
    CHECK(double(v2) / (3.0 * 96 * 96) == doctest::Approx(0.5).epsilon(0.15).scale(0));
}

TEST_CASE("primitives_are_deterministic") {
    const Mesh a = make_genus_surface(2, 36), b = make_genus_surface(2, 36);
    REQUIRE(a.vertex_count() == b.vertex_count());
    CHECK(a.faces == b.faces);
    bool same = true;
    for (size_t v = 0; v < a.positions.size(); ++v) same = same && a.positions[v] == b.positions[v];
    CHECK(same);
    const Mesh e1 = make_ellipsoid(1.0, 2.0, 3.0, 20), e2 = make_ellipsoid(1.0, 2.0, 3.0, 20);
    CHECK(e1.faces == e2.faces);
}

TEST_CASE("genus_surface_honours_cancellation") {
    int calls = 0;
    auto cancel_on_third = [](void* user, double) -> int { return ++*static_cast<int*>(user) >= 3; };
    try {
        make_genus_surface(3, 60, Progress(cancel_on_third, &calls));
        FAIL("not cancelled");
    } catch (const Error& e) {
        CHECK(e.status() == SMAP_ERROR_CANCELLED);
    }
    CHECK(calls == 3);
}

TEST_CASE("invalid_parameters_are_rejected_naming_the_parameter") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (double bad : {0.0, -1.0, nan, inf}) {
        check_invalid([&] { make_uv_sphere(bad, 8); }, "radius must");
        check_invalid([&] { make_icosphere(bad, 2); }, "radius must");
        check_invalid([&] { make_ellipsoid(1.0, bad, 1.0, 8); }, "b must");
        check_invalid([&] { make_disk(bad, 8); }, "radius must");
        check_invalid([&] { make_annulus(bad, 1.0, 8); }, "inner_radius must");
        check_invalid([&] { make_annulus(0.5, bad, 8); }, "outer_radius must");
        check_invalid([&] { make_rectangle(1.0, bad, 8); }, "height must");
        check_invalid([&] { make_cylinder(bad, 1.0, 8); }, "radius must");
        check_invalid([&] { make_cylinder(1.0, bad, 8); }, "height must");
        check_invalid([&] { make_torus(bad, 0.5, 8); }, "major_radius must");
        check_invalid([&] { make_torus(1.0, bad, 8); }, "minor_radius must");
    }
    check_invalid([] { make_torus(1.0, 1.0, 8); }, "minor_radius (1) must be less than major_radius");
    check_invalid([] { make_annulus(2.0, 1.0, 8); }, "inner_radius (2) must be less than outer_radius");
    check_invalid([] { make_annulus(1.0, 1.0, 8); }, "inner_radius (1) must be less than outer_radius");
    check_invalid([] { make_uv_sphere(1.0, 2); }, "resolution must");
    check_invalid([] { make_disk(1.0, -5); }, "resolution must");
    check_invalid([] { make_torus(1.0, 0.5, 2); }, "resolution must");
    check_invalid([] { make_genus_surface(3, 2); }, "resolution must");
    check_invalid([] { make_icosphere(1.0, -1); }, "subdivisions must");
    check_invalid([] { make_icosphere(1.0, 9); }, "subdivisions must");
    check_invalid([] { make_genus_surface(0, 32); }, "genus must");
    check_invalid([] { make_genus_surface(65, 32); }, "genus must");
    // Sizes that would need gigabytes are refused up front, not attempted.
    check_invalid([] { make_annulus(1e-300, 1.0, 100000); }, "annulus would have");
    check_invalid([] { make_uv_sphere(1.0, 1 << 20); }, "uv sphere would have");
}

}  // TEST_SUITE
