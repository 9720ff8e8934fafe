// smap transfer, smap map, smap morph: the surface-mapping main jobs.
//
//   smap transfer SRC TGT -o OUT.glb [--landmarks L.json] [--bake N] [--report R.json]
//                 [--preview P.png]
//       Maps SRC onto TGT (surfacemap/map_surfaces.h chooses the construction by genus: conformal
//       sphere maps for genus 0, flat tori for genus 1) and writes TGT with SRC's texture: TEXCOORD_0 pulled back through the map and SRC's
//       base-color image, seams split where SRC has them. With --bake N, TGT keeps its own
//       texture coordinates and gets a new N x N image painted through the map instead.
//       --preview renders SRC and the result side by side into a PNG.
//   smap map SRC TGT -o MAP.json [--source-mesh S.obj] [--target-mesh T.obj] [--report R.json]
//            [--landmarks L.json]
//       Writes the map's vertex tables (format in src/surfacemap/map_json.h). Where SRC was
//       refined because straight image triangles folded (surfacemap/fold_refinement.h), the
//       tables index the refined source, SRC's vertices first; --source-mesh and --target-mesh
//       write the meshes they index.
//   smap morph SRC TGT -o MORPH.glb [--frames N] [--landmarks L.json] [--report R.json]
//       Writes SRC with its image on TGT as a glTF morph target (animated); with --frames N also
//       N OBJ frames MORPH_000.obj ... beside it.
//
// --method pants makes the map through consistent pants decompositions (surfacemap/pants_map.h),
// the landmarks its markers; --surgery P,Q[,P,Q...] (or a JSON file of [[p, q], ...]) names pairs of SRC vertices that stand for
// handles of TGT that SRC lacks (a genus-0 SRC onto a TGT of genus = the number of pairs; the
// pants map without --method), and the map's source is then SRC without the points' one-rings;
// --pants-relaxation N caps the pants map's relaxation of each hexagon at N steps (0: none);
// --guides G.json ({"source": [...], "target": [...]}, guides_input.h) steers its decompositions.
// With --source-curves A.json --target-curves B.json (CURVES.json as for smap signature: closed
// vertex cycles) the map is the piecewise map by feature curves (surfacemap/curve_patch_map.h),
// the curves paired by their signatures or by --curve-pairing J1,J2,... (per curve of A, 0-based,
// its curve of B).
// All three also take --sphere-method auto|fast|heat-flow|punctured and the mesh options of
// mesh_input.h, and --plot CURVE.png: the convergence curve of the report's "history" (energy,
// mean and max D' per iteration; convergence_plot.h), 800 x 600. Only the genus >= 2
// construction iterates; for the sphere and flat-torus maps --plot is an error, reported before
// anything is written. The report (JSON) has the inputs, the alignment, the sphere maps, the map's
// quality figures (surfacemap/map_quality.h), what the transfer did, and each stage's time in
// seconds.
#include "commands.h"
#include "convergence_plot.h"
#include "guides_input.h"
#include "json_report.h"
#include "mesh_input.h"

#include "apps/morph.h"
#include "apps/preview.h"
#include "apps/texture_transfer.h"
#include "core/error.h"
#include "core/timing.h"
#include "io/image.h"
#include "io/io.h"
#include "surfacemap/connectivity_refinement.h"
#include "surfacemap/homotopy_class.h"
#include "surfacemap/map_json.h"
#include "surfacemap/map_quality.h"
#include "surfacemap/map_surfaces.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

