// The piecewise map by feature curves (src/surfacemap/curve_patch_map.h) between two genus-0
// surfaces, stage by stage, against the sphere construction of the same pair as the baseline.
//
//   bench_curve_map [--vertices N]   (N: each surface's size, default 100000)
//
// Inputs: an ellipsoid (semi-axes 1, 1.5, 2) and a bumped copy tessellated at about 0.8 N, each
// cut by two curves (the boundaries of the faces above z = 0.6 and below z = -0.6: two caps and a
// band), paired by their signatures. Rows: the whole map (signatures of the five curves, the three
// patch layouts per surface, both vertex tables, the overlay refinement where straight image
// triangles folded), each stage of it (the refinement's row: folded image triangles before and
// after it, faces cut, vertices added, rounds), and the genus-0 sphere map of the same pair
// (map_surfaces without curves). The ratio column is the time over the sphere map's.
#include "bench_util.h"

#include "mesh/editing.h"
#include "mesh/primitives.h"
#include "surfacemap/map_quality.h"
#include "surfacemap/map_surfaces.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>

using namespace smap;
using namespace smap::bench;

namespace {

std::vector<std::vector<int>> two_curves(const Mesh& m) {
    return {region_boundary(m, [](const Vec3& p) { return p.z() > 0.6; }),
            region_boundary(m, [](const Vec3& p) { return p.z() < -0.6; })};
}

}  // namespace

int main(int argc, char** argv) {
    const double vertices = vertices_option(argc, argv, "bench_curve_map", 1e5);
    if (vertices < 0) return 2;
    Table table("curve map", "vertices", "time/sphere map");
    auto source = std::make_shared<const Mesh>(sized([](int r) { return make_ellipsoid(1.0, 1.5, 2.0, r); }, vertices));
    Mesh bumped = sized([](int r) { return make_ellipsoid(1.0, 1.5, 2.0, r); }, 0.8 * vertices);
    for (Vec3& p : bumped.positions) p *= 1.0 + 0.15 * std::exp(-4.0 * (p.normalized() - Vec3(1, 0, 0)).squaredNorm());
    auto target = std::make_shared<const Mesh>(std::move(bumped));
    const double size = source->vertex_count() + target->vertex_count();

    surfacemap::MapOptions sphere_options;
    std::unique_ptr<surfacemap::BuiltMap> sphere;
    const Measurement baseline = measure([&] {
        sphere = std::make_unique<surfacemap::BuiltMap>(surfacemap::map_surfaces(source, target, sphere_options));
    });

    surfacemap::MapOptions curve_options;
    curve_options.source_curves = two_curves(*source);
    curve_options.target_curves = two_curves(*target);
    std::unique_ptr<surfacemap::BuiltMap> curves;
    const Measurement whole = measure([&] {
        curves = std::make_unique<surfacemap::BuiltMap>(surfacemap::map_surfaces(source, target, curve_options));
    });
    const surfacemap::MapQuality q = surfacemap::map_quality(curves->map);
    char quality[160];
    std::snprintf(quality, sizeof quality, "%s, mean D' %.3f, %d flips, %d degenerate, paired %s",
                  q.bijective ? "certified bijective" : "NOT bijective", q.mean_dilatation, q.flipped_triangles,
                  q.degenerate_triangles, curves->construction["pairing"].dump().c_str());
    Row row = measured_row("curve_map.total", "map by two curves (5 signatures, 6 layouts, tables, fold refinement)",
                           size, whole, quality);
    row.ratio = whole.seconds / baseline.seconds;
    table.add(row);
    const auto& folds = curves->construction["fold_refinement"];
    for (const char* stage : {"signatures", "patch_layouts", "point_location", "fold_refinement"}) {
        Row part;
        part.key = std::string("curve_map.") + stage;
        part.input = std::string("  stage: ") + stage;
        part.size = size;
        part.seconds = curves->timings[stage].get<double>();
        part.ratio = part.seconds / baseline.seconds;
        if (std::string(stage) == "fold_refinement") {
            std::snprintf(quality, sizeof quality, "folded %d -> %d, %d faces cut, +%d vertices, %d rounds",
                          folds["folded_before"].get<int>(), folds["folded_after"].get<int>(),
                          folds["cut_faces"].get<int>(), folds["added_vertices"].get<int>(),
                          folds["rounds"].get<int>());
            part.quality = quality;
        }
        table.add(part);
    }
    const surfacemap::MapQuality sq = surfacemap::map_quality(sphere->map);
    std::snprintf(quality, sizeof quality, "%s, mean D' %.3f", sq.bijective ? "bijective" : "NOT bijective",
                  sq.mean_dilatation);
    Row base =
        measured_row("curve_map.sphere_baseline", "sphere map of the same pair (baseline)", size, baseline, quality);
    base.ratio = 1.0;
    table.add(base);
    table.print();
    return 0;
}
