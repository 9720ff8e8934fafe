// smap signature MESH CURVES.json -o SIG.json [--plot SIG.png] [--samples N]
// smap match-curves A CURVES_A.json B CURVES_B.json -o MATCH.json [--samples N] [--fit-rotation] [--metric l2|wp]
//
// Curve signatures (src/signature, dissertation section 3.2) of simple closed curves (vertex
// cycles, or polylines through points on edges) on a genus-0 mesh, and the matching of two surfaces' curves by signature distance (section 3.3.1).
//
// CURVES.json: {"curves": [...]}, each curve either a closed vertex cycle [v0, v1, ...]
// (consecutive vertices joined by an edge, the first vertex not repeated) or a closed polyline
// {"points": [{"vertex": 3}, {"edge": [4, 9], "t": 0.25}, ...]} of points on vertices and on edges
// ((1 - t) x4 + t x9, 0 < t < 1; consecutive points in a common face, the first not repeated;
// signature/curve_signature.h's polyline_signature), optionally "markers": [m0, ...], one + side
// marker vertex per curve (-1: the default).
// SIG.json: {"mesh", "sample_count", "curves": [{"samples", "density", "closed_surface",
// "plus_side", "marker", "direction_vertex", "minus_marker", "boundary_marker", "modulus",
// "plus_angles", "minus_angles"}]}, samples being Psi at the angles 2 pi k / N and the angles one
// per curve vertex or polyline point (its image on the + and on the - circle). MATCH.json: {"cost": rows A's curves, "assignment":
// B's curve for each of A's (-1: left out), "total_cost", "converged", "metric"}: --metric wp fills
// the cost matrix with the Weil-Petersson-type distance (signature_distance.h), l2 (default) with
// the RMS chordal distance modulo Moebius.
#include "commands.h"
#include "convergence_plot.h"
#include "json_report.h"
#include "mesh_input.h"

#include "core/error.h"
#include "io/image.h"
#include "io/io.h"
#include "signature/signature.h"

#include <cstdio>

