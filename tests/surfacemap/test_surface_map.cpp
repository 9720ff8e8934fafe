// Surface maps between genus-0 meshes: point location, Moebius fits, alignment, and the map's
// defining properties (identity, round trip, no flips, exact landmarks).
#include <doctest.h>

#include "test_support.h"

#include "apps/sample_models.h"
#include "core/error.h"
#include "core/numbers.h"
#include "mesh/geometry.h"
#include "mesh/predicates.h"
#include "mesh/primitives.h"
#include "surfacemap/alignment.h"
#include "surfacemap/genus0_map.h"
#include "surfacemap/map_json.h"
#include "surfacemap/map_quality.h"
#include "surfacemap/moebius.h"
#include "location/sphere_locator.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>
#include <memory>
#include <random>

using namespace smap;
using namespace smap::surfacemap;
using smap::location::SphereLocator;

namespace {

using smap::test::shared_mesh;

std::vector<Vec3> unit_directions(const Mesh& mesh) {
    std::vector<Vec3> d;
    for (const Vec3& p : mesh.positions) d.push_back(p.normalized());
    return d;
}

double max_vertex_error(const Mesh& a, const std::vector<Vec3>& b) {
    double worst = 0.0;
    for (size_t v = 0; v < b.size(); ++v) worst = std::max(worst, (a.positions[v] - b[v]).norm());
    return worst;
}

Mesh bumpy_sphere(int cells) { return apps::make_cube_sphere(cells, apps::bumpy_radius); }

}  // namespace

