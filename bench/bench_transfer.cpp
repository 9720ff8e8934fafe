// End-to-end texture transfer between two 50k-vertex genus-0 meshes, stage by stage: load
// (GLB read and validation of both), sphere maps (both), alignment, point location (locators and
// both vertex tables), texture transfer, writing the GLB.
//
// Target: under 3 s natively end to end (the ratio column: total over 3 s), wasm within
// 2x of native (bench/run_benchmarks.sh pairs the runs).
//
//   bench_transfer [--vertices N] [--dir DIR] [--self-mesh PATH]
//
// Inputs (generated, written to DIR first, default /tmp): the checker-textured cube sphere of
// data/ and a bumpy cube sphere of another resolution, each about N vertices.
//
// Self-map row: a real mesh (default ../shared/meshes/bunny.off beside the source
// tree, when SMAP_SOURCE_DIR is defined, else relative to the working directory) mapped onto a
// rotated and uniformly scaled copy of itself: the time of the whole genus-0 map (both sphere
// maps, the alignment's candidate search, point location) and its identity error, the largest
// distance between a vertex's image (with the rotation and scale undone) and the vertex, over
// the bounding-box diagonal. Skipped, with a message, when the mesh is absent.
#include "bench_util.h"

#include "apps/sample_models.h"
#include "apps/texture_transfer.h"
#include "conformal/sphere_map.h"
#include "io/io.h"
#include "mesh/connectivity.h"
#include "mesh/geometry.h"
#include "mesh/primitives.h"
#include "mesh/validation.h"
#include "surfacemap/alignment.h"
#include "surfacemap/genus0_map.h"
#include "surfacemap/map_quality.h"
#include "surfacemap/surface_map.h"
#include "surfacemap/torus_map.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>

using namespace smap;
using namespace smap::bench;

