// smap make-samples DIR [--texture-size N]: write the bundled demo models (data/).
//
// The files are generated, not authored, so they can be rebuilt exactly (`smap make-samples
// data`): a textured source with UV seams and three genus-0 targets of other shapes and
// resolutions (apps/sample_models.h), plus a landmark file pairing the source's six axis poles
// with the blob's; for genus 1 a checker torus with a squashed torus as its target; for genus 2
// and 3 a box-textured chain of rings (make_ring_chain_surface) with a bent chain of other ring
// sizes as its target; for a genus-0 to genus-1 surgery map a checker "C" (the torus with a gap,
// capped) with its surgery pair.
#include "commands.h"

#include "apps/sample_models.h"
#include "core/error.h"
#include "io/io.h"
#include "mesh/connectivity.h"
#include "mesh/editing.h"
#include "mesh/primitives.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>
#include <sys/stat.h>

namespace smap::cli {

namespace {

// The vertex farthest along direction d.
int extreme_vertex(const Mesh& mesh, const Vec3& d) {
    int best = 0;
    for (int v = 1; v < mesh.vertex_count(); ++v)
        if (mesh.positions[size_t(v)].dot(d) > mesh.positions[size_t(best)].dot(d)) best = v;
    return best;
}

Mesh named(Mesh mesh, const char* name) {
    mesh.name = name;
    return mesh;
}

void write(const Mesh& mesh, const std::string& path) {
    io::save_mesh(mesh, path);
    std::printf("wrote %s (%d vertices, %d faces%s)\n", path.c_str(), mesh.vertex_count(), mesh.face_count(),
                mesh.base_color_texture ? ", textured" : "");
}

int run_make_samples(const Args& arguments) {
    Args args = arguments;
    const std::string size_text = take_option(args, "--texture-size", "512");
    reject_unknown_options(args);
    if (args.size() != 1)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "expected DIR, got " + std::to_string(args.size()) + " arguments");
    char* end = nullptr;
    errno = 0;
    const long texture_size = std::strtol(size_text.c_str(), &end, 10);
    if (end == size_text.c_str() || *end != '\0' || errno != 0 || texture_size < 16 || texture_size > 4096)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "--texture-size must be an integer in [16, 4096], got '" + size_text + "'");
    const std::string dir = args[0];
    if (mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST) fail(SMAP_ERROR_IO, "cannot create directory " + dir);

    const Mesh source = apps::make_checker_sphere(16, int(texture_size));
    write(source, dir + "/checker_sphere.glb");

    Mesh ellipsoid = apps::make_cube_sphere(14, [](const Vec3& d) { return apps::ellipsoid_radius(d, 1.5, 1.0, 0.7); });
    ellipsoid.name = "ellipsoid";
    write(ellipsoid, dir + "/ellipsoid.glb");

    Mesh bumpy = apps::make_cube_sphere(20, apps::bumpy_radius);
    bumpy.name = "bumpy_sphere";
    write(bumpy, dir + "/bumpy_sphere.glb");

    Mesh blob = apps::make_cube_sphere(18, apps::blob_radius);
    blob.name = "blob";
    write(blob, dir + "/blob.glb");

    // Genus 1: a checker torus, and a squashed torus of other radii as its target.
    write(apps::make_checker_torus(1.0, 0.45, 40, int(texture_size)), dir + "/checker_torus.glb");
    Mesh squashed = make_torus(1.4, 0.5, 36);
    squashed.name = "squashed_torus";
    for (Vec3& p : squashed.positions) p = Vec3(1.15 * p.x(), 0.9 * p.y(), 0.8 * p.z());
    write(squashed, dir + "/squashed_torus.glb");

    // Genus 0 onto genus 1 (surgery, chapter 4.4.4): the checker torus with a gap cut across its
    // tube at -x and each end closed by a cone, a "C" of genus 0. Its two apexes are the surgery
    // pair that stands for the torus's handle (the gap closes up in the map), and its +x point
    // the one marker the pants map needs, paired with the squashed torus's.
    const Mesh ring = apps::make_checker_torus(1.0, 0.45, 40, int(texture_size));
    std::vector<int> kept;
    for (int f = 0; f < ring.face_count(); ++f) {
        Vec3 centre = Vec3::Zero();
        for (const int v : ring.faces[size_t(f)]) centre += ring.positions[size_t(v)] / 3.0;
        if (!(centre.x() < 0.0 && std::abs(std::atan2(centre.y(), -centre.x())) < 0.3)) kept.push_back(f);
    }
    const Mesh tube = extract_faces(ring, kept).mesh;
    ConedMesh c_shape = cone_boundaries(tube, Connectivity(tube));
    if (c_shape.apexes.size() != 2) fail(SMAP_ERROR_INTERNAL, "make-samples: the C's gap did not cut its tube in two");
    c_shape.mesh.name = "checker_c";
    write(c_shape.mesh, dir + "/checker_c.glb");

