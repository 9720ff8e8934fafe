// smap param disk|sphere|annulus IN -o OUT [--method M] [--marker V] [--report R.json]:
// conformal parameterization of a genus-0 mesh (src/conformal).
//
// Disk and annulus maps keep the input's 3D positions and write the parameter coordinates as
// texture coordinates (`vt u v` in OBJ, exact doubles; glTF's (u, 1 - v) in GLB), so OUT opens
// in any 3D tool as a UV layout; the sphere
// map writes the positions on the unit sphere. Vertex and face order are kept. The report
// holds the method, iterations, residual, time, the distortion metrics and the certificate
// (conformal/certificate.h). Where the map can be drawn bijectively only on the common
// subdivision of the input and its intrinsic Delaunay triangulation, OUT holds that refined
// surface (input vertices first, in order), and --mesh REFINED writes its 3D positions and faces
// (for the sphere map, whose OUT holds the sphere points; for disk and annulus it is OUT's
// geometry). A map that fails its certificate is an error (exit status 1), never a result. A heat flow that
// stops at its iteration cap still writes its best result, then exits with status 1.
#include "commands.h"
#include "json_report.h"
#include "mesh_input.h"

#include "conformal/conformal.h"
#include "core/error.h"
#include "core/timing.h"
#include "io/io.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace smap::cli {

namespace {

Json distortion_json(const conformal::DistortionSummary& d) {
    Json j;
    j["mean_dilatation"] = number_json(d.mean_dilatation);
    j["max_dilatation"] = number_json(d.max_dilatation);
    j["mean_angle_error"] = number_json(d.mean_angle_error);
    j["max_angle_error"] = number_json(d.max_angle_error);
    j["mean_area_distortion"] = number_json(d.mean_area_distortion);
    j["max_area_distortion"] = number_json(d.max_area_distortion);
    j["harmonic_energy"] = number_json(d.harmonic_energy);
    j["flipped_triangles"] = d.flipped_count;
    j["degenerate_triangles"] = d.degenerate_count;
    j["boundary_injective"] = d.boundary_injective;
    j["bijective"] = d.bijective;
    return j;
}

struct ParamRequest {
    std::string kind;  // disk, sphere or annulus
    std::string in, out, method, tolerance_text, iterations_text, report_path, refined_path;
    int marker = -1, direction = -1, inner = -1;
    MeshOptions mesh_options;
};

ParamRequest parse_param_request(const Args& arguments) {
    Args args = arguments;
    ParamRequest r;
    r.mesh_options = take_mesh_options(args);
    r.out = take_option(args, "-o");
    r.method = take_option(args, "--method");
    const std::string marker_text = take_option(args, "--marker");
    const std::string direction_text = take_option(args, "--direction");
    const std::string inner_text = take_option(args, "--inner");
    r.tolerance_text = take_option(args, "--tolerance");
    r.iterations_text = take_option(args, "--max-iterations");
    r.report_path = take_option(args, "--report");
    r.refined_path = take_option(args, "--mesh");
    reject_unknown_options(args);
    if (args.size() != 2)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "expected the map kind (disk, sphere or annulus) and IN, got " +
                                              std::to_string(args.size()) + " arguments");
    r.kind = args[0];
    r.in = args[1];
    if (r.kind != "disk" && r.kind != "sphere" && r.kind != "annulus")
        fail(SMAP_ERROR_INVALID_ARGUMENT, "unknown map kind '" + r.kind + "' (disk, sphere or annulus)");
    if (r.out.empty()) fail(SMAP_ERROR_INVALID_ARGUMENT, "missing -o OUT");
    io::format_from_path(r.out);
    if (!r.refined_path.empty()) io::format_from_path(r.refined_path);
    const auto index = [](const std::string& text, const char* name) {
        return text.empty() ? -1 : parse_int_option(text, name, -1, kMaxInt);
    };
    r.marker = index(marker_text, "--marker");
    r.direction = index(direction_text, "--direction");
    r.inner = index(inner_text, "--inner");
    if (!direction_text.empty() && r.kind != "disk") fail(SMAP_ERROR_INVALID_ARGUMENT, "--direction is for disk maps");
    if (!inner_text.empty() && r.kind != "annulus") fail(SMAP_ERROR_INVALID_ARGUMENT, "--inner is for annulus maps");
    return r;
}

