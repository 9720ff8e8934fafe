// smap compare A B [--report R.json] [--difference A_DIFF.glb] [--beta B] [--latitudes L] [--linear-lambda]
// smap compare-all DIR -o MATRIX.csv [--plot MATRIX.png] [--beta B] [--latitudes L] [--linear-lambda]
// (--linear-lambda: compare lambda itself, the dissertation's term, instead of log lambda;
// --difference: A with vertex colours showing where the shapes differ, the integrand of the energy
// at each vertex (shape_distance.h's difference_field) from 0 (blue) to its largest value (red),
// in any mesh format; with --beta 0 the bending-invariant field of figure 10)
//
// The conformal shape distance of dissertation section 7.4 between closed meshes of one genus
// (src/signature/shape_distance.h): each shape's conformal representation (conformal factor and
// mean curvature on the canonical domain of its genus: the sphere, the flat torus, a canonical
// genus-g surface) is computed once, and a pair's distance is sqrt of the matching energy
// minimized over what the domain leaves free.
// compare-all takes every mesh file of DIR (.obj .off .ply .gltf .glb, in name order): n
// representations and n (n - 1) / 2 comparisons; the CSV has a header row and column of the
// file names (without extension). Meshes with a boundary, and a folder of several genera, are
// refused, naming the files and their genera.
#include "commands.h"
#include "convergence_plot.h"
#include "json_report.h"
#include "mesh_input.h"

#include "core/error.h"
#include "core/timing.h"
#include "io/image.h"
#include "io/io.h"
#include "signature/signature.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace smap::cli {

namespace {

struct CompareOptions {
    MeshOptions mesh;
    signature::RepresentationOptions representation;
    signature::ShapeDistanceOptions distance;
};

CompareOptions take_compare_options(Args& args) {
    CompareOptions o;
    o.mesh = take_mesh_options(args);
    const std::string beta = take_option(args, "--beta");
    const std::string latitudes = take_option(args, "--latitudes");
    if (!beta.empty()) o.distance.beta = parse_number_option(beta, "--beta", 0.0);
    if (!latitudes.empty()) o.representation.latitudes = parse_int_option(latitudes, "--latitudes", 8, 1024);
    o.representation.log_conformal_factor = !take_flag(args, "--linear-lambda");
    return o;
}

signature::ConformalRepresentation represent(const std::string& path, const CompareOptions& o, const Progress& progress,
                                             Mesh* loaded = nullptr) {
    Mesh mesh = load_valid_mesh(path, o.mesh);
    if (loaded) *loaded = mesh;
    mesh.name = std::filesystem::path(path).stem().string();
    try {
        return signature::conformal_representation(mesh, o.representation, progress);
    } catch (const Error& e) {
        throw Error(e.status(), path + ": " + e.what());
    }
}

int run_compare(const Args& arguments) {
    Args args = arguments;
    CompareOptions o = take_compare_options(args);
    const std::string report_path = take_option(args, "--report");
    const std::string difference_path = take_option(args, "--difference");
    reject_unknown_options(args);
    if (args.size() != 2)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "expected A and B, got " + std::to_string(args.size()) + " arguments");
    if (!difference_path.empty()) io::format_from_path(difference_path);  // before the work
    const auto start = Clock::now();
    ProgressBar bar("representations");
    const Progress progress(ProgressBar::callback, &bar);
    Mesh first;
    const signature::ConformalRepresentation a = represent(args[0], o, progress.sub(0.0, 0.5), &first);
    const signature::ConformalRepresentation b = represent(args[1], o, progress.sub(0.5, 1.0));
    const signature::ShapeDistance d = signature::shape_distance(a, b, o.distance);
    std::printf("distance %.6g (energy %.6g: conformal factor %.6g, mean curvature %.6g x beta %g)\n", d.distance,
                d.energy, d.lambda_energy, d.curvature_energy, o.distance.beta);
    Json difference;
    if (!difference_path.empty()) {
        const std::vector<double> field = signature::difference_field(a, b, d, o.distance.beta);
        const double largest = std::max(*std::max_element(field.begin(), field.begin() + first.vertex_count()), 1e-300);
        double mean = 0.0;
        Channel& colours = first.vertex_attributes.add(kChannelColor, 3, size_t(first.vertex_count()));
        for (int v = 0; v < first.vertex_count(); ++v) {
            const std::array<uint8_t, 3> c = heat_colour(field[size_t(v)] / largest);
            for (int k = 0; k < 3; ++k) colours.at(size_t(v))[k] = float(c[size_t(k)] / 255.0);
            mean += field[size_t(v)] / first.vertex_count();
        }
        io::save_mesh(first, difference_path);
        std::printf("wrote %s: the difference at each vertex, 0 (blue) to %.4g (red)\n", difference_path.c_str(),
                    largest);
        difference = {{"file", difference_path}, {"largest", number_json(largest)}, {"mean", number_json(mean)}};
    }
    if (!report_path.empty()) {
        Json r;
        r["a"] = args[0];
        r["b"] = args[1];
        r.update(signature::shape_distance_json(a, b, d, o.distance.beta, o.representation.log_conformal_factor));
        r["latitudes"] = o.representation.latitudes;
        if (!difference.is_null()) r["difference"] = difference;
        r["seconds"] = seconds_since(start);
        write_json(r, report_path);
    }
    return 0;
}

