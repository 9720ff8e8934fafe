// Maps between closed surfaces of genus >= 2 under the target's hyperbolic metric: onto another
// triangulation of the same surface the harmonic map is the identity, onto a moved, turned and
// scaled copy it is that similarity; the energy never increases; the certificate is computed
// from the image triangles alone (orientation, hyperbolic area against 4 pi (g - 1), angle sums).
#include "mesh/geometry.h"
#include "mesh/primitives.h"
#include "surfacemap/fold_refinement.h"
#include "surfacemap/homotopy_class.h"
#include "surfacemap/hyperbolic_map.h"
#include "surfacemap/map_quality.h"
#include "io/io.h"
#include "test_support.h"

#include <doctest.h>

#include <cmath>
#include <memory>
#include <set>

using namespace smap;
using namespace smap::surfacemap;
using smap::test::midpoint_subdivision;
using smap::test::moved;
using smap::test::random_rotation;

namespace {

std::shared_ptr<const Mesh> genus_surface(int genus, int resolution) {
    return std::make_shared<const Mesh>(make_genus_surface(genus, resolution));
}

// Mean and largest distance of each source vertex's image from the vertex itself (the map is
// the identity of the surface), over the source's bounding-box diagonal.
std::pair<double, double> displacement(const SurfaceMap& map) {
    const std::vector<Vec3> image = map.image_positions();
    double sum = 0.0, worst = 0.0;
    for (int v = 0; v < map.source().vertex_count(); ++v) {
        const double d = (image[size_t(v)] - map.source().positions[size_t(v)]).norm();
        sum += d;
        worst = std::max(worst, d);
    }
    const double diagonal = bounding_box(map.source()).diagonal();
    return {sum / map.source().vertex_count() / diagonal, worst / diagonal};
}

// The map's images against where each source vertex is known to go (`expected`, per source
// vertex), relative to the target's diagonal: mean and largest.
std::pair<double, double> error_against(const SurfaceMap& map, const std::vector<Vec3>& expected) {
    const std::vector<Vec3> image = map.image_positions();
    double sum = 0.0, worst = 0.0;
    for (size_t v = 0; v < image.size(); ++v) {
        const double d = (image[v] - expected[v]).norm();
        sum += d;
        worst = std::max(worst, d);
    }
    const double diagonal = bounding_box(map.target()).diagonal();
    return {sum / double(image.size()) / diagonal, worst / diagonal};
}

// A few rounds of umbrella smoothing, a different surface near the input.
Mesh smoothed(Mesh mesh, int rounds) {
    const Connectivity c(mesh);
    for (int round = 0; round < rounds; ++round) {
        std::vector<Vec3> next = mesh.positions;
        for (int v = 0; v < mesh.vertex_count(); ++v) {
            Vec3 sum = Vec3::Zero();
            int count = 0;
            c.for_each_outgoing(v, [&](int h) {
                sum += mesh.positions[size_t(c.to(h))];
                ++count;
            });
            if (count > 0) next[size_t(v)] = 0.5 * mesh.positions[size_t(v)] + 0.5 * sum / count;
        }
        mesh.positions = std::move(next);
    }
    return mesh;
}

}  // namespace

