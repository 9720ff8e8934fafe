// The 4g-gon initial map (dissertation 5.3.2) and the uniqueness of the harmonic map in its
// homotopy class (figure 33): relaxed from the polygon map and from the closest-point map, the
// map between two triangulations of one genus-2 surface is the same.
#include "mesh/geometry.h"
#include "mesh/primitives.h"
#include "surfacemap/hyperbolic_map.h"
#include "surfacemap/polygon_initial_map.h"
#include "test_support.h"
#include "topology/system_of_loops.h"

#include <doctest.h>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <memory>
#include <string>

using namespace smap;
using namespace smap::surfacemap;

namespace {

// Largest distance between the two maps' images of a source vertex, over the source's
// bounding-box diagonal.
double largest_image_distance(const SurfaceMap& a, const SurfaceMap& b) {
    const std::vector<Vec3> pa = a.image_positions(), pb = b.image_positions();
    double worst = 0.0;
    for (size_t v = 0; v < pa.size(); ++v) worst = std::max(worst, (pa[v] - pb[v]).norm());
    return worst / bounding_box(a.source()).diagonal();
}

// The target vertex nearest in space to source vertex v (the surfaces are two meshes of one
// shape).
int nearest_vertex(const Mesh& target, const Vec3& p) {
    int best = 0;
    for (int v = 1; v < target.vertex_count(); ++v)
        if ((target.positions[size_t(v)] - p).norm() < (target.positions[size_t(best)] - p).norm()) best = v;
    return best;
}

}  // namespace

