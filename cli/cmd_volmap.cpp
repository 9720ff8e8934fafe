// smap volmap, smap volmap-sequence: harmonic volumetric maps.
//
//   smap volmap SRC TGT [--eval POINTS.xyz -o MAPPED.xyz [--jacobians]]
//                       [--tets IN -o OUT] [--report R.json] [--slices DIR]
//       SRC and TGT are closed surfaces with the same connectivity: TGT's vertices are the
//       images of SRC's (a deformation, a correspondence, the image of a surface map). Builds
//       the harmonic map of the solid bounded by SRC onto the one bounded by TGT and prints its
//       quality: C-Error, harmonic and deformation energy, fold-overs. --eval maps the points of
//       an .xyz file (one "x y z" per line) into MAPPED.xyz, same order, with the nine Jacobian
//       entries appended per line if --jacobians. --tets maps every vertex of a tetrahedral
//       mesh of SRC's solid (.mesh MEDIT or .node/.ele TetGen; "voxel:N" generates a grid of N
//       cubes along the longest side of SRC's solid) and writes OUT (format by extension).
//       --slices writes PNG cross-sections through the centre along x, y and z of the harmonic
//       density, the elastic density and det J (colour map: blue low, red high), and a PLY
//       point cloud of the grid samples with those fields.
//   smap volmap SRC --check [--report R.json]
//       The known-answer check of volume/reproduction.h with these settings: an affine and a
//       harmonic polynomial map reproduced at interior points; one line, exit status 1 if it
//       misses 1e-5 of the model size or 1e-3 of the displacement.
//   smap volmap-sequence SRC FRAME... [--report R.json]
//       One factorization for SRC, one boundary condition per FRAME (same connectivity); prints
//       the deformation energy of each frame (section 8.2).
//
// Both take the MFS options --offset R (offset distance / model size, 0.1), --uniform-offset (every
// source on the offset surface, none nearer to thin parts), --sphere (sources on a bounding sphere
// instead; --sphere-radius R as a ratio of the model size), --source-ratio S
// (0.6), --collocation-ratio C (0.8), --sources N, --collocation N, --method
// regularized|qr|cod|svd (regularized: Tikhonov, the default), --regularization T (lambda /
// sigma_max, 1e-8), --allow-rank-deficient, --grid N (energy grid cells along the longest side, 32), --lambda L,
// --mu M (Lame constants), --threads N, --seed N, and the mesh options of mesh_input.h.
#include "commands.h"
#include "json_report.h"
#include "mesh_input.h"

#include "core/error.h"
#include "core/timing.h"
#include "io/io.h"
#include "volume/applications.h"
#include "volume/export.h"
#include "volume/measures.h"
#include "volume/mfs_domain.h"
#include "volume/point_file.h"
#include "volume/reproduction.h"
#include "volume/tet_mesh.h"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/stat.h>
#include <tuple>