namespace smap::cli {

namespace {

// What every mapping command shares: the inputs, the map and the timings so far.
struct MappingJob {
    std::string source_path, target_path, output_path, report_path, landmarks_path, plot_path, guides_path;
    MeshOptions mesh_options;
    surfacemap::MapOptions map_options;
    std::shared_ptr<const Mesh> source, target;
    std::unique_ptr<surfacemap::SurfaceMap> map;
    Json construction = Json::object();  // how the map was built (alignment and sphere maps, or flat tori)
    std::string construction_summary;
    Json timings = Json::object();
    std::string refined_image_path;  // --refined-image: the image refined by 5.6.5
    std::string difference_path;     // --difference: the map by curves' difference field as colours
    double refine_tolerance = 1e-3;
    Json refined_image;
};

// --difference: the source as given, coloured by where its patches differ from their partners
// (the patches' matching-energy integrand, beta 1), from 0 (blue) to the largest value (red).
void write_difference(MappingJob& job, const surfacemap::BuiltMap& built) {
    if (built.source_lambda_difference.empty())
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "--difference needs the map by feature curves (--source-curves and "
             "--target-curves): it compares corresponding patches");
    Mesh coloured = *job.source;
    const size_t n = size_t(coloured.vertex_count());
    std::vector<double> field(n);
    for (size_t v = 0; v < n; ++v) field[v] = built.source_lambda_difference[v] + built.source_curvature_difference[v];
    const double largest = std::max(*std::max_element(field.begin(), field.end()), 1e-300);
    Channel& colours = coloured.vertex_attributes.add(kChannelColor, 3, n);
    for (size_t v = 0; v < n; ++v) {
        const std::array<uint8_t, 3> c = heat_colour(field[v] / largest);
        for (int k = 0; k < 3; ++k) colours.at(v)[k] = float(c[size_t(k)] / 255.0);
    }
    io::save_mesh(coloured, job.difference_path);
    std::printf("wrote %s: where the patches differ, 0 (blue) to %.4g (red)\n", job.difference_path.c_str(), largest);
}

// Takes SRC TGT -o OUT and the shared options from args (leaving command-specific options).
MappingJob parse_job(Args& args) {
    MappingJob job;
    job.mesh_options = take_mesh_options(args);
    job.output_path = take_option(args, "-o");
    job.report_path = take_option(args, "--report");
    job.landmarks_path = take_option(args, "--landmarks");
    job.plot_path = take_option(args, "--plot");
    job.refined_image_path = take_option(args, "--refined-image");
    job.difference_path = take_option(args, "--difference");
    if (!job.difference_path.empty()) io::format_from_path(job.difference_path);        // before the work
    if (!job.refined_image_path.empty()) io::format_from_path(job.refined_image_path);  // before the long work
    const std::string refine = take_option(args, "--refine-tolerance");
    if (!refine.empty()) job.refine_tolerance = parse_number_option(refine, "--refine-tolerance", 1e-8, 1.0);
    job.map_options.genus0.sphere.method =
        conformal::sphere_method_named(take_option(args, "--sphere-method"), "--sphere-method");
    job.map_options.method = surfacemap::map_method_named(take_option(args, "--method", "auto"), "--method");
    job.map_options.initial_map = surfacemap::initial_map_named(take_option(args, "--initial", "auto"), "--initial");
    const std::string shift = take_option(args, "--handle-shift");
    if (!shift.empty()) job.map_options.handle_shift = parse_int_option(shift, "--handle-shift", 0, 63);
    // --pairing 2,-1: per source handle its signed, 1-based target handle (the library checks it).
    const std::string pairing = take_option(args, "--pairing");
    if (!pairing.empty()) job.map_options.pairing = surfacemap::signed_handles_of(pairing);
    // --surgery P,Q[,P,Q...] or S.json ([[p, q], ...]): source vertex pairs, each standing for a
    // target handle (the pants map).
    const std::string surgery = take_option(args, "--surgery");
    if (surgery.size() > 5 && surgery.compare(surgery.size() - 5, 5, ".json") == 0) {
        const std::vector<uint8_t> bytes = io::read_file(surgery);
        try {
            for (const surfacemap::Landmark& pair :
                 surfacemap::parse_landmarks(std::string(bytes.begin(), bytes.end())))
                job.map_options.surgery.push_back({pair.source_vertex, pair.target_vertex});
        } catch (const Error& e) {
            throw Error(e.status(), surgery + ": " + e.what());
        }
    } else if (!surgery.empty()) {
        const std::vector<int> points = parse_int_list_option(surgery, "--surgery", 0, 1 << 30);
        if (points.size() % 2 != 0)
            fail(SMAP_ERROR_INVALID_ARGUMENT,
                 "--surgery takes pairs of source vertices, got " + std::to_string(points.size()) + " numbers");
        for (size_t i = 0; i < points.size(); i += 2) job.map_options.surgery.push_back({points[i], points[i + 1]});
    }
    // --source-curves A.json --target-curves B.json: the piecewise map by feature curves;
    // --curve-pairing 1,0: per source curve its target curve (default: by their signatures).
    const std::string source_curves = take_option(args, "--source-curves");
    const std::string target_curves = take_option(args, "--target-curves");
    if (!source_curves.empty()) {
        MapCurves c = read_map_curves(source_curves);
        job.map_options.source_curves = std::move(c.cycles);
        job.map_options.source_curve_points = std::move(c.polylines);
    }
    if (!target_curves.empty()) {
        MapCurves c = read_map_curves(target_curves);
        job.map_options.target_curves = std::move(c.cycles);
        job.map_options.target_curve_points = std::move(c.polylines);
    }
    const std::string curve_pairing = take_option(args, "--curve-pairing");
    if (!curve_pairing.empty())
        job.map_options.curve_pairing = parse_int_list_option(curve_pairing, "--curve-pairing", 0, 1 << 20);
    const std::string tolerance = take_option(args, "--tolerance"), iterations = take_option(args, "--max-iterations");
    if (!tolerance.empty())
        job.map_options.relaxation_tolerance = parse_number_option(tolerance, "--tolerance", 1e-14, 1.0);
    if (!iterations.empty())
        job.map_options.relaxation_max_iterations = parse_int_option(iterations, "--max-iterations", 0, 100000);
    // --guides G.json: guiding curves of the pants map's decompositions (guides_input.h).
    job.guides_path = take_option(args, "--guides");
    // --pants-relaxation N: the pants map's relaxation of each hexagon, at most N steps (0: none).
    const std::string pants_relaxation = take_option(args, "--pants-relaxation");
    if (!pants_relaxation.empty())
        job.map_options.pants_relaxation_iterations =
            parse_int_option(pants_relaxation, "--pants-relaxation", 0, 100000);
    return job;
}

bool ends_with_png(const std::string& path) {
    if (path.size() < 4) return false;
    std::string tail = path.substr(path.size() - 4);
    for (char& c : tail) c = char(std::tolower(static_cast<unsigned char>(c)));
    return tail == ".png";
}

void finish_parse(MappingJob& job, Args& args, const char* output_what) {
    reject_unknown_options(args);
    if (args.size() != 2)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "expected SRC and TGT, got " + std::to_string(args.size()) + " arguments");
    if (job.output_path.empty()) fail(SMAP_ERROR_INVALID_ARGUMENT, std::string("-o ") + output_what + " is required");
    if (!job.plot_path.empty() && !ends_with_png(job.plot_path))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "--plot must name a .png file, got " + job.plot_path);
    job.source_path = args[0];
    job.target_path = args[1];
}

