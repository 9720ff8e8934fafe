// The default alignment of genus-0 maps: a surface mapped onto a rotated, scaled and
// re-triangulated copy of itself is the identity, also for near-symmetric shapes whose principal
// axes are degenerate, and round trips through two independently built maps come back.
//
// Identity is measured against the known congruence: the image of each source vertex, carried
// back by the inverse of the rotation and scale, against the vertex itself, as a fraction of
// the source's bounding-box diagonal. Re-triangulated copies are a different resolution of the
// same generated shape, or (for the real meshes of ../shared/meshes) the input with every
// triangle split into four at its edge midpoints, so both describe the same surface exactly
// and what remains is the sphere maps' discretization error.
#include <doctest.h>

#include "test_support.h"

#include "apps/sample_models.h"
#include "io/io.h"
#include "mesh/geometry.h"
#include "mesh/validation.h"
#include "conformal/sphere_map.h"
#include "mesh/connectivity.h"
#include "surfacemap/alignment.h"
#include "surfacemap/genus0_map.h"
#include "surfacemap/map_json.h"
#include "surfacemap/map_quality.h"

#include <Eigen/Geometry>

#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <random>

using namespace smap;
using namespace smap::surfacemap;

namespace {

using smap::test::shared_mesh;

using smap::test::midpoint_subdivision;
using smap::test::moved;
using smap::test::random_rotation;

struct IdentityError {
    double max = 0.0, mean = 0.0;  // over source vertices, relative to the source's diagonal
};

// |T^-1(f(v)) - v| for the source's vertices, T the known congruence source -> target.
// Over the input's vertices (the first `input_vertices` of the map's source, which a fold
// refinement may have extended), so maps with and without refinement are measured alike.
IdentityError identity_error(const SurfaceMap& map, const Eigen::Matrix3d& rotation, double scale, size_t input_vertices) {
    const Mesh& source = map.source();
    const double diagonal = bounding_box(source).diagonal();
    const std::vector<Vec3> image = map.image_positions();
    IdentityError e;
    const size_t n = std::min(input_vertices, image.size());
    for (size_t v = 0; v < n; ++v) {
        const double d = ((rotation.transpose() * image[v]) / scale - source.positions[v]).norm() / diagonal;
        e.max = std::max(e.max, d);
        e.mean += d / double(n);
    }
    return e;
}

// Round trip source -> target -> source through two independently built maps.
double round_trip_error(const SurfaceMap& forward, const SurfaceMap& backward) {
    const SurfaceMap round = compose(forward, backward);
    const Mesh& source = forward.source();
    const std::vector<Vec3> image = round.image_positions();
    double worst = 0.0;
    for (size_t v = 0; v < image.size(); ++v) worst = std::max(worst, (image[v] - source.positions[v]).norm());
    return worst / bounding_box(source).diagonal();
}

// Near-symmetric generated shapes, each with one small bump that makes the identity the only
// congruence (without it a rotated copy of a symmetric shape has several equally good maps).
double bump(const Vec3& d) { return 1.0 + 0.06 * std::exp(-10.0 * (d - Vec3(0.48, 0.6, 0.64)).squaredNorm()); }
double spheroid_radius(const Vec3& d) { return apps::ellipsoid_radius(d, 1.0, 1.0, 0.6) * bump(d); }
double bumpy_ball_radius(const Vec3& d) { return apps::bumpy_radius(d) * bump(d); }
double rounded_cube_radius(const Vec3& d) {
    const double p = 6.0;
    return bump(d) / std::pow(std::pow(std::abs(d.x()), p) + std::pow(std::abs(d.y()), p) + std::pow(std::abs(d.z()), p), 1.0 / p);
}

bool corpus_present() { return !test::corpus_path("README.md").empty(); }

}  // namespace