namespace smap::cli {

namespace {

using namespace volume;

// Removes "--name VALUE [-o OUT]" and returns {VALUE, OUT}; OUT is required when VALUE is given.
std::pair<std::string, std::string> take_with_output(Args& args, const std::string& name) {
    for (size_t i = 0; i < args.size(); ++i) {
        if (args[i] != name) continue;
        if (i + 3 >= args.size() || args[i + 2] != "-o")
            fail(SMAP_ERROR_INVALID_ARGUMENT, "option " + name + " must be followed by a value and -o OUT");
        std::pair<std::string, std::string> out{args[i + 1], args[i + 3]};
        args.erase(args.begin() + std::ptrdiff_t(i), args.begin() + std::ptrdiff_t(i) + 4);
        return out;
    }
    return {};
}

struct Settings {
    MfsOptions mfs;
    GridOptions grid;
    MeshOptions mesh;
    std::string report;
};

Settings take_settings(Args& args) {
    Settings s;
    s.mesh = take_mesh_options(args);
    if (take_flag(args, "--sphere")) s.mfs.placement = SourcePlacement::BoundingSphere;
    if (take_flag(args, "--uniform-offset")) s.mfs.placement = SourcePlacement::OffsetSurface;
    std::string v;
    if (!(v = take_option(args, "--offset")).empty()) s.mfs.offset_ratio = parse_number_option(v, "--offset");
    if (!(v = take_option(args, "--sphere-radius")).empty()) s.mfs.sphere_radius_ratio = parse_number_option(v, "--sphere-radius");
    if (!(v = take_option(args, "--source-ratio")).empty()) s.mfs.source_ratio = parse_number_option(v, "--source-ratio");
    if (!(v = take_option(args, "--collocation-ratio")).empty())
        s.mfs.collocation_ratio = parse_number_option(v, "--collocation-ratio");
    if (!(v = take_option(args, "--sources")).empty()) s.mfs.source_count = parse_int_option(v, "--sources", 1, 1 << 20);
    if (!(v = take_option(args, "--collocation")).empty())
        s.mfs.collocation_count = parse_int_option(v, "--collocation", 1, 1 << 20);
    if (!(v = take_option(args, "--method")).empty()) s.mfs.method = volume::method_named(v, "--method");
    if (!(v = take_option(args, "--regularization")).empty())
        s.mfs.regularization = parse_number_option(v, "--regularization");
    s.mfs.allow_rank_deficient = take_flag(args, "--allow-rank-deficient");
    if (!(v = take_option(args, "--threads")).empty()) s.mfs.threads = parse_int_option(v, "--threads", 0, 1024);
    if (!(v = take_option(args, "--seed")).empty()) s.mfs.seed = uint64_t(parse_int_option(v, "--seed", 0, 1 << 30));
    if (!(v = take_option(args, "--grid")).empty()) s.grid.resolution = parse_int_option(v, "--grid", 2, 1024);
    if (!(v = take_option(args, "--lambda")).empty()) s.grid.material.lambda = parse_number_option(v, "--lambda");
    if (!(v = take_option(args, "--mu")).empty()) s.grid.material.mu = parse_number_option(v, "--mu");
    s.report = take_option(args, "--report");
    return s;
}

// Target positions from a mesh that must share SRC's connectivity.
Eigen::MatrixXd targets_from(const Mesh& source, const Mesh& target, const std::string& name) {
    if (target.vertex_count() != source.vertex_count())
        fail(SMAP_ERROR_SIZE_MISMATCH, name + " has " + std::to_string(target.vertex_count()) + " vertices, SRC has " +
                                           std::to_string(source.vertex_count()) + "; they must share connectivity");
    if (target.faces != source.faces)
        fail(SMAP_ERROR_INVALID_ARGUMENT, name + " has different triangles from SRC; they must share connectivity");
    Eigen::MatrixXd t(target.vertex_count(), 3);
    for (int v = 0; v < target.vertex_count(); ++v) t.row(v) = target.positions[size_t(v)].transpose();
    return t;
}

std::unique_ptr<MfsDomain> build_domain(const Mesh& source, const MfsOptions& options) {
    ProgressBar bar("volume map");
    return std::make_unique<MfsDomain>(source, options, Progress(&ProgressBar::callback, &bar));
}

Json info_json(const MfsInfo& i) {
    Json j;
    j["boundary_vertices"] = i.boundary_vertex_count;
    j["boundary_components"] = i.boundary_component_count;
    j["placement"] = i.custom_sources ? "custom" : placement_name(i.placement);
    j["model_size"] = number_json(i.model_size);
    if (i.placement == SourcePlacement::BoundingSphere)
        j["sphere_radius"] = number_json(i.sphere_radius);
    else
        j["offset_distance"] = number_json(i.offset_distance);
    if (i.placement == SourcePlacement::FeatureAdaptive) j["near_sources"] = i.near_source_count;
    j["sources"] = i.source_count;
    j["collocation_points"] = i.collocation_count;
    j["min_source_distance"] = number_json(i.min_source_distance);
    j["method"] = method_name(i.factorization.method);
    j["rank"] = i.factorization.rank;
    j["effective_rank"] = number_json(i.factorization.effective_rank);
    if (i.factorization.method == LeastSquaresMethod::RegularizedQr)
        j["regularization"] = number_json(i.factorization.regularization);
    j["condition_number"] = number_json(i.factorization.condition_number);
    j["condition_is_estimate"] = i.factorization.condition_is_estimate;
    j["rank_tolerance"] = number_json(i.factorization.rank_tolerance);
    j["seconds"] = {{"placement", number_json(i.placement_seconds)},
                    {"matrix", number_json(i.matrix_seconds)},
                    {"factorization", number_json(i.factorization.seconds)}};
    return j;
}

Json fit_json(const FitError& e) {
    return {{"points", e.count}, {"c_error", number_json(e.sum_squared)}, {"rms", number_json(e.rms)},
            {"max", number_json(e.max)}};
}

Json energy_json(const EnergyReport& e) {
    return {{"grid_samples", e.sample_count},
            {"grid_spacing", number_json(e.spacing)},
            {"grid_volume", number_json(e.grid_volume)},
            {"source_volume", number_json(e.source_volume)},
            {"target_volume", number_json(e.target_volume)},
            {"harmonic_energy", number_json(e.harmonic_energy)},
            {"normalized_harmonic_energy", number_json(e.normalized_harmonic_energy)},
            {"deformation_energy", number_json(e.deformation_energy)},
            {"max_elastic_density", number_json(e.max_elastic_density)},
            {"max_strain", number_json(e.max_strain)},
            {"min_jacobian_determinant", number_json(e.min_jacobian_determinant)},
            {"folded_samples", e.folded_count},
            {"fold_fraction", number_json(e.fold_fraction)}};
}

void print_summary(const MfsInfo& i) {
    std::printf("sources %d (%s), collocation points %d, boundary vertices %d\n", i.source_count,
                i.custom_sources ? "custom" : placement_name(i.placement), i.collocation_count, i.boundary_vertex_count);
    std::printf("factorization %s: effective rank %.0f of %d, condition %s %.3g, %.3f s (placement %.3f s)\n",
                method_name(i.factorization.method), i.factorization.effective_rank, i.source_count,
                i.factorization.condition_is_estimate ? "~" : "=", i.factorization.condition_number,
                i.factorization.seconds, i.placement_seconds);
}

void make_directory(const std::string& dir) {
    if (mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST)
        fail(SMAP_ERROR_IO, "cannot create directory '" + dir + "'");
}

// smap volmap SRC --check: the known-answer check of reproduction.h, one summary line and exit
// status 1 if it fails.
int run_check(const Mesh& source, const Settings& s, const std::string& name, int grid) {
    const auto started = Clock::now();
    const auto domain = build_domain(source, s.mfs);
    const double build_seconds = seconds_since(started);
    print_summary(domain->info());
    const ReproductionCheck check = reproduction_check(*domain, grid);
    const MfsInfo& i = domain->info();
    std::printf("check %s: %d interior points; affine error %.3g of the model size (held-out %.3g, "
                "collocation %.3g); harmonic polynomial error %.3g of its displacement (held-out %.3g); %s\n",
                name.c_str(), check.interior_points, check.affine.interior_max, check.affine.held_out_max,
                check.affine.collocation_max, check.harmonic_polynomial.interior_max,
                check.harmonic_polynomial.held_out_max, check.passed() ? "pass" : "FAIL");
    if (!s.report.empty()) {
        auto error_json = [](const ReproductionError& e) {
            return Json{{"interior_max", number_json(e.interior_max)}, {"interior_rms", number_json(e.interior_rms)},
                        {"held_out_max", number_json(e.held_out_max)},
                        {"collocation_max", number_json(e.collocation_max)}, {"scale", number_json(e.scale)}};
        };
        Json report;
        report["source"] = name;
        report["domain"] = info_json(i);
        report["build_seconds"] = number_json(build_seconds);
        report["check"] = {{"interior_points", check.interior_points},
                           {"affine", error_json(check.affine)},
                           {"harmonic_polynomial", error_json(check.harmonic_polynomial)},
                           {"affine_tolerance", number_json(kAffineReproductionTolerance)},
                           {"polynomial_tolerance", number_json(kPolynomialReproductionTolerance)},
                           {"passed", check.passed()}};
        write_json(report, s.report);
    }
    return check.passed() ? 0 : 1;
}

struct VolmapRequest {
    Args files;  // SRC, and TGT unless --check
    bool check = false, jacobians = false;
    std::string eval_in, eval_out, tets_in, tets_out, slices;
    Settings settings;
};

VolmapRequest parse_volmap_request(const Args& arguments) {
    Args args = arguments;
    VolmapRequest r;
    r.check = take_flag(args, "--check");
    std::tie(r.eval_in, r.eval_out) = take_with_output(args, "--eval");
    std::tie(r.tets_in, r.tets_out) = take_with_output(args, "--tets");
    r.jacobians = take_flag(args, "--jacobians");
    r.slices = take_option(args, "--slices");
    r.settings = take_settings(args);
    reject_unknown_options(args);
    for (const auto& a : args)
        if (a == "-o") fail(SMAP_ERROR_INVALID_ARGUMENT, "-o must follow --eval IN or --tets IN");
    if (r.check) {
        if (args.size() != 1 || !r.eval_in.empty() || !r.tets_in.empty() || !r.slices.empty())
            fail(SMAP_ERROR_INVALID_ARGUMENT, "--check takes SRC alone (no TGT, --eval, --tets or --slices)");
    } else {
        if (args.size() != 2)
            fail(SMAP_ERROR_INVALID_ARGUMENT,
                 "expected SRC and TGT, got " + std::to_string(args.size()) + " arguments");
        if (r.jacobians && r.eval_in.empty()) fail(SMAP_ERROR_INVALID_ARGUMENT, "--jacobians needs --eval");
    }
    r.files = args;
    return r;
}

// Prints the map's fit at the boundary and its energies on the solid's grid, and adds them to the report.
void measure_map(const MfsDomain& domain, const HarmonicField& map, const Eigen::MatrixXd& targets,
                 const GridOptions& grid, double solve_seconds, Json& report) {
    const BoundaryFit fit = boundary_fit(domain, map, targets);
    const auto started = Clock::now();
    const EnergyReport energy = map_energies(domain, map, targets, grid);
    const double energy_seconds = seconds_since(started);
    std::printf("solve %.4f s; C-Error %.4g (rms %.3g, max %.3g), held-out rms %.3g\n", solve_seconds,
                fit.collocation.sum_squared, fit.collocation.rms, fit.collocation.max, fit.held_out.rms);
    std::printf(
        "grid %d samples: harmonic energy %.6g (normalized %.6g), deformation energy %.6g, "
        "folded %d (%.3g%%), min det J %.4g\n",
        energy.sample_count, energy.harmonic_energy, energy.normalized_harmonic_energy, energy.deformation_energy,
        energy.folded_count, 100.0 * energy.fold_fraction, energy.min_jacobian_determinant);
    report["solve_seconds"] = number_json(solve_seconds);
    report["collocation_fit"] = fit_json(fit.collocation);
    report["held_out_fit"] = fit_json(fit.held_out);
    report["energy"] = energy_json(energy);
    report["energy"]["lambda"] = number_json(grid.material.lambda);
    report["energy"]["mu"] = number_json(grid.material.mu);
    report["energy"]["seconds"] = number_json(energy_seconds);
}

Json evaluate_points(const MfsDomain& domain, const HarmonicField& map, const VolmapRequest& r) {
    const PointMatrix points = read_xyz(r.eval_in);
    const auto started = Clock::now();
    const FieldEvaluation e = map.evaluate(points, r.jacobians, domain.threads());
    write_xyz(r.eval_out, e.values, r.jacobians ? &e : nullptr);
    std::printf("mapped %lld points -> %s (%.3f s)\n", (long long)points.rows(), r.eval_out.c_str(),
                seconds_since(started));
    return {{"input", r.eval_in}, {"output", r.eval_out}, {"points", points.rows()}, {"jacobians", r.jacobians}};
}

Json map_tets(const MfsDomain& domain, const HarmonicField& map, const std::string& in, const std::string& out) {
    TetMesh tets;
    if (in.rfind("voxel:", 0) == 0)
        tets = voxel_tet_mesh(domain.solid(), parse_int_option(in.substr(6), "voxel:N", 1, 512), domain.threads());
    else
        tets = read_tet_mesh(in);
    TetQuality quality;
    const TetMesh mapped = map_tet_mesh(tets, map, &quality, domain.threads());
    write_tet_mesh(mapped, out);
    std::printf("remeshed %d tetrahedra -> %s: %d inverted, volume %.6g\n", quality.tet_count, out.c_str(),
                quality.inverted_count, quality.total_volume);
    return {{"input", in},
            {"output", out},
            {"vertices", mapped.vertices.size()},
            {"tetrahedra", quality.tet_count},
            {"inverted", quality.inverted_count},
            {"mapped_volume", number_json(quality.total_volume)}};
}

// The samples behind the energies, as a PLY point cloud, so the fields can be viewed in 3D;
// returns the file's path.
std::string write_sample_cloud(const MfsDomain& domain, const HarmonicField& map, const Eigen::MatrixXd& targets,
                               const GridOptions& grid_options, const std::string& dir) {
    std::vector<PointMeasures> per_point;
    SolidGrid grid;
    map_energies(domain, map, targets, grid_options, &per_point, &grid);
    std::vector<ScalarProperty> properties = {{"harmonic", {}}, {"deformation", {}}, {"jacobian", {}}, {"strain", {}}};
    for (const PointMeasures& p : per_point) {
        properties[0].values.push_back(p.harmonic_density);
        properties[1].values.push_back(p.elastic_density);
        properties[2].values.push_back(p.jacobian_determinant);
        properties[3].values.push_back(p.strain_norm);
    }
    const auto ply = point_cloud_ply(grid.points, properties);
    const std::string ply_path = dir + "/samples.ply";
    io::write_file(ply_path, ply.data(), ply.size());
    return ply_path;
}

Json write_slices(const MfsDomain& domain, const HarmonicField& map, const Eigen::MatrixXd& targets,
                  const GridOptions& grid, const std::string& dir) {
    make_directory(dir);
    Json files = Json::array();
    const char* axes = "xyz";
    for (int axis = 0; axis < 3; ++axis)
        for (SliceQuantity q :
             {SliceQuantity::HarmonicDensity, SliceQuantity::ElasticDensity, SliceQuantity::JacobianDeterminant}) {
            ColourRange range;
            const auto png = map_slice_png(domain.solid(), map, central_slice(domain.solid(), axis, 256), q,
                                           grid.material, range, domain.threads());
            const std::string path = dir + "/" + quantity_name(q) + "_" + axes[axis] + ".png";
            io::write_file(path, png.data(), png.size());
            files.push_back({{"file", path}, {"min", number_json(range.min)}, {"max", number_json(range.max)}});
        }
    const std::string ply_path = write_sample_cloud(domain, map, targets, grid, dir);
    files.push_back({{"file", ply_path}});
    std::printf("wrote 9 cross-sections and %s\n", ply_path.c_str());
    return files;
}

int run_volmap(const Args& arguments) {
    const VolmapRequest r = parse_volmap_request(arguments);
    const Settings& s = r.settings;
    if (r.check) return run_check(load_valid_mesh(r.files[0], s.mesh), s, r.files[0], s.grid.resolution);

    const Mesh source = load_valid_mesh(r.files[0], s.mesh);
    const Eigen::MatrixXd targets = targets_from(source, load_valid_mesh(r.files[1], s.mesh), "TGT");
    const auto domain = build_domain(source, s.mfs);
    print_summary(domain->info());

    const auto started = Clock::now();
    const HarmonicField map = domain->solve(targets);
    const double solve_seconds = seconds_since(started);
    Json report;
    report["source"] = r.files[0];
    report["target"] = r.files[1];
    report["domain"] = info_json(domain->info());
    measure_map(*domain, map, targets, s.grid, solve_seconds, report);
    if (!r.eval_in.empty()) report["eval"] = evaluate_points(*domain, map, r);
    if (!r.tets_in.empty()) report["tets"] = map_tets(*domain, map, r.tets_in, r.tets_out);
    if (!r.slices.empty()) report["slices"] = write_slices(*domain, map, targets, s.grid, r.slices);
    if (!s.report.empty()) write_json(report, s.report);
    return 0;
}

int run_volmap_sequence(const Args& arguments) {
    Args args = arguments;
    Settings s = take_settings(args);
    reject_unknown_options(args);
    if (args.size() < 2)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "expected SRC and at least one FRAME, got " + std::to_string(args.size()) +
                                              " arguments");
    const Mesh source = load_valid_mesh(args[0], s.mesh);
    std::vector<Eigen::MatrixXd> frames;
    for (size_t i = 1; i < args.size(); ++i)
        frames.push_back(targets_from(source, load_valid_mesh(args[i], s.mesh), "frame " + args[i]));
    const auto domain = build_domain(source, s.mfs);
    print_summary(domain->info());
    const auto started = Clock::now();
    std::vector<FrameEnergy> energies;
    {
        ProgressBar bar("frames");
        energies = sequence_energies(*domain, frames, s.grid, Progress(&ProgressBar::callback, &bar));
    }
    const double seconds = seconds_since(started);
    std::printf("%-6s %-40s %16s %16s %12s %10s\n", "frame", "file", "deformation", "harmonic (norm)", "C-Error rms",
                "folded %");
    Json list = Json::array();
    for (size_t f = 0; f < energies.size(); ++f) {
        const FrameEnergy& e = energies[f];
        std::printf("%-6zu %-40s %16.8g %16.8g %12.4g %10.4g\n", f, args[f + 1].c_str(), e.energy.deformation_energy,
                    e.energy.normalized_harmonic_energy, e.collocation.rms, 100.0 * e.energy.fold_fraction);
        Json j = energy_json(e.energy);
        j["frame"] = args[f + 1];
        j["collocation_fit"] = fit_json(e.collocation);
        list.push_back(j);
    }
    std::printf("%zu frames in %.3f s after one factorization\n", energies.size(), seconds);
    if (!s.report.empty()) {
        Json report;
        report["source"] = args[0];
        report["domain"] = info_json(domain->info());
        report["frames_seconds"] = number_json(seconds);
        report["frames"] = list;
        write_json(report, s.report);
    }
    return 0;
}

constexpr const char* kMfsUsage =
    "[--offset R] [--uniform-offset | --sphere [--sphere-radius R]] [--source-ratio S] [--collocation-ratio C] "
    "[--method regularized|qr|cod|svd] [--regularization T] [--grid N]";

const Registrar volmap_command({
    "volmap",
    std::string("volmap SRC TGT [--eval P.xyz -o M.xyz [--jacobians]] [--tets IN|voxel:N -o OUT] "
                "[--report R.json] [--slices DIR] | volmap SRC --check ") +
        kMfsUsage,
    "harmonic volumetric map of the solid SRC onto TGT (same connectivity): quality, energies, mapped points and tets",
    run_volmap,
});

const Registrar volmap_sequence_command({
    "volmap-sequence",
    std::string("volmap-sequence SRC FRAME... [--report R.json] ") + kMfsUsage,
    "deformation energy of each frame of a sequence, one factorization for SRC",
    run_volmap_sequence,
});

}  // namespace

}  // namespace smap::cli
