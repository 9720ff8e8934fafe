// Globally optimal maps between closed surfaces of genus >= 2 (dissertation chapter 5): the
// harmonic map under the target's hyperbolic metric, relaxed from a closest-point initial map.
// Sources are deformed copies of generated genus-g surfaces (stretched, squeezed and bent, so
// that the relaxation has work to do), targets the undeformed surface at another resolution.
//
// Rows: the dissertation's Table 2 pair sizes (14.8k / 10k vertices, genus 4: 5.07 s per
// iteration there) and a 15k-vertex genus-2 pair, time per relaxation iteration against the
// 50 ms target (the ratio column; 100 times faster than the dissertation); 50k-vertex genus-2
// and genus-4 pairs, time to convergence against the 30 s target. Uniformization of the target
// and the initial map are timed separately in the quality column.
//
//   bench_hyperbolic [--vertices N]   (N: the large pairs' source size, default 50000)
#include "bench_util.h"

#include "mesh/primitives.h"
#include "surfacemap/hyperbolic_map.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

using namespace smap;
using namespace smap::bench;
using namespace smap::surfacemap;

namespace {

Mesh deformed_genus_surface(int genus, double vertices) {
    Mesh m = sized([genus](int r) { return make_genus_surface(genus, r); }, vertices);
    for (Vec3& p : m.positions) p = Vec3(1.08 * p.x(), 0.92 * p.y(), p.z() + 0.12 * std::sin(0.8 * p.x()));
    return m;
}

}  // namespace

int main(int argc, char** argv) {
    const double vertices = vertices_option(argc, argv, "bench_hyperbolic", 5e4);
    if (vertices < 0) return 2;
    Table table("hyperbolic", "vertices", "target");
    struct Pair {
        std::string key, name;
        int genus;
        double source_vertices, target_vertices;
        bool per_iteration;  // else: to convergence
    };
    const Pair pairs[] = {
        {"genus2.15k", "genus 2, 15k -> 10k", 2, 15000, 10000, true},
        {"genus4.15k", "genus 4, 14.8k -> 10k (Table 2)", 4, 14800, 10000, true},
        {"genus2.50k", "genus 2, 50k -> 35k", 2, vertices, 0.7 * vertices, false},
        {"genus4.50k", "genus 4, 50k -> 35k", 4, vertices, 0.7 * vertices, false},
    };
    for (const Pair& p : pairs) {
        const auto source = std::make_shared<const Mesh>(deformed_genus_surface(p.genus, p.source_vertices));
        const auto target = std::make_shared<const Mesh>(
            sized([&](int r) { return make_genus_surface(p.genus, r); }, p.target_vertices));
        std::optional<HyperbolicMap> result;
        bool ok = true;
        std::string failure;
        const Measurement t = measure([&] {
            try {
                result.emplace(map_hyperbolic(source, target));
            } catch (const std::exception& e) {
                ok = false;
                failure = e.what();
            }
        });
        const HyperbolicMapStats s = result ? result->stats : HyperbolicMapStats{};
        char text[256];
        if (ok)
            std::snprintf(
                text, sizeof text, "it %d%s D' %.3f uniformize %.2fs initial %.2fs relax %.2fs class %.2fs (%s) %s",
                s.iterations, s.converged ? "" : " NOT CONVERGED", s.history.back().mean_dilatation,
                s.uniformization_seconds, s.initial_map_seconds, s.relaxation_seconds, s.class_seconds,
                s.pairing.empty() ? "no pairing" : s.pairing.c_str(), s.bijective ? "certified" : "NOT CERTIFIED");
        else
            std::snprintf(text, sizeof text, "FAILED: %.200s", failure.c_str());
        Row row = measured_row(p.key + (p.per_iteration ? ".iteration" : ".converged"), p.name, source->vertex_count(),
                               t, text);
        if (ok && p.per_iteration) {
            const double per = s.relaxation_seconds / std::max(1, s.iterations);
            row.seconds = per;
            row.cpu_seconds = t.cpu_seconds * per / std::max(t.seconds, 1e-12);
            row.ratio = per / 0.05;
        } else {
            row.ratio = t.seconds / 30.0;
        }
        table.add(row);
    }
    table.print();
    return 0;
}
