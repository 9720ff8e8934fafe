// smap uniformize IN -o LAYOUT.obj [--report R.json]: uniformization of a closed surface of
// genus >= 1 (src/uniformization): flat layout in the plane for genus 1, hyperbolic layout in
// the Poincare disk for genus >= 2.
//
// The OBJ keeps the 3D positions and the vertex and face order of the surface the layout
// refers to (the input's vertices and faces first, then those that cutting along the loops
// added by edge splits) and carries the layout as per-corner texture coordinates (exact `vt u v`
// in OBJ), so the cut appears as seams. The report holds the genus, the curvature residual, the iterations, the
// time, the fundamental domain's corners and the deck transformations with their gluing errors.
// A metric that does not reach the tolerance exits with status 1 and writes nothing but the
// report.
#include "commands.h"
#include "json_report.h"
#include "mesh_input.h"

#include "core/error.h"
#include "io/io.h"
#include "uniformization/uniformization.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace smap::cli {

namespace {

constexpr double kSmallestPositive = 1e-300;

using namespace smap::uniformization;

Json complex_json(Complex z) { return Json::array({number_json(z.real()), number_json(z.imag())}); }

Json moebius_json(const Moebius& m) {
    Json j;
    j["a"] = complex_json(m.a);
    j["b"] = complex_json(m.b);
    j["c"] = complex_json(m.c);
    j["d"] = complex_json(m.d);
    return j;
}

int run_uniformize(const Args& arguments) {
    Args args = arguments;
    const MeshOptions mesh_options = take_mesh_options(args);
    const std::string out = take_option(args, "-o");
    const std::string report_path = take_option(args, "--report");
    const std::string solver = take_option(args, "--solver");
    const std::string tolerance_text = take_option(args, "--tolerance");
    const std::string iterations_text = take_option(args, "--max-iterations");
    const std::string base_text = take_option(args, "--base-vertex");
    const std::string flips = take_option(args, "--flips");
    reject_unknown_options(args);
    if (args.size() != 1) fail(SMAP_ERROR_INVALID_ARGUMENT, "expected one input file, got " + std::to_string(args.size()));
    if (out.empty()) fail(SMAP_ERROR_INVALID_ARGUMENT, "missing -o LAYOUT.obj");
    io::format_from_path(out);
    UniformizeOptions options;
    if (solver == "gradient-flow")
        options.metric.solver = MetricSolver::GradientFlow;
    else if (!solver.empty() && solver != "newton")
        fail(SMAP_ERROR_INVALID_ARGUMENT, "unknown solver '" + solver + "' (newton, gradient-flow)");
    if (flips == "never")
        options.metric.flips = FlipPolicy::Never;
    else if (flips == "always")
        options.metric.flips = FlipPolicy::Always;
    else if (!flips.empty() && flips != "auto")
        fail(SMAP_ERROR_INVALID_ARGUMENT, "unknown --flips '" + flips + "' (auto, never, always)");
    if (!tolerance_text.empty())
        options.metric.tolerance = parse_number_option(tolerance_text, "--tolerance", kSmallestPositive);
    if (!iterations_text.empty())
        options.metric.max_iterations = parse_int_option(iterations_text, "--max-iterations", 0, kMaxInt);
    if (!base_text.empty()) options.loops.base_vertex = parse_int_option(base_text, "--base-vertex", -1, kMaxInt);
    const std::string& in = args[0];
    const Mesh input = load_valid_mesh(in, mesh_options);

    ProgressBar bar("uniformize");
    Json report;
    report["input"] = in;
    report["output"] = out;
    report["vertices"] = input.vertex_count();
    report["faces"] = input.face_count();
    Uniformization u;
    try {
        u = uniformize(input, options, Progress(&ProgressBar::callback, &bar));
    } catch (const Error& e) {
        if (e.status() != SMAP_ERROR_NOT_CONVERGED) throw;
        report["converged"] = false;
        report["error"] = e.what();
        if (!report_path.empty()) write_json(report, report_path);
        std::fprintf(stderr, "smap uniformize: %s\n", e.what());
        return 1;
    }
    const UniformizationMetric& m = u.metric;
    const FundamentalDomain& d = u.domain;
    report["genus"] = m.genus;
    report["geometry"] = m.geometry == Geometry::Euclidean ? "flat" : "hyperbolic";
    report["model"] = m.geometry == Geometry::Euclidean ? "plane" : "poincare_disk";
    report["surface_vertices"] = u.loops.mesh.vertex_count();
    report["surface_faces"] = u.loops.mesh.face_count();
    report["split_vertices"] = u.loops.split_count;
    report["solver"] = options.metric.solver == MetricSolver::Newton ? "newton" : "gradient-flow";
    report["tolerance"] = options.metric.tolerance;
    report["curvature_residual"] = number_json(m.residual);
    report["iterations"] = m.iterations;
    report["converged"] = m.converged;
    report["degenerate_faces"] = m.degenerate_faces;
    report["delaunay_flips"] = m.flips;
    report["inexact_edges"] = int(m.inexact_edges.size());
    report["refined_edges"] = u.refined_edges;
    report["subdivision_vertices"] = u.subdivision_vertices;
    Json history = Json::array();
    for (double r : m.residual_history) history.push_back(number_json(r));
    report["residual_history"] = history;
    report["total_area"] = number_json(m.total_area);
    report["metric_seconds"] = m.seconds;
    report["seconds"] = u.seconds;
    report["edge_length_error"] = number_json(d.edge_length_error);
    Json corners = Json::array(), sides = Json::array();
    double worst_gluing = 0.0;
    for (int s = 0; s < d.side_count(); ++s) {
        const int corner_vertex = d.cut.boundary[size_t(d.cut.corners[size_t(s)])];
        corners.push_back(complex_json(d.position[size_t(corner_vertex)]));
        Json side;
        side["partner"] = d.cut.side_partner[size_t(s)];
        side["loop"] = d.cut.side_loop[size_t(s)];
        side["sign"] = d.cut.side_sign[size_t(s)];
        side["deck_transformation"] = moebius_json(d.deck[size_t(s)]);
        side["gluing_error"] = number_json(d.side_gluing_error[size_t(s)]);
        worst_gluing = std::max(worst_gluing, d.side_gluing_error[size_t(s)]);
        sides.push_back(side);
    }
    report["fundamental_domain_corners"] = corners;
    report["sides"] = sides;
    report["max_gluing_error"] = number_json(worst_gluing);
    report["relation_order"] = d.relation_order;
    report["relation_error"] = number_json(d.relation_error);

    const Mesh& layout = u.loops.mesh;
    std::vector<Vec2> corner_uv(3 * layout.faces.size());
    for (size_t f = 0; f < layout.faces.size(); ++f)
        for (size_t k = 0; k < 3; ++k) {
            const Complex z = d.position[size_t(d.cut.disk.faces[f][k])];
            corner_uv[3 * f + k] = Vec2(z.real(), z.imag());
        }
    io::save_mesh_with_parameters(layout, corner_uv, out);
    if (!report_path.empty()) write_json(report, report_path);
    std::printf("uniformized %s -> %s: genus %d, %s, residual %.3g after %d Newton iterations, %.3f s, "
                "gluing error %.3g, relation error %.3g\n",
                in.c_str(), out.c_str(), m.genus, m.geometry == Geometry::Euclidean ? "flat" : "hyperbolic", m.residual,
                m.iterations, u.seconds, worst_gluing, d.relation_error);
    return 0;
}

const Registrar uniformize_command({
    "uniformize",
    std::string("uniformize IN -o LAYOUT.obj [--report R.json] [--solver newton|gradient-flow] [--tolerance T] "
                "[--max-iterations N] [--base-vertex V] [--flips auto|never|always] ") + kMeshOptionsUsage,
    "flat (genus 1) or hyperbolic (genus >= 2) uniformization: metric, fundamental domain, deck transformations",
    run_uniformize,
});

}  // namespace

}  // namespace smap::cli
