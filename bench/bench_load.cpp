// Load, validate and build connectivity of a ~1M-triangle mesh from OBJ and GLB.
//
// Target: under 1 s per million triangles natively for the whole pipeline
// (read + parse + validate + connectivity), WebAssembly under Node within 2x of native.
// The topology summary (components, boundary loops) is timed too but is not part of the total.
// Times are wall clock and CPU; the target is checked against CPU time (see bench_util.h).
//
//   bench_load [--triangles N] [--dir DIR]
//
// The mesh is a torus (genus 1, so chi = 0 and E = 3F/2 check the connectivity); the files are
// written to DIR (default: a fresh directory under /tmp) and removed afterwards.
#include "bench_util.h"

#include "core/error.h"
#include "io/io.h"
#include "mesh/connectivity.h"
#include "mesh/primitives.h"
#include "mesh/topology_summary.h"
#include "mesh/validation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

using namespace smap;
using namespace smap::bench;

namespace {

struct Options {
    double triangles = 1e6;
    std::string dir;
};

Options parse_options(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--triangles" && i + 1 < argc)
            o.triangles = std::strtod(argv[++i], nullptr);
        else if (a == "--dir" && i + 1 < argc)
            o.dir = argv[++i];
        else {
            std::fprintf(stderr, "usage: bench_load [--triangles N] [--dir DIR]\n");
            std::exit(2);
        }
    }
    if (!(o.triangles >= 100)) {
        std::fprintf(stderr, "bench_load: --triangles must be at least 100\n");
        std::exit(2);
    }
    return o;
}

// A torus with about `triangles` faces: the face count grows with the square of the
// resolution, so one small probe tells which resolution to use.
Mesh make_benchmark_torus(double triangles) {
    const int probe_resolution = 32;
    const double probe_faces = double(make_torus(1.0, 0.4, probe_resolution).face_count());
    const int resolution = std::max(3, int(std::lround(probe_resolution * std::sqrt(triangles / probe_faces))));
    return make_torus(1.0, 0.4, resolution);
}

std::string format_count(double n) {
    char text[64];
    std::snprintf(text, sizeof text, "%.0f", n);
    return text;
}

// How far the loaded mesh is from the generated one (positions may be rounded by the format).
std::string compare_meshes(const Mesh& loaded, const Mesh& original) {
    if (loaded.vertex_count() != original.vertex_count() || loaded.face_count() != original.face_count())
        return "SIZE MISMATCH V " + std::to_string(loaded.vertex_count()) + " F " + std::to_string(loaded.face_count());
    if (loaded.faces != original.faces) return "FACE ORDER DIFFERS";
    double worst = 0.0;
    for (size_t v = 0; v < loaded.positions.size(); ++v)
        worst = std::max(worst, (loaded.positions[v] - original.positions[v]).lpNorm<Eigen::Infinity>());
    char text[64];
    std::snprintf(text, sizeof text, "same V,F order; max |dx| %.1e", worst);
    return text;
}

}  // namespace

int main(int argc, char** argv) {
    const Options options = parse_options(argc, argv);
    std::string dir = options.dir;
    bool own_dir = false;
    if (dir.empty()) {
        char pattern[] = "/tmp/smap-bench-load-XXXXXX";
        if (!mkdtemp(pattern)) {
            std::perror("bench_load: mkdtemp");
            return 1;
        }
        dir = pattern;
        own_dir = true;
    }

    try {
        Table table("load", "triangles", "cpu s per Mtri (target < 1)");
        const double baseline_mb = current_memory_mb();
        double mtri = 1.0;
        auto row = [&](const std::string& key, const std::string& input, const Measurement& m, std::string quality) {
            table.add({key, input, mtri * 1e6, m.seconds, m.cpu_seconds, m.memory_mb, std::move(quality),
                       m.cpu_seconds / mtri});
        };

        Mesh original;
        const Measurement generated = measure([&] { original = make_benchmark_torus(options.triangles); });
        mtri = original.face_count() / 1e6;
        row("generate", "generate torus", generated,
            "V " + format_count(original.vertex_count()) + " F " + format_count(original.face_count()));

        const std::string stem = dir + "/bench_torus";
        for (const std::string ext : {"obj", "glb"}) {
            const std::string path = stem + "." + ext;
            const io::Format format = io::format_from_path(path);
            const std::string name = io::format_name(format);

            const Measurement written = measure([&] { io::save_mesh(original, path); });
            struct stat info {};
            stat(path.c_str(), &info);
            char size_text[64];
            std::snprintf(size_text, sizeof size_text, "file %.1f MB", double(info.st_size) / (1024.0 * 1024.0));
            row(ext + ".write", name + " write", written, size_text);

            // The stages a caller of smap_mesh_load goes through, one at a time.
            std::vector<uint8_t> bytes;
            Mesh loaded, prepared;
            TopologySummary topology;
            const Measurement read = measure([&] { bytes = io::read_file(path); });
            const Measurement parsed = measure([&] { loaded = io::load_mesh_memory(bytes.data(), bytes.size(), format); });
            std::vector<uint8_t>().swap(bytes);
            const std::string loaded_quality = compare_meshes(loaded, original);
            const Measurement validated = measure([&] { prepared = prepare_mesh(loaded, MeshOptions{}); });
            loaded = Mesh();
            std::unique_ptr<Connectivity> connectivity;
            const Measurement connected = measure([&] { connectivity = std::make_unique<Connectivity>(prepared); });
            const Measurement summarized = measure([&] { topology = summarize_topology(prepared, *connectivity); });
            char topology_text[96];
            std::snprintf(topology_text, sizeof topology_text, "E %d (3F/2 %s), chi %ld", topology.edge_count,
                          2 * topology.edge_count == 3 * topology.face_count ? "ok" : "WRONG",
                          topology.euler_characteristic);

            row(ext + ".read", name + " read file", read, "");
            row(ext + ".parse", name + " parse", parsed, loaded_quality);
            row(ext + ".validate", name + " validate (prepare_mesh)", validated, "valid");
            row(ext + ".connectivity", name + " connectivity", connected, topology_text);
            row(ext + ".topology", name + " topology summary", summarized, "components, loops, genus");
            Measurement total;
            for (const Measurement* m : {&read, &parsed, &validated, &connected}) {
                total.seconds += m->seconds;
                total.cpu_seconds += m->cpu_seconds;
                total.memory_mb = std::max(total.memory_mb, m->memory_mb);
            }
            row(ext + ".total", name + " total load", total,
                total.cpu_seconds / mtri < 1.0 ? "meets 1 s/Mtri" : "MISSES 1 s/Mtri");
            std::remove(path.c_str());
        }
        table.print();
        std::printf("memory before the run %.1f MB; %s\n", baseline_mb,
                    reset_peak_memory() ? "memory column: peak resident set during each stage"
                                        : "memory column: wasm heap size (high-water mark of the run so far)");
    } catch (const Error& e) {
        std::fprintf(stderr, "bench_load: %s\n", e.what());
        if (own_dir) rmdir(dir.c_str());
        return 1;
    }
    if (own_dir) rmdir(dir.c_str());
    return 0;
}
