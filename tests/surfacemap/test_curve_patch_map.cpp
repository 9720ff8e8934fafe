// The piecewise map by feature curves (surfacemap/curve_patch_map.h), through the one entry point.
#include "core/error.h"
#include "core/numbers.h"
#include "mesh/hand_meshes.h"
#include "mesh/primitives.h"
#include "signature/signature_fixtures.h"
#include "surfacemap/map_quality.h"
#include "surfacemap/map_surfaces.h"
#include "surfacemap/refinement_link.h"
#include "test_support.h"

#include <doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>

using namespace smap;
using namespace smap::surfacemap;

namespace {

// The parallel of a UV sphere nearest polar angle theta, started at its vertex nearest longitude 0.
std::vector<int> parallel_near(const Mesh& sphere, int resolution, double theta) {
    const int bands = int(std::lround(resolution / 2.0));
    const int band = std::clamp(int(std::lround(theta / kPi * bands)), 1, bands - 1);
    std::vector<int> ring = test::uv_sphere_parallel(resolution, band);
    const auto longitude = [&](int v) {
        const Vec3& p = sphere.positions[size_t(v)];
        return std::abs(std::atan2(p.y(), p.x()));
    };
    std::rotate(ring.begin(),
                std::min_element(ring.begin(), ring.end(), [&](int a, int b) { return longitude(a) < longitude(b); }),
                ring.end());
    return ring;
}

// A smooth, asymmetric embedding of the unit sphere (no symmetry makes two curves' signatures agree).
Vec3 lumpy(const Vec3& p) {
    return Vec3(p.x() * (1.0 + 0.25 * p.z()), p.y() * (1.0 - 0.15 * p.z() + 0.1 * p.x()), p.z() * (1.0 + 0.2 * p.x()));
}

Mesh lumpy_copy(Mesh m) {
    for (Vec3& p : m.positions) p = lumpy(p);
    return m;
}

BuiltMap map_by(const Mesh& source, const Mesh& target, std::vector<std::vector<int>> source_curves,
                std::vector<std::vector<int>> target_curves, std::vector<int> pairing = {}, bool turn = true) {
    MapOptions options;
    options.turn_target_curves = turn;
    options.source_curves = std::move(source_curves);
    options.target_curves = std::move(target_curves);
    options.curve_pairing = std::move(pairing);
    return map_surfaces(std::make_shared<const Mesh>(source), std::make_shared<const Mesh>(target), options);
}

double diagonal_of(const Mesh& m) {
    Vec3 lo = m.positions[0], hi = m.positions[0];
    for (const Vec3& p : m.positions) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return (hi - lo).norm();
}

// Largest distance from a source vertex's image to where `expected` puts it, over the diagonal.
template <class Expected>
double largest_displacement(const SurfaceMap& map, Expected&& expected) {
    const std::vector<Vec3> images = map.image_positions();
    double worst = 0.0;
    for (size_t v = 0; v < images.size(); ++v)
        worst = std::max(worst, (images[v] - expected(map.source().positions[v])).norm());
    return worst / diagonal_of(map.target());
}

// The largest distance between the images of a point of a curve edge (0.7 of the way from its
// first vertex), seen from the faces of `mesh` on either side: the map's source, or the mesh that
// `refinement` (the map's first step) refines.
double largest_gap_across_curves(const SurfaceMap& map, const Mesh& mesh, const std::vector<std::vector<int>>& curves,
                                 const RefinementLink* refinement = nullptr) {
    const Connectivity connectivity(mesh);
    double largest = 0.0;
    for (const std::vector<int>& curve : curves)
        for (size_t i = 0; i < curve.size(); ++i) {
            const int a = curve[i], b = curve[(i + 1) % curve.size()];
            const int h = find_halfedge(connectivity, a, b), o = connectivity.opposite(h);
            Vec3 images[2];
            for (int side = 0; side < 2; ++side) {
                const int f = Connectivity::face_of(side == 0 ? h : o);
                SurfacePoint p{f, Vec3::Zero()};
                for (int k = 0; k < 3; ++k) {
                    if (mesh.faces[size_t(f)][size_t(k)] == a) p.bary[k] = 0.7;
                    if (mesh.faces[size_t(f)][size_t(k)] == b) p.bary[k] = 0.3;
                }
                images[side] = position_of(map.target(), map.evaluate(refinement ? refinement->a_to_b(p).point : p));
            }
            largest = std::max(largest, (images[0] - images[1]).norm());
        }
    return largest;
}

std::string failure_of(const std::function<void()>& call, smap_status& status) {
    try {
        call();
    } catch (const Error& e) {
        status = e.status();
        return e.what();
    }
    status = SMAP_OK;
    return "";
}

}  // namespace

