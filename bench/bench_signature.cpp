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
// aspect ratio with three bumps of varying height, each about 20k vertices; twenty tori of
// revolution of growing minor radius and ten genus-2 chains of two rings, the second widening,
// each about 20k vertices (compare-all on the flat torus and the canonical genus-2 surface). The
// ratio column is the wall time over the target.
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

// compare-all over `shapes`: their representations, every pair's distance, how many steps of
// `stride` along the list increase the distance to the first shape, and the ratio to `target`
// seconds (none if 0).
void compare_all_rows(Table& table, const std::string& key, const std::vector<Mesh>& shapes, int stride,
                      double target) {
    const size_t n = shapes.size();
    double size = 0;
    for (const Mesh& m : shapes) size += m.vertex_count();
    std::vector<ConformalRepresentation> reps;
    const Measurement tr = measure([&] {
        for (const Mesh& m : shapes) reps.push_back(conformal_representation(m));
    });
    const std::string domain = reps.front().domain;
    table.add(
        measured_row(key + ".representations", std::to_string(n) + " representations (" + domain + ")", size, tr));
    std::vector<double> d(n * n, 0.0);
    const Measurement tc = measure([&] {
        for (size_t i = 0; i < n; ++i)
            for (size_t j = i + 1; j < n; ++j) d[i * n + j] = d[j * n + i] = shape_distance(reps[i], reps[j]).distance;
    });
    int monotone = 0, steps = 0;
    for (size_t k = 2 * size_t(stride); k < n; k += size_t(stride), ++steps) monotone += d[k] > d[k - size_t(stride)];
    char q[96];
    std::snprintf(q, sizeof q, "%zu pairs; %d/%d steps monotone", n * (n - 1) / 2, monotone, steps);
    table.add(measured_row(key + ".comparisons", std::to_string(n * (n - 1) / 2) + " comparisons", size, tc, q));
    Measurement total{tr.seconds + tc.seconds, tr.cpu_seconds + tc.cpu_seconds, std::max(tr.memory_mb, tc.memory_mb)};
    Row row = measured_row(key, "compare-all, " + std::to_string(n) + " shapes", size, total);
    if (target > 0.0) row.ratio = total.seconds / target;
    table.add(row);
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
        // Along the family of equal bump height the distance to the first grows.
        compare_all_rows(table, "compare_all", shapes, 5, 60.0);
    }
    {
        std::vector<Mesh> tori;
        for (int k = 0; k < 20; ++k)
            tori.push_back(sized([&](int r) { return make_torus(1.0, 0.22 + 0.012 * k, r); }, 2e4));
        compare_all_rows(table, "compare_all_genus1", tori, 1, 0.0);
    }
    {
        std::vector<Mesh> chains;
        for (int k = 0; k < 10; ++k)
            chains.push_back(sized(
                [&](int r) {
                    return make_ring_chain_surface({{-0.9, 0.0, 0.9}, {0.95, 0.0, 0.8 + 0.04 * k}}, 0.45, r);
                },
                2e4));
        compare_all_rows(table, "compare_all_genus2", chains, 1, 0.0);
    }
    table.print();
    return 0;
}