// Before any output, so that a --plot the construction cannot serve fails without leaving
// half of the outputs behind.
void write_plot(MappingJob& job) {
    const auto history = job.construction.find("history");
    if (history == job.construction.end() || !history->is_array() || history->empty()) {
        const std::string construction = job.construction.value("construction", std::string("this"));
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "--plot: the " + construction +
                                            " construction is not iterative, so there is no convergence curve "
                                            "(only genus >= 2 maps, relaxed by iterations, have one)");
    }
    const std::vector<uint8_t> pixels = plot_convergence(*history);
    const std::vector<uint8_t> png = io::encode_png(kPlotWidth, kPlotHeight, 3, pixels.data());
    io::write_file(job.plot_path, png.data(), png.size());
}

void run_mapping(MappingJob& job) {
    auto start = Clock::now();
    job.source = std::make_shared<const Mesh>(load_valid_mesh(job.source_path, job.mesh_options));
    job.target = std::make_shared<const Mesh>(load_valid_mesh(job.target_path, job.mesh_options));
    if (!job.landmarks_path.empty()) {
        const std::vector<uint8_t> bytes = io::read_file(job.landmarks_path);
        try {
            job.map_options.genus0.landmarks = surfacemap::parse_landmarks(std::string(bytes.begin(), bytes.end()));
        } catch (const Error& e) {
            throw Error(e.status(), job.landmarks_path + ": " + e.what());
        }
    }
    if (!job.guides_path.empty()) read_map_guides(job.guides_path, *job.source, *job.target, job.map_options);
    job.timings["load"] = seconds_since(start);
    ProgressBar bar("mapping");
    const Progress progress(&ProgressBar::callback, &bar);
    surfacemap::BuiltMap built = surfacemap::map_surfaces(job.source, job.target, job.map_options, progress);
    job.map = std::make_unique<surfacemap::SurfaceMap>(std::move(built.map));
    job.construction = std::move(built.construction);
    job.construction_summary = std::move(built.summary);
    job.timings.update(built.timings);
    if (!job.plot_path.empty()) write_plot(job);
    if (!job.difference_path.empty()) write_difference(job, built);
    if (!job.refined_image_path.empty()) {
        start = Clock::now();
        surfacemap::ConnectivityRefinementOptions refine;
        refine.tolerance = job.refine_tolerance;
        const surfacemap::RefinedImage r = surfacemap::refine_connectivity(*job.map, refine);
        io::save_mesh(r.mesh, job.refined_image_path);
        job.refined_image = {{"path", job.refined_image_path},       {"vertices", r.mesh.vertex_count()},
                             {"added_vertices", r.added_vertices},   {"rounds", r.rounds},
                             {"tolerance", job.refine_tolerance},    {"initial_deviation", r.initial_deviation},
                             {"final_deviation", r.final_deviation}, {"reached", r.reached}};
        job.timings["refined_image"] = seconds_since(start);
    }
}

