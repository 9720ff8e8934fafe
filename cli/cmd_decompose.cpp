// smap decompose MESH --markers V,V,... [--order I,J,...] [--handle-order I,J,...]
// [--guides G.json] -o DEC.json [--glb PANTS.glb] [--mesh MESH.obj]: a surface cut into pairs of
// pants (src/pants).
//
// Markers are vertices punched as their one-rings (3 for a closed sphere, 2 for a disk, 1 for an
// annulus or a torus); --order is the queue of boundaries (boundary b is b, marker k is B + k,
// waist i B + K + i); --handle-order which handle and tunnel pair is handle i. DEC.json is
// the library's report: per cycle its kind, sides, length and vertices ("path"), per pants its
// three cycles, the pants graph ("adjacency") and per face its pants ("face_pants"). The cycles
// and faces index the decomposition's mesh (the input refined where cycles needed
// room, its first vertices the input's), which --mesh writes; --glb writes it with each pants in
// its own colour and the markers' caps grey. G.json holds guiding curves (4.4.6):
// [{"cycle": C, "vertices": [v, ...]} or {"cycle": C, "points": [[x, y, z], ...]}, optionally
// with "strength" and "radius"], each steering cycle C of the result towards its sketch.
#include "commands.h"
#include "convergence_plot.h"
#include "json_report.h"
#include "guides_input.h"
#include "mesh_input.h"

#include "core/error.h"
#include "io/io.h"
#include "pants/pants.h"

#include <cmath>
#include <cstdio>

namespace smap::cli {

namespace {

void write_pants_glb(const pants::PantsDecomposition& d, const std::string& path) {
    Mesh coloured = d.mesh;
    Channel& colours = coloured.corner_attributes.add(kChannelColor, 3, 3 * size_t(coloured.face_count()));
    const double count = std::max<double>(1.0, double(d.pants.size()));
    for (size_t f = 0; f < coloured.faces.size(); ++f) {
        const int label = d.face_pants[f];
        // Pants spread over the heat scale, golden-ratio steps so that neighbours differ.
        const std::array<uint8_t, 3> c = label < 0
                                             ? std::array<uint8_t, 3>{160, 160, 160}
                                             : heat_colour(std::fmod(0.618034 * label, 1.0) * (count > 1 ? 1.0 : 0.5));
        for (int k = 0; k < 3; ++k)
            for (int i = 0; i < 3; ++i) colours.at(3 * f + size_t(k))[i] = float(c[size_t(i)] / 255.0);
    }
    // The cycles drawn over the pants, in black.
    io::ScenePart part(&coloured, Eigen::Matrix4d::Identity(), "pants");
    for (const pants::Cycle& cycle : d.cycles)
        for (size_t i = 0; i < cycle.vertices.size(); ++i)
            part.lines.push_back({cycle.vertices[i], cycle.vertices[(i + 1) % cycle.vertices.size()]});
    const std::vector<uint8_t> bytes = io::save_gltf_scene({part}, io::format_from_path(path) == io::Format::Glb);
    io::write_file(path, bytes.data(), bytes.size());
}

int run_decompose(const Args& arguments) {
    Args args = arguments;
    const MeshOptions mesh_options = take_mesh_options(args);
    const std::string out = take_option(args, "-o");
    const std::string markers_text = take_option(args, "--markers");
    const std::string order_text = take_option(args, "--order");
    const std::string handle_order_text = take_option(args, "--handle-order");
    const std::string glb_path = take_option(args, "--glb");
    const std::string mesh_path = take_option(args, "--mesh");
    const std::string guides_path = take_option(args, "--guides");
    reject_unknown_options(args);
    if (args.size() != 1) fail(SMAP_ERROR_INVALID_ARGUMENT, "expected one mesh, got " + std::to_string(args.size()));
    if (out.empty()) fail(SMAP_ERROR_INVALID_ARGUMENT, "missing -o DEC.json");
    if (!glb_path.empty()) io::format_from_path(glb_path);
    if (!mesh_path.empty()) io::format_from_path(mesh_path);
    pants::DecompositionOptions o;
    if (!markers_text.empty()) o.markers = parse_int_list_option(markers_text, "--markers", 0, kMaxInt);
    if (!order_text.empty()) o.order = parse_int_list_option(order_text, "--order", 0, kMaxInt);
    if (!handle_order_text.empty())
        o.handle_order = parse_int_list_option(handle_order_text, "--handle-order", 0, kMaxInt);
    const Mesh input = load_valid_mesh(args[0], mesh_options);
    if (!guides_path.empty()) o.guides = read_guides(guides_path, input);
    ProgressBar bar("pants");
    const pants::PantsDecomposition d = pants::decompose_into_pants(input, o, Progress(&ProgressBar::callback, &bar));
    Json report;
    report["input"] = args[0];
    report.update(Json(pants::decomposition_json(d, /*face_labels=*/true)));
    write_json(report, out);
    if (!glb_path.empty()) write_pants_glb(d, glb_path);
    if (!mesh_path.empty()) io::save_mesh(d.mesh, mesh_path);
    std::printf("decompose %s -> %s: %zu pants, %zu cycles, %d edges split\n", args[0].c_str(), out.c_str(),
                d.pants.size(), d.cycles.size(), d.dangerous_splits + d.room_splits);
    return 0;
}

const Registrar decompose_command({
    "decompose",
    std::string(
        "decompose MESH --markers V,V,... [--order I,J,...] [--handle-order I,J,...] [--guides G.json] -o DEC.json "
        "[--glb PANTS.glb] [--mesh MESH.obj] ") +
        kMeshOptionsUsage,
    "cut a surface into pairs of pants: its handles, then at feature points (markers)",
    run_decompose,
});

}  // namespace

}  // namespace smap::cli