TEST_SUITE("surfacemap") {
    TEST_CASE("hyperbolic_map_between_two_triangulations_of_a_genus_2_surface_is_the_identity") {
        const auto source = genus_surface(2, 40), target = genus_surface(2, 56);
        const HyperbolicMap m = map_hyperbolic(source, target);
        const auto& s = m.stats;
        const auto [mean, worst] = displacement(m.map);
        MESSAGE("genus 2 identity: " << source->vertex_count() << " -> " << target->vertex_count() << " vertices, "
                                     << s.iterations << " iterations, energy " << s.history.front().energy << " -> "
                                     << s.history.back().energy << ", mean D' " << s.history.back().mean_dilatation
                                     << ", mean displacement " << mean << ", worst " << worst << ", "
                                     << s.relaxation_seconds << " s relaxing");
        CHECK(s.converged);
        CHECK(s.bijective);
        CHECK(std::abs(s.target_area - 4.0 * M_PI) < 1e-8 * 4.0 * M_PI);
        for (size_t k = 1; k < s.history.size(); ++k) CHECK(s.history[k].energy <= s.history[k - 1].energy);
        CHECK(mean < 5e-3);
        const MapQuality q = map_quality(m.map);
        CHECK(q.flipped_triangles == 0);
        CHECK(q.round_trip_error < 1e-3);
    }

    TEST_CASE("hyperbolic_map_identity_error_falls_under_refinement_for_genus_3") {
        double previous = 1.0;
        for (int resolution : {32, 48}) {
            const auto source = genus_surface(3, resolution), target = genus_surface(3, resolution + 14);
            const HyperbolicMap m = map_hyperbolic(source, target);
            const auto [mean, worst] = displacement(m.map);
            MESSAGE("genus 3 identity at " << source->vertex_count() << " vertices: mean " << mean << ", worst "
                                           << worst << ", " << m.stats.iterations << " iterations");
            CHECK(m.stats.bijective);
            CHECK(std::abs(m.stats.image_area - 8.0 * M_PI) < 1e-6 * 8.0 * M_PI);
            CHECK(mean < 5e-3);
            CHECK(mean < previous);
            previous = mean;
        }
    }

    TEST_CASE("hyperbolic_map_onto_a_moved_turned_scaled_copy_is_that_similarity") {
        const auto source = genus_surface(2, 40);
        const Eigen::Matrix3d rotation = random_rotation(7);
        const double scale = 2.5;
        Mesh copy = moved(*source, rotation, scale);
        for (Vec3& p : copy.positions) p += Vec3(3.0, -1.0, 2.0);
        const auto target = smap::test::shared_mesh(std::move(copy));
        const HyperbolicMap m = map_hyperbolic(source, target);
        std::vector<Vec3> expected = target->positions;
        const auto [mean, worst] = error_against(m.map, expected);
        const MapQuality q = map_quality(m.map);
        MESSAGE("similarity: alignment '" << m.stats.alignment.candidate << "' scale " << m.stats.alignment.scale
                                          << ", mean error " << mean << ", worst " << worst << ", D' mean "
                                          << q.mean_dilatation << " max " << q.max_dilatation);
        CHECK(std::abs(m.stats.alignment.scale / scale - 1.0) < 1e-9);
        CHECK(m.stats.bijective);
        CHECK(mean < 1e-3);
        CHECK(std::abs(q.mean_dilatation - 1.0) < 1e-2);
    }

    TEST_CASE("hyperbolic_map_of_a_deformed_surface_decreases_the_energy_monotonically_to_a_certified_map") {
        // Stretched along x, squeezed along y, bent in z: the closest points are far from harmonic.
        Mesh deformed = make_genus_surface(2, 40);
        for (Vec3& p : deformed.positions) p = Vec3(1.3 * p.x(), 0.75 * p.y(), p.z() + 0.25 * std::sin(p.x()));
        const auto source = smap::test::shared_mesh(std::move(deformed)), target = genus_surface(2, 52);
        const HyperbolicMap m = map_hyperbolic(source, target);
        const auto& h = m.stats.history;
        MESSAGE("deformed: energy " << h.front().energy << " -> " << h.back().energy << " in " << m.stats.iterations
                                    << " iterations, D' mean " << h.front().mean_dilatation << " -> "
                                    << h.back().mean_dilatation << ", " << m.stats.clamped_weights
                                    << " clamped weights");
        CHECK(m.stats.converged);
        CHECK(m.stats.bijective);
        CHECK(h.back().energy < 0.99 * h.front().energy);
        for (size_t k = 1; k < h.size(); ++k) CHECK(h[k].energy <= h[k - 1].energy);
        const MapQuality q = map_quality(m.map);
        CHECK(q.flipped_triangles == 0);
        CHECK(q.round_trip_error < 1e-3);
    }

    TEST_CASE("hyperbolic_map_keeps_landmarks_on_their_targets") {
        const auto source = genus_surface(2, 40), target = genus_surface(2, 52);
        HyperbolicMapOptions options;
        // Two source vertices held at the target vertices nearest to them (a little away from where
        // the harmonic map would send them).
        auto nearest = [&](int v) {
            int best = 0;
            for (int w = 0; w < target->vertex_count(); ++w)
                if ((target->positions[size_t(w)] - source->positions[size_t(v)]).squaredNorm() <
                    (target->positions[size_t(best)] - source->positions[size_t(v)]).squaredNorm())
                    best = w;
            return best;
        };
        for (int v : {0, source->vertex_count() / 2}) options.landmarks.push_back({v, nearest(v)});
        const HyperbolicMap m = map_hyperbolic(source, target, options);
        const std::vector<Vec3> image = m.map.image_positions();
        for (const Landmark& l : options.landmarks)
            CHECK((image[size_t(l.source_vertex)] - target->positions[size_t(l.target_vertex)]).norm() < 1e-9);
        CHECK(m.stats.bijective);
    }

    TEST_CASE("hyperbolic_map_refuses_landmarks_that_contradict_the_pairing") {
        // A landmark on handle 1 of the source, held at its place on the target: the identity's
        // class (closest points) keeps it on handle 1; the pairing 2,1 sends handle 1
        // onto handle 2 and contradicts it, which is refused before anything is relaxed.
        const auto source = genus_surface(2, 40), target = genus_surface(2, 52);
        const Connectivity c(*source), tc(*target);
        const HomologyBasis source_basis = homology_basis(*source, c), target_basis = homology_basis(*target, tc);
        const int on_handle = source_basis.loop_paths[2].front();  // on the tunnel loop of handle 1
        int partner = 0;
        for (int w = 0; w < target->vertex_count(); ++w)
            if ((target->positions[size_t(w)] - source->positions[size_t(on_handle)]).squaredNorm() <
                (target->positions[size_t(partner)] - source->positions[size_t(on_handle)]).squaredNorm())
                partner = w;
        CHECK(nearest_handles(*source, c, source_basis, {on_handle}) == std::vector<int>{0});
        CHECK(nearest_handles(*target, tc, target_basis, {partner}) == std::vector<int>{0});

        HyperbolicMapOptions options;
        options.landmarks = {{on_handle, partner}};
        const HyperbolicMap kept = map_hyperbolic(source, target, options);
        REQUIRE(!kept.stats.pairing.empty());  // handle 1 onto handle 1 (either orientation)
        CHECK(std::abs(signed_handles_of(kept.stats.pairing)[0]) == 1);
        CHECK(kept.stats.bijective);
        options.pairing = {2, 1};
        std::string message;
        CHECK(smap::test::status_of([&] { map_hyperbolic(source, target, options); }, &message) ==
              SMAP_ERROR_INVALID_ARGUMENT);
        MESSAGE(message);
        CHECK(message.find("landmark pair 0 (" + std::to_string(on_handle) + ", " + std::to_string(partner) + ")") !=
              std::string::npos);
        CHECK(message.find("target handle 2") != std::string::npos);
    }

    TEST_CASE("hyperbolic_map_cuts_needles_whose_straight_images_fold_into_overlay_cells") {
        // Every fifth face of the genus-2 surface split at a point 0.2% off the middle of its first
        // edge (a needle with an angle near 180 degrees): certified in the disk, the straight 3D
        // image triangles of some needles turn over; cut into their overlay cells, none does.
        Mesh needles = make_genus_surface(2, 24);
        const std::vector<Face> faces = needles.faces;
        needles.faces.clear();
        for (size_t f = 0; f < faces.size(); ++f) {
            const auto [a, b, c] = faces[f];
            if (f % 5) {
                needles.faces.push_back(faces[f]);
                continue;
            }
            needles.positions.push_back(0.499 * (needles.positions[size_t(a)] + needles.positions[size_t(b)]) +
                                        0.002 * needles.positions[size_t(c)]);
            const int p = needles.vertex_count() - 1;
            for (const Face& t : {Face{a, b, p}, Face{b, c, p}, Face{c, a, p}}) needles.faces.push_back(t);
        }
        const auto mesh = smap::test::shared_mesh(std::move(needles));
        HyperbolicMapOptions options;
        options.fold_refinement_rounds = 0;
        const HyperbolicMap kept = map_hyperbolic(mesh, mesh, options);
        const int folded = int(folded_image_faces(kept.map).size());
        options.fold_refinement_rounds = 6;
        const HyperbolicMap cut = map_hyperbolic(mesh, mesh, options);
        const FoldRefinement& r = cut.stats.fold_refinement;
        MESSAGE(folded << " folded image triangles; cut: " << r.folded_before << " -> " << r.folded_after << " in "
                       << r.rounds << " rounds, " << r.cut_faces << " faces cut, " << r.added_vertices
                       << " vertices added");
        CHECK(folded > 0);
        CHECK(r.folded_before == folded);
        CHECK(r.folded_after == 0);
        CHECK(folded_image_faces(cut.map).empty());
        CHECK(cut.map.source().vertex_count() == mesh->vertex_count() + r.added_vertices);
        // The input's vertices keep their images.
        const std::vector<Vec3> before = kept.map.image_positions(), after = cut.map.image_positions();
        double moved = 0.0;
        for (int v = 0; v < mesh->vertex_count(); ++v)
            moved = std::max(moved, (before[size_t(v)] - after[size_t(v)]).norm());
        CHECK(moved < 1e-9);
        const MapQuality q = map_quality(cut.map);
        CHECK(q.flipped_triangles == 0);
        CHECK(q.round_trip_error < 1e-6);
    }

    TEST_CASE("the_inverse_of_a_hyperbolic_map_cuts_target_faces_into_cells_inside_one_source_face_each") {
        // Texture transfer cuts the target where its UVs fold, through the inverse map's overlay
        // cells: every cell of a target face is its part of one source face's image. Checked here
        // on chosen target faces, from the refined map's own tables against the source's faces
        // (not the cells' construction): the three corners of each cell have preimages on one
        // source face's closure, the cells tile their faces, and the surface keeps its topology.
        const auto source = genus_surface(2, 24), target = genus_surface(2, 33);
        const HyperbolicMap m = map_hyperbolic(source, target);
        REQUIRE(m.stats.bijective);
        const SurfaceMap inverse = m.map.inverted();
        std::set<int> chosen;
        for (int t = 0; t < target->face_count(); t += 7) chosen.insert(t);
        FoldRefinement r;
        const SurfaceMap cut = refine_where_folded(inverse, 1, &r, [&](const SurfaceMap& candidate) {
            // The given map: the chosen faces; a refinement: none (one round).
            return candidate.source().vertex_count() == target->vertex_count()
                       ? std::vector<int>(chosen.begin(), chosen.end())
                       : std::vector<int>{};
        });
        const Mesh& refined = cut.source();
        MESSAGE(chosen.size() << " target faces chosen (target refined by " << m.stats.target_refined_vertices
                              << " vertices for its uniformization): " << r.cut_faces << " cut, " << r.added_vertices
                              << " vertices added, " << refined.face_count() << " faces");
        REQUIRE(r.cut_faces == int(chosen.size()));
        CHECK(refined.vertex_count() == target->vertex_count() + r.added_vertices);
        for (int v = 0; v < target->vertex_count(); ++v)
            CHECK(refined.positions[size_t(v)] == target->positions[size_t(v)]);
        const TopologySummary topology = test::topology_of(refined);
        CHECK(topology.euler_characteristic == -2);
        CHECK(topology.boundary_loop_count == 0);

        const Connectivity source_connectivity(*source);
        int cells = 0, cells_in_one_face = 0;
        std::vector<double> tiled(size_t(target->face_count()), 0.0);
        for (int g = 0; g < refined.face_count(); ++g) {
            const Face& corners = refined.faces[size_t(g)];
            const Vec3 centre = (refined.positions[size_t(corners[0])] + refined.positions[size_t(corners[1])] +
                                 refined.positions[size_t(corners[2])]) /
                                3.0;
            int parent = -1;
            for (int t : chosen) {
                const Face& f = target->faces[size_t(t)];
                const Vec3 b = barycentric_in_plane(centre, target->positions[size_t(f[0])],
                                                    target->positions[size_t(f[1])], target->positions[size_t(f[2])]);
                const Vec3 back = b[0] * target->positions[size_t(f[0])] + b[1] * target->positions[size_t(f[1])] +
                                  b[2] * target->positions[size_t(f[2])];
                if (b.minCoeff() > -1e-9 && (back - centre).norm() < 1e-9) parent = t;
            }
            if (parent < 0) continue;
            ++cells;
            tiled[size_t(parent)] += face_area(refined, g);
            // The source vertices each corner's preimage has weight on: together at most one face's.
            std::set<int> support;
            for (int k = 0; k < 3; ++k) {
                const SurfacePoint& p = cut.forward()[size_t(corners[size_t(k)])];
                for (int j = 0; j < 3; ++j)
                    if (p.bary[j] > 1e-5) support.insert(source->faces[size_t(p.face)][size_t(j)]);
            }
            bool one_face = support.size() < 3;
            if (support.size() == 3)
                source_connectivity.for_each_outgoing(*support.begin(), [&](int h) {
                    const Face& f = source->faces[size_t(h / 3)];
                    one_face = one_face || std::all_of(support.begin(), support.end(), [&](int v) {
                                   return std::find(f.begin(), f.end(), v) != f.end();
                               });
                });
            if (one_face) ++cells_in_one_face;
        }
        MESSAGE(cells << " cells, " << cells_in_one_face << " of them inside one source face");
        CHECK(cells > 2 * int(chosen.size()));  // the source's images do cut the chosen faces
        CHECK(cells_in_one_face == cells);
        double worst = 0.0;
        for (int t : chosen)
            worst = std::max(worst, std::abs(tiled[size_t(t)] - face_area(*target, t)) / face_area(*target, t));
        CAPTURE(worst);
        CHECK(worst < 1e-9);
        CHECK(map_quality(cut).round_trip_error < 1e-6);
    }

    TEST_CASE("hyperbolic_map_refuses_what_it_cannot_map") {
        const auto two = genus_surface(2, 24), three = genus_surface(3, 24);
        std::string message;
        CHECK(smap::test::status_of([&] { map_hyperbolic(two, three); }, &message) == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(message.find("genus 2") != std::string::npos);
        const auto torus = smap::test::shared_mesh(make_torus(1.0, 0.4, 24));
        CHECK(smap::test::status_of([&] { map_hyperbolic(torus, torus); }, &message) == SMAP_ERROR_WRONG_TOPOLOGY);
        CHECK(message.rfind("target: ", 0) == 0);
        HyperbolicMapOptions bad;
        bad.tolerance = 0.0;
        CHECK(smap::test::status_of([&] { map_hyperbolic(two, two, bad); }) == SMAP_ERROR_INVALID_ARGUMENT);
    }

    TEST_CASE("real_genus_3_and_4_meshes_map_onto_subdivided_and_smoothed_copies_by_the_identity") {
        for (const char* name : {"3holes.off", "fertility.off"}) {
            const std::string path = smap::test::corpus_path(name);
            if (path.empty()) {
                MESSAGE("skipped: ../shared/meshes/" << name << " is not there");
                continue;
            }
            CAPTURE(name);
            const auto source = smap::test::shared_mesh(io::load_mesh(path));
            const auto subdivided = smap::test::shared_mesh(midpoint_subdivision(*source));
            const auto smooth = smap::test::shared_mesh(smoothed(*subdivided, 3));
            for (const auto& target : {subdivided, smooth}) {
                const HyperbolicMap m = map_hyperbolic(source, target);
                // The subdivision keeps the source's vertices first, so vertex v's image should be
                // target vertex v (moved by the smoothing in the second case).
                std::vector<Vec3> expected(target->positions.begin(),
                                           target->positions.begin() + source->vertex_count());
                const auto [mean, worst] = error_against(m.map, expected);
                MESSAGE(std::string(name) << " onto " << std::string(target == subdivided ? "subdivided" : "smoothed")
                                          << " copy: mean " << mean << ", worst " << worst << ", " << m.stats.iterations
                                          << " iterations, " << m.stats.relaxation_seconds << " s");
                CHECK(m.stats.bijective);
                CHECK(mean < 1e-2);
            }
        }
    }

    TEST_CASE("hyperbolic_map_from_the_4g_gon_chooses_the_class_of_least_energy_which_is_the_identity's") {
        // Both canonical systems grown from corresponding base points; of the two handle shifts
        // the identity's class has the least harmonic energy, and the harmonic map in it is the one
        // the closest points reach (unique in its class).
        const auto source = genus_surface(2, 40), target = genus_surface(2, 56);
        HyperbolicMapOptions polygon;
        polygon.initial_map = InitialMap::Polygon;
        const HyperbolicMap from_polygon = map_hyperbolic(source, target, polygon);
        const HyperbolicMap from_points = map_hyperbolic(source, target);
        const auto& s = from_polygon.stats;
        REQUIRE(s.shift_energies.size() == 2);
        MESSAGE("4g-gon: shift energies " << s.shift_energies[0] << ", " << s.shift_energies[1] << "; chose "
                                          << s.handle_shift << " after " << s.iterations << " iterations");
        CHECK(s.initial_map == "4g-gon");
        CHECK(s.handle_shift == 0);
        CHECK(s.bijective);
        CHECK(s.shift_energies[0] < s.shift_energies[1]);
        const std::vector<Vec3> a = from_polygon.map.image_positions(), b = from_points.map.image_positions();
        double worst = 0.0;
        for (size_t v = 0; v < a.size(); ++v) worst = std::max(worst, (a[v] - b[v]).norm());
        CHECK(worst / bounding_box(*source).diagonal() < 1e-2);
        HyperbolicMapOptions bad;
        bad.handle_shift = 2;
        CHECK(smap::test::status_of([&] { map_hyperbolic(source, target, bad); }) == SMAP_ERROR_INVALID_ARGUMENT);
    }

}  // TEST_SUITE
