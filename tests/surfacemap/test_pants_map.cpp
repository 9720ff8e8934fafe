// The piecewise map through consistent pants decompositions (surfacemap/pants_map.h), through the
// one entry point.
#include "core/error.h"
#include "core/numbers.h"
#include "io/io.h"
#include "mesh/connectivity.h"
#include "mesh/editing.h"
#include "mesh/geometry.h"
#include "mesh/primitives.h"
#include "surfacemap/map_quality.h"
#include "surfacemap/map_surfaces.h"
#include "surfacemap/pants_map.h"
#include "test_support.h"

#include <doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

using namespace smap;
using namespace smap::surfacemap;
using namespace smap::test;

namespace {

int nearest_to(const Mesh& mesh, const Vec3& p) {
    int best = 0;
    for (int v = 1; v < mesh.vertex_count(); ++v)
        if ((mesh.positions[size_t(v)] - p).squaredNorm() < (mesh.positions[size_t(best)] - p).squaredNorm()) best = v;
    return best;
}

// Five directions, none of them special to the meshes below, in pairs that the default queue
// order joins first (0 with 1, then 2 with 3): each cut then has one natural class on both
// surfaces (two markers far apart leave shortest cycles of two classes of nearly equal length,
// which two triangulations may choose differently).
std::vector<Vec3> marker_directions(int count = 5) {
    std::vector<Vec3> all{Vec3(0.3, 0.2, 1.0).normalized(), Vec3(-0.4, 0.1, 0.9).normalized(),
                          Vec3(0.9, -0.3, 0.1).normalized(), Vec3(0.6, -0.7, -0.4).normalized(),
                          Vec3(-0.5, 0.6, -0.7).normalized()};
    all.resize(size_t(count));
    return all;
}

MapOptions pants_options(const Mesh& source, const Mesh& target, const std::vector<Vec3>& source_points,
                         const std::vector<Vec3>& target_points) {
    MapOptions o;
    o.method = MapMethod::Pants;
    for (size_t i = 0; i < source_points.size(); ++i)
        o.genus0.landmarks.push_back({nearest_to(source, source_points[i]), nearest_to(target, target_points[i])});
    return o;
}

// The largest distance of a vertex's image from the vertex itself: 0 for the identity.
double largest_displacement(const SurfaceMap& map) {
    const std::vector<Vec3> images = map.image_positions();
    double worst = 0.0;
    for (int v = 0; v < map.source().vertex_count(); ++v)
        worst = std::max(worst, (images[size_t(v)] - map.source().positions[size_t(v)]).norm());
    return worst;
}

// The image of vertex v computed through each face around it: the same point from every side of
// every cycle and seam it lies on, if the map is continuous there.
double largest_disagreement_at_vertices(const SurfaceMap& map) {
    const Mesh& source = map.source();
    const Mesh& target = map.target();
    double worst = 0.0;
    std::vector<Vec3> first(size_t(source.vertex_count()));
    std::vector<char> seen(size_t(source.vertex_count()), 0);
    for (size_t f = 0; f < source.faces.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            SurfacePoint p;
            p.face = int(f);
            p.bary = Vec3::Zero();
            p.bary[k] = 1.0;
            const Vec3 image = position_of(target, map.evaluate(p));
            const int v = source.faces[f][size_t(k)];
            if (!seen[size_t(v)]) {
                first[size_t(v)] = image;
                seen[size_t(v)] = 1;
            }
            worst = std::max(worst, (image - first[size_t(v)]).norm());
        }
    return worst;
}

double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 d = b - a;
    const double t = std::clamp((p - a).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
    return (p - (a + t * d)).norm();
}

}  // namespace