namespace smap::cli {

namespace {

struct CurveFile {
    std::vector<std::vector<int>> curves;           // vertex cycles (empty for a polyline)
    std::vector<std::vector<PathPoint>> polylines;  // polylines (empty for a vertex cycle)
    std::vector<int> markers;                       // per curve, -1: default
};

int vertex_index_of(const Json& v, const std::string& where) {
    if (!v.is_number_integer() || v.get<long long>() < -2147483647LL || v.get<long long>() > 2147483647LL)
        fail(SMAP_ERROR_PARSE, where + " holds a value that is not a vertex index");
    return int(v.get<long long>());
}

// One polyline point: {"vertex": v} or {"edge": [a, b], "t": t}.
PathPoint polyline_point(const Json& p, const std::string& where) {
    PathPoint point;
    if (!p.is_object())
        fail(SMAP_ERROR_PARSE, where + " is not an object {\"vertex\": v} or {\"edge\": [a, b], \"t\": t}");
    const auto vertex = p.find("vertex"), edge = p.find("edge"), t = p.find("t");
    if (vertex != p.end() && edge == p.end() && t == p.end()) {
        point.a = vertex_index_of(*vertex, where);
        return point;
    }
    if (vertex == p.end() && edge != p.end() && t != p.end() && edge->is_array() && edge->size() == 2 &&
        t->is_number()) {
        point.a = vertex_index_of((*edge)[0], where);
        point.b = vertex_index_of((*edge)[1], where);
        if (point.b == -1) fail(SMAP_ERROR_PARSE, where + ": -1 is not a vertex of an edge");
        point.t = t->get<double>();
        return point;
    }
    fail(SMAP_ERROR_PARSE, where + " must be {\"vertex\": v} or {\"edge\": [a, b], \"t\": t}");
}

CurveFile read_curves(const std::string& path) {
    const std::vector<uint8_t> bytes = io::read_file(path);
    Json j;
    try {
        j = Json::parse(bytes.begin(), bytes.end());
    } catch (const std::exception& e) {
        fail(SMAP_ERROR_PARSE, path + ": not JSON (" + e.what() + ")");
    }
    const auto curves = j.find("curves");
    if (!j.is_object() || curves == j.end() || !curves->is_array() || curves->empty())
        fail(SMAP_ERROR_PARSE, path +
                                   ": expected {\"curves\": [[v0, v1, ...] or {\"points\": [...]}, ...]} with at "
                                   "least one curve");
    CurveFile f;
    for (size_t i = 0; i < curves->size(); ++i) {
        const Json& c = (*curves)[i];
        const std::string where = path + ": curve " + std::to_string(i);
        std::vector<int> vertices;
        std::vector<PathPoint> points;
        if (c.is_array()) {
            for (const Json& v : c) vertices.push_back(vertex_index_of(v, where));
        } else if (c.is_object() && c.find("points") != c.end() && c["points"].is_array()) {
            const Json& list = c["points"];
            for (size_t k = 0; k < list.size(); ++k)
                points.push_back(polyline_point(list[k], where + " point " + std::to_string(k)));
            if (points.empty()) fail(SMAP_ERROR_PARSE, where + ": \"points\" is empty");
        } else {
            fail(SMAP_ERROR_PARSE, where + " is neither a vertex cycle [v0, v1, ...] nor {\"points\": [...]}");
        }
        f.curves.push_back(std::move(vertices));
        f.polylines.push_back(std::move(points));
    }
    f.markers.assign(f.curves.size(), -1);
    const auto markers = j.find("markers");
    if (markers != j.end()) {
        if (!markers->is_array() || markers->size() != f.curves.size())
            fail(SMAP_ERROR_PARSE, path + ": \"markers\" must hold one vertex per curve");
        for (size_t i = 0; i < markers->size(); ++i) {
            if (!(*markers)[i].is_number_integer())
                fail(SMAP_ERROR_PARSE, path + ": marker " + std::to_string(i) + " is not an integer");
            f.markers[i] = (*markers)[i].get<int>();
        }
    }
    return f;
}

std::vector<signature::CurveSignature> signatures_of(const std::string& mesh_path, const std::string& curves_path,
                                                     const MeshOptions& mesh_options, int samples) {
    const Mesh mesh = load_valid_mesh(mesh_path, mesh_options);
    const CurveFile file = read_curves(curves_path);
    std::vector<signature::CurveSignature> out;
    ProgressBar bar("signatures");
    for (size_t i = 0; i < file.curves.size(); ++i) {
        signature::SignatureOptions o;
        o.samples = samples;
        o.marker = file.markers[i];
        const double begin = double(i) / double(file.curves.size()), end = double(i + 1) / double(file.curves.size());
        try {
            const Progress progress = Progress(ProgressBar::callback, &bar).sub(begin, end);
            out.push_back(file.polylines[i].empty()
                              ? signature::curve_signature(mesh, file.curves[i], o, progress)
                              : signature::polyline_signature(mesh, file.polylines[i], o, progress));
        } catch (const Error& e) {
            throw Error(e.status(), curves_path + ": curve " + std::to_string(i) + ": " + e.what());
        }
    }
    return out;
}

Json signature_json(const signature::CurveSignature& s) {
    Json j;
    j["closed_surface"] = s.closed_surface;
    j["plus_side"] = s.plus_side;
    j["marker"] = s.marker;
    j["direction_vertex"] = s.direction_vertex;
    j["minus_marker"] = s.minus_marker;
    j["boundary_marker"] = s.boundary_marker;
    j["modulus"] = number_json(s.modulus);
    Json samples = Json::array(), density = Json::array();
    for (double v : s.samples) samples.push_back(number_json(v));
    for (double v : s.density) density.push_back(number_json(v));
    j["samples"] = std::move(samples);
    j["density"] = std::move(density);
    Json plus = Json::array(), minus = Json::array();
    for (double v : s.plus_angles) plus.push_back(number_json(v));
    for (double v : s.minus_angles) minus.push_back(number_json(v));
    j["plus_angles"] = std::move(plus);
    j["minus_angles"] = std::move(minus);
    return j;
}

int take_samples(Args& args) {
    const std::string text = take_option(args, "--samples");
    return text.empty() ? signature::kDefaultSamples : parse_int_option(text, "--samples", 8, 1 << 20);
}

int run_signature(const Args& arguments) {
    Args args = arguments;
    const MeshOptions mesh_options = take_mesh_options(args);
    const std::string out = take_option(args, "-o");
    const std::string plot = take_option(args, "--plot");
    const int samples = take_samples(args);
    reject_unknown_options(args);
    if (args.size() != 2)
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "expected MESH and CURVES.json, got " + std::to_string(args.size()) + " arguments");
    if (out.empty()) fail(SMAP_ERROR_INVALID_ARGUMENT, "missing -o SIG.json");
    if (!plot.empty() && (plot.size() < 4 || plot.compare(plot.size() - 4, 4, ".png") != 0))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "--plot must name a .png file, got " + plot);
    const std::vector<signature::CurveSignature> signatures = signatures_of(args[0], args[1], mesh_options, samples);
    Json report;
    report["mesh"] = args[0];
    report["sample_count"] = samples;
    Json curves = Json::array();
    std::vector<std::vector<double>> values;
    for (const auto& s : signatures) {
        curves.push_back(signature_json(s));
        values.push_back(s.samples);
    }
    report["curves"] = std::move(curves);
    if (!plot.empty()) {
        const std::vector<uint8_t> pixels = plot_signatures(values);
        const std::vector<uint8_t> png = io::encode_png(kPlotWidth, kPlotHeight, 3, pixels.data());
        io::write_file(plot, png.data(), png.size());
    }
    write_json(report, out);
    std::printf("%s: %zu signature(s) of %d samples -> %s\n", args[0].c_str(), signatures.size(), samples, out.c_str());
    return 0;
}

