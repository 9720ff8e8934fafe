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

struct UniformizeRequest {
    std::string in, out, report_path;
    MeshOptions mesh_options;
    UniformizeOptions options;
};

void parse_metric_options(const std::string& solver, const std::string& flips, MetricOptions& metric) {
    if (solver == "gradient-flow")
        metric.solver = MetricSolver::GradientFlow;
    else if (!solver.empty() && solver != "newton")
        fail(SMAP_ERROR_INVALID_ARGUMENT, "unknown solver '" + solver + "' (newton, gradient-flow)");
    if (flips == "never")
        metric.flips = FlipPolicy::Never;
    else if (flips == "always")
        metric.flips = FlipPolicy::Always;
    else if (!flips.empty() && flips != "auto")
        fail(SMAP_ERROR_INVALID_ARGUMENT, "unknown --flips '" + flips + "' (auto, never, always)");
}

UniformizeRequest parse_uniformize_request(const Args& arguments) {
    Args args = arguments;
    UniformizeRequest r;
    r.mesh_options = take_mesh_options(args);
    r.out = take_option(args, "-o");
    r.report_path = take_option(args, "--report");
    const std::string solver = take_option(args, "--solver");
    const std::string tolerance_text = take_option(args, "--tolerance");
    const std::string iterations_text = take_option(args, "--max-iterations");
    const std::string base_text = take_option(args, "--base-vertex");
    const std::string flips = take_option(args, "--flips");
    reject_unknown_options(args);
    if (args.size() != 1)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "expected one input file, got " + std::to_string(args.size()));
    if (r.out.empty()) fail(SMAP_ERROR_INVALID_ARGUMENT, "missing -o LAYOUT.obj");
    io::format_from_path(r.out);
    MetricOptions& metric = r.options.metric;
    parse_metric_options(solver, flips, metric);
    if (!tolerance_text.empty())
        metric.tolerance = parse_number_option(tolerance_text, "--tolerance", kSmallestPositive);
    if (!iterations_text.empty())
        metric.max_iterations = parse_int_option(iterations_text, "--max-iterations", 0, kMaxInt);
    if (!base_text.empty()) r.options.loops.base_vertex = parse_int_option(base_text, "--base-vertex", -1, kMaxInt);
    r.in = args[0];
    return r;
}

const char* geometry_name(Geometry geometry) { return geometry == Geometry::Euclidean ? "flat" : "hyperbolic"; }

void add_metric_json(Json& report, const Uniformization& u, const MetricOptions& options) {
    const UniformizationMetric& m = u.metric;
    report["genus"] = m.genus;
    report["geometry"] = geometry_name(m.geometry);
    report["model"] = m.geometry == Geometry::Euclidean ? "plane" : "poincare_disk";
    report["surface_vertices"] = u.loops.mesh.vertex_count();
    report["surface_faces"] = u.loops.mesh.face_count();
    report["split_vertices"] = u.loops.split_count;
    report["solver"] = options.solver == MetricSolver::Newton ? "newton" : "gradient-flow";
    report["tolerance"] = options.tolerance;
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
}

// Returns the largest gluing error of a side, which the summary line states as well.
double add_domain_json(Json& report, const FundamentalDomain& d) {
    report["edge_length_error"] = number_json(d.edge_length_error);
    Json corners = Json::array(), sides = Json::array();
    for (int s = 0; s < d.side_count(); ++s) {
        corners.push_back(complex_json(d.side_start(s)));
        Json side;
        side["partner"] = d.cut.side_partner[size_t(s)];
        side["loop"] = d.cut.side_loop[size_t(s)];
        side["sign"] = d.cut.side_sign[size_t(s)];
        side["deck_transformation"] = moebius_json(d.deck[size_t(s)]);
        side["gluing_error"] = number_json(d.side_gluing_error[size_t(s)]);
        sides.push_back(side);
    }
    report["fundamental_domain_corners"] = corners;
    report["sides"] = sides;
    report["max_gluing_error"] = number_json(d.max_gluing_error());
    report["relation_order"] = d.relation_order;
    report["relation_error"] = number_json(d.relation_error);
    return d.max_gluing_error();
}

// The layout per face corner: a vertex on the cut has one position for each side it lies on.
std::vector<Vec2> layout_corner_uv(const Uniformization& u) {
    std::vector<Vec2> corner_uv;
    for (const Complex& z : u.domain.corner_positions()) corner_uv.emplace_back(z.real(), z.imag());
    return corner_uv;
}

int run_uniformize(const Args& arguments) {
    const UniformizeRequest r = parse_uniformize_request(arguments);
    const Mesh input = load_valid_mesh(r.in, r.mesh_options);

    ProgressBar bar("uniformize");
    Json report;
    report["input"] = r.in;
    report["output"] = r.out;
    report["vertices"] = input.vertex_count();
    report["faces"] = input.face_count();
    Uniformization u;
    try {
        u = uniformize(input, r.options, Progress(&ProgressBar::callback, &bar));
    } catch (const Error& e) {
        if (e.status() != SMAP_ERROR_NOT_CONVERGED) throw;
        report["converged"] = false;
        report["error"] = e.what();
        if (!r.report_path.empty()) write_json(report, r.report_path);
        std::fprintf(stderr, "smap uniformize: %s\n", e.what());
        return 1;
    }
    add_metric_json(report, u, r.options.metric);
    const double worst_gluing = add_domain_json(report, u.domain);

    io::save_mesh_with_parameters(u.loops.mesh, layout_corner_uv(u), r.out);
    if (!r.report_path.empty()) write_json(report, r.report_path);
    const UniformizationMetric& m = u.metric;
    std::printf(
        "uniformized %s -> %s: genus %d, %s, residual %.3g after %d Newton iterations, %.3f s, "
        "gluing error %.3g, relation error %.3g\n",
        r.in.c_str(), r.out.c_str(), m.genus, geometry_name(m.geometry), m.residual, m.iterations, u.seconds,
        worst_gluing, u.domain.relation_error);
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