int main(int argc, char** argv) {
    double vertices = 5e4;
    std::string dir = "/tmp";
#ifdef SMAP_SOURCE_DIR
    std::string self_mesh = std::string(SMAP_SOURCE_DIR) + "/../shared/meshes/bunny.off";
#else
    std::string self_mesh = "../shared/meshes/bunny.off";
#endif
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--vertices" && i + 1 < argc) vertices = std::strtod(argv[++i], nullptr);
        else if (a == "--dir" && i + 1 < argc) dir = argv[++i];
        else if (a == "--self-mesh" && i + 1 < argc) self_mesh = argv[++i];
        else {
            std::fprintf(stderr, "usage: bench_transfer [--vertices N] [--dir DIR] [--self-mesh PATH]\n");
            return 2;
        }
    }
    if (!(vertices >= 100 && vertices <= 1e7)) {
        std::fprintf(stderr, "bench_transfer: --vertices must be in [100, 1e7]\n");
        return 2;
    }
    try {
        // A cube sphere with c cells per edge has 6 c^2 + 2 vertices.
        const int cells = std::max(2, int(std::lround(std::sqrt((vertices - 2.0) / 6.0))));
        const std::string source_path = dir + "/smap_bench_transfer_source.glb";
        const std::string target_path = dir + "/smap_bench_transfer_target.glb";
        const std::string output_path = dir + "/smap_bench_transfer_result.glb";
        io::save_mesh(apps::make_checker_sphere(cells, 1024), source_path);
        io::save_mesh(apps::make_cube_sphere(cells - 1, apps::bumpy_radius), target_path);

        Table table("transfer", "vertices", "total/3s");
        Measurement total_time;
        auto add = [&](const std::string& key, const std::string& input, double size, const Measurement& m,
                       const std::string& quality) {
            table.add(measured_row(key, input, size, m, quality));
            total_time.seconds += m.seconds;
            total_time.cpu_seconds += m.cpu_seconds;
            total_time.memory_mb = std::max(total_time.memory_mb, m.memory_mb);
        };

        std::shared_ptr<const Mesh> source, target;
        const Measurement load = measure([&] {
            source = std::make_shared<const Mesh>(prepare_mesh(io::load_mesh(source_path), {}));
            target = std::make_shared<const Mesh>(prepare_mesh(io::load_mesh(target_path), {}));
        });
        const double both = double(source->vertex_count() + target->vertex_count());
        add("load", "load both GLBs", both, load, "");

        conformal::SphereMapResult s1, s2;
        const Measurement spheres = measure([&] {
            const surfacemap::Genus0Options defaults;  // the sphere method `smap transfer` uses
            s1 = conformal::sphere_map(*source, Connectivity(*source), defaults.sphere);
            s2 = conformal::sphere_map(*target, Connectivity(*target), defaults.sphere);
        });
        char text[160];
        std::snprintf(text, sizeof text, "residual %.1e / %.1e", s1.residual, s2.residual);
        add("sphere_maps", "sphere maps (both)", both, spheres, text);

        surfacemap::Alignment alignment;
        const Measurement align = measure(
            [&] { alignment = surfacemap::align_sphere_maps(*source, s1.positions, *target, s2.positions, {}); });
        add("alignment", "alignment (" + alignment.method + ")", both, align, "");

        std::unique_ptr<surfacemap::SurfaceMap> map;
        const Measurement locate = measure([&] {
            auto link = std::make_shared<surfacemap::SphericalLink>(source, alignment.source_sphere, target, s2.positions);
            map = std::make_unique<surfacemap::SurfaceMap>(link);
        });
        std::snprintf(text, sizeof text, "misses %d", map->forward_misses() + map->inverse_misses());
        add("point_location", "point location, both tables", both, locate, text);

        apps::TextureTransferReport report;
        Mesh result;
        const Measurement transfer = measure([&] { result = apps::transfer_texture(*map, &report); });
        std::snprintf(text, sizeof text, "uv flips %d, split %d", report.orientation.flipped, report.uv.split_vertices);
        add("transfer", "texture transfer", double(target->vertex_count()), transfer, text);

        const Measurement write = measure([&] { io::save_mesh(result, output_path); });
        add("writing", "write the result GLB", double(target->vertex_count()), write, "");

        const surfacemap::MapQuality q = surfacemap::map_quality(*map);
        Row total = measured_row("total", "end to end", both, total_time);
        std::snprintf(text, sizeof text, "D' %.4f/%.3f flip %d %s", q.mean_dilatation, q.max_dilatation, q.flipped_triangles,
                      q.bijective ? "bijective" : "NOT BIJECTIVE");
        total.quality = text;
        total.ratio = total_time.cpu_seconds / 3.0;
        table.add(total);

        // Genus 1: two tori of revolution of the same size, mapped through their flat tori (both
        // uniformizations, the affine map, both vertex tables). Its distortion is known exactly.
        const auto torus_a = std::make_shared<const Mesh>(sized([](int r) { return make_torus(1.0, 0.5, r); }, vertices));
        const auto torus_b = std::make_shared<const Mesh>(sized([](int r) { return make_torus(2.0, 0.6, r); }, vertices));
        std::unique_ptr<surfacemap::TorusMap> torus_map;
        const Measurement torus = measure([&] {
            torus_map = std::make_unique<surfacemap::TorusMap>(surfacemap::map_genus1(torus_a, torus_b));
        });
        const double expected = (0.5 / std::sqrt(0.75)) / (0.6 / std::sqrt(3.64));
        std::snprintf(text, sizeof text, "K %.4f (exact %.4f)", torus_map->conformal_distortion, expected);
        Row torus_row = measured_row("torus_map", "torus map (genus 1, both)",
                                     double(torus_a->vertex_count() + torus_b->vertex_count()), torus, text);
        torus_row.ratio = torus.cpu_seconds / 3.0;
        table.add(torus_row);

        if (std::ifstream(self_mesh).good()) {
            const auto mesh = std::make_shared<const Mesh>(prepare_mesh(io::load_mesh(self_mesh), {}));
            const Eigen::Matrix3d rotation =
                Eigen::AngleAxisd(2.0, Vec3(0.3, -0.8, 0.5).normalized()).toRotationMatrix();
            const double scale = 0.4;
            Mesh copy = *mesh;
            for (Vec3& p : copy.positions) p = scale * (rotation * p);
            const auto moved = std::make_shared<const Mesh>(std::move(copy));
            std::unique_ptr<surfacemap::Genus0Map> self;
            const Measurement self_time =
                measure([&] { self = std::make_unique<surfacemap::Genus0Map>(surfacemap::map_genus0(mesh, moved)); });
            const std::vector<Vec3> image = self->map.image_positions();
            const double diagonal = bounding_box(*mesh).diagonal();
            double worst = 0.0;
            for (size_t v = 0; v < image.size(); ++v)
                worst = std::max(worst, ((rotation.transpose() * image[v]) / scale - mesh->positions[v]).norm() / diagonal);
            const surfacemap::AlignmentChoice& c = self->alignment.choice;
            std::snprintf(text, sizeof text, "identity %.1e, align %.2f s, d %.1e / %.1e", worst,
                          self->stats.alignment_seconds, c.score, c.runner_up_score);
            const std::string name = self_mesh.substr(self_mesh.find_last_of('/') + 1);
            Row self_row = measured_row("self_map", "self map (" + name + ", rotated, scaled)",
                                        double(2 * mesh->vertex_count()), self_time, text);
            self_row.ratio = self_time.cpu_seconds / 3.0;
            table.add(self_row);
        } else {
            std::printf("self-map row skipped: %s is absent (--self-mesh PATH)\n", self_mesh.c_str());
        }
        table.print();
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_transfer: %s\n", e.what());
        return 1;
    }
}