TEST_SUITE("surfacemap") {
    TEST_CASE("curve map: a sphere onto itself by two parallels is the identity, cap, band and cap") {
        const Mesh sphere = make_uv_sphere(1.0, 32);
        const std::vector<std::vector<int>> curves{parallel_near(sphere, 32, kPi / 3),
                                                   parallel_near(sphere, 32, 2 * kPi / 3)};
        const BuiltMap built = map_by(sphere, sphere, curves, curves, {0, 1});
        CHECK(built.construction["construction"] == "curves");
        CHECK(built.construction["pairing_origin"] == "caller");
        const auto& patches = built.construction["patches"];
        REQUIRE(patches.size() == 3);
        int disks = 0;
        for (const auto& p : patches) disks += p["kind"] == "disk";
        CHECK(disks == 2);
        CHECK(largest_displacement(built.map, [](const Vec3& p) { return p; }) < 1e-9);
        const MapQuality q = map_quality(built.map);
        CHECK(q.flipped_triangles == 0);
        CHECK(q.bijective);
        CHECK(q.round_trip_error < 1e-9);
    }

    TEST_CASE("curve map: a moved, turned and scaled copy is the similarity, curves paired by their signatures") {
        const Mesh source = lumpy_copy(make_uv_sphere(1.0, 32));
        const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
        const auto similarity = [&](const Vec3& p) { return Vec3(1.7 * (turn * p) + Vec3(3, -1, 2)); };
        Mesh target = source;
        for (Vec3& p : target.positions) p = similarity(p);
        const std::vector<int> north = parallel_near(source, 32, kPi / 3),
                               south = parallel_near(source, 32, 2 * kPi / 3);
        std::vector<int> south_reversed{south[0]};
        south_reversed.insert(south_reversed.end(), south.rbegin(), south.rend() - 1);

        // The target's curves listed the other way round, and its south parallel run backwards.
        const BuiltMap built = map_by(source, target, {north, south}, {south_reversed, north});
        CHECK(built.construction["pairing_origin"] == "signatures");
        CHECK(built.construction["pairing"] == nlohmann::json::array({1, 0}));
        CHECK(built.construction["reversed"] == nlohmann::json::array({false, true}));
        // Corresponding curves are Moebius-equivalent (distance 0 up to the conformal maps' tolerance); the
        // others are not.
        const auto& d = built.construction["signature_distances"];
        const double matched = std::max(double(d[0][1]), double(d[1][0]));
        const double unmatched = std::min(double(d[0][0]), double(d[1][1]));
        MESSAGE("signature distances: matched " << matched << ", unmatched " << unmatched);
        CHECK(matched < 2e-3);
        CHECK(unmatched > 10 * matched);
        CHECK(largest_displacement(built.map, similarity) < 1e-9);
        // The loops of the map are the pairs, in the source's order and the matched direction.
        REQUIRE(built.target_loops.size() == 2);
        CHECK(std::vector<int>(built.target_loops[1].begin(), built.target_loops[1].end() - 1) == south);
    }

    TEST_CASE("curve map: a finer triangulation of the sphere converges to the identity") {
        // Patches bounded by parallels are symmetric under rotation, so the exact map is the identity;
        // what is left is the discretization.
        double previous = 1.0;
        for (int resolution : {24, 48, 96}) {
            const Mesh source = make_uv_sphere(1.0, resolution), target = make_uv_sphere(1.0, 2 * resolution);
            const BuiltMap built = map_by(
                source, target,
                {parallel_near(source, resolution, kPi / 3), parallel_near(source, resolution, 2 * kPi / 3)},
                {parallel_near(target, 2 * resolution, kPi / 3), parallel_near(target, 2 * resolution, 2 * kPi / 3)},
                {0, 1});
            const double error = largest_displacement(built.map, [](const Vec3& p) { return p; });
            const MapQuality q = map_quality(built.map);
            MESSAGE(resolution << " -> " << 2 * resolution << " vertices per parallel: largest displacement " << error
                               << " of the diagonal, flips " << q.flipped_triangles);
            CHECK(q.bijective);
            CHECK(error < 0.35 * previous);  // second order: a quarter per halving of the edges
            previous = error;
        }
        CHECK(previous < 1e-5);
    }

    TEST_CASE("curve map: the caps of two parallels are compared on the disk to their exact matching energy") {
        // A spherical cap of angular radius a goes onto the unit disk conformally by
        // r = tan(theta / 2) / tan(a / 2) (a rotationally symmetric cap: the harmonic layout is that
        // map), so on the unit sphere (area 4 pi) lambda(r) = 4 t^2 / (1 + t^2 r^2)^2, t = tan(a / 2),
        // and H = 1: two caps' energy is 2 pi integral_0^1 (log lambda_a - log lambda_b)^2 r dr, and
        // the H term vanishes. The equator against the parallel nearest theta = 1.2: the northern
        // caps and the southern caps.
        const auto log_lambda = [](double a, double r) {
            const double t = std::tan(0.5 * a);
            return std::log(4.0 * t * t / ((1.0 + t * t * r * r) * (1.0 + t * t * r * r)));
        };
        const auto exact = [&](double a, double b) {
            double e = 0.0;
            const int steps = 20000;
            for (int k = 0; k < steps; ++k) {
                const double r = (k + 0.5) / steps, d = log_lambda(a, r) - log_lambda(b, r);
                e += 2.0 * kPi * d * d * r / steps;
            }
            return e;
        };
        std::vector<double> errors;
        for (int resolution : {32, 64, 128, 256}) {
            const Mesh sphere = make_uv_sphere(1.0, resolution);
            const std::vector<int> equator = parallel_near(sphere, resolution, kPi / 2);
            const std::vector<int> north = parallel_near(sphere, resolution, 1.2);
            const double theta = std::acos(sphere.positions[size_t(north[0])].z());
            const BuiltMap built = map_by(sphere, sphere, {equator}, {north}, {0});
            const nlohmann::ordered_json& energy = built.construction["matching_energy"];
            const double expected = exact(kPi / 2, theta) + exact(kPi / 2, kPi - theta);
            const double lambda = energy["lambda"].get<double>(), curvature = energy["curvature"].get<double>();
            errors.push_back(std::abs(lambda - expected) / expected);
            MESSAGE(resolution << " vertices per parallel: matching energy " << lambda << " (exact " << expected
                               << ", relative error " << errors.back() << "), H term " << curvature);
            CHECK(curvature < 0.02 * expected);
            // The same surface and curve on both sides: nothing differs.
            const BuiltMap same = map_by(sphere, sphere, {equator}, {equator}, {0});
            CHECK(same.construction["matching_energy"]["lambda"].get<double>() < 1e-20);
        }
        CHECK(errors.back() < 5e-4);
        CHECK(errors.back() < 0.5 * errors.front());
    }

    TEST_CASE("curve map: curves given as polylines through edges are laid into the surfaces first") {
        // Plane sections z = 0.3 and z = -0.35 of an icosphere: points on edges. The sphere onto
        // itself by the same polylines is the identity; onto a lumpy copy of a finer sphere by its
        // sections it is certified bijective; a polyline of vertices only is the vertex cycle.
        const auto section = [](const Mesh& m, double z) {
            std::vector<double> values;
            for (const Vec3& p : m.positions) values.push_back(p.z() - z);
            return test::level_set_path(m, values);
        };
        const Mesh sphere = make_icosphere(1.0, 3);
        const std::vector<std::vector<PathPoint>> polylines = {section(sphere, 0.3), section(sphere, -0.35)};
        REQUIRE(!polylines[0].empty());
        REQUIRE(!polylines[1].empty());
        int on_edges = 0;
        for (const auto& line : polylines)
            for (const PathPoint& p : line) on_edges += p.b >= 0;
        CHECK(on_edges > 20);
        MapOptions options;
        options.source_curve_points = polylines;
        options.target_curve_points = polylines;
        options.curve_pairing = {0, 1};
        const auto shared = std::make_shared<const Mesh>(sphere);
        const BuiltMap self = map_surfaces(shared, shared, options);
        CHECK(self.map.source().vertex_count() > sphere.vertex_count());
        CHECK(self.construction["polyline_vertices"]["source"].get<int>() == on_edges);
        CHECK(largest_displacement(self.map, [](const Vec3& p) { return p; }) < 1e-9);
        CHECK(map_quality(self.map).bijective);

        const Mesh fine = make_icosphere(1.0, 4), lumpy_fine = lumpy_copy(fine);
        MapOptions other = options;
        other.target_curve_points = {section(fine, 0.3), section(fine, -0.35)};
        const BuiltMap onto = map_surfaces(shared, std::make_shared<const Mesh>(lumpy_fine), other);
        const MapQuality q = map_quality(onto.map);
        MESSAGE("icosphere onto a lumpy finer one by two plane sections: " << q.flipped_triangles << " flips, mean D' "
                                                                           << q.mean_dilatation);
        CHECK(q.bijective);

        // Vertex points only: the polyline is the vertex cycle, and the map the same.
        const std::vector<int> ring = parallel_near(make_uv_sphere(1.0, 24), 24, kPi / 2);
        std::vector<PathPoint> vertices;
        for (int v : ring) vertices.push_back(PathPoint{v, -1, 0.0});
        const Mesh uv = make_uv_sphere(1.0, 24);
        const BuiltMap by_cycle = map_by(uv, uv, {ring}, {ring}, {0});
        MapOptions by_points;
        by_points.source_curve_points = {vertices};
        by_points.target_curve_points = {vertices};
        by_points.curve_pairing = {0};
        const auto uv_shared = std::make_shared<const Mesh>(uv);
        const BuiltMap by_polyline = map_surfaces(uv_shared, uv_shared, by_points);
        REQUIRE(by_polyline.map.source().vertex_count() == by_cycle.map.source().vertex_count());
        double gap = 0.0;
        for (int v = 0; v < uv.vertex_count(); ++v)
            gap = std::max(gap, (position_of(by_polyline.map.target(), by_polyline.map.forward()[size_t(v)]) -
                                 position_of(by_cycle.map.target(), by_cycle.map.forward()[size_t(v)]))
                                    .norm());
        CHECK(gap < 1e-12);

        // Both forms for one surface, and crossing polylines, are refused naming the problem.
        MapOptions both = options;
        both.source_curves = {ring};
        std::string message;
        CHECK(test::status_of([&] { map_surfaces(shared, shared, both); }, &message) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("both as vertex cycles and as polylines") != std::string::npos);
        MapOptions twice = options;
        twice.source_curve_points = {polylines[0], polylines[0]};
        CHECK(test::status_of([&] { map_surfaces(shared, shared, twice); }, &message) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("curves 0 and 1 share") != std::string::npos);
    }

    TEST_CASE("curve map: continuous across the curves, and each patch onto its partner (segmentation transfer)") {
        const Mesh plain = make_uv_sphere(1.0, 40);
        const Mesh target = lumpy_copy(plain);
        const Mesh source = make_icosphere(1.0, 4);
        const double z_north = 0.45, z_south = -0.3;
        // Each curve starts at its vertex nearest longitude 0, so that their first vertices correspond.
        const auto curve_of = [](const Mesh& m, const std::function<bool(const Vec3&)>& inside) {
            std::vector<int> curve = test::region_boundary(m, inside);
            const auto longitude = [&](int v) {
                return std::abs(std::atan2(m.positions[size_t(v)].y(), m.positions[size_t(v)].x()));
            };
            std::rotate(
                curve.begin(),
                std::min_element(curve.begin(), curve.end(), [&](int a, int b) { return longitude(a) < longitude(b); }),
                curve.end());
            return curve;
        };
        const std::vector<int> source_north = curve_of(source, [&](const Vec3& c) { return c.z() > z_north; });
        const std::vector<int> source_south = curve_of(source, [&](const Vec3& c) { return c.z() < z_south; });
        const std::vector<int> target_north = curve_of(plain, [&](const Vec3& c) { return c.z() > z_north; });
        const std::vector<int> target_south = curve_of(plain, [&](const Vec3& c) { return c.z() < z_south; });
        const BuiltMap built =
            map_by(source, target, {source_north, source_south}, {target_north, target_south}, {0, 1});
        const SurfaceMap& map = built.map;
        const MapQuality q = map_quality(map);
        MESSAGE("icosphere onto a lumpy UV sphere by two curves: flips " << q.flipped_triangles << ", mean D' "
                                                                         << q.mean_dilatation);
        CHECK(q.flipped_triangles == 0);
        CHECK(q.bijective);

        // Every source vertex strictly inside a cap lands in the corresponding cap of the target
        // (classified on the target's undeformed copy, by the region the target's curves bound).
        std::vector<char> on_curve(size_t(source.vertex_count()), 0);
        for (const auto* c : {&source_north, &source_south})
            for (int v : *c) on_curve[size_t(v)] = 1;
        const auto region_of = [&](const Mesh& m, const SurfacePoint& p) {
            const Vec3 c =
                (m.positions[size_t(m.faces[size_t(p.face)][0])] + m.positions[size_t(m.faces[size_t(p.face)][1])] +
                 m.positions[size_t(m.faces[size_t(p.face)][2])]) /
                3.0;
            return c.z() > z_north ? 0 : c.z() < z_south ? 2 : 1;
        };
        int wrong = 0;
        for (int v = 0; v < source.vertex_count(); ++v) {
            if (on_curve[size_t(v)]) continue;
            const double z = source.positions[size_t(v)].z();
            const int expected = z > z_north + 0.1                          ? 0
                                 : z < z_south - 0.1                        ? 2
                                 : (z < z_north - 0.1 && z > z_south + 0.1) ? 1
                                                                            : -1;
            if (expected >= 0 && region_of(plain, map.forward()[size_t(v)]) != expected) ++wrong;
        }
        CHECK(wrong == 0);

        // A point of a curve, seen from the faces on either side, has one image. (The map's source is
        // the icosphere with the edges that join two vertices of one curve split: its first vertices
        // are the icosphere's.)
        const Mesh& refined = map.source();
        CHECK(refined.vertex_count() - source.vertex_count() == built.construction["split_edges"]["source"]);
        const double largest_gap = largest_gap_across_curves(map, refined, {source_north, source_south});
        CHECK(largest_gap < 1e-12);
    }

    TEST_CASE("curve map: curves started anywhere are turned so that the band goes on without twist") {
        // The boundaries of regions start wherever the loop happens to; kept as given, the band between
        // the two curves is sheared by the difference of the starts and its thin triangles fold.
        const Mesh source = make_icosphere(1.0, 4), plain = make_uv_sphere(1.0, 40), target = lumpy_copy(plain);
        const auto north = [](const Vec3& c) { return c.z() > 0.45; };
        const auto south = [](const Vec3& c) { return c.z() < -0.3; };
        const std::vector<std::vector<int>> source_curves{test::region_boundary(source, north),
                                                          test::region_boundary(source, south)};
        const std::vector<std::vector<int>> target_curves{test::region_boundary(plain, north),
                                                          test::region_boundary(plain, south)};
        const MapQuality kept = map_quality(map_by(source, target, source_curves, target_curves, {0, 1}, false).map);
        const BuiltMap turned = map_by(source, target, source_curves, target_curves, {0, 1}, true);
        const MapQuality q = map_quality(turned.map);
        MESSAGE("starts as given: " << kept.flipped_triangles << " flips, mean D' " << kept.mean_dilatation
                                    << "; turned: " << q.flipped_triangles << " flips, mean D' " << q.mean_dilatation);
        CHECK(turned.construction["unturned_curves"] == 0);
        CHECK(q.bijective);
        CHECK(q.mean_dilatation < kept.mean_dilatation);
        // The first curve keeps its start; the second's start is where the turn put it.
        CHECK(turned.construction["target_starts"][0] == target_curves[0][0]);
        CHECK(turned.target_loops[1].front() == turned.construction["target_starts"][1]);
    }

    TEST_CASE("curve map: where straight images fold beside jagged curves, overlay cells make it bijective") {
        // bench_curve_map's pair at 3000 vertices: an ellipsoid onto a bumped one, each cut by the
        // boundaries of the faces above z = 0.6 and below z = -0.6 (jagged vertex cycles: two caps
        // and a band). Laid out as it is, a few straight image triangles beside the curves fold.
        const Mesh source = make_ellipsoid(1.0, 1.5, 2.0, 105);
        Mesh bumped = make_ellipsoid(1.0, 1.5, 2.0, 95);
        for (Vec3& p : bumped.positions)
            p *= 1.0 + 0.15 * std::exp(-4.0 * (p.normalized() - Vec3(1, 0, 0)).squaredNorm());
        const auto curves = [](const Mesh& m) {
            return std::vector<std::vector<int>>{test::region_boundary(m, [](const Vec3& c) { return c.z() > 0.6; }),
                                                 test::region_boundary(m, [](const Vec3& c) { return c.z() < -0.6; })};
        };
        MapOptions options;
        options.source_curves = curves(source);
        options.target_curves = curves(bumped);
        options.genus0.fold_refinement_rounds = 0;
        const auto source_ptr = std::make_shared<const Mesh>(source);
        const auto target_ptr = std::make_shared<const Mesh>(bumped);
        const BuiltMap kept = map_surfaces(source_ptr, target_ptr, options);
        options.genus0.fold_refinement_rounds = MapOptions{}.genus0.fold_refinement_rounds;
        const BuiltMap built = map_surfaces(source_ptr, target_ptr, options);
        const MapQuality before = map_quality(kept.map), q = map_quality(built.map);
        const auto& refinement = built.construction["fold_refinement"];
        MESSAGE("folded image triangles: " << before.flipped_triangles + before.degenerate_triangles << " as laid out, "
                                           << q.flipped_triangles + q.degenerate_triangles << " refined ("
                                           << refinement.dump() << "); " << built.summary);
        const int folded = before.flipped_triangles + before.degenerate_triangles;
        CHECK(folded > 0);
        CHECK_FALSE(before.bijective);
        CHECK(kept.construction["fold_refinement"]["cut_faces"] == 0);
        CHECK(refinement["folded_before"] == folded);
        CHECK(refinement["folded_after"] == 0);
        CHECK(refinement["cut_faces"] > 0);
        CHECK(built.timings.contains("fold_refinement"));
        CHECK(q.flipped_triangles == 0);
        CHECK(q.degenerate_triangles == 0);
        CHECK(q.bijective);
        CHECK(folded_image_faces(built.map).empty());

        // The refinement only adds vertices: those of the map as laid out come first and keep their images.
        const Mesh& laid_out = kept.map.source();
        REQUIRE(built.map.source().vertex_count() == laid_out.vertex_count() + int(refinement["added_vertices"]));
        const std::vector<Vec3> old_images = kept.map.image_positions(), new_images = built.map.image_positions();
        double moved = 0.0;
        for (int v = 0; v < laid_out.vertex_count(); ++v)
            moved = std::max(moved, (new_images[size_t(v)] - old_images[size_t(v)]).norm());
        CHECK(moved < 1e-12);

        // Continuous across the curves: a point of a curve edge, seen from the refined faces on
        // either side, has one image.
        const auto* link = dynamic_cast<const RefinementLink*>(built.map.steps().front().link.get());
        REQUIRE(link != nullptr);
        const double largest_gap = largest_gap_across_curves(built.map, laid_out, options.source_curves, link);
        CHECK(largest_gap < 1e-12);
    }

    TEST_CASE("curve map: refusals name the problem") {
        const Mesh sphere = make_uv_sphere(1.0, 24);
        const std::vector<int> a = parallel_near(sphere, 24, kPi / 4), b = parallel_near(sphere, 24, kPi / 2),
                               c = parallel_near(sphere, 24, 3 * kPi / 4);
        smap_status status = SMAP_OK;
        std::string message = failure_of([&] { map_by(sphere, sphere, {a, b}, {a}); }, status);
        CHECK(status == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("2 feature curves and the target 1") != std::string::npos);

        message = failure_of([&] { map_by(sphere, sphere, {a, b}, {a, b}, {0, 0}); }, status);
        CHECK(status == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("not a permutation") != std::string::npos);

        // The middle parallel's partner is an end one: a band would go onto a cap.
        message = failure_of([&] { map_by(sphere, sphere, {a, b, c}, {a, b, c}, {1, 0, 2}); }, status);
        CHECK(status == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("do not correspond") != std::string::npos);

        std::vector<int> shifted = b;
        shifted[3] = a[3];
        message = failure_of([&] { map_by(sphere, sphere, {a, shifted}, {a, b}, {0, 1}); }, status);
        CHECK(status == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("source curve 1") != std::string::npos);

        // Three curves around one patch: a pair of pants.
        const Mesh ball = make_icosphere(1.0, 3);
        std::vector<std::vector<int>> three;
        for (const Vec3& axis : {Vec3(1, 0, 0), Vec3(-0.5, 0.866, 0), Vec3(-0.5, -0.866, 0)})
            three.push_back(test::region_boundary(ball, [&](const Vec3& p) { return p.dot(axis) > 0.7; }));
        message = failure_of([&] { map_by(ball, ball, three, three, {0, 1, 2}); }, status);
        CHECK(status == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(message.find("3 holes") != std::string::npos);

        const Mesh torus = make_torus(2.0, 0.7, 24);
        message = failure_of([&] { map_by(torus, torus, {{0, 1, 2}}, {{0, 1, 2}}); }, status);
        CHECK(status == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(message.find("genus 1") != std::string::npos);
    }

}  // TEST_SUITE
