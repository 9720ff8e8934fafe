// Conformal maps of 100k-vertex genus-0 meshes: disk (fast, double cover), annulus, sphere
// (fast, heat flow), with time, iterations and the dilatation D' of each result.
//
// Targets: disk and annulus maps under 1 s natively; sphere map under 3 s natively
// with mean D' <= 1.05 on smooth meshes; WebAssembly within 2x of native.
//
//   bench_conformal [--vertices N]
//
// Inputs are primitives: a unit disk, an annulus 1 <= r <= 2 (exact modulus 2), and an
// ellipsoid with semi-axes 1, 1.5, 2, each sized to about N vertices. The ratio column is the
// wall time over the target; CPU time is beside it because a loaded machine stretches wall time.
#include "bench_util.h"

#include "conformal/conformal.h"
#include "mesh/connectivity.h"
#include "mesh/primitives.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

using namespace smap;
using namespace smap::bench;
using namespace smap::conformal;

namespace {

std::string quality(int iterations, const DistortionSummary& d, const std::string& extra = "") {
    char text[160];
    std::snprintf(text, sizeof text, "it %d D' %.4f/%.3f flip %d%s", iterations, d.mean_dilatation, d.max_dilatation,
                  d.flipped_count, extra.c_str());
    return text;
}

}  // namespace

int main(int argc, char** argv) {
    const double vertices = vertices_option(argc, argv, "bench_conformal", 1e5);
    if (vertices < 0) return 2;
    Table table("conformal", "vertices", "time/target");
    auto add = [&](const std::string& key, const std::string& input, const Mesh& m, const Measurement& t, double target,
                   const std::string& q) {
        Row row = measured_row(key, input, m.vertex_count(), t, q);
        row.ratio = t.seconds / target;
        table.add(row);
    };

    const Mesh disk = sized([](int r) { return make_disk(1.0, r); }, vertices);
    const Connectivity disk_c(disk);
    for (DiskMethod method : {DiskMethod::Fast, DiskMethod::DoubleCover}) {
        DiskMapOptions o;
        o.method = method;
        DiskMapResult r;
        const Measurement t = measure([&] { r = disk_map(disk, disk_c, o); });
        const DistortionSummary d = measure_distortion(disk, disk_c, r.uv).summary;
        add("disk." + r.method, "disk map, " + r.method, disk, t, 1.0, quality(r.iterations, d));
    }

    const Mesh annulus = sized([](int r) { return make_annulus(1.0, 2.0, r); }, vertices);
    const Connectivity annulus_c(annulus);
    {
        AnnulusMapResult r;
        const Measurement t = measure([&] { r = annulus_map(annulus, annulus_c); });
        const DistortionSummary d = measure_distortion(annulus, annulus_c, r.uv).summary;
        char extra[64];
        std::snprintf(extra, sizeof extra, " R err %.1e", std::abs(r.modulus / 2.0 - 1.0));
        add("annulus", "annulus map", annulus, t, 1.0, quality(0, d, extra));
    }

    const Mesh ellipsoid = sized([](int r) { return make_ellipsoid(1.0, 1.5, 2.0, r); }, vertices);
    const Connectivity ellipsoid_c(ellipsoid);
    for (SphereMethod method : {SphereMethod::Fast, SphereMethod::HeatFlow}) {
        SphereMapOptions o;
        o.method = method;
        SphereMapResult r;
        const Measurement t = measure([&] { r = sphere_map(ellipsoid, ellipsoid_c, o); });
        const DistortionSummary d = measure_distortion(ellipsoid, ellipsoid_c, r.positions).summary;
        char extra[64];
        std::snprintf(extra, sizeof extra, " res %.0e%s", r.residual, r.converged ? "" : " NOT CONVERGED");
        add("sphere." + r.method, "sphere map (ellipsoid), " + r.method, ellipsoid, t, 3.0, quality(r.iterations, d, extra));
    }
    table.print();
    return 0;
}