Json mesh_json(const std::string& path, const Mesh& mesh) {
    Json j;
    j["path"] = path;
    j["vertices"] = mesh.vertex_count();
    j["faces"] = mesh.face_count();
    j["texture_coordinates"] = mesh.uvs() != nullptr;
    j["texture"] = mesh.base_color_texture != nullptr;
    return j;
}

Json base_report(const char* command, const MappingJob& job, const surfacemap::MapQuality& quality) {
    Json report;
    report["command"] = command;
    report["source"] = mesh_json(job.source_path, *job.source);
    report["target"] = mesh_json(job.target_path, *job.target);
    report.update(job.construction);
    report["quality"] = surfacemap::quality_json(quality);
    return report;
}

void print_summary(const MappingJob& job, const surfacemap::MapQuality& q) {
    std::printf("%s (%d vertices) -> %s (%d vertices): %s\n", job.source_path.c_str(), job.source->vertex_count(),
                job.target_path.c_str(), job.target->vertex_count(), job.construction_summary.c_str());
    std::printf("  D' mean %.4f max %.4f, area ratio %.4f, flipped %d, round trip %.2e: %s\n", q.mean_dilatation,
                q.max_dilatation, q.area_ratio, q.flipped_triangles, q.round_trip_error, q.verdict.c_str());
    if (!job.plot_path.empty())
        std::printf("  convergence curve of %zu iterations in %s\n", job.construction.at("history").size() - 1,
                    job.plot_path.c_str());
    if (!job.refined_image.is_null())
        std::printf(
            "  refined image: %d vertices added in %d rounds, deviation %.2e -> %.2e of the diagonal%s, in %s\n",
            job.refined_image.at("added_vertices").get<int>(), job.refined_image.at("rounds").get<int>(),
            job.refined_image.at("initial_deviation").get<double>(),
            job.refined_image.at("final_deviation").get<double>(),
            job.refined_image.at("reached").get<bool>() ? "" : " (tolerance not reached)",
            job.refined_image_path.c_str());
}