TEST_SUITE("pants map") {
    TEST_CASE("a_sphere_onto_itself_through_five_markers_is_the_identity_continuous_across_every_cycle_and_seam") {
        const auto sphere = shared_mesh(make_icosphere(1.0, 3));
        const MapOptions o = pants_options(*sphere, *sphere, marker_directions(), marker_directions());
        const BuiltMap built = map_surfaces(sphere, sphere, o);
        CHECK(built.construction["construction"] == "pants");
        CHECK(built.construction["hexagons"]["count"] == 6);
        const SurfaceMap& map = built.map;
        REQUIRE(map.source().vertex_count() >= sphere->vertex_count());
        CHECK(largest_displacement(map) < 1e-9);
        CHECK(largest_disagreement_at_vertices(map) < 1e-9);
        const MapQuality q = map_quality(map);
        CHECK(q.bijective);
        CHECK(q.flipped_triangles == 0);
        CHECK(q.mean_dilatation == doctest::Approx(1.0).epsilon(1e-9));
        CHECK(built.source_loops.size() == 5 + 2);  // 5 punches and 2 cuts
    }

    TEST_CASE("closed_surfaces_of_genus_1_to_3_mapped_onto_themselves_by_pants_are_the_identity_across_handle_cycles") {
        struct Case {
            const char* name;
            std::shared_ptr<const Mesh> mesh;
            int marker;  // -1: none
            int pants;
        };
        for (const Case& c : {Case{"torus, 1 marker", shared_mesh(make_torus(1.0, 0.4, 24)), 0, 1},
                              Case{"genus 2", shared_mesh(make_genus_surface(2, 24)), -1, 2},
                              Case{"genus 3", shared_mesh(make_genus_surface(3, 24)), -1, 4}}) {
            INFO(std::string(c.name));
            MapOptions o;
            o.method = MapMethod::Pants;
            if (c.marker >= 0) o.genus0.landmarks.push_back({c.marker, c.marker});
            const BuiltMap built = map_surfaces(c.mesh, c.mesh, o);
            CHECK(built.construction["hexagons"]["count"] == 2 * c.pants);
            const SurfaceMap& map = built.map;
            CHECK(largest_displacement(map) < 1e-9);
            // Every vertex on a handle cycle (its two sides sliced apart for the hexagons) gets one
            // image from the faces on both sides.
            CHECK(largest_disagreement_at_vertices(map) < 1e-9);
            const MapQuality q = map_quality(map);
            CHECK(q.bijective);
            CHECK(q.flipped_triangles == 0);
        }
    }

    TEST_CASE("two_meshes_of_one_genus_2_surface_map_by_pants_certified_through_the_positional_pairing") {
        // Resolutions 24 and 32 of the same surface: the handles paired by position (their
        // order as found differs), each handle cycle run as its partner's.
        const auto coarse = shared_mesh(make_genus_surface(2, 24));
        const auto fine = shared_mesh(make_genus_surface(2, 32));
        MapOptions o;
        o.method = MapMethod::Pants;
        const BuiltMap built = map_surfaces(coarse, fine, o);
        CHECK(built.construction["pairing"]["origin"] == "positional");
        const SurfaceMap& map = built.map;
        CHECK(largest_disagreement_at_vertices(map) < 1e-9);
        const MapQuality q = map_quality(map);
        INFO(q.verdict);
        CHECK(q.flipped_triangles == 0);
        CHECK(q.bijective);
        CHECK(q.mean_dilatation < 1.5);
        // Vertices land near themselves (the same surface): within a few edge lengths.
        const std::vector<Vec3> images = map.image_positions();
        double mean = 0.0;
        for (int v = 0; v < coarse->vertex_count(); ++v)
            mean += (images[size_t(v)] - coarse->positions[size_t(v)]).norm();
        mean /= coarse->vertex_count();
        // The faces' pants: every face of both surfaces has one, each pants covers a like share of
        // both (one surface at two resolutions), and a source vertex inside pants k maps into the
        // target's pants k.
        REQUIRE(built.source_face_pants.size() == map.source().faces.size());
        REQUIRE(built.target_face_pants.size() == map.target().faces.size());
        const size_t pants_count = built.construction["decompositions"]["target"]["pants"].size();
        REQUIRE(pants_count == 2);
        const auto shares = [&](const Mesh& mesh, const std::vector<int>& labels) {
            std::vector<double> share(pants_count, 0.0);
            const std::vector<double> area = face_areas(mesh);
            double total = 0.0;
            for (size_t f = 0; f < labels.size(); ++f) {
                REQUIRE(labels[f] >= 0);
                REQUIRE(labels[f] < int(pants_count));
                share[size_t(labels[f])] += area[f];
                total += area[f];
            }
            for (double& x : share) x /= total;
            return share;
        };
        const std::vector<double> on_source = shares(map.source(), built.source_face_pants);
        const std::vector<double> on_target = shares(map.target(), built.target_face_pants);
        for (size_t k = 0; k < pants_count; ++k) CHECK(std::abs(on_source[k] - on_target[k]) < 0.02);
        std::vector<int> vertex_pants(size_t(map.source().vertex_count()), -2);
        for (size_t f = 0; f < map.source().faces.size(); ++f)
            for (const int v : map.source().faces[f]) {
                int& label = vertex_pants[size_t(v)];
                label = label == -2 || label == built.source_face_pants[f] ? built.source_face_pants[f] : -1;
            }
        int inside = 0, agreeing = 0;
        for (size_t v = 0; v < vertex_pants.size(); ++v) {
            const SurfacePoint& image = map.forward()[v];
            if (vertex_pants[v] < 0 || image.bary.minCoeff() < 1e-9) continue;
            ++inside;
            agreeing += built.target_face_pants[size_t(image.face)] == vertex_pants[v];
        }
        CHECK(inside > map.source().vertex_count() / 2);
        CHECK(agreeing == inside);
        MESSAGE("genus 2 pants shares " << on_source[0] << " / " << on_target[0] << "; " << agreeing << " of " << inside
                                        << " vertices inside a pants map into its partner");
        MESSAGE("genus 2, resolution 24 onto 32 by pants (pairing "
                << built.construction["pairing"]["pairing"].get<std::string>() << "): mean D' " << q.mean_dilatation
                << ", max D' " << q.max_dilatation << ", mean distance to itself " << mean);
        CHECK(mean < 0.3);
        // The caller's pairing is used as given.
        o.pairing = {1, 2};
        const BuiltMap given = map_surfaces(coarse, fine, o);
        CHECK(given.construction["pairing"]["origin"] == "caller");
        CHECK(given.construction["pairing"]["pairing"] == "1,2");
    }

    TEST_CASE("surfaces_of_genus_1_and_2_with_boundaries_map_by_pants_certified_boundary_onto_boundary") {
        // One surface at two resolutions, with holes at the same places: each boundary maps onto
        // its partner and every vertex near itself.
        struct Case {
            const char* name;
            Mesh coarse, fine;
            std::vector<Vec3> holes;
        };
        std::vector<Case> cases;
        cases.push_back({"torus, 2 holes",
                         make_torus(2.0, 0.5, 24),
                         make_torus(2.0, 0.5, 32),
                         {{2.5, 0.0, 0.0}, {-2.5, 0.0, 0.0}}});
        cases.push_back({"genus 2, 2 holes",
                         make_genus_surface(2, 24),
                         make_genus_surface(2, 32),
                         {{-2.0, 0.0, 0.5}, {2.0, 0.0, -0.5}}});
        for (const Case& k : cases) {
            INFO(std::string(k.name));
            const auto coarse = shared_mesh(with_holes_at(k.coarse, k.holes));
            const auto fine = shared_mesh(with_holes_at(k.fine, k.holes));
            MapOptions o;
            o.method = MapMethod::Pants;
            const BuiltMap built = map_surfaces(coarse, fine, o);
            const SurfaceMap& map = built.map;
            CHECK(largest_disagreement_at_vertices(map) < 1e-9);
            const MapQuality q = map_quality(map);
            INFO(q.verdict);
            CHECK(q.flipped_triangles == 0);
            CHECK(q.bijective);
            // The holes are one vertex's faces on each mesh, so the fine one's are 3/4 the size:
            // the map stretches around them (the closed pair: mean D' 1.21).
            CHECK(q.mean_dilatation < 2.0);
            // The boundary loops map onto their partners: each boundary vertex's image lies on the
            // partner loop, measured against the fine mesh's boundary edges.
            const Connectivity cc(map.source()), fc(*fine);
            const std::vector<std::vector<int>> source_rims = cc.boundary_vertex_loops();
            const std::vector<std::vector<int>> target_rims = fc.boundary_vertex_loops();
            REQUIRE(source_rims.size() == k.holes.size());
            const std::vector<Vec3> images = map.image_positions();
            double off_rim = 0.0, mean = 0.0;
            for (const std::vector<int>& rim : source_rims)
                for (const int v : rim) {
                    double nearest = std::numeric_limits<double>::infinity();
                    for (const std::vector<int>& partner : target_rims)
                        for (size_t i = 0; i < partner.size(); ++i)
                            nearest = std::min(
                                nearest,
                                distance_to_segment(images[size_t(v)], fine->positions[size_t(partner[i])],
                                                    fine->positions[size_t(partner[(i + 1) % partner.size()])]));
                    off_rim = std::max(off_rim, nearest);
                }
            for (int v = 0; v < coarse->vertex_count(); ++v)
                mean += (images[size_t(v)] - coarse->positions[size_t(v)]).norm();
            mean /= coarse->vertex_count();
            MESSAGE(std::string(k.name) << ", resolution 24 onto 32 by pants: mean D' " << q.mean_dilatation
                                        << ", max D' " << q.max_dilatation
                                        << ", boundary images off the partner boundary by " << off_rim
                                        << ", mean distance to itself " << mean);
            CHECK(off_rim < 1e-9);
            CHECK(mean < 0.3);
        }
    }

    TEST_CASE("a_sphere_with_a_surgery_pair_maps_onto_a_torus_bijectively_away_from_the_handle_cycle") {
        // Surgery (4.4.4): a torus with a gap cut across its tube and each end capped by a cone is
        // a closed genus-0 "C"; the cones' apexes as the surgery pair close the gap, their two
        // holes going onto the two sides of the torus's handle cycle.
        const Mesh torus = make_torus(2.0, 0.6, 32);
        std::vector<int> kept;
        for (int f = 0; f < torus.face_count(); ++f) {
            const Face& t = torus.faces[size_t(f)];
            const Vec3 centre =
                (torus.positions[size_t(t[0])] + torus.positions[size_t(t[1])] + torus.positions[size_t(t[2])]) / 3.0;
            if (!(centre.x() < -1.0 && std::abs(centre.y()) < 0.5)) kept.push_back(f);
        }
        const Mesh tube = extract_faces(torus, kept).mesh;
        const ConedMesh c_shape = cone_boundaries(tube, Connectivity(tube));
        REQUIRE(c_shape.apexes.size() == 2);
        const Mesh& sphere = c_shape.mesh;
        PantsMapOptions o;
        o.markers = {{nearest_to(sphere, Vec3(2.6, 0.0, 0.0)), nearest_to(torus, Vec3(2.6, 0.0, 0.0))}};
        o.surgery = {{c_shape.apexes[0], c_shape.apexes[1]}};
        const PantsMap r = map_by_pants(sphere, torus, o);
        CHECK(r.report["surgery"]["pairs"][0]["target_handle"] == 0);
        CHECK(r.source.pants.size() == 1);  // a sphere with three holes, a torus with one
        CHECK(r.target.pants.size() == 1);
        const SurfaceMap& map = r.map;
        // The map's source is the C without the two points' one-rings: the tube, its first vertices.
        const Connectivity opened(map.source());
        REQUIRE(opened.boundary_vertex_loops().size() == 2);
        for (int v = 0; v < tube.vertex_count(); ++v)
            REQUIRE(map.source().positions[size_t(v)] == tube.positions[size_t(v)]);
        CHECK(largest_disagreement_at_vertices(map) < 1e-9);
        const MapQuality q_map = map_quality(map);
        INFO(q_map.verdict);
        CHECK(q_map.flipped_triangles == 0);
        CHECK(q_map.bijective);
        // Both holes' rims land on the handle cycle, and between them they cover it.
        std::vector<int> handle;
        for (const pants::Cycle& c : r.target.cycles)
            if (c.kind == pants::CycleKind::Handle) handle = c.vertices;
        REQUIRE(!handle.empty());
        const std::vector<Vec3> images = map.image_positions();
        double off = 0.0;
        for (const std::vector<int>& rim : opened.boundary_vertex_loops())
            for (const int v : rim) {
                double nearest = std::numeric_limits<double>::infinity();
                for (size_t i = 0; i < handle.size(); ++i)
                    nearest = std::min(
                        nearest, distance_to_segment(images[size_t(v)], r.target.mesh.positions[size_t(handle[i])],
                                                     r.target.mesh.positions[size_t(handle[(i + 1) % handle.size()])]));
                off = std::max(off, nearest);
            }
        CHECK(off < 1e-9);
        // The cycles correspond by index: the source's at the handle cycle's two sides are the holes.
        REQUIRE(r.source_cycles.size() == r.target_cycles.size());
        for (size_t k = 0; k < r.target.cycles.size(); ++k) {
            if (r.target.cycles[k].kind != pants::CycleKind::Handle) continue;
            for (const size_t side : {k, r.target_cycles.size() - 1})
                for (const int v : r.source_cycles[side]) CHECK(opened.is_boundary_vertex(v));
        }
        // Every target vertex has a preimage, which maps back onto it: onto the whole torus.
        double back = 0.0;
        for (int v = 0; v < map.target().vertex_count(); ++v) {
            SurfacePoint at;
            const Connectivity tc(map.target());
            at.face = Connectivity::face_of(tc.vertex_halfedge(v));
            at.bary = Vec3::Zero();
            for (int k = 0; k < 3; ++k)
                if (map.target().faces[size_t(at.face)][size_t(k)] == v) at.bary[k] = 1.0;
            const Vec3 again = position_of(map.target(), map.evaluate(map.evaluate_inverse(at)));
            back = std::max(back, (again - map.target().positions[size_t(v)]).norm());
            if (v > 400) break;  // a sample: the connectivity is rebuilt per vertex
        }
        CHECK(back < 1e-6);
        CHECK(std::abs(q_map.area_ratio - 1.0) < 0.05);
        CHECK(q_map.mean_dilatation < 1.5);
        MESSAGE("a capped C onto the torus by one surgery pair: mean D' "
                << q_map.mean_dilatation << ", max D' " << q_map.max_dilatation << ", area ratio " << q_map.area_ratio
                << ", rims off the handle cycle by " << off);
    }

    TEST_CASE("a_genus_0_surface_with_two_surgery_pairs_maps_onto_genus_2_each_pair_onto_the_handle_beside_it") {
        // The genus-2 slab with a gap cut through the outer rim of each hole, each end capped: genus
        // 0 with four apexes, two per gap. Each gap's pair goes onto the handle at its side of the
        // slab (positional), on a finer mesh of the slab.
        const Mesh slab = make_genus_surface(2, 24);
        std::vector<int> kept;
        for (int f = 0; f < slab.face_count(); ++f) {
            const Face& t = slab.faces[size_t(f)];
            const Vec3 c =
                (slab.positions[size_t(t[0])] + slab.positions[size_t(t[1])] + slab.positions[size_t(t[2])]) / 3.0;
            if (!(std::abs(c.x()) > 1.3 && std::abs(c.y()) < 0.25)) kept.push_back(f);
        }
        const Mesh cut = extract_faces(slab, kept).mesh;
        const ConedMesh closed = cone_boundaries(cut, Connectivity(cut));
        REQUIRE(closed.apexes.size() == 4);
        std::vector<int> left, right;
        for (const int a : closed.apexes) (closed.mesh.positions[size_t(a)].x() < 0.0 ? left : right).push_back(a);
        REQUIRE(left.size() == 2);
        REQUIRE(right.size() == 2);
        const Mesh target = make_genus_surface(2, 32);
        PantsMapOptions o;
        o.surgery = {{right[0], right[1]}, {left[0], left[1]}};
        const PantsMap r = map_by_pants(closed.mesh, target, o);
        const MapQuality q = map_quality(r.map);
        INFO(q.verdict);
        CHECK(q.flipped_triangles == 0);
        CHECK(q.bijective);
        CHECK(largest_disagreement_at_vertices(r.map) < 1e-9);
        // Each pair's handle cycle lies on its side of the slab.
        for (int pair = 0; pair < 2; ++pair) {
            const int handle = r.report["surgery"]["pairs"][size_t(pair)]["target_handle"];
            double x = 0.0;
            int count = 0;
            for (const pants::Cycle& c : r.target.cycles)
                if (c.kind == pants::CycleKind::Handle && c.origin == pair)
                    for (const int v : c.vertices) {
                        x += r.target.mesh.positions[size_t(v)].x();
                        ++count;
                    }
            REQUIRE(count > 0);
            INFO("pair " << pair << " onto handle " << handle);
            CHECK((x / count > 0.0) == (pair == 0));
        }
        CHECK(q.mean_dilatation < 2.5);
        MESSAGE("genus 0 with two surgery pairs onto the genus-2 slab: mean D' " << q.mean_dilatation << ", max D' "
                                                                                 << q.max_dilatation);
    }

    TEST_CASE("guides_on_both_surfaces_steer_the_pants_maps_cut_onto_the_equator") {
        // Two markers near each pole of two UV spheres of different resolutions: unguided, the cut
        // between the pairs runs round the north pair, over the pole, on each; with the equator
        // sketched on both, it follows the equator on both, and the map is certified.
        const auto source = shared_mesh(make_uv_sphere(1.0, 32));
        const auto target = shared_mesh(make_uv_sphere(1.0, 48));
        const std::vector<Vec3> poles{Vec3(0.4, 0.0, 0.9).normalized(), Vec3(-0.4, 0.0, 0.9).normalized(),
                                      Vec3(0.4, 0.0, -0.9).normalized(), Vec3(-0.4, 0.0, -0.9).normalized()};
        MapOptions o = pants_options(*source, *target, poles, poles);
        const auto off_equator = [](const pants::PantsDecomposition& d) {
            double worst = 0.0;
            for (const int v : d.cycles.back().vertices)
                worst = std::max(worst, std::abs(d.mesh.positions[size_t(v)].z()));
            return worst;
        };
        const auto decompositions = [&](const MapOptions& options) {
            PantsMapOptions p;
            for (const Landmark& l : options.genus0.landmarks) p.markers.push_back({l.source_vertex, l.target_vertex});
            p.source_guides = options.pants_source_guides;
            p.target_guides = options.pants_target_guides;
            return map_by_pants(*source, *target, p);
        };
        const PantsMap plain = decompositions(o);
        pants::DecompositionOptions::Guide guide;
        guide.cycle = 4;  // the one cut, after the four punches
        for (int k = 0; k < 32; ++k)
            guide.points.push_back(Vec3(std::cos(kPi * k / 16.0), std::sin(kPi * k / 16.0), 0.0));
        o.pants_source_guides = o.pants_target_guides = {guide};
        const PantsMap guided = decompositions(o);
        MESSAGE("the cut's largest |z|: unguided " << off_equator(plain.source) << " and " << off_equator(plain.target)
                                                   << ", guided " << off_equator(guided.source) << " and "
                                                   << off_equator(guided.target));
        CHECK(off_equator(plain.source) > 0.5);
        CHECK(off_equator(plain.target) > 0.5);
        CHECK(off_equator(guided.source) < 0.05);
        CHECK(off_equator(guided.target) < 0.05);
        const BuiltMap built = map_surfaces(source, target, o);
        const MapQuality q = map_quality(built.map);
        INFO(q.verdict);
        CHECK(q.bijective);
        CHECK(largest_disagreement_at_vertices(built.map) < 1e-9);
        // A guide naming a cycle the decomposition does not have is refused by name.
        o.pants_target_guides[0].cycle = 40;
        CHECK(status_of([&] { map_surfaces(source, target, o); }) == SMAP_ERROR_INVALID_ARGUMENT);
    }

    TEST_CASE("surgery_pairs_are_refused_on_a_source_of_genus_1_and_in_the_wrong_number") {
        const Mesh sphere = make_icosphere(1.0, 2);
        const Mesh torus = make_torus(2.0, 0.6, 24);
        std::string message;
        PantsMapOptions o;
        o.markers = {{0, 0}};
        o.surgery = {{5, 9}};
        CHECK(status_of([&] { map_by_pants(torus, torus, o); }, &message) == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(message.find("the source must have genus 0") != std::string::npos);
        o.surgery = {{5, 9}, {20, 30}};
        CHECK(status_of([&] { map_by_pants(sphere, torus, o); }, &message) == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(message.find("2 surgery pairs for a target of genus 1") != std::string::npos);
        o.surgery = {{5, 99999}};
        CHECK(status_of([&] { map_by_pants(sphere, torus, o); }, &message) == SMAP_ERROR_INDEX_OUT_OF_RANGE);
        CHECK(message.find("surgery pair 0 names vertex 99999") != std::string::npos);
        // A surgery point on the boundary is named as the caller gave it (a disk onto a holed torus).
        const Mesh disk = make_disk(1.0, 48);
        const Connectivity dc(disk);
        int rim = 0;
        while (!dc.is_boundary_vertex(rim)) ++rim;
        std::vector<int> most;
        for (int f = 1; f < torus.face_count(); ++f) most.push_back(f);
        const Mesh holed = extract_faces(torus, most).mesh;
        PantsMapOptions on_rim;
        on_rim.surgery = {{nearest_to(disk, Vec3(0.2, 0.0, 0.0)), rim}};
        CHECK(status_of([&] { map_by_pants(disk, holed, on_rim); }, &message) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(message.find("surgery point 1 of pair 0 (vertex " + std::to_string(rim) + ") is on the boundary") !=
              std::string::npos);
    }

    TEST_CASE("the_demo_pairs_of_genus_2_and_3_map_by_pants_certified") {
        // The checker surfaces onto their bent partners (data/): different shapes, no markers; the
        // target's cycles and seam ends settled towards the source's, aligned in space.
        for (const char* genus : {"2", "3"}) {
            INFO("genus " << std::string(genus));
            const auto source =
                shared_mesh(io::load_mesh(source_path(std::string("data/checker_genus") + genus + ".glb")));
            const auto target =
                shared_mesh(io::load_mesh(source_path(std::string("data/bent_genus") + genus + ".glb")));
            MapOptions o;
            o.method = MapMethod::Pants;
            const BuiltMap built = map_surfaces(source, target, o);
            const SurfaceMap& map = built.map;
            CHECK(largest_disagreement_at_vertices(map) < 1e-9);
            const MapQuality q = map_quality(map);
            INFO(q.verdict);
            CHECK(q.flipped_triangles == 0);
            CHECK(q.bijective);
            CHECK(q.mean_dilatation < 2.0);
            MESSAGE("checker genus " << std::string(genus) << " onto bent by pants (pairing "
                                     << built.construction["pairing"]["pairing"].get<std::string>() << "): mean D' "
                                     << q.mean_dilatation << ", max D' " << q.max_dilatation);
        }
    }

    TEST_CASE("a_torus_onto_a_squashed_torus_through_one_marker_by_pants_is_certified_and_continuous") {
        const auto torus = shared_mesh(io::load_mesh(source_path("data/checker_torus.glb")));
        const auto squashed = shared_mesh(io::load_mesh(source_path("data/squashed_torus.glb")));
        MapOptions o;
        o.method = MapMethod::Pants;
        o.genus0.landmarks.push_back({0, 0});
        const BuiltMap built = map_surfaces(torus, squashed, o);
        const SurfaceMap& map = built.map;
        CHECK((map.image_positions()[0] - map.target().positions[0]).norm() < 1e-12);
        CHECK(largest_disagreement_at_vertices(map) < 1e-9);
        const MapQuality q = map_quality(map);
        INFO(q.verdict);
        CHECK(q.flipped_triangles == 0);
        CHECK(q.bijective);
        MESSAGE("torus onto squashed torus by pants: mean D' " << q.mean_dilatation << ", max D' " << q.max_dilatation);
        // The relaxation of 4.5: the same map without it is certified too, with a larger D' (both
        // measured by map_quality, independently of the relaxation's own energy), and the report
        // gives the vertex map's D' before and after.
        MapOptions unrelaxed = o;
        unrelaxed.pants_relaxation_iterations = 0;
        const BuiltMap composed = map_surfaces(torus, squashed, unrelaxed);
        const MapQuality before = map_quality(composed.map);
        CHECK(before.bijective);
        CHECK(q.mean_dilatation < before.mean_dilatation - 0.05);
        CHECK(composed.construction["relaxation"].count("hexagons") == 0);
        const nlohmann::ordered_json& relaxation = built.construction["relaxation"];
        CHECK(relaxation["mean_dilatation_after"].get<double>() < relaxation["mean_dilatation_before"].get<double>());
        CHECK(relaxation["hexagons"].size() == 2 * built.construction["decompositions"]["source"]["pants"].size());
        for (const auto& row : relaxation["hexagons"]) CHECK(row["energy_after"] <= row["energy_before"]);
        MESSAGE("the relaxation took torus onto squashed torus from mean D' " << before.mean_dilatation << " to "
                                                                              << q.mean_dilatation);
        // Different genera are refused by name.
        MapOptions other = o;
        const auto genus2 = shared_mesh(make_genus_surface(2, 16));
        CHECK(status_of([&] { map_surfaces(torus, genus2, other); }) != SMAP_OK);
    }

    TEST_CASE("a_sphere_onto_a_turned_ellipsoid_and_onto_a_finer_sphere_sends_each_marker_onto_its_partner_certified") {
        const auto sphere = shared_mesh(make_icosphere(1.0, 3));
        const Eigen::Matrix3d turn = random_rotation(7);
        Mesh stretched = make_ellipsoid(1.0, 1.4, 0.8, 40);
        for (Vec3& p : stretched.positions) p = turn * p;
        const auto ellipsoid = shared_mesh(stretched);
        const auto finer = shared_mesh(make_icosphere(1.0, 4));
        struct Case {
            std::shared_ptr<const Mesh> target;
            int markers;
            const char* name;
        };
        for (const Case& c : {Case{ellipsoid, 3, "turned ellipsoid, 3 markers (one pants)"},
                              Case{finer, 4, "finer sphere, 4 markers (two pants)"}}) {
            INFO(std::string(c.name));
            std::vector<Vec3> partners;
            for (const Vec3& d : marker_directions(c.markers))
                partners.push_back(c.target == ellipsoid ? Vec3(turn * d.cwiseProduct(Vec3(1.0, 1.4, 0.8))) : d);
            const MapOptions o = pants_options(*sphere, *c.target, marker_directions(c.markers), partners);
            const BuiltMap built = map_surfaces(sphere, c.target, o);
            const SurfaceMap& map = built.map;
            const std::vector<Vec3> images = map.image_positions();
            for (const Landmark& l : o.genus0.landmarks) {
                INFO("marker " << l.source_vertex << " -> " << l.target_vertex);
                CHECK((images[size_t(l.source_vertex)] - map.target().positions[size_t(l.target_vertex)]).norm() <
                      1e-12);
            }
            CHECK(largest_disagreement_at_vertices(map) < 1e-9);
            const MapQuality q = map_quality(map);
            INFO(q.verdict);
            CHECK(q.forward_misses == 0);
            CHECK(q.inverse_misses == 0);
            CHECK(q.round_trip_error < 1e-6);
            CHECK(q.flipped_triangles == 0);
            CHECK(q.bijective);
            CHECK(std::abs(q.area_ratio - 1.0) < 2e-2);
            CHECK(q.mean_dilatation < 1.5);
            MESSAGE(std::string(c.name) << ": mean D' " << q.mean_dilatation << ", max D' " << q.max_dilatation
                                        << ", area ratio " << q.area_ratio);
        }
    }

    TEST_CASE("a_pants_map_whose_straight_image_triangles_fold_is_cut_into_its_hexagon_cells_and_certified") {
        // Onto an ellipsoid of axes 1 : 2 : 0.6 through five markers the hexagon layouts stretch
        // by up to two orders of magnitude, and straight image triangles of source faces across
        // their creases turn over. Cut into their cells with the partner hexagons' layout
        // triangles (layout_overlay.h), none does; the markers, the cycles and seams and the
        // input's vertices keep their images.
        const auto sphere = shared_mesh(make_icosphere(1.0, 3));
        const auto ellipsoid = shared_mesh(make_ellipsoid(1.0, 2.0, 0.6, 60));
        std::vector<Vec3> partners;
        for (const Vec3& d : marker_directions(5)) partners.push_back(d.cwiseProduct(Vec3(1.0, 2.0, 0.6)));
        MapOptions o = pants_options(*sphere, *ellipsoid, marker_directions(5), partners);
        o.genus0.fold_refinement_rounds = 0;
        const BuiltMap laid = map_surfaces(sphere, ellipsoid, o);
        const int folded = int(folded_image_faces(laid.map).size());
        o.genus0.fold_refinement_rounds = 6;
        const BuiltMap cut = map_surfaces(sphere, ellipsoid, o);
        const auto& r = cut.construction["fold_refinement"];
        MESSAGE(folded << " folded image triangles as laid out; cut: " << r.dump());
        CHECK(folded > 0);
        CHECK(r["folded_before"].get<int>() == folded);
        CHECK(r["folded_after"].get<int>() == 0);
        CHECK(r["added_vertices"].get<int>() > 0);
        const MapQuality q = map_quality(cut.map);
        INFO(q.verdict);
        CHECK(q.flipped_triangles == 0);
        CHECK(q.bijective);
        CHECK(largest_disagreement_at_vertices(cut.map) < 1e-9);
        const std::vector<Vec3> before = laid.map.image_positions(), after = cut.map.image_positions();
        REQUIRE(cut.map.source().vertex_count() == laid.map.source().vertex_count() + r["added_vertices"].get<int>());
        double moved = 0.0;
        for (int v = 0; v < laid.map.source().vertex_count(); ++v)
            moved = std::max(moved, (before[size_t(v)] - after[size_t(v)]).norm());
        CHECK(moved < 1e-12);
        // Short of rounds the folds stay. With 3 the relaxed layout leaves more than the one
        // without it: the relaxation is undone, and the map is the unrelaxed one. With 1 both
        // leave as many: the relaxed map stays.
        for (const int rounds : {3, 1}) {
            INFO(rounds << " rounds of fold refinement");
            o.genus0.fold_refinement_rounds = rounds;
            o.pants_relaxation_iterations = kPantsRelaxationIterations;
            const BuiltMap short_of_rounds = map_surfaces(sphere, ellipsoid, o);
            const auto& folds = short_of_rounds.construction["relaxation"]["folded_after_refinement"];
            REQUIRE(folds.is_object());
            CHECK(folds["relaxed"].get<int>() > 0);
            o.pants_relaxation_iterations = 0;
            const BuiltMap unrelaxed = map_surfaces(sphere, ellipsoid, o);
            CHECK(unrelaxed.construction["fold_refinement"]["folded_after"] == folds["unrelaxed"]);
            const bool undone = folds["unrelaxed"].get<int>() < folds["relaxed"].get<int>();
            CHECK(undone == (rounds == 3));
            CHECK(short_of_rounds.construction["relaxation"].count("undone") == size_t(undone));
            CHECK((short_of_rounds.map.image_positions() == unrelaxed.map.image_positions()) == undone);
        }
        for (const Landmark& l : o.genus0.landmarks)
            CHECK((after[size_t(l.source_vertex)] - cut.map.target().positions[size_t(l.target_vertex)]).norm() <
                  1e-12);
    }

    TEST_CASE("the_pants_map_refuses_too_few_markers_and_names_the_surface") {
        const auto sphere = shared_mesh(make_icosphere(1.0, 2));
        MapOptions o;
        o.method = MapMethod::Pants;
        o.genus0.landmarks = {{0, 0}, {1, 1}};
        std::string message;
        CHECK(status_of([&] { map_surfaces(sphere, sphere, o); }, &message) == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(message.find("the source: pants decomposition needs a negative Euler characteristic") !=
              std::string::npos);
        CHECK(map_method_named("pants") == MapMethod::Pants);
    }
}