int run_match_curves(const Args& arguments) {
    Args args = arguments;
    const MeshOptions mesh_options = take_mesh_options(args);
    const std::string out = take_option(args, "-o");
    const int samples = take_samples(args);
    signature::SignatureDistanceOptions options;
    options.fit_rotation = take_flag(args, "--fit-rotation");
    const std::string metric = take_option(args, "--metric");
    if (metric == "wp")
        options.metric = signature::SignatureMetric::WeilPetersson;
    else if (!metric.empty() && metric != "l2")
        fail(SMAP_ERROR_INVALID_ARGUMENT, "--metric must be l2 or wp, got " + metric);
    reject_unknown_options(args);
    if (args.size() != 4)
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "expected A CURVES_A.json B CURVES_B.json, got " + std::to_string(args.size()) + " arguments");
    if (out.empty()) fail(SMAP_ERROR_INVALID_ARGUMENT, "missing -o MATCH.json");
    std::vector<std::vector<double>> a, b;
    for (const auto& s : signatures_of(args[0], args[1], mesh_options, samples)) a.push_back(s.samples);
    for (const auto& s : signatures_of(args[2], args[3], mesh_options, samples)) b.push_back(s.samples);
    const signature::CurveMatching m = signature::match_curves(a, b, options);
    Json report;
    report["a"] = args[0];
    report["b"] = args[2];
    Json cost = Json::array();
    for (int i = 0; i < m.rows; ++i) {
        Json row = Json::array();
        for (int j = 0; j < m.columns; ++j) row.push_back(number_json(m.cost[size_t(i * m.columns + j)]));
        cost.push_back(std::move(row));
    }
    report["cost"] = std::move(cost);
    report["assignment"] = m.assignment.column_of_row;
    report["total_cost"] = number_json(m.assignment.total_cost);
    report["converged"] = m.converged;
    report["metric"] = options.metric == signature::SignatureMetric::WeilPetersson ? "wp" : "l2";
    write_json(report, out);
    std::printf("matched %d curve(s) of %s with %d of %s, total cost %.6g -> %s\n", m.rows, args[0].c_str(), m.columns,
                args[2].c_str(), m.assignment.total_cost, out.c_str());
    return 0;
}

const Registrar signature_command({
    "signature",
    std::string("signature MESH CURVES.json -o SIG.json [--plot SIG.png] [--samples N] ") + kMeshOptionsUsage,
    "conformal signatures of closed vertex cycles or polylines on a genus-0 mesh",
    run_signature,
});

const Registrar match_curves_command({
    "match-curves",
    std::string("match-curves A CURVES_A.json B CURVES_B.json -o MATCH.json [--fit-rotation] [--metric l2|wp] ") +
        kMeshOptionsUsage,
    "match two meshes' curves by signature distance (optimal assignment)",
    run_match_curves,
});

}  // namespace

MapCurves read_map_curves(const std::string& path) {
    CurveFile f = read_curves(path);
    MapCurves r;
    bool any_polyline = false;
    for (const auto& p : f.polylines) any_polyline = any_polyline || !p.empty();
    if (!any_polyline) {
        r.cycles = std::move(f.curves);
        return r;
    }
    for (size_t i = 0; i < f.curves.size(); ++i) {
        std::vector<PathPoint> line = f.polylines[i];
        for (int v : f.curves[i]) line.push_back(PathPoint{v, -1, 0.0});
        r.polylines.push_back(std::move(line));
    }
    return r;
}

}  // namespace smap::cli
