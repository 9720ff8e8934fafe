// Uniformization metric of 50k-vertex closed surfaces: a torus of revolution (flat metric) and
// a genus-3 surface (hyperbolic metric). Newton's method to max |K_i| <= 1e-10 against the
// dissertation's gradient flow du/dt = -K given the same wall time, plus the whole pipeline
// (loops, metric, cut, layout) with its gluing and relation errors.
//
// Targets: the Newton metric under 2 s natively for each surface at 1e-10;
// WebAssembly within 2x of native. The ratio column is the wall time over the 2 s target.
//
//   bench_uniformization [--vertices N]
#include "bench_util.h"

#include "mesh/primitives.h"
#include "uniformization/uniformization.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

using namespace smap;
using namespace smap::bench;
using namespace smap::uniformization;

namespace {

std::string metric_quality(const UniformizationMetric& m) {
    char text[160];
    std::snprintf(text, sizeof text, "it %d |K| %.1e%s", m.iterations, m.residual, m.converged ? "" : " NOT CONVERGED");
    return text;
}

}  // namespace

int main(int argc, char** argv) {
    const double vertices = vertices_option(argc, argv, "bench_uniformization", 5e4);
    if (vertices < 0) return 2;
    Table table("uniformization", "vertices", "time/2s");
    auto add = [&](const std::string& key, const std::string& input, const Mesh& m, const Measurement& t,
                   const std::string& q) {
        Row row = measured_row(key, input, m.vertex_count(), t, q);
        row.ratio = t.seconds / 2.0;
        table.add(row);
    };

    struct Input {
        std::string key, name;
        Mesh mesh;
    };
    std::vector<Input> inputs;
    inputs.push_back({"genus1", "torus R=1 r=0.5", sized([](int r) { return make_torus(1.0, 0.5, r); }, vertices)});
    inputs.push_back({"genus3", "genus-3 surface", sized([](int r) { return make_genus_surface(3, r); }, vertices)});
    // One untimed solve first: in wasm the first seconds run baseline-compiled code and grow
    // the memory, which would be charged to whichever row came first.
    uniformization_metric(inputs.front().mesh);
    for (const Input& input : inputs) {
        UniformizationMetric newton;
        const Measurement t = measure([&] { newton = uniformization_metric(input.mesh); });
        add(input.key + ".newton", input.name + ", Newton", input.mesh, t, metric_quality(newton));

        // The same solve on the intrinsic Delaunay triangulation (Ptolemy flips, then the flips
        // undone in the new metric), which Auto uses only where the mesh's own has no solution.
        MetricOptions delaunay;
        delaunay.flips = FlipPolicy::Always;
        UniformizationMetric flipped;
        const Measurement d = measure([&] { flipped = uniformization_metric(input.mesh, delaunay); });
        add(input.key + ".newton_delaunay", input.name + ", Newton, Delaunay flips", input.mesh, d,
            metric_quality(flipped) + " flips " + std::to_string(flipped.flips));

        MetricOptions flow;
        flow.solver = MetricSolver::GradientFlow;
        flow.max_iterations = 1 << 30;
        flow.max_seconds = std::max(t.seconds, 0.1);  // the same time as Newton took
        UniformizationMetric slow;
        const Measurement f = measure([&] { slow = uniformization_metric(input.mesh, flow); });
        add(input.key + ".gradient_flow", input.name + ", gradient flow", input.mesh, f, metric_quality(slow));

        UniformizeOptions options;
        Uniformization full;
        const Measurement p = measure([&] { full = uniformize(input.mesh, options); });
        double gluing = 0.0;
        for (double e : full.domain.side_gluing_error) gluing = std::max(gluing, e);
        char text[160];
        std::snprintf(text, sizeof text, "glue %.1e rel %.1e split %d", gluing, full.domain.relation_error,
                      full.loops.split_count);
        add(input.key + ".pipeline", input.name + ", loops+metric+layout", input.mesh, p, text);
    }
    table.print();
    return 0;
}