bool is_mesh_file(const std::filesystem::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".obj" || ext == ".off" || ext == ".ply" || ext == ".gltf" || ext == ".glb";
}

std::string csv_field(const std::string& text) {
    if (text.find_first_of(",\"\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

int run_compare_all(const Args& arguments) {
    Args args = arguments;
    CompareOptions o = take_compare_options(args);
    const std::string out = take_option(args, "-o");
    const std::string plot = take_option(args, "--plot");
    reject_unknown_options(args);
    if (args.size() != 1)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "expected one folder, got " + std::to_string(args.size()) + " arguments");
    if (out.empty()) fail(SMAP_ERROR_INVALID_ARGUMENT, "missing -o MATRIX.csv");
    if (!plot.empty() && (plot.size() < 4 || plot.compare(plot.size() - 4, 4, ".png") != 0))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "--plot must name a .png file, got " + plot);
    std::error_code error;
    if (!std::filesystem::is_directory(args[0], error)) fail(SMAP_ERROR_IO, args[0] + " is not a folder");
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(args[0], error))
        if (entry.is_regular_file() && is_mesh_file(entry.path())) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    if (files.size() < 2)
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             args[0] + " holds " + std::to_string(files.size()) + " mesh file(s); comparing needs two");

    const auto start = Clock::now();
    std::vector<signature::ConformalRepresentation> shapes;
    {
        ProgressBar bar("representations");
        const Progress progress(ProgressBar::callback, &bar);
        for (size_t i = 0; i < files.size(); ++i)
            shapes.push_back(
                represent(files[i].string(), o,
                          progress.sub(double(i) / double(files.size()), double(i + 1) / double(files.size()))));
    }
    const double representation_seconds = seconds_since(start);
    for (size_t i = 1; i < shapes.size(); ++i)
        if (shapes[i].genus != shapes[0].genus)
            fail(SMAP_ERROR_WRONG_TOPOLOGY,
                 "compare-all: the shapes must share one genus (each genus has its own "
                 "canonical domain), but " +
                     files[0].filename().string() + " has genus " + std::to_string(shapes[0].genus) + " and " +
                     files[i].filename().string() + " genus " + std::to_string(shapes[i].genus));
    const size_t n = shapes.size();
    std::vector<double> matrix(n * n, 0.0);
    {
        ProgressBar bar("comparisons");
        const size_t pairs = n * (n - 1) / 2;
        size_t done = 0;
        for (size_t i = 0; i < n; ++i)
            for (size_t j = i + 1; j < n; ++j) {
                matrix[i * n + j] = matrix[j * n + i] =
                    signature::shape_distance(shapes[i], shapes[j], o.distance).distance;
                bar.update(double(++done) / double(pairs));
            }
    }
    std::vector<std::string> names;
    for (const auto& s : shapes) names.push_back(s.name);
    std::ofstream csv(out);
    if (!csv) fail(SMAP_ERROR_IO, "cannot write " + out);
    for (const std::string& name : names) csv << ',' << csv_field(name);
    csv << '\n';
    char number[32];
    for (size_t i = 0; i < n; ++i) {
        csv << csv_field(names[i]);
        for (size_t j = 0; j < n; ++j) {
            std::snprintf(number, sizeof number, "%.9g", matrix[i * n + j]);
            csv << ',' << number;
        }
        csv << '\n';
    }
    csv.close();
    if (!csv) fail(SMAP_ERROR_IO, "cannot write " + out);
    if (!plot.empty()) {
        const HeatMap h = plot_heat_map(names, matrix);
        const std::vector<uint8_t> png = io::encode_png(h.width, h.height, 3, h.pixels.data());
        io::write_file(plot, png.data(), png.size());
    }
    std::printf("%zu shapes: %zu representations in %.2f s, %zu comparisons in %.2f s -> %s\n", n, n,
                representation_seconds, n * (n - 1) / 2, seconds_since(start) - representation_seconds, out.c_str());
    return 0;
}

const Registrar compare_command({
    "compare",
    std::string("compare A B [--report R.json] [--beta B] [--latitudes L] [--linear-lambda] ") + kMeshOptionsUsage,
    "conformal shape distance of two closed meshes of one genus",
    run_compare,
});

const Registrar compare_all_command({
    "compare-all",
    std::string("compare-all DIR -o MATRIX.csv [--plot MATRIX.png] [--beta B] [--latitudes L] [--linear-lambda] ") +
        kMeshOptionsUsage,
    "distance matrix of the closed meshes of one genus in a folder",
    run_compare_all,
});

}  // namespace

}  // namespace smap::cli