// What the rest of the command needs from a map, whichever kind it is. The kind's own figures
// go straight into the report.
struct ParamMap {
    bool converged = true;
    conformal::DistortionSummary distortion;
    // The surface the map's output indexes: the input, or its common subdivision with the
    // intrinsic Delaunay triangulation where the map could only be drawn bijectively on that.
    std::shared_ptr<const CommonSubdivision> refinement;
    conformal::Certificate certificate;
    std::vector<Vec2> corner_uv;  // disk and annulus layouts, written as texture coordinates
};

// Distortion is measured where the values live: on the refined surface when the map needed one,
// which then replaces `mesh` for the outputs as well.
template <class Values>
void measure_on_output(Mesh& mesh, const Values& values, ParamMap& map) {
    if (map.refinement) mesh = map.refinement->mesh;
    map.distortion = conformal::measure_distortion(mesh, Connectivity(mesh), values).summary;
}

// Only the disk and sphere routes iterate; the annulus and harmonic maps ignore these options.
template <class Options>
void apply_iteration_options(const ParamRequest& r, Options& o) {
    if (!r.tolerance_text.empty()) o.tolerance = parse_number_option(r.tolerance_text, "--tolerance");
    if (!r.iterations_text.empty())
        o.max_iterations = parse_int_option(r.iterations_text, "--max-iterations", 0, kMaxInt);
}

ParamMap map_disk(const ParamRequest& r, Mesh& mesh, const Connectivity& connectivity, const Progress& progress,
                  Json& report) {
    ParamMap map;
    std::vector<Vec2> uv;
    if (r.method == "harmonic") {
        const conformal::HarmonicMapResult h = conformal::harmonic_map(mesh, connectivity, {}, progress);
        uv = h.uv;
        report["method"] = "harmonic";
        report["weights"] = h.weights;
        report["cotangent_flips"] = h.cotangent_flips;
    } else {
        conformal::DiskMapOptions o;
        o.method = conformal::disk_method_named(r.method);
        o.marker = r.marker;
        o.direction_vertex = r.direction;
        apply_iteration_options(r, o);
        const conformal::DiskMapResult d = conformal::disk_map(mesh, connectivity, o, progress);
        uv = d.uv;
        map.refinement = d.refinement;
        map.certificate = d.certificate;
        report["crowded_boundary_vertices"] = d.crowded_boundary_vertices;
        map.converged = d.converged;
        report["method"] = d.method;
        report["marker"] = d.marker;
        report["iterations"] = d.iterations;
        report["residual"] = number_json(d.residual);
        report["converged"] = d.converged;
    }
    measure_on_output(mesh, uv, map);
    map.corner_uv = io::corner_parameters(mesh, uv);
    return map;
}

ParamMap map_annulus(const ParamRequest& r, Mesh& mesh, const Connectivity& connectivity, const Progress& progress,
                     Json& report) {
    if (!r.method.empty() && r.method != "conjugate")
        fail(SMAP_ERROR_INVALID_ARGUMENT, "unknown annulus method '" + r.method + "' (conjugate)");
    conformal::AnnulusMapOptions o;
    o.marker = r.marker;
    o.inner_vertex = r.inner;
    const conformal::AnnulusMapResult a = conformal::annulus_map(mesh, connectivity, o, progress);
    ParamMap map;
    map.refinement = a.refinement;
    map.certificate = a.certificate;
    measure_on_output(mesh, a.uv, map);
    report["method"] = "conjugate";
    report["marker"] = a.marker;
    report["modulus"] = number_json(a.modulus);
    report["period"] = number_json(a.period);
    report["residual"] = number_json(a.conjugate_residual);
    map.corner_uv = io::corner_parameters(mesh, a.uv);
    return map;
}

// Leaves `mesh` with the sphere points as positions; --mesh gets the 3D surface before that.
ParamMap map_sphere(const ParamRequest& r, Mesh& mesh, const Connectivity& connectivity, const Progress& progress,
                    Json& report) {
    conformal::SphereMapOptions o;
    o.method = conformal::sphere_method_named(r.method);
    if (r.marker >= 0) fail(SMAP_ERROR_INVALID_ARGUMENT, "--marker is for disk and annulus maps");
    apply_iteration_options(r, o);
    const conformal::SphereMapResult s = conformal::sphere_map(mesh, connectivity, o, progress);
    ParamMap map;
    map.refinement = s.refinement;
    map.certificate = s.certificate;
    measure_on_output(mesh, s.positions, map);
    map.converged = s.converged;
    report["method"] = s.method;
    report["iterations"] = s.iterations;
    report["residual"] = number_json(s.residual);
    report["tolerance"] = o.tolerance;
    report["converged"] = s.converged;
    if (!r.refined_path.empty()) io::save_mesh(mesh, r.refined_path);
    mesh.positions = s.positions;
    // Normals of the input no longer describe the surface.
    mesh.vertex_attributes.remove(kChannelNormal);
    mesh.corner_attributes.remove(kChannelNormal);
    return map;
}

