// Texture transfer, baking, attribute transfer, morphing and previews through genus-0 maps.
// Every GLB written goes to the scratch directory, where scripts/test.sh runs the Khronos glTF
// validator on it.
#include <doctest.h>

#include "test_support.h"

#include "apps/attribute_transfer.h"
#include "apps/morph.h"
#include "apps/preview.h"
#include "apps/sample_models.h"
#include "apps/texture_sampling.h"
#include "apps/texture_transfer.h"
#include "core/error.h"
#include "io/image.h"
#include "io/io.h"
#include "mesh/geometry.h"
#include "mesh/primitives.h"
#include "surfacemap/genus0_map.h"
#include "surfacemap/surface_map.h"
#include "surfacemap/torus_map.h"

#include <Eigen/LU>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <set>

using namespace smap;
using namespace smap::apps;
using surfacemap::Genus0Map;
using surfacemap::map_genus0;

namespace {

using smap::test::shared_mesh;

double total_uv_area(const Mesh& mesh) {
    const Channel& uv = *mesh.uvs();
    double sum = 0.0;
    for (int f = 0; f < mesh.face_count(); ++f) {
        const float* a = uv.at(3 * size_t(f));
        const float* b = uv.at(3 * size_t(f) + 1);
        const float* c = uv.at(3 * size_t(f) + 2);
        sum += 0.5 * std::abs((double(b[0]) - a[0]) * (double(c[1]) - a[1]) - (double(c[0]) - a[0]) * (double(b[1]) - a[1]));
    }
    return sum;
}

double max_uv_edge(const Mesh& mesh) {
    const Channel& uv = *mesh.uvs();
    double worst = 0.0;
    for (int c = 0; c < 3 * mesh.face_count(); ++c) {
        const int next = 3 * (c / 3) + (c % 3 + 1) % 3;
        worst = std::max(worst, std::hypot(double(uv.at(size_t(c))[0]) - uv.at(size_t(next))[0],
                                           double(uv.at(size_t(c))[1]) - uv.at(size_t(next))[1]));
    }
    return worst;
}

// The JSON chunk of a GLB file.
nlohmann::json glb_json(const std::vector<uint8_t>& glb) {
    REQUIRE(glb.size() > 20);
    uint32_t length = 0;
    std::memcpy(&length, glb.data() + 12, 4);
    return nlohmann::json::parse(std::string(glb.begin() + 20, glb.begin() + 20 + length));
}

}  // namespace

