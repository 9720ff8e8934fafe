#include "conformal/distortion.h"
#include "conformal_fixtures.h"
#include "mesh/geometry.h"

#include <doctest.h>

#include <cmath>

using namespace smap;
using namespace smap::conformal;

TEST_SUITE("conformal") {

TEST_CASE("distortion_of_a_similarity_is_conformal_with_energy_equal_to_scaled_area") {
    const Mesh m = make_disk(1.0, 24);
    const Connectivity c(m);
    const double s = 2.5, t = 0.7;
    std::vector<Vec2> image;
    for (const Vec3& p : m.positions)
        image.push_back(s * Vec2(std::cos(t) * p.x() - std::sin(t) * p.y(), std::sin(t) * p.x() + std::cos(t) * p.y()) +
                        Vec2(3, -1));
    const DistortionReport r = measure_distortion(m, c, image);
    CHECK(r.summary.mean_dilatation == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(r.summary.max_dilatation == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(r.summary.max_angle_error < 1e-12);
    CHECK(r.summary.max_area_distortion == doctest::Approx(1.0).epsilon(1e-12));
    // 1/2 |J|_F^2 = s^2 for a similarity: the energy is s^2 times the area.
    CHECK(r.summary.harmonic_energy == doctest::Approx(s * s * total_area(m)).epsilon(1e-12));
    CHECK(r.summary.bijective);
    CHECK(r.faces.size() == m.faces.size());
}

TEST_CASE("distortion_of_an_axis_stretch_is_its_ratio") {
    const Mesh m = make_rectangle(1.0, 1.0, 8);
    const Connectivity c(m);
    std::vector<Vec2> image;
    for (const Vec3& p : m.positions) image.push_back(Vec2(3.0 * p.x(), p.y()));
    const DistortionReport r = measure_distortion(m, c, image);
    for (const FaceDistortion& f : r.faces) CHECK(f.dilatation == doctest::Approx(3.0).epsilon(1e-12));
    CHECK(r.summary.harmonic_energy == doctest::Approx(0.5 * (9.0 + 1.0) * total_area(m)).epsilon(1e-12));
    CHECK(r.summary.max_area_distortion == doctest::Approx(1.0).epsilon(1e-12));  // uniform scaling of area
}

TEST_CASE("distortion_counts_flipped_faces_and_denies_bijectivity") {
    const Mesh m = make_disk(1.0, 16);
    const Connectivity c(m);
    std::vector<Vec2> image;
    for (const Vec3& p : m.positions) image.push_back(p.head<2>());
    // Push an interior vertex far across its neighbours.
    int v = 0;
    while (c.is_boundary_vertex(v)) ++v;
    image[size_t(v)] += Vec2(3.0, 0.0);
    const DistortionSummary s = measure_distortion(m, c, image).summary;
    CHECK(s.flipped_count > 0);
    CHECK_FALSE(s.bijective);
    CHECK(s.boundary_injective);
}

TEST_CASE("distortion_detects_a_self_intersecting_boundary") {
    const Mesh m = make_disk(1.0, 16);
    const Connectivity c(m);
    std::vector<Vec2> image;
    for (const Vec3& p : m.positions) image.push_back(p.head<2>());
    const std::vector<int> loop = c.boundary_vertex_loops()[0];
    std::swap(image[size_t(loop[2])], image[size_t(loop[9])]);
    const DistortionSummary s = measure_distortion(m, c, image).summary;
    CHECK_FALSE(s.boundary_injective);
    CHECK_FALSE(s.bijective);
}

TEST_CASE("distortion_of_the_identity_on_the_unit_sphere_is_bijective_of_degree_one") {
    const Mesh m = make_icosphere(1.0, 2);
    const Connectivity c(m);
    const DistortionSummary s = measure_distortion(m, c, m.positions).summary;
    CHECK(s.mean_dilatation == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(s.bijective);
    // A reflection turns every face against the radial direction.
    std::vector<Vec3> mirrored = m.positions;
    for (Vec3& p : mirrored) p.x() = -p.x();
    const DistortionSummary r = measure_distortion(m, c, mirrored).summary;
    CHECK(r.flipped_count == m.face_count());
    CHECK_FALSE(r.bijective);
}

}  // TEST_SUITE
