// smap loops IN --kind homology|system|handle-tunnel -o LOOPS.json [--cut DISK.obj] [--mesh MESH.obj]
// [--base-vertex V]: loops of a surface (src/topology).
//
//   homology       tree-cotree basis: 2g cycles (+ b - 1 boundary generators)
//   system         greedy system of loops meeting only at the base vertex; --cut writes the
//                  surface cut along them into one 4g-gon (sides and gluing in the JSON)
//   handle-tunnel  g handle loops and the g tunnel loops paired with them; the JSON adds
//                  linking_determinant (of tunnel_handle_linking, lk(t_i^-, h_j^+), +-1 for dual
//                  bases), simple, shortest_in_class and completed_classes
//
// The JSON lists each loop's vertex indices (first vertex repeated at the end), length and
// kind. A system of loops may refine the mesh by edge splits: then the loops index the refined
// mesh, which keeps the input's vertices first and in order; --mesh writes it (for the other
// kinds it is the input mesh). A sphere or disk gives an empty list.
#include "commands.h"
#include "json_report.h"
#include "mesh_input.h"

#include "core/error.h"
#include "io/io.h"
#include "topology/topology.h"

#include <cstdio>
#include <cstdlib>

namespace smap::cli {

namespace {

using namespace smap::topology;

Json loop_json(const std::vector<int>& loop, double length, const char* kind) {
    Json j;
    j["kind"] = kind;
    j["length"] = number_json(length);
    j["vertices"] = loop;
    return j;
}

void append_loops(Json& list, const std::vector<std::vector<int>>& loops, const std::vector<double>& lengths,
                  const char* kind) {
    for (size_t i = 0; i < loops.size(); ++i) list.push_back(loop_json(loops[i], lengths[i], kind));
}

struct LoopsRequest {
    std::string in, kind, out, cut_path, mesh_path;
    int base = -1;
    MeshOptions mesh_options;
};

LoopsRequest parse_loops_request(const Args& arguments) {
    Args args = arguments;
    LoopsRequest r;
    r.mesh_options = take_mesh_options(args);
    r.kind = take_option(args, "--kind", "system");
    r.out = take_option(args, "-o");
    r.cut_path = take_option(args, "--cut");
    r.mesh_path = take_option(args, "--mesh");
    const std::string base_text = take_option(args, "--base-vertex", "-1");
    reject_unknown_options(args);
    if (args.size() != 1) fail(SMAP_ERROR_INVALID_ARGUMENT, "expected one input file, got " + std::to_string(args.size()));
    if (r.out.empty()) fail(SMAP_ERROR_INVALID_ARGUMENT, "missing -o LOOPS.json");
    char* end = nullptr;
    const long base = std::strtol(base_text.c_str(), &end, 10);
    if (base_text.empty() || *end != '\0' || base < -1 || base > 2147483647L)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "--base-vertex needs a vertex index, got '" + base_text + "'");
    r.base = int(base);
    if (r.kind != "homology" && r.kind != "system" && r.kind != "handle-tunnel")
        fail(SMAP_ERROR_INVALID_ARGUMENT, "unknown --kind '" + r.kind + "' (homology, system, handle-tunnel)");
    if (!r.cut_path.empty() && r.kind != "system") fail(SMAP_ERROR_INVALID_ARGUMENT, "--cut needs --kind system");
    if (!r.cut_path.empty()) io::format_from_path(r.cut_path);
    if (!r.mesh_path.empty()) io::format_from_path(r.mesh_path);
    r.in = args[0];
    return r;
}

// Each kind adds its own figures to the report and returns its loops.
Json homology_loops_json(const Mesh& input, int base, const Progress& progress, Json& report) {
    HomologyOptions o;
    o.root_vertex = base;
    const HomologyBasis basis = homology_basis(input, o, progress);
    report["genus"] = basis.genus;
    report["boundary_loops"] = basis.boundary_count;
    report["base_vertex"] = basis.root_vertex;
    Json loops = Json::array();
    for (size_t i = 0; i < basis.cycles.size(); ++i)
        loops.push_back(
            loop_json(basis.cycles[i], basis.lengths[i], int(i) < basis.handle_cycle_count ? "homology" : "boundary"));
    return loops;
}

Json system_loops_json(const SystemOfLoops& system, Json& report) {
    report["genus"] = system.genus;
    report["base_vertex"] = system.base_vertex;
    report["split_vertices"] = system.split_count;
    Json loops = Json::array();
    append_loops(loops, system.loops, system.lengths, "system");
    return loops;
}

Json handle_tunnel_loops_json(const Mesh& input, const Progress& progress, Json& report) {
    const HandleTunnelLoops ht = handle_tunnel_loops(input, {}, progress);
    report["genus"] = ht.genus;
    report["paired"] = ht.paired;
    // |det| = 1 is what makes the handles and tunnels dual bases; a script checks it here.
    report["linking_determinant"] = ht.linking_determinant;
    report["tunnel_handle_linking"] = ht.tunnel_handle_linking;
    report["simple"] = ht.simple;
    report["shortest_in_class"] = ht.shortest;
    report["completed_classes"] = ht.completed_classes;
    Json loops = Json::array();
    append_loops(loops, ht.handles, ht.handle_lengths, "handle");
    append_loops(loops, ht.tunnels, ht.tunnel_lengths, "tunnel");
    return loops;
}

// Writes the disk to `path` and returns its report entry: the polygon's sides and their gluing.
Json write_cut(const SystemOfLoops& system, const std::string& path, const Progress& progress) {
    if (system.loops.empty())
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "--cut: the surface has genus 0, there are no loops to cut along");
    const DiskCut cut = cut_to_disk(system, progress);
    io::save_mesh(cut.disk, path);
    Json c;
    c["path"] = path;
    c["vertices"] = cut.disk.vertex_count();
    c["disk_to_surface"] = cut.disk_to_surface;
    c["boundary"] = cut.boundary;
    c["corners"] = cut.corners;
    Json sides = Json::array();
    for (size_t s = 0; s < cut.corners.size(); ++s) {
        Json side;
        side["partner"] = cut.side_partner[s];
        side["loop"] = cut.side_loop[s];
        side["sign"] = cut.side_sign[s];
        sides.push_back(side);
    }
    c["sides"] = sides;
    return c;
}

