// Curve signatures, curve matching and conformal shape comparison (src/signature).
//
// Targets: one signature on a 100k-vertex surface under 0.5 s natively; compare-all over 50
// shapes of 20k vertices (50 representations, 1225 comparisons) under 60 s; WebAssembly within
// 2x of native.
//
//   bench_signature [--vertices N]   (N: the signature surface's size, default 100000)
//
// Inputs: an ellipsoid (semi-axes 1, 1.5, 2) with a curve around it (the boundary of the faces
// above z = 0.3); ten curves on each of two 20k-vertex ellipsoids, one a copy stretched by 1%
// (matching 10 against 10: twenty signatures and 100 distances); fifty ellipsoids of growing
// aspect ratio with three bumps of varying height, each about 20k vertices. The ratio column is
// the wall time over the target.
#include "bench_util.h"

#include "mesh/editing.h"
#include "mesh/primitives.h"
#include "signature/signature.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

using namespace smap;
using namespace smap::bench;
using namespace smap::signature;

namespace {

Mesh bumped(Mesh m, double height) {
    for (Vec3& p : m.positions) {
        const Vec3 u = p.normalized();
        p *= 1.0 + height * (std::exp(-6.0 * (u - Vec3(1, 0, 0)).squaredNorm()) +
                             0.7 * std::exp(-6.0 * (u - Vec3(0, 0.6, 0.8)).squaredNorm()));
    }
    return m;
}

}  // namespace

int main(int argc, char** argv) {
    const double vertices = vertices_option(argc, argv, "bench_signature", 1e5);
    if (vertices < 0) return 2;
    Table table("signature", "vertices", "time/target");

    {
        const Mesh surface = sized([](int r) { return make_ellipsoid(1.0, 1.5, 2.0, r); }, vertices);
        const std::vector<int> curve = region_boundary(surface, [](const Vec3& p) { return p.z() > 0.3; });
        CurveSignature s;
        const Measurement t = measure([&] { s = curve_signature(surface, curve); });
        char q[96];
        std::snprintf(q, sizeof q, "curve %zu vertices, N %zu", curve.size(), s.samples.size());
        Row row = measured_row("signature", "one signature (ellipsoid)", surface.vertex_count(), t, q);
        row.ratio = t.seconds / 0.5;
        table.add(row);
        // The first call pays a page fault for every page its assembly and factorizations touch
        // first (about 10 us each on the development machine); a process computing several
        // signatures pays that once.
        const Measurement again = measure([&] { s = curve_signature(surface, curve); });
        Row repeated = measured_row("signature.repeated", "the same signature again", surface.vertex_count(), again, q);
        repeated.ratio = again.seconds / 0.5;
        table.add(repeated);
    }

    {
        const Mesh a = sized([](int r) { return make_ellipsoid(1.0, 1.5, 2.0, r); }, 2e4);
        Mesh b = a;
        for (Vec3& p : b.positions) p.x() *= 1.01;
        std::vector<std::vector<int>> curves;
        for (int k = 0; k < 10; ++k) {
            const double z = -1.5 + 0.3 * k, tilt = 0.15 * (k % 3);
            curves.push_back(region_boundary(a, [&](const Vec3& p) { return p.z() + tilt * p.x() > z; }));
        }
        std::vector<std::vector<double>> sa, sb;
        const Measurement ts = measure([&] {
            for (const auto& c : curves) sa.push_back(curve_signature(a, c).samples);
            for (const auto& c : curves) sb.push_back(curve_signature(b, c).samples);
        });
        table.add(measured_row("match.signatures", "20 signatures (for matching)", a.vertex_count(), ts));
        CurveMatching m;
        const Measurement tm = measure([&] { m = match_curves(sa, sb); });
        int correct = 0;
        for (int i = 0; i < 10; ++i) correct += m.assignment.column_of_row[size_t(i)] == i;
        char q[96];
        std::snprintf(q, sizeof q, "%d/10 matched to their counterparts", correct);
        table.add(measured_row("match.assign", "matching 10 vs 10", a.vertex_count(), tm, q));
    }

    {
        std::vector<Mesh> shapes;
        for (int k = 0; k < 50; ++k) {
            const double aspect = 1.0 + 0.04 * k, height = 0.05 * (k % 5);
            Mesh m = bumped(sized([&](int r) { return make_ellipsoid(1.0, 1.0, aspect, r); }, 2e4), height);
            m.name = "shape" + std::to_string(k);
            shapes.push_back(std::move(m));
        }
        double size = 0;
        for (const Mesh& m : shapes) size += m.vertex_count();
        std::vector<ConformalRepresentation> reps;
        const Measurement tr = measure([&] {
            for (const Mesh& m : shapes) reps.push_back(conformal_representation(m));
        });
        table.add(measured_row("compare_all.representations", "50 representations", size, tr));
        std::vector<double> d(50 * 50, 0.0);
        const Measurement tc = measure([&] {
            for (size_t i = 0; i < 50; ++i)
                for (size_t j = i + 1; j < 50; ++j)
                    d[i * 50 + j] = d[j * 50 + i] = shape_distance(reps[i], reps[j]).distance;
        });
        int monotone = 0;  // along the family of equal bump height: distance to the first grows
        for (int k = 10; k < 50; k += 5) monotone += d[size_t(k)] > d[size_t(k - 5)];
        char q[96];
        std::snprintf(q, sizeof q, "1225 pairs; %d/8 steps monotone", monotone);
        table.add(measured_row("compare_all.comparisons", "1225 comparisons", size, tc, q));
        Measurement total{tr.seconds + tc.seconds, tr.cpu_seconds + tc.cpu_seconds,
                          std::max(tr.memory_mb, tc.memory_mb)};
        Row row = measured_row("compare_all", "compare-all, 50 shapes", size, total);
        row.ratio = total.seconds / 60.0;
        table.add(row);
    }
    table.print();
    return 0;
}