void finish_report(Json& report, const MappingJob& job) {
    if (!job.plot_path.empty()) report["plot"] = job.plot_path;
    if (!job.refined_image.is_null()) report["refined_image"] = job.refined_image;
    report["timings_seconds"] = job.timings;
    if (!job.report_path.empty()) write_json(report, job.report_path);
}

int run_transfer(const Args& arguments) {
    Args args = arguments;
    MappingJob job = parse_job(args);
    const std::string bake = take_option(args, "--bake");
    const std::string preview_path = take_option(args, "--preview");
    finish_parse(job, args, "OUT.glb");
    const int bake_size = bake.empty() ? 0 : parse_int_option(bake, "--bake", 8, 8192);
    io::format_from_path(job.output_path);  // fail on a bad extension before the long work
    run_mapping(job);

    auto start = Clock::now();
    Json transfer;
    Mesh result;
    if (bake_size > 0) {
        ProgressBar bar("baking");
        apps::BakeReport bake_report;
        result = apps::bake_texture(*job.map, bake_size, Progress(&ProgressBar::callback, &bar), &bake_report);
        transfer["mode"] = "bake";
        transfer["size"] = bake_report.size;
        transfer["covered_texels"] = bake_report.covered_texels;
        transfer["coverage"] = double(bake_report.covered_texels) / (double(bake_size) * bake_size);
    } else {
        apps::TextureTransferReport t;
        result = apps::transfer_texture(*job.map, &t);
        transfer["mode"] = "texture-coordinates";
        transfer["source_charts"] = t.uv.charts;
        transfer["direct_corners"] = t.uv.direct_corners;
        transfer["seam_corners"] = t.uv.seam_corners;
        transfer["extrapolated_corners"] = t.uv.extrapolated_corners;
        transfer["split_vertices"] = t.uv.split_vertices;
        transfer["flipped_uv_triangles"] = t.orientation.flipped;
        transfer["degenerate_uv_triangles"] = t.orientation.degenerate;
        transfer["target_refinement"] = surfacemap::fold_refinement_json(t.target_refinement);
        const surfacemap::FoldRefinement& cut = t.target_refinement;
        if (cut.added_vertices > 0)
            std::printf("  target cut into overlay cells where its UVs flipped (%d triangles, %d faces cut, +%d vertices, "
                        "%d still flipped)\n",
                        cut.folded_before, cut.cut_faces, cut.added_vertices, cut.folded_after);
    }
    job.timings["transfer"] = seconds_since(start);

    start = Clock::now();
    io::save_mesh(result, job.output_path);
    job.timings["writing"] = seconds_since(start);

    const surfacemap::MapQuality quality = surfacemap::map_quality(*job.map);
    Json report = base_report("transfer", job, quality);
    report["transfer"] = transfer;
    report["output"] = job.output_path;
    if (!preview_path.empty()) {
        start = Clock::now();
        const Image image = apps::render_preview({job.source.get(), &result});
        io::write_file(preview_path, image.encoded.data(), image.encoded.size());
        job.timings["preview"] = seconds_since(start);
        report["preview"] = preview_path;
    }
    finish_report(report, job);
    print_summary(job, quality);
    std::printf("  wrote %s%s%s\n", job.output_path.c_str(), preview_path.empty() ? "" : " and ", preview_path.c_str());
    return 0;
}