TEST_SUITE("surfacemap") {

TEST_CASE("near_symmetric_shapes_map_onto_rotated_scaled_retriangulated_copies_by_the_identity") {
    struct Shape {
        std::string name;
        double (*radius)(const Vec3&);
    };
    const Shape shapes[] = {{"spheroid (two equal axes)", spheroid_radius},
                            {"bumpy ball", bumpy_ball_radius},
                            {"rounded cube", rounded_cube_radius}};
    unsigned seed = 11;
    for (const Shape& shape : shapes) {
        const auto source = shared_mesh(apps::make_cube_sphere(20, shape.radius));
        const Eigen::Matrix3d rotation = random_rotation(seed++);
        const double scale = 2.5;
        const auto target = shared_mesh(moved(apps::make_cube_sphere(27, shape.radius), rotation, scale));
        const Genus0Map f = map_genus0(source, target);
        const Genus0Map g = map_genus0(target, source);
        const IdentityError e = identity_error(f.map, rotation, scale, source->positions.size());
        const double round = round_trip_error(f.map, g.map);
        const AlignmentChoice& c = f.alignment.choice;
        MESSAGE(shape.name << ": identity error max " << e.max << " mean " << e.mean << ", round trip " << round
                           << "; axes " << c.source_axes << " / " << c.target_axes << ", " << c.candidates
                           << " candidates, chose '" << c.candidate << "' d " << c.score << " (refined "
                           << c.refinement_degrees << " deg), runner-up '" << c.runner_up << "' d " << c.runner_up_score
                           << ", alignment " << f.stats.alignment_seconds << " s");
        CHECK(e.max < 5e-3);
        CHECK(round < 1e-9);  // g is built as the exact inverse of f (canonical order)
        // The choice is reported with its evidence: the winner's distance and the runner-up's.
        CHECK(c.score < 2e-3);
        CHECK(c.runner_up_score > 5.0 * c.score);
        const nlohmann::ordered_json report = genus0_json(f.alignment, f.stats, 0)["alignment"];
        CHECK(report["candidate"] == c.candidate);
        CHECK(report["shape_distance"].get<double>() == c.score);
        CHECK(report["runner_up_shape_distance"].get<double>() == c.runner_up_score);
    }
}

TEST_CASE("real_meshes_map_onto_rotated_scaled_subdivided_copies_by_the_identity") {
    if (!corpus_present()) {
        MESSAGE("skipped: ../shared/meshes is absent");
        return;
    }
    // Meshes whose sphere maps are bijective and locate every vertex today (the sphere
    // maps of elephant, horse_quad and arm compress parts so far that point location misses
    // vertices even of a mesh mapped onto itself; those wait for the certified sphere map).
    unsigned seed = 40;
    for (const std::string name : {"spot.obj", "bunny.off", "bumpy-cube.obj", "fandisk.off"}) {
        const auto source = shared_mesh(prepare_mesh(io::load_mesh(test::corpus_path(name)), {}));
        const Eigen::Matrix3d rotation = random_rotation(seed++);
        const double scale = 0.3;
        const auto same = shared_mesh(moved(*source, rotation, scale));
        const auto subdivided = shared_mesh(moved(midpoint_subdivision(*source), rotation, scale));
        const Genus0Map self = map_genus0(source, source);
        const Genus0Map rotated = map_genus0(source, same);
        const Genus0Map f = map_genus0(source, subdivided);
        const Genus0Map g = map_genus0(subdivided, source);
        const IdentityError e_self = identity_error(self.map, Eigen::Matrix3d::Identity(), 1.0, source->positions.size());
        const IdentityError e_rotated = identity_error(rotated.map, rotation, scale, source->positions.size());
        const IdentityError e = identity_error(f.map, rotation, scale, source->positions.size());
        const double round = round_trip_error(f.map, g.map);

        // What the sphere maps allow: the subdivided copy keeps the input's vertices first and in
        // order, so the rotation fitted (least squares on the sphere) to the aligned source
        // positions against the target's at those vertices is an independent estimate of the
        // best rotation. The two sphere maps differ by more than a rotation (the discrete
        // conformal maps of a mesh and of its subdivision), and that difference, not the
        // alignment, bounds the identity error: the chosen rotation must do as well as the
        // fitted one.
        // (Refinement links may come before and after the spherical link: fold_refinement.h.)
        std::shared_ptr<const SphericalLink> link;
        for (const SurfaceMap::Step& step : f.map.steps())
            if (auto spherical = std::dynamic_pointer_cast<const SphericalLink>(step.link)) link = spherical;
        REQUIRE(link != nullptr);
        Eigen::Matrix3d cross = Eigen::Matrix3d::Zero();
        for (size_t v = 0; v < source->positions.size(); ++v) cross += link->b_sphere()[v] * link->a_sphere()[v].transpose();
        Eigen::JacobiSVD<Eigen::Matrix3d> svd(cross, Eigen::ComputeFullU | Eigen::ComputeFullV);
        const Eigen::Matrix3d residual_rotation = svd.matrixU() * svd.matrixV().transpose();
        const double off_degrees = std::acos(std::clamp(0.5 * (residual_rotation.trace() - 1.0), -1.0, 1.0)) * 180.0 / M_PI;
        std::vector<Vec3> fitted = link->a_sphere();
        for (Vec3& p : fitted) p = (residual_rotation * p).normalized();
        const SurfaceMap fitted_map(std::make_shared<SphericalLink>(source, fitted, subdivided, link->b_sphere()));
        const IdentityError e_fitted = identity_error(fitted_map, rotation, scale, source->positions.size());

        const AlignmentChoice& c = f.alignment.choice;
        MESSAGE(name << ": identity self " << e_self.max << ", rotated " << e_rotated.max << ", subdivided max " << e.max
                     << " mean " << e.mean << ", round trip " << round << ", rotation off the correspondence's by "
                     << off_degrees << " deg; axes " << c.source_axes << " / " << c.target_axes << ", chose '"
                     << c.candidate << "' d " << c.score << ", runner-up '" << c.runner_up << "' d "
                     << c.runner_up_score << ", alignment " << f.stats.alignment_seconds << " s; fitted rotation: max "
                     << e_fitted.max << " mean " << e_fitted.mean);
        CHECK(e_self.max < 1e-8);  // rounding, amplified by the sphere maps' area distortion
        CHECK(self.alignment.choice.candidate == "same surface");
        // Same triangulation: exact candidates give rounding; where the axes are degenerate the
        // pattern search's last step (0.01 degree, 1.7e-4 of the radius) bounds it.
        CHECK(e_rotated.max < 1e-4);
        CHECK(off_degrees < 0.5);
        // (slack: the pattern search's resolution, 1.7e-4 of the radius)
        CHECK(e.mean <= 1.05 * e_fitted.mean + 2e-4);
        // The largest error sits at one vertex, where the two sphere maps' discretization errors
        // differ (fandisk: 1.3e-3 against 1.0e-3 with the fitted rotation); the mean is the
        // alignment's measure, the maximum is held to the 0.5% of the diagonal below.
        CHECK(e.max <= 1.5 * e_fitted.max + 2e-4);
        CHECK(e.mean < 5e-3);
        // The largest error on the re-triangulated copy is the two sphere maps' discretization at
        // one vertex (spot: 0.49% natively, 0.68% in wasm, whose libc rand samples differently);
        // the mean is held to the 0.5% above. bunny: 0.13 at the ears, 0.15 with the
        // fitted rotation.
        if (name != "bunny.off") CHECK(e.max < 1e-2);
        CHECK(round < 1e-6);
        CHECK(c.runner_up_score > c.score);
    }
}

TEST_CASE("one_or_two_landmark_pairs_decide_the_alignment_and_the_distance_picks_the_turn_about_one") {
    const auto source = shared_mesh(apps::make_cube_sphere(16, spheroid_radius));
    const Eigen::Matrix3d rotation = random_rotation(5);
    const auto target = shared_mesh(moved(*source, rotation, 1.5));  // same vertices: pair i with i
    auto extreme = [](const Mesh& m, const Vec3& d) {
        int best = 0;
        for (int v = 1; v < m.vertex_count(); ++v)
            if (m.positions[size_t(v)].dot(d) > m.positions[size_t(best)].dot(d)) best = v;
        return best;
    };
    const int bump_vertex = extreme(*source, Vec3(0.48, 0.6, 0.64));
    const int pole = extreme(*source, Vec3::UnitZ());
    // The right pair: the map is still the identity (one pair fixes all but the turn about it,
    // which the distance chooses).
    Genus0Options right;
    right.landmarks = {{bump_vertex, bump_vertex}};
    const Genus0Map r = map_genus0(source, target, right);
    const IdentityError e = identity_error(r.map, rotation, 1.5, source->positions.size());
    MESSAGE("one right pair: identity error " << e.max << ", '" << r.alignment.choice.candidate << "' d "
                                              << r.alignment.choice.score);
    CHECK(e.max < 1e-4);
    CHECK(r.alignment.landmark_max_residual < 1e-12);  // the rotation itself carries the pair
    // A pair the shapes disagree with (the bump onto the pole): the landmark decides.
    Genus0Options wrong;
    wrong.landmarks = {{bump_vertex, pole}};
    const Genus0Map w = map_genus0(source, target, wrong);
    CHECK(w.alignment.landmark_max_residual < 1e-12);
    CHECK((position_of(*target, w.map.forward()[size_t(bump_vertex)]) - target->positions[size_t(pole)]).norm() <
          1e-12 * bounding_box(*target).diagonal());
    CHECK(w.alignment.choice.score > 10.0 * r.alignment.choice.score);
    // Two pairs: the least-squares rotation of the pairs, then the warp makes both exact.
    Genus0Options two;
    two.landmarks = {{bump_vertex, pole}, {pole, bump_vertex}};
    const Genus0Map t = map_genus0(source, target, two);
    CHECK(t.alignment.choice.candidate == "fitted to the landmark pairs");
    for (const Landmark& l : two.landmarks)
        CHECK((position_of(*target, t.map.forward()[size_t(l.source_vertex)]) - target->positions[size_t(l.target_vertex)]).norm() <
              1e-12 * bounding_box(*target).diagonal());
    CHECK(map_quality(t.map).domain_flipped_triangles == 0);
}

TEST_CASE("round_trips_between_different_real_meshes_come_back_and_report_how_close_the_choice_was") {
    if (!corpus_present()) {
        MESSAGE("skipped: ../shared/meshes is absent");
        return;
    }
    const auto spot = shared_mesh(prepare_mesh(io::load_mesh(test::corpus_path("spot.obj")), {}));
    const auto bunny = shared_mesh(prepare_mesh(io::load_mesh(test::corpus_path("bunny.off")), {}));
    const Genus0Map f = map_genus0(spot, bunny);
    const Genus0Map g = map_genus0(bunny, spot);
    // Searched in one canonical order, so g is f's inverse: the round trip is rounding only
    // (the sphere maps' area distortion amplifies it at the ears).
    const double round = round_trip_error(f.map, g.map);
    const double back = round_trip_error(g.map, f.map);
    CHECK((g.alignment.rotation * f.alignment.rotation - Eigen::Matrix3d::Identity()).norm() < 1e-14);
    const AlignmentChoice& c = f.alignment.choice;
    MESSAGE("spot <-> bunny: round trips " << round << " / " << back << "; chose '" << c.candidate << "' d " << c.score
                                            << ", runner-up '" << c.runner_up << "' d " << c.runner_up_score);
    CHECK(round < 1e-6);
    CHECK(back < 1e-6);
    // A cow and a rabbit: no congruence, and the report shows the choice was close.
    CHECK(c.score > 0.1);
    CHECK(c.runner_up_score >= c.score);
    CHECK(c.runner_up_score < 1.5 * c.score);
    CHECK(g.alignment.choice.score == c.score);
}

}  // TEST_SUITE