Json certificate_json(const conformal::Certificate& certificate) {
    Json cert;
    cert["bijective"] = certificate.bijective;
    cert["delaunay_flips"] = certificate.delaunay_flips;
    cert["mesh_flips"] = certificate.mesh_flips;
    cert["clamped_weights"] = certificate.clamped_weights;
    cert["added_vertices"] = certificate.added_vertices;
    cert["added_faces"] = certificate.added_faces;
    return cert;
}

void write_param_outputs(const ParamRequest& r, const Mesh& mesh, const ParamMap& map, const Json& report) {
    if (!r.refined_path.empty() && r.kind != "sphere") io::save_mesh(mesh, r.refined_path);
    if (map.corner_uv.empty())
        io::save_mesh(mesh, r.out);
    else
        io::save_mesh_with_parameters(mesh, map.corner_uv, r.out);
    if (!r.report_path.empty()) write_json(report, r.report_path);
}

void print_param_summary(const ParamRequest& r, const ParamMap& map, const Json& report, double seconds) {
    const conformal::DistortionSummary& distortion = map.distortion;
    std::printf("%s map of %s -> %s: %s, %.3f s, mean D' %.6f, max D' %.4f, %d flipped, %s\n", r.kind.c_str(),
                r.in.c_str(), r.out.c_str(), report["method"].get<std::string>().c_str(), seconds,
                distortion.mean_dilatation, distortion.max_dilatation, distortion.flipped_count,
                distortion.bijective ? "bijective" : "not bijective");
    if (r.kind == "annulus") std::printf("conformal modulus R = %.9g\n", report["modulus"].get<double>());
    if (map.refinement)
        std::printf(
            "drawn on the common subdivision with the intrinsic Delaunay triangulation: %d vertices and %d faces added "
            "(input vertices first%s)\n",
            map.certificate.added_vertices, map.certificate.added_faces,
            r.refined_path.empty() ? "; --mesh writes that surface" : "");
}

int run_param(const Args& arguments) {
    const ParamRequest r = parse_param_request(arguments);
    Mesh mesh = load_valid_mesh(r.in, r.mesh_options);
    const Connectivity connectivity(mesh);
    ProgressBar bar("param " + r.kind);
    const Progress progress(&ProgressBar::callback, &bar);
    const auto start = std::chrono::steady_clock::now();

    Json report;
    report["input"] = r.in;
    report["output"] = r.out;
    report["map"] = r.kind;
    report["vertices"] = mesh.vertex_count();
    report["faces"] = mesh.face_count();
    const ParamMap map = r.kind == "disk"      ? map_disk(r, mesh, connectivity, progress, report)
                         : r.kind == "annulus" ? map_annulus(r, mesh, connectivity, progress, report)
                                               : map_sphere(r, mesh, connectivity, progress, report);
    const double seconds = seconds_since(start);
    report["seconds"] = seconds;
    report["distortion"] = distortion_json(map.distortion);
    report["certificate"] = certificate_json(map.certificate);
    report["output_vertices"] = mesh.vertex_count();
    report["output_faces"] = mesh.face_count();
    write_param_outputs(r, mesh, map, report);
    print_param_summary(r, map, report, seconds);
    if (!map.converged) {
        std::fprintf(stderr, "smap param: the %s route did not reach its tolerance (residual %g); the best result was written\n",
                     report["method"].get<std::string>().c_str(), report["residual"].get<double>());
        return 1;
    }
    return 0;
}

const Registrar param_command({
    "param",
    std::string("param disk|sphere|annulus IN -o OUT [--method M] [--marker V] [--report R.json] [--mesh REFINED.obj] ") +
        kMeshOptionsUsage,
    "conformal map onto the disk (fast, double-cover, harmonic), sphere (auto, fast, heat-flow, punctured) or annulus",
    run_param,
});

}  // namespace

}  // namespace smap::cli