TEST_SUITE("surfacemap") {
    TEST_CASE("polygon_initial_map_relaxes_to_the_closest_point_map_in_its_homotopy_class") {
        const auto start = std::chrono::steady_clock::now();
        const auto source = std::make_shared<const Mesh>(make_genus_surface(2, 40));
        const auto target_mesh = std::make_shared<const Mesh>(make_genus_surface(2, 56));
        // The identity's class: the two canonical systems grown from corresponding base points
        // (the same greedy loops, the same cut-and-paste steps), read with no handle shift. With
        // each surface's default base vertex the classes differ (both shifts relax to energy
        // 36.7 against the identity's 25.2).
        uniformization::UniformizeOptions options = polygon_target_options();
        const int source_base = topology::system_of_loops(*source).base_vertex;
        options.loops.base_vertex = nearest_vertex(*target_mesh, source->positions[size_t(source_base)]);
        const auto target = std::make_shared<const HyperbolicSurface>(target_mesh, options);
        const HyperbolicMap closest = map_hyperbolic(source, target_mesh);
        const Connectivity connectivity(*source);

        double distance[2] = {0.0, 0.0}, energy[2] = {0.0, 0.0};
        for (int shift = 0; shift < 2; ++shift) {
            PolygonInitialMapStats initial;
            HyperbolicLift lift = polygon_initial_lift(*source, *target, {shift, (shift + 1) % 2}, &initial);
            CHECK(discontinuous_faces(connectivity, lift) == 0);
            const HyperbolicMap relaxed = relax_hyperbolic(source, target, std::move(lift), "polygon");
            const auto& s = relaxed.stats;
            distance[shift] = largest_image_distance(relaxed.map, closest.map);
            energy[shift] = s.history.back().energy;
            MESSAGE("polygon map, handle shift "
                    << shift << ": " << initial.source_split_vertices << " source split vertices, "
                    << initial.unlocated_vertices << " unlocated, " << initial.flipped_triangles << " of "
                    << source->face_count() << " faces flipped initially, " << s.flipped_triangles << " after "
                    << s.iterations << " iterations, energy " << s.history.front().energy << " -> " << energy[shift]
                    << " (closest point: " << closest.stats.history.back().energy
                    << "), largest image distance to the closest-point map " << distance[shift] << " of the diagonal");
            CHECK(initial.unlocated_vertices == 0);
            CHECK(initial.flipped_triangles > 0);  // the Euclidean harmonic map folds in the disk
            CHECK(s.converged);
            CHECK(s.bijective);
            CHECK(s.flipped_triangles == 0);
            for (size_t k = 1; k < s.history.size(); ++k) CHECK(s.history[k].energy <= s.history[k - 1].energy);
        }
        MESSAGE("polygon + relaxation vs closest point: "
                << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s in all");
        // Uniqueness: shift 0 is the identity's class, and its harmonic map is the closest-point one.
        CHECK(distance[0] < 0.01);
        CHECK(std::abs(energy[0] - closest.stats.history.back().energy) < 1e-6 * energy[0]);
        // The other shift is another class, with a harmonic map of its own.
        CHECK(distance[1] > 0.1);
        CHECK(energy[1] > energy[0]);
    }

    // Genus 3 and 4: the canonical polygons' corners come within 2e-3 and 3e-4 of the disk's rim,
    // where products of their deck elements lose 1e-5 to rounding. The lift is written in the
    // greedy loops' domain (CoverTransfer), and of the g classes the one of least energy relaxes
    // to the closest-point map, the identity's class: the map does not depend on the initial cut.
    TEST_CASE("polygon_initial_map_of_genus_3_and_4_relaxes_to_the_closest_point_map") {
        for (const int genus : {3, 4}) {
            CAPTURE(genus);
            const auto source = std::make_shared<const Mesh>(make_genus_surface(genus, 30));
            const auto target = std::make_shared<const Mesh>(make_genus_surface(genus, 40));
            HyperbolicMapOptions options;
            options.report_class = false;
            const HyperbolicMap closest = map_hyperbolic(source, target, options);
            options.initial_map = InitialMap::Polygon;
            const HyperbolicMap polygon = map_hyperbolic(source, target, options);
            const auto& s = polygon.stats;
            const double distance = largest_image_distance(polygon.map, closest.map);
            std::string energies;
            for (double e : s.shift_energies) energies += " " + std::to_string(e);
            MESSAGE("genus " << genus << ": relaxed energy per handle shift" << energies << "; shift " << s.handle_shift
                             << " kept, " << s.iterations << " iterations, energy " << s.history.back().energy
                             << " (closest point " << closest.stats.history.back().energy
                             << "), largest image distance " << distance << " of the diagonal");
            CHECK(s.initial_map == "4g-gon");
            CHECK(s.shift_energies.size() == size_t(genus));
            // Relaxed shifts: at most one refused. Natively all 3 for genus 3 (shift 2's lift closes
            // once its two open faces are joined by a dual path) and 3 of 4 for genus 4 (shift 3
            // keeps two open faces whose deck elements reach 6e4); the wasm build's walks stall
            // elsewhere and relax 2 of 3 for genus 3.
            const long relaxed = std::count_if(s.shift_energies.begin(), s.shift_energies.end(),
                                               [](double e) { return std::isfinite(e); });
            MESSAGE(relaxed << " of " << genus << " shifts relaxed");
            CHECK(relaxed >= genus - 1);
            CHECK(s.converged);
            CHECK(s.bijective);
            CHECK(s.flipped_triangles == 0);
            CHECK(std::abs(s.image_area - s.target_area) < 1e-6 * s.target_area);
            for (size_t k = 1; k < s.history.size(); ++k) CHECK(s.history[k].energy <= s.history[k - 1].energy);
            CHECK(distance < 0.01);
            CHECK(std::abs(s.history.back().energy - closest.stats.history.back().energy) <
                  1e-5 * closest.stats.history.back().energy);
        }
    }

    TEST_CASE("polygon_initial_map_rejects_a_pairing_of_the_wrong_size_and_a_genus_mismatch") {
        const auto target_mesh = std::make_shared<const Mesh>(make_genus_surface(2, 24));
        const HyperbolicSurface target(target_mesh, polygon_target_options());
        const Mesh genus3 = make_genus_surface(3, 24);
        CHECK(test::status_of([&] { polygon_initial_lift(*target_mesh, target, {0}); }) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(test::status_of([&] {
                  polygon_initial_lift(*target_mesh, target, {0, 0});
              }) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(test::status_of([&] { polygon_initial_lift(genus3, target, {}); }) == SMAP_ERROR_WRONG_TOPOLOGY);
        // Onto itself with the same canonical loops: continuous, and its shift 0 is the identity.
        const HyperbolicLift lift = polygon_initial_lift(*target_mesh, target);
        CHECK(discontinuous_faces(Connectivity(*target_mesh), lift) == 0);
    }
}  // TEST_SUITE
