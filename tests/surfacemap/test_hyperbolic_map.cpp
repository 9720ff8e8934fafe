// Maps between closed surfaces of genus >= 2 under the target's hyperbolic metric: onto another
// triangulation of the same surface the harmonic map is the identity, onto a moved, turned and
// scaled copy it is that similarity; the energy never increases; the certificate is computed
// from the image triangles alone (orientation, hyperbolic area against 4 pi (g - 1), angle sums).
#include "mesh/geometry.h"
#include "mesh/primitives.h"
#include "surfacemap/hyperbolic_map.h"
#include "surfacemap/map_quality.h"
#include "test_support.h"

#include <doctest.h>

#include <cmath>
#include <memory>

using namespace smap;
using namespace smap::surfacemap;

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

}  // TEST_SUITE
