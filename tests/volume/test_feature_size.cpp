// Inner medial radii by shrinking balls, against solids whose medial axis is known: a ball's is
// its centre (radius R at every boundary point), a torus of revolution's is its core circle
// (radius r, the tube's, at every boundary point).
#include <doctest.h>

#include "volume/feature_size.h"

#include "mesh/geometry.h"
#include "mesh/primitives.h"

#include <algorithm>
#include <cmath>

using namespace smap;
using namespace smap::volume;

namespace {

// Largest |h - exact| / exact over the vertices.
double worst_relative_error(const Mesh& m, double exact, double cap) {
    const Solid solid(m);
    const std::vector<double> h = inner_medial_radii(solid, vertex_normals(m), cap, mean_edge_length(m), 1);
    double worst = 0.0;
    for (double r : h) worst = std::max(worst, std::abs(r - exact) / exact);
    return worst;
}

}  // namespace

TEST_SUITE("volume") {
    TEST_CASE("the inner medial radius of a torus is its tube's radius, closer under refinement") {
        // The vertices lie on the exact torus; the error is the polygon's (its faces cut into the
        // tube) and the normals' (their tilt makes the ray miss the core circle): 8.5% with 16
        // vertices around the tube, 3.5% with 32.
        const double tube = 0.3;
        const double coarse = worst_relative_error(make_torus(1.0, tube, 48), tube, 1.0);
        const double fine = worst_relative_error(make_torus(1.0, tube, 96), tube, 1.0);
        CAPTURE(coarse);
        CAPTURE(fine);
        CHECK(coarse < 0.1);
        CHECK(fine < 0.5 * coarse);
    }

    TEST_CASE("the inner medial radius of a ball is its radius, and the cap bounds it") {
        const double radius = 2.0;
        // 3.8% with 162 vertices, 1.5% with 642. Every ray here ends at the centre, where all the
        // boundary is equally near, so each distance query there visits every triangle: a finer
        // ball costs the square of its size.
        const double coarse = worst_relative_error(make_icosphere(radius, 2), radius, 10.0);
        const double fine = worst_relative_error(make_icosphere(radius, 3), radius, 10.0);
        CAPTURE(coarse);
        CAPTURE(fine);
        CHECK(coarse < 0.05);
        CHECK(fine < 0.02);
        CHECK(fine < 0.5 * coarse);
        const Mesh ball = make_icosphere(radius, 3);
        const std::vector<double> capped =
            inner_medial_radii(Solid(ball), vertex_normals(ball), 0.5, mean_edge_length(ball), 1);
        CHECK(*std::max_element(capped.begin(), capped.end()) == 0.5);
    }

    TEST_CASE("a vertex without a normal keeps the cap") {
        const Mesh ball = make_icosphere(1.0, 2);
        std::vector<Vec3> normals = vertex_normals(ball);
        normals[3] = Vec3::Zero();
        const std::vector<double> h = inner_medial_radii(Solid(ball), normals, 7.0, mean_edge_length(ball), 1);
        CHECK(h[3] == 7.0);
        CHECK(h[4] < 1.05);
    }
}