int run_map(const Args& arguments) {
    Args args = arguments;
    MappingJob job = parse_job(args);
    const std::string source_mesh_path = take_option(args, "--source-mesh");
    const std::string target_mesh_path = take_option(args, "--target-mesh");
    finish_parse(job, args, "MAP.json");
    for (const std::string* path : {&source_mesh_path, &target_mesh_path})
        if (!path->empty()) io::format_from_path(*path);  // a bad extension fails now
    run_mapping(job);
    const surfacemap::SurfaceMap& map = *job.map;
    auto start = Clock::now();
    write_json(surfacemap::map_tables_json(surfacemap::map_tables(map)), job.output_path);
    if (!source_mesh_path.empty()) io::save_mesh(map.source(), source_mesh_path);
    if (!target_mesh_path.empty()) io::save_mesh(map.target(), target_mesh_path);
    job.timings["writing"] = seconds_since(start);
    const surfacemap::MapQuality quality = surfacemap::map_quality(map);
    Json report = base_report("map", job, quality);
    report["output"] = job.output_path;
    if (!source_mesh_path.empty()) report["source_mesh"] = source_mesh_path;
    if (!target_mesh_path.empty()) report["target_mesh"] = target_mesh_path;
    finish_report(report, job);
    print_summary(job, quality);
    std::string wrote = job.output_path;
    for (const std::string* path : {&source_mesh_path, &target_mesh_path})
        if (!path->empty()) wrote += " and " + *path;
    std::printf("  wrote %s\n", wrote.c_str());
    return 0;
}

int run_morph(const Args& arguments) {
    Args args = arguments;
    MappingJob job = parse_job(args);
    const std::string frames_text = take_option(args, "--frames");
    finish_parse(job, args, "MORPH.glb");
    const int frames = frames_text.empty() ? 0 : parse_int_option(frames_text, "--frames", 2, 10000);
    const io::Format format = io::format_from_path(job.output_path);
    if (format != io::Format::Glb) fail(SMAP_ERROR_UNSUPPORTED_FORMAT, "morph output must be a .glb file, got " + job.output_path);
    run_mapping(job);
    auto start = Clock::now();
    const std::vector<uint8_t> glb = apps::morph_glb(*job.map);
    io::write_file(job.output_path, glb.data(), glb.size());
    std::vector<std::string> frame_paths;
    if (frames > 0) {
        std::string prefix = job.output_path;
        prefix.erase(prefix.size() - 4);  // ".glb"
        frame_paths = apps::write_morph_obj_frames(*job.map, frames, prefix);
    }
    job.timings["writing"] = seconds_since(start);
    const surfacemap::MapQuality quality = surfacemap::map_quality(*job.map);
    Json report = base_report("morph", job, quality);
    report["output"] = job.output_path;
    report["frames"] = frame_paths;
    finish_report(report, job);
    print_summary(job, quality);
    std::printf("  wrote %s%s\n", job.output_path.c_str(),
                frames > 0 ? (" and " + std::to_string(frames) + " OBJ frames").c_str() : "");
    return 0;
}

const std::string kCommon =
    "[--landmarks L.json] [--report R.json] [--method auto|sphere|torus|hyperbolic|curves|pants] [--surgery "
    "P,Q,...|S.json] [--guides G.json] [--pants-relaxation N] "
    "[--sphere-method auto|fast|heat-flow|punctured] [--tolerance T] [--max-iterations N] "
    "[--initial auto|closest-point|polygon] [--handle-shift K] [--pairing H1,H2,...] "
    "[--source-curves A.json --target-curves B.json [--curve-pairing J1,J2,...]] [--plot CURVE.png] "
    "[--refined-image OUT.obj [--refine-tolerance T]] [--difference SRC_DIFF.glb]";

const Registrar transfer_command({
    "transfer",
    "transfer SRC TGT -o OUT.glb [--bake N] [--preview P.png] " + kCommon,
    "map SRC onto TGT (any genus) and give TGT SRC's texture",
    run_transfer,
});

const Registrar map_command({
    "map",
    "map SRC TGT -o MAP.json [--source-mesh S.obj] [--target-mesh T.obj] " + kCommon,
    "map SRC onto TGT (any genus) and write the vertex tables",
    run_map,
});

const Registrar morph_command({
    "morph",
    "morph SRC TGT -o MORPH.glb [--frames N] " + kCommon,
    "morph SRC into its image on TGT: glTF morph target and OBJ frames",
    run_morph,
});

}  // namespace

}  // namespace smap::cli
