// Certified genus-0 maps (conformal/certificate.h) on real meshes and on shapes that defeat
// the mesh's own cotangent weights: every returned map is bijective when measured here from
// its output alone, and a refined output is the input surface with the input's vertices first.
#include "conformal/annulus_map.h"
#include "conformal/certificate.h"
#include "conformal/disk_map.h"
#include "conformal/distortion.h"
#include "conformal/sphere_map.h"
#include "io/io.h"
#include "mesh/editing.h"
#include "mesh/geometry.h"
#include "mesh/primitives.h"
#include "test_support.h"

#include <doctest.h>

#include <cmath>

using namespace smap;
using namespace smap::conformal;

namespace {

// The surface the values index: the input, or the refinement.
const Mesh& output_mesh(const Mesh& input, const std::shared_ptr<const CommonSubdivision>& refinement) {
    return refinement ? refinement->mesh : input;
}

void check_refinement_is_the_input(const Mesh& input, const std::shared_ptr<const CommonSubdivision>& refinement) {
    if (!refinement) return;
    const Mesh& r = refinement->mesh;
    REQUIRE(r.vertex_count() > input.vertex_count());
    for (int v = 0; v < input.vertex_count(); ++v) REQUIRE(r.positions[size_t(v)] == input.positions[size_t(v)]);
    const double relative_area = std::abs(total_area(r) - total_area(input)) / total_area(input);
    CAPTURE(relative_area);
    CHECK(relative_area < 1e-10);
}

template <class Value>
DistortionSummary measured(const Mesh& mesh, const std::vector<Value>& values) {
    REQUIRE(values.size() == mesh.positions.size());
    return measure_distortion(mesh, Connectivity(mesh), values).summary;
}

}  // namespace

TEST_SUITE("conformal") {

TEST_CASE("disk_map_of_a_long_strip_is_bijective_where_conformal_boundary_points_crowd_below_double_precision") {
    // Seen from the centre of a 40 x 1 strip, the harmonic measure of its ends is about
    // exp(-20 pi) ~ 5e-28: a conformal map would put them on the circle closer than rounding.
    const Mesh m = make_rectangle(40.0, 1.0, 160);
    const DiskMapResult r = disk_map(m, Connectivity(m));
    CHECK(r.crowded_boundary_vertices > 0);
    const DistortionSummary s = measured(output_mesh(m, r.refinement), r.uv);
    CHECK(s.flipped_count == 0);
    CHECK(s.degenerate_count == 0);
    CHECK(s.bijective);
    CHECK(r.certificate.bijective);
}

TEST_CASE("a_map_that_folds_fails_its_certificate_with_the_counts") {
    const Mesh m = make_disk(1.0, 12);
    std::vector<Vec2> folded;
    for (const Vec3& p : m.positions) folded.push_back(Vec2(std::abs(p.x()), p.y()));  // folds the left half over
    std::string message;
    CHECK(test::status_of([&] { require_bijective(m, Connectivity(m), folded, "test map"); }, &message) ==
          SMAP_ERROR_NOT_BIJECTIVE);
    CHECK(message.find("triangles flipped") != std::string::npos);
}

TEST_CASE("genus0_maps_of_real_meshes_are_certified_bijective") {
    struct Case {
        const char* file;
        bool disk;
    };
    // The meshes of ../shared/meshes on which the mesh's own weights fold the map or boundary
    // points crowd: alligator and camel_b (disks with long appendages), cheburashka, the
    // decimated knight and Max Planck (closed, coarse and obtuse).
    for (const Case& k : {Case{"alligator.obj", true}, Case{"camel_b.obj", true}, Case{"cheburashka.off", false},
                          Case{"decimated-knight.off", false}, Case{"decimated-max.obj", false}}) {
        const std::string path = test::corpus_path(k.file);
        if (path.empty()) {
            MESSAGE("skipped: ../shared/meshes/" << k.file << " not found");
            continue;
        }
        CAPTURE(k.file);
        const Mesh m = io::load_mesh(path);
        const Connectivity c(m);
        if (k.disk) {
            const DiskMapResult r = disk_map(m, c);
            check_refinement_is_the_input(m, r.refinement);
            const DistortionSummary s = measured(output_mesh(m, r.refinement), r.uv);
            CHECK(s.bijective);
            CHECK(s.flipped_count == 0);
            for (const Vec2& z : r.uv) CHECK(z.norm() <= 1.0 + 1e-12);
        } else {
            const SphereMapResult r = sphere_map(m, c);
            CAPTURE(r.method);
            check_refinement_is_the_input(m, r.refinement);
            const DistortionSummary s = measured(output_mesh(m, r.refinement), r.positions);
            CHECK(s.bijective);  // no flipped face and degree one (signed solid angles sum to 4 pi)
            CHECK(s.flipped_count == 0);
            for (const Vec3& p : r.positions) CHECK(std::abs(p.norm() - 1.0) < 1e-12);
        }
    }
}

TEST_CASE("annulus_maps_of_real_tubes_are_certified_bijective") {
    // Closed real meshes with the stars of their two extreme vertices along an axis removed:
    // coarse, obtuse tubes on which the mesh's own cotangent weights fold the annulus map (39,
    // 37, 11 and 6 flipped triangles with the least-squares conjugate on the mesh's faces).
    struct Case {
        const char* file;
        int axis;
    };
    for (const Case& k : {Case{"cheburashka.off", 0}, Case{"cheburashka.off", 1}, Case{"decimated-max.obj", 1},
                          Case{"decimated-knight.off", 2}}) {
        const std::string path = test::corpus_path(k.file);
        if (path.empty()) {
            MESSAGE("skipped: ../shared/meshes/" << k.file << " not found");
            continue;
        }
        CAPTURE(k.file);
        CAPTURE(k.axis);
        const Mesh closed = io::load_mesh(path);
        int lowest = 0, highest = 0;
        for (int v = 0; v < closed.vertex_count(); ++v) {
            if (closed.positions[size_t(v)][k.axis] < closed.positions[size_t(lowest)][k.axis]) lowest = v;
            if (closed.positions[size_t(v)][k.axis] > closed.positions[size_t(highest)][k.axis]) highest = v;
        }
        std::vector<int> stars;
        for (int f = 0; f < closed.face_count(); ++f)
            for (int v : closed.faces[size_t(f)])
                if (v == lowest || v == highest) {
                    stars.push_back(f);
                    break;
                }
        const Mesh m = remove_faces(closed, stars).mesh;
        const Connectivity c(m);
        const AnnulusMapResult r = annulus_map(m, c);
        check_refinement_is_the_input(m, r.refinement);
        const DistortionSummary s = measured(output_mesh(m, r.refinement), r.uv);
        CHECK(s.bijective);
        CHECK(s.flipped_count == 0);
        CHECK(r.certificate.bijective);
        // Inside the canonical annulus, its two loops on the two circles.
        for (const Vec2& z : r.uv) {
            CHECK(z.norm() >= 1.0 - 1e-12);
            CHECK(z.norm() <= r.modulus * (1.0 + 1e-12));
        }
        for (int v : r.inner_loop) CHECK(std::abs(r.uv[size_t(v)].norm() - 1.0) < 1e-12);
        for (int v : r.outer_loop) CHECK(std::abs(r.uv[size_t(v)].norm() / r.modulus - 1.0) < 1e-12);
    }
}

}  // TEST_SUITE
