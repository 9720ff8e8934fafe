// smap info FILE [--json] [--repair]: counts, topology, attributes and every validation problem.
//
// A valid mesh gets its topology from the half-edge Connectivity. An invalid one still gets
// what its faces determine without a manifold structure (edge count, components, Euler
// characteristic, and orientability while every edge has at most two faces), so the report
// helps to find out what is wrong with a file rather than just refusing it. What loading
// reported comes first ("load" lines; "warnings" and "welding" in JSON): warnings such as an
// OBJ's missing material library, and for glTF how many of the file's vertices were welded and
// which were kept apart because welding them would make the surface non-manifold.
#include "commands.h"
#include "json_report.h"
#include "mesh_input.h"

#include "core/error.h"
#include "io/io.h"
#include "mesh/geometry.h"
#include "mesh/repair.h"
#include "mesh/topology_summary.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <optional>
#include <utility>

namespace smap::cli {

namespace {

// Topology as far as it is defined; absent values could not be determined for this input (a
// refused input has only the raw counts).
struct InfoTopology : RawTopology {
    std::optional<int> boundary_loops;
    std::optional<long> genus;  // of a connected orientable surface
};

InfoTopology topology_of_valid(const Mesh& mesh) {
    const Connectivity connectivity(mesh);
    const TopologySummary s = summarize_topology(mesh, connectivity);
    InfoTopology t;
    t.referenced_vertices = s.vertex_count;
    t.edges = s.edge_count;
    t.components = s.component_count;
    t.euler_characteristic = s.euler_characteristic;
    t.boundary_loops = s.boundary_loop_count;
    if (s.component_count == 1) t.genus = s.genus;
    t.orientable = s.orientable;
    return t;
}

InfoTopology topology_of_invalid(const Mesh& mesh) {
    InfoTopology t;
    static_cast<RawTopology&>(t) = summarize_raw_topology(mesh);
    return t;
}

bool has_status(const std::vector<Problem>& problems, smap_status status) {
    return std::any_of(problems.begin(), problems.end(), [&](const Problem& p) { return p.status == status; });
}

std::vector<std::string> split_lines(const std::string& text) {
    std::vector<std::string> lines;
    size_t start = 0;
    while (start < text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        if (end > start) lines.push_back(text.substr(start, end - start));
        start = end + 1;
    }
    return lines;
}

std::string yes_no(bool b) { return b ? "yes" : "no"; }

template <class T>
Json optional_json(const std::optional<T>& v) {
    return v ? Json(*v) : Json(nullptr);
}

void print_vec3(const Vec3& v) { std::printf("[%.9g, %.9g, %.9g]", v.x(), v.y(), v.z()); }

struct InfoRequest {
    std::string path;
    bool json = false;
    size_t max_problems = 0;
    MeshOptions options;
};

InfoRequest parse_info_request(const Args& arguments) {
    Args args = arguments;
    InfoRequest request;
    request.json = take_flag(args, "--json");
    const std::string max_text = take_option(args, "--max-problems", "0");
    request.options = take_mesh_options(args);
    reject_unknown_options(args);
    if (args.size() != 1) fail(SMAP_ERROR_INVALID_ARGUMENT,
             "expected one FILE, got " + std::to_string(args.size()) + " (usage: smap info FILE [--json] [--repair])");
    char* end = nullptr;
    const long max_value = std::strtol(max_text.c_str(), &end, 10);
    if (end == max_text.c_str() || *end != '\0' || max_value < 0)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "--max-problems must be an integer >= 0, got '" + max_text + "'");
    request.max_problems = max_value == 0 ? std::numeric_limits<size_t>::max() : size_t(max_value);
    request.path = args[0];
    return request;
}

// What info reports about a file it could read.
struct InfoFindings {
    Mesh mesh;
    io::LoadReport load;
    std::vector<std::string> repairs;
    std::vector<Problem> problems;  // empty for a valid mesh
    std::optional<InfoTopology> topology;
};

// A file that cannot be read still gets a report (with the format when its name gives one),
// so a script reading --json output never has to parse stderr.
int report_unreadable(const InfoRequest& request, const std::optional<std::string>& format, const Error& e) {
    if (request.json) {
        Json report;
        report["file"] = request.path;
        if (format) report["format"] = *format;
        report["valid"] = false;
        report["problems"] = Json::array({problem_json(e.status(), e.what())});
        write_json(report);
    }
    const std::string message = e.what();
    if (message.find(request.path) == std::string::npos)
        std::fprintf(stderr, "smap info: %s: %s\n", request.path.c_str(), message.c_str());
    else
        std::fprintf(stderr, "smap info: %s\n", message.c_str());
    return 1;
}

// Repairs as asked, then validates what is left; a repair that fails is a problem, not an error.
void repair_and_validate(const MeshOptions& options, size_t max_problems, InfoFindings& found) {
    std::optional<Problem> repair_failure;
    if (options.repair != 0) {
        try {
            std::string repair_text;
            found.mesh = repair_mesh(found.mesh, options, &repair_text);
            found.repairs = split_lines(repair_text);
        } catch (const Error& e) {
            // The mesh stays as loaded; validation below reports what the repair could not fix.
            repair_failure = Problem{e.status(), std::string("repair failed: ") + e.what()};
        }
    }
    found.problems = validate(found.mesh, options, max_problems);
    // A repair that failed for a reason validation states anyway is not listed twice.
    if (repair_failure && !has_status(found.problems, repair_failure->status))
        found.problems.insert(found.problems.begin(), *repair_failure);
    if (found.problems.empty())
        found.topology = topology_of_valid(found.mesh);
    else if (!found.mesh.faces.empty() && !has_status(found.problems, SMAP_ERROR_INDEX_OUT_OF_RANGE))
        found.topology = topology_of_invalid(found.mesh);
}

void add_topology_json(Json& report, const std::optional<InfoTopology>& topology, int vertex_count) {
    if (!topology) {
        for (const char* key : {"referenced_vertices", "unreferenced_vertices", "edges", "components", "boundary_loops",
                                "euler_characteristic", "genus", "orientable"})
            report[key] = nullptr;
        return;
    }
    report["referenced_vertices"] = topology->referenced_vertices;
    report["unreferenced_vertices"] = vertex_count - topology->referenced_vertices;
    report["edges"] = topology->edges;
    report["components"] = topology->components;
    report["boundary_loops"] = optional_json(topology->boundary_loops);
    report["euler_characteristic"] = topology->euler_characteristic;
    report["genus"] = optional_json(topology->genus);
    report["orientable"] = optional_json(topology->orientable);
}

Json texture_json(const Image* texture) {
    if (!texture) return nullptr;
    Json t;
    t["mime_type"] = texture->mime_type;
    t["width"] = texture->width;
    t["height"] = texture->height;
    t["bytes"] = texture->encoded.size();
    return t;
}

// glTF: the file's own vertices, welded where the surface stays manifold; null for other formats.
Json welding_json(const io::LoadReport& load) {
    if (load.file_vertices <= 0) return nullptr;
    Json welding;
    welding["file_vertices"] = load.file_vertices;
    welding["welded_vertices"] = load.welded_vertices;
    welding["kept_apart_positions"] = load.kept_apart.size();
    welding["kept_apart"] = load.kept_apart;
    return welding;
}

void print_info_json(const InfoRequest& request, const std::string& format, const InfoFindings& found) {
    const Mesh& mesh = found.mesh;
    Json report;
    report["file"] = request.path;
    report["format"] = format;
    report["valid"] = found.problems.empty();
    report["vertices"] = mesh.vertex_count();
    report["faces"] = mesh.face_count();
    add_topology_json(report, found.topology, mesh.vertex_count());
    report["has_uvs"] = mesh.uvs() != nullptr;
    report["has_texture"] = mesh.base_color_texture != nullptr;
    report["texture"] = texture_json(mesh.base_color_texture.get());
    report["bounding_box"] = mesh.positions.empty() ? Json(nullptr) : bounding_box_json(bounding_box(mesh));
    report["warnings"] = found.load.warnings;
    report["welding"] = welding_json(found.load);
    report["repairs"] = found.repairs;
    report["problems"] = problems_json(found.problems);
    write_json(report);
}

void print_topology_text(const InfoTopology& topology, bool valid) {
    // Values an invalid mesh leaves open are shown as such rather than left out.
    const char* open = valid ? "" : "undetermined (invalid mesh)";
    std::printf("components            %d\n", topology.components);
    if (topology.boundary_loops)
        std::printf("boundary loops        %d\n", *topology.boundary_loops);
    else
        std::printf("boundary loops        %s\n", open);
    std::printf("euler characteristic  %ld\n", topology.euler_characteristic);
    if (topology.genus)
        std::printf("genus                 %ld\n", *topology.genus);
    else if (valid)
        std::printf("genus                 undefined for %d components\n", topology.components);
    else
        std::printf("genus                 %s\n", open);
    if (topology.orientable)
        std::printf("orientable            %s\n", yes_no(*topology.orientable).c_str());
    else
        std::printf("orientable            undetermined (an edge has more than two faces)\n");
}

void print_attributes_text(const Mesh& mesh) {
    std::printf("uvs                   %s\n", yes_no(mesh.uvs() != nullptr).c_str());
    const Image* texture = mesh.base_color_texture.get();
    if (texture && texture->width > 0)
        std::printf("texture               %s %dx%d, %zu bytes\n", texture->mime_type.c_str(), texture->width,
                    texture->height, texture->encoded.size());
    else if (texture)
        std::printf("texture               %s, %zu bytes\n", texture->mime_type.c_str(), texture->encoded.size());
    else
        std::printf("texture               no\n");
    if (!mesh.positions.empty()) {
        const BoundingBox box = bounding_box(mesh);
        std::printf("bounding box          ");
        print_vec3(box.min);
        std::printf(" .. ");
        print_vec3(box.max);
        std::printf(", diagonal %.9g\n", box.diagonal());
    }
}

void print_info_text(const InfoRequest& request, const std::string& format, const InfoFindings& found) {
    const Mesh& mesh = found.mesh;
    const std::optional<InfoTopology>& topology = found.topology;
    const bool valid = found.problems.empty();
    std::printf("file                  %s\n", request.path.c_str());
    std::printf("format                %s\n", format.c_str());
    for (const std::string& line : io::load_report_lines(found.load))
        std::printf("load                  %s\n", line.c_str());
    std::printf("vertices              %d", mesh.vertex_count());
    if (topology && topology->referenced_vertices != mesh.vertex_count())
        std::printf(" (%d unreferenced)", mesh.vertex_count() - topology->referenced_vertices);
    std::printf("\n");
    if (topology) std::printf("edges                 %d\n", topology->edges);
    std::printf("faces                 %d\n", mesh.face_count());
    if (topology) print_topology_text(*topology, valid);
    print_attributes_text(mesh);
    for (const std::string& line : found.repairs) std::printf("repair                %s\n", line.c_str());
    std::printf("valid                 %s\n", yes_no(valid).c_str());
    if (!valid) {
        std::printf("problems              %zu\n", found.problems.size());
        for (const Problem& p : found.problems)
            std::printf("  %s: %s\n", smap_status_string(p.status), p.message.c_str());
    }
}

int run_info(const Args& arguments) {
    const InfoRequest request = parse_info_request(arguments);
    InfoFindings found;
    std::optional<std::string> format;
    try {
        format = io::format_name(io::format_from_path(request.path));
        found.mesh = io::load_mesh(request.path, {}, &found.load);
    } catch (const Error& e) {
        return report_unreadable(request, format, e);
    }
    repair_and_validate(request.options, request.max_problems, found);
    if (request.json)
        print_info_json(request, *format, found);
    else
        print_info_text(request, *format, found);
    std::fflush(stdout);

    const std::vector<Problem>& problems = found.problems;
    if (!problems.empty()) {
        std::fprintf(stderr, "smap info: %s is not a valid mesh: %zu problem%s, first: %s\n", request.path.c_str(),
                     problems.size(), problems.size() == 1 ? "" : "s", problems[0].message.c_str());
        return 1;
    }
    return 0;
}

const Registrar info_command({
    "info",
    std::string("info FILE [--json] [--max-problems N] ") + kMeshOptionsUsage,
    "counts, topology, attributes and every validation problem of a mesh",
    run_info,
});

}  // namespace

}  // namespace smap::cli