int run_loops(const Args& arguments) {
    const LoopsRequest r = parse_loops_request(arguments);
    const Mesh input = load_valid_mesh(r.in, r.mesh_options);

    ProgressBar bar("loops");
    const Progress progress(&ProgressBar::callback, &bar);
    Json report;
    report["input"] = r.in;
    report["kind"] = r.kind;
    report["vertices"] = input.vertex_count();
    report["faces"] = input.face_count();
    Json loops;
    // Only a system of loops may refine the mesh by edge splits.
    const Mesh* loop_mesh = &input;
    SystemOfLoops system;
    if (r.kind == "homology") {
        loops = homology_loops_json(input, r.base, progress, report);
    } else if (r.kind == "system") {
        LoopOptions o;
        o.base_vertex = r.base;
        system = system_of_loops(input, o, progress.sub(0.0, r.cut_path.empty() ? 1.0 : 0.8));
        loop_mesh = &system.mesh;
        loops = system_loops_json(system, report);
    } else {
        loops = handle_tunnel_loops_json(input, progress, report);
    }
    report["mesh_vertices"] = loop_mesh->vertex_count();
    report["mesh_faces"] = loop_mesh->face_count();
    report["loop_count"] = loops.size();
    report["loops"] = loops;
    if (!r.cut_path.empty()) report["cut"] = write_cut(system, r.cut_path, progress.sub(0.8, 1.0));
    if (!r.mesh_path.empty()) io::save_mesh(*loop_mesh, r.mesh_path);
    write_json(report, r.out);
    std::printf("loops %s -> %s: %s, genus %d, %zu loops\n", r.in.c_str(), r.out.c_str(), r.kind.c_str(),
                report["genus"].get<int>(), loops.size());
    return 0;
}

const Registrar loops_command({
    "loops",
    std::string("loops IN --kind homology|system|handle-tunnel -o LOOPS.json [--cut DISK.obj] [--mesh MESH.obj] "
                "[--base-vertex V] ") + kMeshOptionsUsage,
    "homology basis, system of loops (cut to a 4g-gon) or handle and tunnel loops, as vertex index lists",
    run_loops,
});

}  // namespace

}  // namespace smap::cli