    // Genus 2 and 3: per genus a checker source and a target of other hole sizes and placements
    // (a bent chain, thicker or thinner tubes) and another resolution, so the map has to bend
    // the handles onto each other. Sized to map in a few seconds in the browser. The genus-3
    // target bends less than the genus-2 one: bent further (a V of 0.5 and rings of 0.75 to 1),
    // the closest-point initial map was no longer continuous, and the 4g-gon route then went to
    // a handle shift that was not bijective (README, "Genus >= 2 maps").
    using Rings = std::vector<HandleRing>;
    write(apps::make_box_checker(
              named(make_ring_chain_surface(Rings{{-0.9, 0.0, 1.0}, {0.85, 0.0, 0.8}}, 0.45, 40), "checker_genus2"),
              int(texture_size)),
          dir + "/checker_genus2.glb");
    write(named(make_ring_chain_surface(Rings{{-0.85, -0.3, 0.75}, {0.85, 0.3, 1.15}}, 0.5, 46), "bent_genus2"),
          dir + "/bent_genus2.glb");
    write(apps::make_box_checker(
              named(make_ring_chain_surface(Rings{{-1.65, 0.0, 0.9}, {0.0, 0.0, 0.8}, {1.65, 0.0, 0.9}}, 0.45, 36),
                    "checker_genus3"),
              int(texture_size)),
          dir + "/checker_genus3.glb");
    write(named(make_ring_chain_surface(Rings{{-1.65, 0.25, 0.95}, {0.0, -0.05, 0.75}, {1.6, 0.2, 0.95}}, 0.42, 46),
                "bent_genus3"),
          dir + "/bent_genus3.glb");

    // A glTF scene of two nodes, one with a transform, and a JPEG texture (apps/sample_models.h).
    const apps::FigureScene figure = apps::make_figure_scene(18, int(texture_size));
    const std::vector<uint8_t> scene = io::save_gltf_scene(
        {{&figure.body, Eigen::Matrix4d::Identity(), "body"}, {&figure.head, figure.head_matrix, "head"}});
    io::write_file(dir + "/figure_scene.glb", scene.data(), scene.size());
    std::printf("wrote %s/figure_scene.glb (2 nodes: %d + %d faces, JPEG texture)\n", dir.c_str(),
                figure.body.face_count(), figure.head.face_count());

    nlohmann::json landmarks = nlohmann::json::array();
    for (int axis = 0; axis < 6; ++axis) {
        const Vec3 d = (axis % 2 == 0 ? 1.0 : -1.0) * Vec3::Unit(axis / 2);
        landmarks.push_back({extreme_vertex(source, d), extreme_vertex(blob, d)});
    }
    // All six poles, and the three positive ones for the pants map: with them its decompositions
    // agree and the map is certified; with four or more of these poles the two decompositions'
    // cuts hug different groups and the map folds (README, "Pants decompositions").
    const auto write_landmarks = [&](const nlohmann::json& pairs, const std::string& name) {
        const std::string text = pairs.dump() + "\n";
        const std::string path = dir + "/" + name;
        io::write_file(path, reinterpret_cast<const uint8_t*>(text.data()), text.size());
        std::printf("wrote %s (%zu landmark pairs)\n", path.c_str(), pairs.size());
    };
    write_landmarks(landmarks, "checker_sphere_to_blob.landmarks.json");
    write_landmarks(nlohmann::json::array({landmarks[0], landmarks[2], landmarks[4]}),
                    "checker_sphere_to_blob.three_poles.landmarks.json");
    write_landmarks(
        nlohmann::json::array({{extreme_vertex(c_shape.mesh, Vec3::UnitX()), extreme_vertex(squashed, Vec3::UnitX())}}),
        "checker_c_to_squashed_torus.landmarks.json");
    write_landmarks(nlohmann::json::array({{c_shape.apexes[0], c_shape.apexes[1]}}), "checker_c.surgery.json");
    return 0;
}

const Registrar make_samples_command({
    "make-samples",
    "make-samples DIR [--texture-size N]",
    "write the bundled demo models of genus 0 to 3 (data/)",
    run_make_samples,
});

}  // namespace

}  // namespace smap::cli
