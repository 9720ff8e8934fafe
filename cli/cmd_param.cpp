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

int run_param(const Args& arguments) {
    Args args = arguments;
    const MeshOptions mesh_options = take_mesh_options(args);
    const std::string out = take_option(args, "-o");
    const std::string method = take_option(args, "--method");
    const std::string marker_text = take_option(args, "--marker");
    const std::string direction_text = take_option(args, "--direction");
    const std::string inner_text = take_option(args, "--inner");
    const std::string tolerance_text = take_option(args, "--tolerance");
    const std::string iterations_text = take_option(args, "--max-iterations");
    const std::string report_path = take_option(args, "--report");
    const std::string refined_path = take_option(args, "--mesh");
    reject_unknown_options(args);
    if (args.size() != 2)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "expected the map kind (disk, sphere or annulus) and IN, got " +
                                              std::to_string(args.size()) + " arguments");
    const std::string kind = args[0];
    const std::string& in = args[1];
    if (kind != "disk" && kind != "sphere" && kind != "annulus")
        fail(SMAP_ERROR_INVALID_ARGUMENT, "unknown map kind '" + kind + "' (disk, sphere or annulus)");
    if (out.empty()) fail(SMAP_ERROR_INVALID_ARGUMENT, "missing -o OUT");
    io::format_from_path(out);
    if (!refined_path.empty()) io::format_from_path(refined_path);
    const int marker = marker_text.empty() ? -1 : parse_int_option(marker_text, "--marker", -1, kMaxInt);
    const int direction = direction_text.empty() ? -1 : parse_int_option(direction_text, "--direction", -1, kMaxInt);
    const int inner = inner_text.empty() ? -1 : parse_int_option(inner_text, "--inner", -1, kMaxInt);
    if (!direction_text.empty() && kind != "disk") fail(SMAP_ERROR_INVALID_ARGUMENT, "--direction is for disk maps");
    if (!inner_text.empty() && kind != "annulus") fail(SMAP_ERROR_INVALID_ARGUMENT, "--inner is for annulus maps");

    Mesh mesh = load_valid_mesh(in, mesh_options);
    const Connectivity connectivity(mesh);
    ProgressBar bar("param " + kind);
    const Progress progress(&ProgressBar::callback, &bar);
    const auto start = std::chrono::steady_clock::now();

    Json report;
    report["input"] = in;
    report["output"] = out;
    report["map"] = kind;
    report["vertices"] = mesh.vertex_count();
    report["faces"] = mesh.face_count();
    bool converged = true;
    conformal::DistortionSummary distortion;
    // The surface the map's output indexes: the input, or its common subdivision with the
    // intrinsic Delaunay triangulation where the map could only be drawn bijectively on that.
    std::shared_ptr<const CommonSubdivision> refinement;
    conformal::Certificate certificate;
    std::vector<Vec2> corner_uv;  // disk and annulus layouts, written as texture coordinates
    if (kind == "disk") {
        std::vector<Vec2> uv;
        if (method == "harmonic") {
            const conformal::HarmonicMapResult r = conformal::harmonic_map(mesh, connectivity, {}, progress);
            uv = r.uv;
            report["method"] = "harmonic";
            report["weights"] = r.weights;
            report["cotangent_flips"] = r.cotangent_flips;
        } else {
            conformal::DiskMapOptions o;
            if (method == "double-cover")
                o.method = conformal::DiskMethod::DoubleCover;
            else if (!method.empty() && method != "fast")
                fail(SMAP_ERROR_INVALID_ARGUMENT, "unknown disk method '" + method + "' (fast, double-cover, harmonic)");
            o.marker = marker;
            o.direction_vertex = direction;
            if (!tolerance_text.empty()) o.tolerance = parse_number_option(tolerance_text, "--tolerance");
            if (!iterations_text.empty())
                o.max_iterations = parse_int_option(iterations_text, "--max-iterations", 0, kMaxInt);
            const conformal::DiskMapResult r = conformal::disk_map(mesh, connectivity, o, progress);
            uv = r.uv;
            refinement = r.refinement;
            certificate = r.certificate;
            report["crowded_boundary_vertices"] = r.crowded_boundary_vertices;
            converged = r.converged;
            report["method"] = r.method;
            report["marker"] = r.marker;
            report["iterations"] = r.iterations;
            report["residual"] = number_json(r.residual);
            report["converged"] = r.converged;
        }
        if (refinement) mesh = refinement->mesh;
        distortion = conformal::measure_distortion(mesh, Connectivity(mesh), uv).summary;
        corner_uv = io::corner_parameters(mesh, uv);
    } else if (kind == "annulus") {
        if (!method.empty() && method != "conjugate")
            fail(SMAP_ERROR_INVALID_ARGUMENT, "unknown annulus method '" + method + "' (conjugate)");
        conformal::AnnulusMapOptions o;
        o.marker = marker;
        o.inner_vertex = inner;
        const conformal::AnnulusMapResult r = conformal::annulus_map(mesh, connectivity, o, progress);
        refinement = r.refinement;
        certificate = r.certificate;
        if (refinement) mesh = refinement->mesh;
        distortion = conformal::measure_distortion(mesh, Connectivity(mesh), r.uv).summary;
        report["method"] = "conjugate";
        report["marker"] = r.marker;
        report["modulus"] = number_json(r.modulus);
        report["period"] = number_json(r.period);
        report["residual"] = number_json(r.conjugate_residual);
        corner_uv = io::corner_parameters(mesh, r.uv);
    } else {
        conformal::SphereMapOptions o;
        o.method = conformal::sphere_method_named(method);
        if (marker >= 0) fail(SMAP_ERROR_INVALID_ARGUMENT, "--marker is for disk and annulus maps");
        if (!tolerance_text.empty()) o.tolerance = parse_number_option(tolerance_text, "--tolerance");
        if (!iterations_text.empty())
            o.max_iterations = parse_int_option(iterations_text, "--max-iterations", 0, kMaxInt);
        const conformal::SphereMapResult r = conformal::sphere_map(mesh, connectivity, o, progress);
        refinement = r.refinement;
        certificate = r.certificate;
        if (refinement) mesh = refinement->mesh;
        distortion = conformal::measure_distortion(mesh, Connectivity(mesh), r.positions).summary;
        converged = r.converged;
        report["method"] = r.method;
        report["iterations"] = r.iterations;
        report["residual"] = number_json(r.residual);
        report["tolerance"] = o.tolerance;
        report["converged"] = r.converged;
        if (!refined_path.empty()) io::save_mesh(mesh, refined_path);
        mesh.positions = r.positions;
        // Normals of the input no longer describe the surface.
        mesh.vertex_attributes.remove(kChannelNormal);
        mesh.corner_attributes.remove(kChannelNormal);
    }
    const double seconds = seconds_since(start);
    report["seconds"] = seconds;
    report["distortion"] = distortion_json(distortion);
    Json cert;
    cert["bijective"] = certificate.bijective;
    cert["delaunay_flips"] = certificate.delaunay_flips;
    cert["mesh_flips"] = certificate.mesh_flips;
    cert["clamped_weights"] = certificate.clamped_weights;
    cert["added_vertices"] = certificate.added_vertices;
    cert["added_faces"] = certificate.added_faces;
    report["certificate"] = cert;
    report["output_vertices"] = mesh.vertex_count();
    report["output_faces"] = mesh.face_count();
    if (!refined_path.empty() && kind != "sphere") io::save_mesh(mesh, refined_path);
    if (corner_uv.empty()) io::save_mesh(mesh, out);
    else io::save_mesh_with_parameters(mesh, corner_uv, out);
    if (!report_path.empty()) write_json(report, report_path);
    std::printf("%s map of %s -> %s: %s, %.3f s, mean D' %.6f, max D' %.4f, %d flipped, %s\n", kind.c_str(), in.c_str(),
                out.c_str(), report["method"].get<std::string>().c_str(), seconds, distortion.mean_dilatation,
                distortion.max_dilatation, distortion.flipped_count, distortion.bijective ? "bijective" : "not bijective");
    if (kind == "annulus") std::printf("conformal modulus R = %.9g\n", report["modulus"].get<double>());
    if (refinement)
        std::printf("drawn on the common subdivision with the intrinsic Delaunay triangulation: %d vertices and %d faces added "
                    "(input vertices first%s)\n",
                    certificate.added_vertices, certificate.added_faces, refined_path.empty() ? "; --mesh writes that surface" : "");
    if (!converged) {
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
