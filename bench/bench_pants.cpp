// Pants benchmarks (chapter 4):
//  - the decomposition of the corpus's genus-0 meshes with holes (the bunny, 5 boundaries; the
//    beetle, 11), and of a 40k-vertex sphere at 5 markers;
//  - the decomposition of closed genus >= 1 surfaces: the corpus's 3holes (genus 3) and
//    fertility (genus 4), and a generated 43k-vertex genus-4 surface against the 2 s
//    (the dissertation's Table 1: its 43k-vertex genus-4 statue in 380 s), with the time per
//    stage (handle pairs, waists, base patch, handle cycles);
//  - the pants map between a 40k-vertex sphere and a 40k-vertex turned ellipsoid through 3
//    markers (one pants, two hexagons a side), and between two meshes of the generated genus-3
//    surface (40k and 33k vertices, handles paired by position), against the 5 s for a
//    pair of 40k-vertex genus-3 surfaces; each with its relaxation's part (the vertex map's mean
//    D' before and after, and its time).
// WebAssembly should stay within 2x of native.
//
//   bench_pants [--corpus DIR]   (DIR defaults to ../shared/meshes beside the checkout)
#include "bench_util.h"

#include "io/io.h"
#include "mesh/primitives.h"
#include "pants/pants.h"
#include "surfacemap/map_quality.h"
#include "surfacemap/pants_map.h"

#include <cstdio>
#include <fstream>
#include <optional>
#include <string>

using namespace smap;
using namespace smap::bench;

namespace {

int nearest_vertex(const Mesh& mesh, const Vec3& p) {
    int best = 0;
    for (int v = 1; v < mesh.vertex_count(); ++v)
        if ((mesh.positions[size_t(v)] - p).squaredNorm() < (mesh.positions[size_t(best)] - p).squaredNorm()) best = v;
    return best;
}

const Vec3 kDirections[5] = {Vec3(0.3, 0.2, 1.0), Vec3(-0.4, 0.1, 0.9), Vec3(0.9, -0.3, 0.1), Vec3(0.6, -0.7, -0.4),
                             Vec3(-0.5, 0.6, -0.7)};

// The relaxation's part of a pants map (its report): the vertex map's mean D' before and after,
// and its time.
std::string relaxation_summary(const nlohmann::ordered_json& report) {
    const nlohmann::ordered_json& r = report.at("relaxation");
    if (!r.contains("mean_dilatation_before")) return "not relaxed";
    char text[96];
    std::snprintf(text, sizeof text, "relaxed D' %.3f -> %.3f in %.2f s", r["mean_dilatation_before"].get<double>(),
                  r["mean_dilatation_after"].get<double>(), r["seconds"].get<double>());
    return text;
}

}  // namespace

int main(int argc, char** argv) {
    std::string corpus = default_corpus_directory();
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--corpus" && i + 1 < argc) {
            corpus = argv[++i];
        } else {
            std::fprintf(stderr, "usage: bench_pants [--corpus DIR]\n");
            return 2;
        }
    }
    Table table("pants", "vertices", "time/target");
    const auto stages = [](const pants::PantsDecomposition& d) {
        char q[160];
        std::snprintf(q, sizeof q, "%zu pants; pairs %.2f s, waists %.2f s, base %.2f s, handle cycles %.2f s",
                      d.pants.size(), d.handle_pair_seconds, d.waist_seconds, d.base_patch_seconds,
                      d.handle_cycle_seconds);
        return std::string(q);
    };
    for (const char* name : {"stanford-bunny.obj", "beetle.off", "3holes.off", "fertility.off"}) {
        const std::string path = corpus + "/" + name;
        if (!std::ifstream(path)) {
            std::printf("skipped %s: not found\n", path.c_str());
            continue;
        }
        const Mesh mesh = io::load_mesh(path);
        pants::PantsDecomposition d;
        const Measurement t = measure([&] { d = pants::decompose_into_pants(mesh); });
        char q[96];
        std::snprintf(q, sizeof q, "%zu pants, %d edges split", d.pants.size(), d.dangerous_splits + d.room_splits);
        table.add(measured_row(std::string("decompose.") + name, std::string("decompose ") + name, mesh.vertex_count(),
                               t, d.genus > 0 ? stages(d) : std::string(q)));
    }
    {
        const Mesh surface = sized([](int r) { return make_genus_surface(4, r); }, 4.3e4);
        pants::PantsDecomposition d;
        const Measurement t = measure([&] { d = pants::decompose_into_pants(surface); });
        Row row = measured_row("decompose.genus4", "decompose genus 4", surface.vertex_count(), t, stages(d));
        row.ratio = t.seconds / 2.0;
        table.add(row);
    }
    const Mesh sphere = make_icosphere(1.0, 6);
    {
        pants::DecompositionOptions o;
        for (const Vec3& d : kDirections) o.markers.push_back(nearest_vertex(sphere, d.normalized()));
        pants::PantsDecomposition d;
        const Measurement t = measure([&] { d = pants::decompose_into_pants(sphere, o); });
        char q[96];
        std::snprintf(q, sizeof q, "%zu pants, %d edges split", d.pants.size(), d.dangerous_splits + d.room_splits);
        table.add(measured_row("decompose.sphere", "decompose sphere, 5 markers", sphere.vertex_count(), t, q));
    }
    {
        const Mesh ellipsoid = sized([](int r) { return make_ellipsoid(1.0, 1.4, 0.8, r); }, 4e4);
        surfacemap::PantsMapOptions o;
        for (int i = 0; i < 3; ++i)
            o.markers.push_back(
                {nearest_vertex(sphere, kDirections[i].normalized()),
                 nearest_vertex(ellipsoid, kDirections[i].normalized().cwiseProduct(Vec3(1.0, 1.4, 0.8)))});
        std::optional<surfacemap::PantsMap> m;
        const Measurement t = measure([&] { m.emplace(surfacemap::map_by_pants(sphere, ellipsoid, o)); });
        const surfacemap::MapQuality quality = surfacemap::map_quality(m->map);
        char q[160];
        std::snprintf(q, sizeof q, "%d flips, mean D' %.3f, %s; %s", quality.flipped_triangles, quality.mean_dilatation,
                      quality.bijective ? "bijective" : "not certified", relaxation_summary(m->report).c_str());
        Row row = measured_row("map", "pants map sphere -> ellipsoid", sphere.vertex_count() + ellipsoid.vertex_count(),
                               t, q);
        row.ratio = t.seconds / 5.0;
        table.add(row);
    }
    {
        const Mesh a = sized([](int r) { return make_genus_surface(3, r); }, 4e4);
        const Mesh b = sized([](int r) { return make_genus_surface(3, r); }, 3.3e4);
        std::optional<surfacemap::PantsMap> m;
        const Measurement t = measure([&] { m.emplace(surfacemap::map_by_pants(a, b, {})); });
        const surfacemap::MapQuality quality = surfacemap::map_quality(m->map);
        char q[192];
        std::snprintf(q, sizeof q, "pairing %s; %d flips, mean D' %.3f, %s; %s", m->pairing.c_str(),
                      quality.flipped_triangles, quality.mean_dilatation,
                      quality.bijective ? "bijective" : "not certified", relaxation_summary(m->report).c_str());
        Row row = measured_row("map.genus3", "pants map genus 3 -> genus 3", a.vertex_count() + b.vertex_count(), t, q);
        row.ratio = t.seconds / 5.0;
        table.add(row);
    }
    table.print();
    return 0;
}