TEST_SUITE("surfacemap") {

TEST_CASE("sphere_locator_recovers_barycentric_coordinates_of_interpolated_points") {
    // Fine (gridded) and coarse (icosahedron: every triangle on the wide list) sphere meshes.
    for (int level : {0, 3}) {
        const Mesh sphere = make_icosphere(1.0, level);
        const std::vector<Vec3> dirs = unit_directions(sphere);
        const SphereLocator locator(dirs, sphere.faces);
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> uniform(0.02, 1.0);
        double worst = 0.0;
        int wrong_face = 0;
        for (int i = 0; i < 2000; ++i) {
            const int f = int(rng() % sphere.faces.size());
            Vec3 b{uniform(rng), uniform(rng), uniform(rng)};
            b /= b.sum();
            const Location l = locator.locate(interpolate(dirs, sphere.faces[size_t(f)], b).normalized());
            CHECK(l.inside);
            if (l.point.face != f) ++wrong_face;
            else worst = std::max(worst, (l.point.bary - b).cwiseAbs().maxCoeff());
        }
        // Interior points (every coordinate >= 0.02 / 3) belong to their face only; the central
        // projection inverts the normalized interpolation exactly, so only rounding remains.
        CHECK(wrong_face == 0);
        CHECK(worst < 1e-12);
    }
}

TEST_CASE("sphere_locator_is_exact_on_a_sphere_map_that_squeezes_a_hemisphere_to_edges_of_1e-8") {
    // The Moebius dilation w -> w / 1e7 of the stereographic plane (from the north pole)
    // squeezes the southern hemisphere into a cap of radius 2e-7: its triangles have edges near
    // 1e-8 and areas near 1e-16, as on the sphere map of an arm at the hand (and smaller).
    // Every vertex must be found at itself and every interior point in its own triangle.
    const Mesh sphere = make_icosphere(1.0, 4);
    std::vector<Vec3> dirs;
    for (const Vec3& p : unit_directions(sphere)) {
        if (!(p.z() < 1.0 - 1e-9)) {  // the north pole stays
            dirs.push_back(p);
            continue;
        }
        const double u = p.x() / (1.0 - p.z()) / 1e7, v = p.y() / (1.0 - p.z()) / 1e7, r2 = u * u + v * v;
        dirs.push_back(Vec3(2.0 * u, 2.0 * v, r2 - 1.0) / (r2 + 1.0));
    }
    int flipped = 0, naive_flipped = 0;
    double smallest_edge = INFINITY;
    for (const Face& f : sphere.faces) {
        const Vec3& a = dirs[size_t(f[0])], &b = dirs[size_t(f[1])], &c = dirs[size_t(f[2])];
        if (orientation(a, b, c) <= 0) ++flipped;
        if (!(a.dot(b.cross(c)) > 0.0)) ++naive_flipped;
        smallest_edge = std::min(smallest_edge, (b - a).norm());
    }
    MESSAGE("smallest edge " << smallest_edge << ", naive triple product flips " << naive_flipped);
    CHECK(smallest_edge < 3e-8);
    REQUIRE(flipped == 0);

    const SphereLocator locator(dirs, sphere.faces);
    int vertices_elsewhere = 0;
    for (int v = 0; v < sphere.vertex_count(); ++v) {
        const Location l = locator.locate(dirs[size_t(v)]);
        if (!l.inside || !test::exactly_at_vertex(sphere, l.point.face, l.point.bary, v)) ++vertices_elsewhere;
    }
    CHECK(vertices_elsewhere == 0);

    std::mt19937 rng(3);
    std::uniform_real_distribution<double> uniform(0.02, 1.0);
    int wrong_face = 0, outside = 0;
    double worst = 0.0;
    for (int f = 0; f < sphere.face_count(); ++f) {
        Vec3 b{uniform(rng), uniform(rng), uniform(rng)};
        b /= b.sum();
        const Location l = locator.locate(interpolate(dirs, sphere.faces[size_t(f)], b));
        if (!l.inside) ++outside;
        if (l.point.face != f)
            ++wrong_face;
        else
            worst = std::max(worst, (l.point.bary - b).cwiseAbs().maxCoeff());
    }
    // The interpolated direction carries rounding of 1e-16 against edges of 1e-8: 1e-8 relative.
    CHECK(outside == 0);
    CHECK(wrong_face == 0);
    CHECK(worst < 1e-6);
}

TEST_CASE("sphere_locator_keeps_full_precision_for_a_query_off_the_sphere_in_triangles_of_1e-10") {
    // A map's inverse locates points interpolated in the other sphere's triangles: a point of a
    // wide triangle lies inside the sphere by that triangle's sag (here 6%). Located in a sphere
    // map squeezed to edges of 7e-11 (the fingers of a real arm reach 1e-11), the barycentric
    // coordinates must still be those of the central projection to rounding: 1e-16 / 7e-11 is
    // 1.4e-6. Off an axis, the query's radial offset dominates its differences with the corners,
    // and cross products of those lose everything below sag^2 * 1e-16 (0.8 of a coordinate).
    const Mesh sphere = make_icosphere(1.0, 4);
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(1.0, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    std::vector<Vec3> dirs;
    for (const Vec3& p : unit_directions(sphere)) {
        Vec3 squeezed = p;
        if (p.z() < 1.0 - 1e-9) {
            const double u = p.x() / (1.0 - p.z()) / 1e9, v = p.y() / (1.0 - p.z()) / 1e9, r2 = u * u + v * v;
            squeezed = Vec3(2.0 * u, 2.0 * v, r2 - 1.0) / (r2 + 1.0);
        }
        dirs.push_back((rotation * squeezed).normalized());
    }
    const SphereLocator locator(dirs, sphere.faces);
    Eigen::Matrix3d wide;  // corners 20 degrees from the squeezed cap's centre
    for (int k = 0; k < 3; ++k) {
        const double t = 20.0 * kPi / 180.0, a = 2.0 * kPi * k / 3.0;
        wide.col(k) = rotation * Vec3(std::sin(t) * std::cos(a), std::sin(t) * std::sin(a), -std::cos(t));
    }
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> uniform(0.02, 1.0);
    int tried = 0, wrong_face = 0;
    double worst = 0.0, smallest_edge = INFINITY;
    for (int f = 0; f < sphere.face_count(); ++f) {
        const Face& t = sphere.faces[size_t(f)];
        if (!((rotation.transpose() * dirs[size_t(t[0])]).z() < -0.999)) continue;
        smallest_edge = std::min(smallest_edge, (dirs[size_t(t[1])] - dirs[size_t(t[0])]).norm());
        Vec3 b{uniform(rng), uniform(rng), uniform(rng)};
        b /= b.sum();
        const Vec3 p = interpolate(dirs, t, b).normalized();
        Vec3 w = wide.inverse() * p;  // p's central projection onto the wide triangle
        w /= w.sum();
        const Location l = locator.locate(wide * w);
        ++tried;
        if (l.point.face != f)
            ++wrong_face;
        else
            worst = std::max(worst, (l.point.bary - b).cwiseAbs().maxCoeff());
    }
    REQUIRE(tried > 1000);
    CHECK(smallest_edge < 1e-10);
    CHECK(wrong_face == 0);
    CHECK(worst < 3e-5);
}

TEST_CASE("moebius_fit_is_exact_for_three_pairs_and_recovers_a_transformation_from_more") {
    const Moebius truth{Complex(1.2, 0.3), Complex(-0.4, 0.5), Complex(0.2, -0.1), Complex(0.9, 0.2)};
    std::mt19937 rng(3);
    std::normal_distribution<double> normal;
    auto random_direction = [&] { return Vec3{normal(rng), normal(rng), normal(rng)}.normalized(); };
    std::vector<Vec3> from, to;
    for (int i = 0; i < 3; ++i) {
        from.push_back(random_direction());
        to.push_back(truth(from.back()));
    }
    const MoebiusFit three = fit_moebius(from, to);
    CHECK(three.max_residual < 1e-12);
    // Three pairs determine the transformation: it agrees with the truth everywhere.
    for (int i = 0; i < 20; ++i) {
        const Vec3 p = random_direction();
        CHECK((three.transform(p) - truth(p)).norm() < 1e-9);
    }
    for (int i = 0; i < 5; ++i) {
        from.push_back(random_direction());
        to.push_back(truth(from.back()));
    }
    const MoebiusFit eight = fit_moebius(from, to);
    CHECK(eight.max_residual < 1e-10);
    const Vec3 p = random_direction();
    CHECK((eight.transform(p) - truth(p)).norm() < 1e-8);
    CHECK_THROWS_AS(fit_moebius({from[0], from[1]}, {to[0], to[1]}), Error);
}

TEST_CASE("landmark_warp_is_exact_and_keeps_the_sphere_mesh_unflipped") {
    const Mesh sphere = make_icosphere(1.0, 3);
    std::vector<Vec3> dirs = unit_directions(sphere);
    const std::vector<int> moving = {0, 5, 11, 40};
    std::vector<Vec3> goals;
    for (int v : moving) goals.push_back((dirs[size_t(v)] + Vec3(0.15, -0.1, 0.05)).normalized());
    const int steps = warp_to_targets(dirs, moving, goals);
    CHECK(steps >= 1);
    for (size_t i = 0; i < moving.size(); ++i) CHECK((dirs[size_t(moving[i])] - goals[i]).norm() == 0.0);
    int flipped = 0;
    for (const Face& f : sphere.faces)
        if (!(dirs[size_t(f[0])].dot(dirs[size_t(f[1])].cross(dirs[size_t(f[2])])) > 0.0)) ++flipped;
    CHECK(flipped == 0);
}

TEST_CASE("mapping_a_mesh_onto_itself_is_the_identity_within_1e-6") {
    const auto mesh = shared_mesh(make_ellipsoid(1.3, 1.0, 0.8, 24));
    const Genus0Map g = map_genus0(mesh, mesh);
    const double diagonal = bounding_box(*mesh).diagonal();
    const double forward = max_vertex_error(*mesh, g.map.image_positions());
    double inverse = 0.0;
    for (int v = 0; v < mesh->vertex_count(); ++v)
        inverse = std::max(inverse, (position_of(*mesh, g.map.inverse()[size_t(v)]) - mesh->positions[size_t(v)]).norm());
    MESSAGE("identity: forward error " << forward / diagonal << ", inverse error " << inverse / diagonal);
    CHECK(forward < 1e-6 * diagonal);
    CHECK(inverse < 1e-6 * diagonal);
    const MapQuality q = map_quality(g.map);
    CHECK(q.mean_dilatation == doctest::Approx(1.0).epsilon(1e-6));
    CHECK(q.conformal_energy_ratio == doctest::Approx(1.0).epsilon(1e-6));
    CHECK(q.bijective);
}

TEST_CASE("round_trip_through_two_independent_maps_is_the_identity_within_1e-9") {
    // f: sphere -> ellipsoid and g: ellipsoid -> sphere are built separately. The default
    // alignment is symmetric (g's rotation is the transpose of f's), and both factor through
    // the same two sphere maps, so g o f is the identity up to rounding: bound 1e-9 of the
    // bounding-box diagonal.
    const auto sphere = shared_mesh(make_icosphere(1.0, 3));
    const auto ellipsoid = shared_mesh(make_ellipsoid(1.5, 1.0, 0.7, 28));
    const Genus0Map f = map_genus0(sphere, ellipsoid);
    const Genus0Map g = map_genus0(ellipsoid, sphere);
    const SurfaceMap round = compose(f.map, g.map);
    const double error = max_vertex_error(*sphere, round.image_positions()) / bounding_box(*sphere).diagonal();
    MESSAGE("round trip error " << error);
    CHECK(error < 1e-9);
    // Composition with the inverse gives the identity as well, without a second construction.
    const SurfaceMap back = compose(f.map, f.map.inverted());
    CHECK(max_vertex_error(*sphere, back.image_positions()) < 1e-9 * bounding_box(*sphere).diagonal());
    CHECK(f.map.inverted().forward().size() == f.map.inverse().size());
}

TEST_CASE("vertex_tables_agree_with_a_brute_force_point_location_on_the_sphere") {
    // Independent of the locator: each source vertex's aligned sphere direction is located by
    // trying every target face (a 3x3 solve for the central projection's coordinates), and the
    // image point it gives must be the table's, both ways.
    const auto sphere = shared_mesh(make_icosphere(1.0, 2));
    const auto ellipsoid = shared_mesh(make_ellipsoid(1.5, 1.0, 0.7, 16));
    const Genus0Map g = map_genus0(sphere, ellipsoid);
    REQUIRE(g.map.steps().size() == 1);
    const auto link = std::dynamic_pointer_cast<const SphericalLink>(g.map.steps().front().link);
    REQUIRE(link != nullptr);
    auto brute_force = [](const Mesh& mesh, const std::vector<Vec3>& on_sphere, const Vec3& d) {
        double best = -INFINITY;
        Vec3 point = Vec3::Zero();
        for (const Face& f : mesh.faces) {
            Eigen::Matrix3d corners;
            for (int k = 0; k < 3; ++k) corners.col(k) = on_sphere[size_t(f[size_t(k)])];
            const Vec3 weights = corners.partialPivLu().solve(d);
            if (!(weights.sum() > 0.0)) continue;  // the antipodal side
            const Vec3 b = weights / weights.sum();
            if (b.minCoeff() > best) {
                best = b.minCoeff();
                point = b[0] * mesh.positions[size_t(f[0])] + b[1] * mesh.positions[size_t(f[1])] +
                        b[2] * mesh.positions[size_t(f[2])];
            }
        }
        return point;
    };
    const double tolerance = 1e-9 * bounding_box(*ellipsoid).diagonal();
    double worst_forward = 0.0, worst_inverse = 0.0;
    for (int v = 0; v < sphere->vertex_count(); ++v)
        worst_forward = std::max(worst_forward, (position_of(*ellipsoid, g.map.forward()[size_t(v)]) -
                                                 brute_force(*ellipsoid, link->b_sphere(), link->a_sphere()[size_t(v)]))
                                                    .norm());
    for (int v = 0; v < ellipsoid->vertex_count(); ++v)
        worst_inverse = std::max(worst_inverse, (position_of(*sphere, g.map.inverse()[size_t(v)]) -
                                                 brute_force(*sphere, link->a_sphere(), link->b_sphere()[size_t(v)]))
                                                    .norm());
    CAPTURE(worst_forward);
    CAPTURE(worst_inverse);
    CHECK(worst_forward < tolerance);
    CHECK(worst_inverse < tolerance);
}

TEST_CASE("sphere_to_ellipsoid_and_sphere_to_bumpy_sphere_have_no_flipped_image_triangles") {
    const auto sphere = shared_mesh(make_icosphere(1.0, 3));
    for (const auto& target : {shared_mesh(make_ellipsoid(1.5, 1.0, 0.7, 28)), shared_mesh(bumpy_sphere(14))}) {
        const Genus0Map g = map_genus0(sphere, target);
        const MapQuality q = map_quality(g.map);
        MESSAGE("D' mean " << q.mean_dilatation << " max " << q.max_dilatation << ", area ratio " << q.area_ratio
                           << ", " << q.verdict);
        CHECK(q.flipped_triangles == 0);
        CHECK(q.degenerate_triangles == 0);
        CHECK(q.forward_misses + q.inverse_misses == 0);
        CHECK(q.bijective);
        // The image is inscribed in the target: its area is at most the target's, and close to
        // it for similar resolutions.
        CHECK(q.area_ratio > 0.9);
        CHECK(q.area_ratio < 1.0 + 1e-9);
        CHECK(q.conformal_energy_ratio >= 1.0 - 1e-9);
    }
}

TEST_CASE("landmark_pairs_land_on_each_other_exactly") {
    const auto sphere = shared_mesh(make_icosphere(1.0, 3));
    const auto blob = shared_mesh(apps::make_cube_sphere(12, apps::blob_radius));
    auto extreme = [](const Mesh& m, const Vec3& d) {
        int best = 0;
        for (int v = 1; v < m.vertex_count(); ++v)
            if (m.positions[size_t(v)].dot(d) > m.positions[size_t(best)].dot(d)) best = v;
        return best;
    };
    // Three pairs (a Moebius transformation fits them exactly) and five (least squares, then the warp).
    for (int count : {3, 5}) {
        Genus0Options options;
        const std::vector<Vec3> directions = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitX(),
                                              Vec3(0.3, -1.0, 0.2).normalized()};
        for (int i = 0; i < count; ++i) {
            // Rotate the target's choice so the pairs are not already close after centring.
            const Vec3 d = directions[size_t(i)];
            options.landmarks.push_back(Landmark{extreme(*sphere, d), extreme(*blob, Vec3(d.y(), d.z(), d.x()))});
        }
        const Genus0Map g = map_genus0(sphere, blob, options);
        const double diagonal = bounding_box(*blob).diagonal();
        for (const Landmark& l : options.landmarks) {
            const Vec3 image = position_of(*blob, g.map.forward()[size_t(l.source_vertex)]);
            const Vec3 preimage = position_of(*sphere, g.map.inverse()[size_t(l.target_vertex)]);
            CHECK((image - blob->positions[size_t(l.target_vertex)]).norm() < 1e-12 * diagonal);
            CHECK((preimage - sphere->positions[size_t(l.source_vertex)]).norm() < 1e-12 * diagonal);
        }
        const MapQuality q = map_quality(g.map);
        MESSAGE(count << " landmarks: Moebius residual " << g.alignment.landmark_max_residual << ", warp steps "
                      << g.alignment.warp_steps << ", " << q.verdict);
        if (count == 3) CHECK(g.alignment.landmark_max_residual < 1e-10);
        CHECK(q.domain_flipped_triangles == 0);
        CHECK(q.forward_misses + q.inverse_misses == 0);
    }
}

TEST_CASE("map_json_round_trips_and_rejects_bad_tables") {
    const auto sphere = shared_mesh(make_icosphere(1.0, 2));
    const auto ellipsoid = shared_mesh(make_ellipsoid(1.2, 1.0, 0.9, 16));
    const Genus0Map g = map_genus0(sphere, ellipsoid);
    MapTables t;
    t.source_vertex_count = sphere->vertex_count();
    t.source_face_count = sphere->face_count();
    t.target_vertex_count = ellipsoid->vertex_count();
    t.target_face_count = ellipsoid->face_count();
    t.forward = g.map.forward();
    t.inverse = g.map.inverse();
    const nlohmann::json document = nlohmann::json::parse(map_tables_json(t).dump());
    const MapTables back = parse_map_tables(document);
    REQUIRE(back.forward.size() == t.forward.size());
    double worst = 0.0;
    for (size_t v = 0; v < t.forward.size(); ++v) {
        CHECK(back.forward[v].face == t.forward[v].face);
        worst = std::max(worst, (back.forward[v].bary - t.forward[v].bary).cwiseAbs().maxCoeff());
    }
    CHECK(worst == 0.0);  // JSON numbers print with round-trip precision
    nlohmann::json broken = document;
    broken["forward"]["face"][0] = t.target_face_count;
    CHECK_THROWS_AS(parse_map_tables(broken), Error);
    CHECK(parse_landmarks("[[1, 2], [3, 4]]").size() == 2);
    CHECK_THROWS_AS(parse_landmarks("[[1, -2]]"), Error);
    CHECK_THROWS_AS(parse_landmarks("{\"a\": 1}"), Error);
}

TEST_CASE("genus0_map_names_the_surface_that_is_not_genus_0") {
    const auto sphere = shared_mesh(make_icosphere(1.0, 2));
    const auto torus = shared_mesh(make_torus(1.0, 0.4, 16));
    try {
        map_genus0(sphere, torus);
        FAIL("a torus target was accepted");
    } catch (const Error& e) {
        CHECK(e.status() == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(std::string(e.what()).rfind("target: ", 0) == 0);
    }
    Genus0Options options;
    options.landmarks = {{0, 1}, {0, 2}};
    CHECK_THROWS_AS(map_genus0(sphere, sphere, options), Error);
    options.landmarks = {{0, sphere->vertex_count()}};
    CHECK_THROWS_AS(map_genus0(sphere, sphere, options), Error);
}

}  // TEST_SUITE