TEST_SUITE("apps") {

TEST_CASE("checkerboard_transfer_splits_target_vertices_along_source_seams_without_flipping_uv_triangles") {
    // The source's six charts meet along 12 seams; the target has other connectivity.
    const auto source = shared_mesh(make_checker_sphere(12, 128));
    const auto target = shared_mesh(make_cube_sphere(15, [](const Vec3& d) { return ellipsoid_radius(d, 1.5, 1.0, 0.7); }));
    const Genus0Map g = map_genus0(source, target);
    TextureTransferReport report;
    const Mesh out = transfer_texture(g.map, &report);
    MESSAGE("charts " << report.uv.charts << ", corners direct " << report.uv.direct_corners << " seam "
                      << report.uv.seam_corners << " extrapolated " << report.uv.extrapolated_corners << ", split vertices "
                      << report.uv.split_vertices);
    CHECK(report.uv.charts == 6);
    CHECK(report.orientation.flipped == 0);
    CHECK(report.orientation.degenerate == 0);
    // Seams were carried over: target vertices on them got one UV per adjacent chart.
    CHECK(report.uv.split_vertices > 0);
    CHECK(out.base_color_texture == source->base_color_texture);
    // No target triangle interpolates across a seam: the target's UV triangles tile the charts
    // (their total area matches the source's up to the overlap of triangles straddling a seam,
    // O(edge length)), and none is longer than a few source triangles. A triangle interpolating
    // between two charts of the 3 x 2 atlas would span a third of the image.
    const double source_area = total_uv_area(*source), target_area = total_uv_area(out);
    MESSAGE("UV area source " << source_area << " target " << target_area << ", longest target UV edge " << max_uv_edge(out));
    CHECK(std::abs(target_area - source_area) < 0.05 * source_area);
    CHECK(max_uv_edge(out) < 0.1);
    // Independently of the map's tables: each target vertex's preimage by a brute-force point
    // location over every source triangle on the spheres, and the source UV interpolated there,
    // must be the UV the transfer gave the vertex (wherever all its corners share one UV).
    REQUIRE(g.map.steps().size() == 1);
    const auto link = std::dynamic_pointer_cast<const surfacemap::SphericalLink>(g.map.steps().front().link);
    REQUIRE(link != nullptr);
    REQUIRE(out.face_count() == target->face_count());
    const Channel& source_uv = *source->uvs();
    const Channel& out_uv = *out.uvs();
    std::vector<std::vector<int>> corners_of(size_t(target->vertex_count()));
    for (int f = 0; f < target->face_count(); ++f)
        for (int k = 0; k < 3; ++k) corners_of[size_t(target->faces[size_t(f)][size_t(k)])].push_back(3 * f + k);
    int compared = 0;
    double worst = 0.0;
    for (int w = 0; w < target->vertex_count(); ++w) {
        const float* first = out_uv.at(size_t(corners_of[size_t(w)].front()));
        bool one_uv = true;
        for (int corner : corners_of[size_t(w)])
            one_uv = one_uv && out_uv.at(size_t(corner))[0] == first[0] && out_uv.at(size_t(corner))[1] == first[1];
        if (!one_uv) continue;
        const Vec3& d = link->b_sphere()[size_t(w)];
        double best = -INFINITY;
        Vec2 expected = Vec2::Zero();
        for (int f = 0; f < source->face_count(); ++f) {
            Eigen::Matrix3d m;
            for (int k = 0; k < 3; ++k) m.col(k) = link->a_sphere()[size_t(source->faces[size_t(f)][size_t(k)])];
            const Vec3 weights = m.partialPivLu().solve(d);
            if (!(weights.sum() > 0.0)) continue;
            const Vec3 b = weights / weights.sum();
            if (b.minCoeff() <= best) continue;
            best = b.minCoeff();
            expected = Vec2::Zero();
            for (int k = 0; k < 3; ++k)
                expected += b[k] * Vec2(source_uv.at(3 * size_t(f) + size_t(k))[0], source_uv.at(3 * size_t(f) + size_t(k))[1]);
        }
        worst = std::max(worst, (Vec2(first[0], first[1]) - expected).norm());
        ++compared;
    }
    CAPTURE(compared);
    CAPTURE(worst);
    CHECK(compared > target->vertex_count() / 2);
    CHECK(worst < 1e-5);  // float texture coordinates
    io::save_mesh(out, test::scratch_path("transfer_checker_to_ellipsoid.glb"));
    const Mesh back = io::load_mesh(test::scratch_path("transfer_checker_to_ellipsoid.glb"));
    CHECK(back.uvs() != nullptr);
    CHECK(back.base_color_texture != nullptr);
}

TEST_CASE("torus_transfer_keeps_the_periodic_texture_coordinates_together_across_their_seam") {
    // The checker torus is one chart whose coordinates jump by 1 where it meets itself. A target
    // triangle whose corners' preimages lie on both sides takes the continuation from one side,
    // so no target UV triangle spans the texture (without it, corners at u = 0.98 and u = 0.02
    // give a triangle smeared across the whole image).
    const auto source = shared_mesh(make_checker_torus(1.0, 0.45, 24, 64));
    const auto target = shared_mesh(make_torus(1.5, 0.5, 20));
    const surfacemap::TorusMap m = surfacemap::map_genus1(source, target);
    TextureTransferReport report;
    const Mesh result = transfer_texture(m.map, &report);
    CHECK(report.uv.charts == 1);
    CHECK(report.uv.extrapolated_corners > 0);
    CHECK(report.orientation.flipped == 0);
    const double source_edge = max_uv_edge(*source);
    MESSAGE("longest UV edge: source " << source_edge << ", transferred " << max_uv_edge(result));
    CHECK(max_uv_edge(result) < 3.0 * source_edge);
    CHECK(max_uv_edge(result) < 0.3);
    // The transferred coordinates tile the texture once: total UV area 1 (the torus covers the
    // periodic square exactly once), within the sampling of the target.
    CHECK(std::abs(total_uv_area(result) - 1.0) < 2e-2);
    io::save_mesh(result, test::scratch_path("torus_transfer.glb"));
}

TEST_CASE("identity_transfer_gives_every_target_corner_the_uv_of_the_matching_source_corner") {
    const auto source = shared_mesh(make_checker_sphere(8, 64));
    const auto copy = shared_mesh(Mesh(*source));
    const Genus0Map g = map_genus0(source, copy);
    TextureTransferReport report;
    const Mesh out = transfer_texture(g.map, &report);
    double worst = 0.0;
    for (size_t i = 0; i < source->uvs()->values.size(); ++i)
        worst = std::max(worst, double(std::abs(out.uvs()->values[i] - source->uvs()->values[i])));
    MESSAGE("largest corner UV difference " << worst << " (" << report.uv.seam_corners << " corners on seams)");
    // Each preimage is the vertex itself; on a seam the corner of the face in the right chart is
    // chosen, so the UVs agree to float rounding of the interpolation.
    CHECK(worst < 1e-6);
    CHECK(report.uv.extrapolated_corners == 0);
}

TEST_CASE("transfer_onto_a_rotated_scaled_retriangulated_copy_of_a_near_symmetric_shape_keeps_the_texture") {
    // A spheroid (two equal axes, so its principal axes do not fix a frame) with one
    // small bump, as a cube sphere of two resolutions; the copy rotated and scaled. Both carry
    // the same atlas (a function of the direction), so a correct map gives each target corner
    // its own texture coordinates back, up to the map's error; a wrong frame (a turn about the
    // axis, or a flip) moves most corners into other charts.
    const auto radius = [](const Vec3& d) {
        return ellipsoid_radius(d, 1.0, 1.0, 0.6) * (1.0 + 0.06 * std::exp(-10.0 * (d - Vec3(0.48, 0.6, 0.64)).squaredNorm()));
    };
    const auto source = shared_mesh(make_cube_sphere(18, radius));
    Mesh copy = make_cube_sphere(25, radius);
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(2.2, Vec3(0.6, -0.2, 0.77).normalized()).toRotationMatrix();
    for (Vec3& p : copy.positions) p = 1.7 * (rotation * p);
    const auto target = shared_mesh(std::move(copy));
    const Genus0Map g = map_genus0(source, target);
    const Mesh out = transfer_texture(g.map);
    REQUIRE(out.faces.size() == target->faces.size());
    std::vector<double> differences;
    const std::vector<float>& got = out.uvs()->values;
    const std::vector<float>& own = target->uvs()->values;
    for (size_t c = 0; 2 * c + 1 < own.size(); ++c)
        differences.push_back(std::hypot(double(got[2 * c] - own[2 * c]), double(got[2 * c + 1] - own[2 * c + 1])));
    std::sort(differences.begin(), differences.end());
    const double median = differences[differences.size() / 2];
    const double p95 = differences[differences.size() * 95 / 100];
    MESSAGE("UV difference per target corner: median " << median << ", 95th percentile " << p95 << ", largest "
                                                        << differences.back() << " ('" << g.alignment.choice.candidate
                                                        << "', d " << g.alignment.choice.score << ")");
    // A chart spans about 0.3 of the atlas and the map's identity error is about 5e-4 of the
    // diagonal: some 1e-3 of a chart at most (measured: median 5e-5, 95th percentile 3e-4).
    // Corners at a seam may take the neighbouring chart (the largest differences).
    CHECK(median < 5e-4);
    CHECK(p95 < 3e-3);
}

TEST_CASE("transfer_counts_uv_flips_against_the_source_triangle_each_face_comes_from") {
    // Spot's atlas holds UV triangles of both orientations (mirrored charts): against the
    // majority orientation, a faithful transfer onto the arm shows thousands of "flipped" faces.
    // The report counts a face as flipped only against the source triangle under its centre,
    // which this test finds again through the map's inverse with its own UV areas.
    const std::string spot_path = test::corpus_path("spot.obj"), arm_path = test::corpus_path("arm.obj");
    if (spot_path.empty() || arm_path.empty()) {
        MESSAGE("skipped: ../shared/meshes/spot.obj or arm.obj not found");
        return;
    }
    const auto spot = shared_mesh(io::load_mesh(spot_path));
    const auto arm = shared_mesh(io::load_mesh(arm_path));
    const Genus0Map g = map_genus0(spot, arm);
    TextureTransferReport report;
    const Mesh out = transfer_texture(g.map, &report);
    auto uv_area = [](const Mesh& m, int f) {
        const float* a = m.uvs()->at(3 * size_t(f));
        const float* b = m.uvs()->at(3 * size_t(f) + 1);
        const float* c = m.uvs()->at(3 * size_t(f) + 2);
        return (double(b[0]) - a[0]) * (double(c[1]) - a[1]) - (double(c[0]) - a[0]) * (double(b[1]) - a[1]);
    };
    int positive = 0, negative = 0;
    for (int f = 0; f < spot->face_count(); ++f) (uv_area(*spot, f) > 0.0 ? positive : negative) += 1;
    const bool majority_positive = positive > negative;
    // The returned mesh may be a refinement of the arm: each face's centre is located on the
    // arm's own faces (a grid of their bounding boxes, then the closest), and pulled back to spot
    // through the map.
    const double cell = 0.02 * bounding_box(*arm).diagonal();
    std::map<std::array<long, 3>, std::vector<int>> grid;
    auto key = [&](const Vec3& p) {
        return std::array<long, 3>{long(std::floor(p.x() / cell)), long(std::floor(p.y() / cell)), long(std::floor(p.z() / cell))};
    };
    for (int f = 0; f < arm->face_count(); ++f) {
        Eigen::AlignedBox3d box;
        for (int v : arm->faces[size_t(f)]) box.extend(arm->positions[size_t(v)]);
        const auto lo = key(box.min()), hi = key(box.max());
        for (long i = lo[0]; i <= hi[0]; ++i)
            for (long j = lo[1]; j <= hi[1]; ++j)
                for (long k = lo[2]; k <= hi[2]; ++k) grid[{i, j, k}].push_back(f);
    }
    auto locate_on_arm = [&](const Vec3& p) {
        SurfacePoint best;
        double nearest = 1e300;
        for (int f : grid[key(p)]) {
            const Face& t = arm->faces[size_t(f)];
            const Vec3 a = arm->positions[size_t(t[0])], b = arm->positions[size_t(t[1])], c = arm->positions[size_t(t[2])];
            const Vec3 n = (b - a).cross(c - a);
            const Vec3 w((b - p).cross(c - p).dot(n), (c - p).cross(a - p).dot(n), (a - p).cross(b - p).dot(n));
            const double distance = std::abs((p - a).dot(n.normalized())) + std::max(0.0, -w.minCoeff() / n.squaredNorm());
            if (distance < nearest) {
                nearest = distance;
                best = SurfacePoint{f, w / w.sum()};
            }
        }
        return best;
    };
    int against_majority = 0, against_source = 0;
    for (int f = 0; f < out.face_count(); ++f) {
        const double a = uv_area(out, f);
        if (std::abs(a) < 2e-14) continue;
        against_majority += (a > 0.0) != majority_positive;
        const Face& t = out.faces[size_t(f)];
        const Vec3 centre = (out.positions[size_t(t[0])] + out.positions[size_t(t[1])] + out.positions[size_t(t[2])]) / 3.0;
        // On the map's source: spot, or the refinement of it where its own images folded.
        const SurfacePoint p = g.map.evaluate_inverse(locate_on_arm(centre));
        against_source += (a > 0.0) != (uv_area(g.map.source(), p.face) > 0.0);
    }
    const surfacemap::FoldRefinement& r = report.target_refinement;
    MESSAGE("spot's UV triangles: " << positive << " counter-clockwise, " << negative << " clockwise; the arm's: "
                                    << against_majority << " against the majority, " << against_source
                                    << " against their source triangle; " << r.folded_before << " flipped before the arm was cut ("
                                    << r.cut_faces << " faces, +" << r.added_vertices << " vertices)");
    CHECK(std::min(positive, negative) > 0);
    CHECK(report.orientation.flipped == against_source);
    CHECK(r.folded_before > 0);
    CHECK(r.folded_after < r.folded_before);
    // Natively none is left (3 before); in wasm the sphere maps differ in the last digits, and 1
    // of 5 is left after the rounds.
    CHECK(against_source <= 1);
    REQUIRE(out.vertex_count() == arm->vertex_count() + r.added_vertices);
    int moved = 0;
    for (int v = 0; v < arm->vertex_count(); ++v) moved += out.positions[size_t(v)] != arm->positions[size_t(v)];
    CHECK(moved == 0);
    CHECK(std::abs(total_area(out) - total_area(*arm)) < 1e-12 * total_area(*arm));
}

TEST_CASE("baking_through_the_identity_reproduces_the_source_texture") {
    const auto source = shared_mesh(make_checker_sphere(8, 64));
    const auto copy = shared_mesh(Mesh(*source));
    const Genus0Map g = map_genus0(source, copy);
    BakeReport report;
    const Mesh baked = bake_texture(g.map, 64, {}, &report);
    const std::shared_ptr<const Image> original = decoded(source->base_color_texture);
    const std::shared_ptr<const Image> result = decoded(baked.base_color_texture);
    REQUIRE(result->width == 64);
    // Texel centres of the bake are texel centres of the source, so inside the triangles the
    // bilinear lookup returns the source texel itself: at most one level of rounding.
    int worst = 0, compared = 0;
    const Channel& uv = *source->uvs();
    for (int f = 0; f < source->face_count(); ++f) {
        // Compare at the texel under each face's centroid (inside the painted area).
        double u = 0, v = 0;
        for (int k = 0; k < 3; ++k) {
            u += uv.at(3 * size_t(f) + size_t(k))[0] / 3.0;
            v += uv.at(3 * size_t(f) + size_t(k))[1] / 3.0;
        }
        const int x = int(u * 64), y = int(v * 64);
        for (int c = 0; c < 3; ++c) {
            const int a = original->pixels[(size_t(y) * 64 + size_t(x)) * size_t(original->channels) + size_t(c)];
            const int b = result->pixels[(size_t(y) * 64 + size_t(x)) * size_t(result->channels) + size_t(c)];
            worst = std::max(worst, std::abs(a - b));
        }
        ++compared;
    }
    MESSAGE("bake: " << report.covered_texels << " texels covered, largest difference " << worst << " of 255 over "
                     << compared << " faces");
    CHECK(worst <= 1);
    io::save_mesh(baked, test::scratch_path("bake_checker_identity.glb"));

    // Baking onto another shape: the target keeps its own layout, and the painted texels are the
    // ones its UV triangles cover (their total area, up to texels cut by triangle edges).
    const auto bumpy = shared_mesh(make_cube_sphere(12, bumpy_radius));
    const Mesh onto = bake_texture(map_genus0(source, bumpy).map, 96, {}, &report);
    CHECK(onto.uvs()->values == bumpy->uvs()->values);
    const double coverage = double(report.covered_texels) / (96.0 * 96.0);
    MESSAGE("bake onto the bumpy sphere: coverage " << coverage << ", UV area " << total_uv_area(*bumpy));
    CHECK(std::abs(coverage - total_uv_area(*bumpy)) < 0.05);
    io::save_mesh(onto, test::scratch_path("bake_checker_to_bumpy.glb"));
}

TEST_CASE("vertex_values_and_labels_transfer_by_interpolation_at_the_preimages") {
    const auto source = shared_mesh(make_icosphere(1.0, 3));
    const auto target = shared_mesh(make_ellipsoid(1.4, 1.0, 0.8, 24));
    const Genus0Map g = map_genus0(source, target);
    const surfacemap::AlignmentChoice& c = g.alignment.choice;
    MESSAGE("alignment: '" << c.candidate << "' d " << c.score << ", runner-up '" << c.runner_up << "' d "
                           << c.runner_up_score << ", pose kept " << c.pose_kept);
    // A linear function is reproduced exactly by linear interpolation: the value transferred to
    // each target vertex is the function at its preimage point.
    Channel height{"height", 1, {}};
    std::vector<int> hemisphere;
    for (const Vec3& p : source->positions) {
        height.values.push_back(float(p.z()));
        hemisphere.push_back(p.z() > 0.0 ? 1 : 0);
    }
    const Channel moved = transfer_vertex_channel(g.map, height);
    double worst = 0.0;
    for (int w = 0; w < target->vertex_count(); ++w)
        worst =
            std::max(worst, std::abs(moved.values[size_t(w)] - position_of(*source, g.map.inverse()[size_t(w)]).z()));
    CHECK(worst < 1e-6);  // float channel
    const std::vector<int> labels = transfer_vertex_labels(g.map, hemisphere);
    // The default alignment keeps poses for a sphere source: the upper half maps to the upper half.
    int wrong = 0;
    for (int w = 0; w < target->vertex_count(); ++w)
        if (std::abs(target->positions[size_t(w)].z()) > 0.2 && labels[size_t(w)] != (target->positions[size_t(w)].z() > 0 ? 1 : 0))
            ++wrong;
    CHECK(wrong == 0);
    // Face labels through the identity: each face's centre pulls back into the face itself.
    std::vector<int> face_ids(source->faces.size());
    for (size_t f = 0; f < face_ids.size(); ++f) face_ids[f] = int(f);
    CHECK(transfer_face_labels(map_genus0(source, source).map, face_ids) == face_ids);
    CHECK_THROWS_AS(transfer_vertex_labels(g.map, {1, 2, 3}), Error);
}

TEST_CASE("morph_glb_carries_the_image_as_a_morph_target_and_obj_frames_reach_it") {
    const auto source = shared_mesh(make_checker_sphere(8, 64));
    const auto target = shared_mesh(make_cube_sphere(10, blob_radius));
    const Genus0Map g = map_genus0(source, target);
    const std::vector<Vec3> start = morph_positions(g.map, 0.0), end = morph_positions(g.map, 1.0);
    const std::vector<Vec3> image = g.map.image_positions();
    for (size_t v = 0; v < start.size(); ++v) {
        CHECK((start[v] - source->positions[v]).norm() == 0.0);
        CHECK((end[v] - image[v]).norm() < 1e-15);
    }
    const std::vector<uint8_t> glb = morph_glb(g.map);
    io::write_file(test::scratch_path("morph_checker_to_blob.glb"), glb.data(), glb.size());
    const nlohmann::json doc = glb_json(glb);
    CHECK(doc["meshes"][0]["primitives"][0]["targets"].size() == 1);
    CHECK(doc["animations"][0]["channels"][0]["target"]["path"] == "weights");
    CHECK(doc["images"].size() == 1);

    const std::vector<std::string> frames = write_morph_obj_frames(g.map, 3, test::scratch_path("morph_frame"));
    REQUIRE(frames.size() == 3);
    const Mesh last = io::load_mesh(frames.back());
    REQUIRE(last.vertex_count() == source->vertex_count());
    double worst = 0.0;
    for (size_t v = 0; v < image.size(); ++v) worst = std::max(worst, (last.positions[v] - image[v]).norm());
    CHECK(worst < 1e-5 * bounding_box(*target).diagonal());
    CHECK_THROWS_AS(write_morph_obj_frames(g.map, 1, test::scratch_path("morph_bad")), Error);
}

TEST_CASE("preview_shows_the_transferred_texture_on_the_target") {
    const auto source = shared_mesh(make_checker_sphere(8, 64));
    const auto target = shared_mesh(make_cube_sphere(10, bumpy_radius));
    const Mesh out = transfer_texture(map_genus0(source, target).map);
    PreviewOptions options;
    options.width = 200;
    options.height = 100;
    const Image image = render_preview({source.get(), &out}, options);
    io::write_file(test::scratch_path("preview_checker_to_bumpy.png"), image.encoded.data(), image.encoded.size());
    // The right panel (the target) is mostly covered, in many colours (the six charts' checkers).
    int covered = 0;
    std::set<int> colours;
    for (int y = 0; y < 100; ++y)
        for (int x = 100; x < 200; ++x) {
            const uint8_t* p = &image.pixels[(size_t(y) * 200 + size_t(x)) * 3];
            if (p[0] == 245 && p[1] == 245 && p[2] == 245) continue;
            ++covered;
            colours.insert((p[0] / 32) * 64 + (p[1] / 32) * 8 + p[2] / 32);
        }
    MESSAGE("preview: " << covered << " target pixels, " << colours.size() << " colour bins");
    CHECK(covered > 2000);
    CHECK(colours.size() > 12);
}

TEST_CASE("texture_sampling_follows_the_samplers_wrap_modes") {
    // A 4 x 1 image of texels 0, 1, 2, 3 (red = 60 k): at texel centres u = (i + 0.5) / 4 the
    // bilinear sample is the texel itself, so each wrap mode's reading of outside coordinates
    // is the texel its rule names.
    std::vector<uint8_t> pixels(16, 0);
    for (int i = 0; i < 4; ++i) {
        pixels[size_t(4 * i)] = uint8_t(60 * i);
        pixels[size_t(4 * i + 3)] = 255;
    }
    Image image = io::make_png_image(4, 1, 4, pixels);
    const auto red_at = [&](double u) { return std::lround(255.0 * apps::sample_bilinear(image, u, 0.5)[0] / 60.0); };
    const double centre[] = {0.125, 0.375, 0.625, 0.875};
    for (int i = 0; i < 4; ++i) CHECK(red_at(centre[i]) == i);
    // u = -0.125 is texel -1, u = 1.125 texel 4, u = -1.625 texel -7 and u = 1e9 + 0.375 texel
    // 4e9 + 1: repeat reads them mod 4, mirroring reflects them at the edges (period 8),
    // clamping takes the nearest edge texel.
    const double outside[] = {-0.125, 1.125, -1.625, 1e9 + 0.375};
    const long repeat[] = {3, 0, 1, 1}, mirrored[] = {0, 3, 1, 1}, clamped[] = {0, 3, 0, 3};
    for (int k = 0; k < 4; ++k) {
        CAPTURE(outside[k]);
        image.wrap_s = Image::kWrapRepeat;
        CHECK(red_at(outside[k]) == repeat[k]);
        image.wrap_s = Image::kWrapMirroredRepeat;
        CHECK(red_at(outside[k]) == mirrored[k]);
        image.wrap_s = Image::kWrapClampToEdge;
        CHECK(red_at(outside[k]) == clamped[k]);
    }
    // decoded() keeps the modes of the image it decodes.
    auto encoded_only = std::make_shared<Image>(image);
    encoded_only->pixels.clear();
    encoded_only->wrap_t = Image::kWrapMirroredRepeat;
    const std::shared_ptr<const Image> pixels_again = apps::decoded(encoded_only);
    CHECK(pixels_again->wrap_s == Image::kWrapClampToEdge);
    CHECK(pixels_again->wrap_t == Image::kWrapMirroredRepeat);
}

}  // TEST_SUITE
