// smap benchmarks: timing, peak memory, and the one table every benchmark prints.
//
// Each benchmark prints a human table (input, size, time, memory, quality, ratio) and, per
// row, one machine-readable line
//   BENCH bench=load platform=native row=obj.parse size=1000000 seconds=0.41 cpu_seconds=0.40 ...
// so that bench/run_benchmarks.sh can pair the native and the WebAssembly run row by row.
//
// Time: wall-clock and CPU time of the process. The machines we run on are often shared, and
// there wall time measures the other jobs as much as ours; CPU time (getrusage natively,
// process.cpuUsage() under Node) does not, so targets are checked against it. Include this
// header from one source file per benchmark program (it defines a JavaScript import under
// Emscripten).
//
// Memory: natively the process's peak resident set (VmHWM in /proc/self/status), reset before
// each stage where the kernel allows it (writing 5 to /proc/self/clear_refs), so a row shows the
// peak reached while that stage ran. Under Emscripten the wasm heap size, which only grows, is
// the high-water mark of the linear memory the module needed.
#pragma once

#include "mesh/connectivity.h"
#include "mesh/editing.h"
#include "mesh/mesh.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#ifdef __EMSCRIPTEN__
#include <emscripten/em_js.h>
#include <emscripten/heap.h>
#include <malloc.h>
#else
#include <sys/resource.h>
#endif

namespace smap::bench {

#ifdef __EMSCRIPTEN__
// CPU time of the Node process (all its threads, as getrusage counts them natively).
EM_JS(double, smap_bench_node_cpu_seconds, (), {
    if (typeof process !== "undefined" && process.cpuUsage) {
        const u = process.cpuUsage();
        return (u.user + u.system) / 1e6;
    }
    return performance.now() / 1000;
});
#endif

// CPU seconds used by this process so far (user + system).
inline double process_cpu_seconds() {
#ifdef __EMSCRIPTEN__
    return smap_bench_node_cpu_seconds();
#else
    rusage usage {};
    getrusage(RUSAGE_SELF, &usage);
    return double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
           1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
#endif
}

class Timer {
public:
    Timer() { restart(); }
    void restart() {
        start_ = std::chrono::steady_clock::now();
        cpu_start_ = process_cpu_seconds();
    }
    double seconds() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    double cpu_seconds() const { return process_cpu_seconds() - cpu_start_; }

private:
    std::chrono::steady_clock::time_point start_;
    double cpu_start_ = 0;
};

inline const char* platform_name() {
#if defined(__EMSCRIPTEN_PTHREADS__)
    return "wasm-mt";  // the SMAP_WASM_THREADS build: its rows must not pass for the default one's
#elif defined(__EMSCRIPTEN__)
    return "wasm";
#else
    return "native";
#endif
}

#ifndef __EMSCRIPTEN__
// A "Vm...: 1234 kB" field of /proc/self/status in MiB; NaN if unavailable.
inline double proc_status_mb(const char* field) {
    std::ifstream status("/proc/self/status");
    std::string line;
    const std::string key = std::string(field) + ":";
    while (std::getline(status, line))
        if (line.compare(0, key.size(), key) == 0) return std::strtod(line.c_str() + key.size(), nullptr) / 1024.0;
    return std::nan("");
}
#endif

// Starts a new peak-memory window; returns false if the platform keeps one peak per process.
inline bool reset_peak_memory() {
#ifdef __EMSCRIPTEN__
    return false;
#else
    std::ofstream clear("/proc/self/clear_refs");
    clear << "5";
    clear.flush();
    return bool(clear);
#endif
}

// Peak memory (MiB) since start or the last successful reset_peak_memory.
inline double peak_memory_mb() {
#ifdef __EMSCRIPTEN__
    return double(emscripten_get_heap_size()) / (1024.0 * 1024.0);
#else
    return proc_status_mb("VmHWM");
#endif
}

// Memory in use now (MiB): resident set natively, allocated heap bytes under Emscripten.
inline double current_memory_mb() {
#ifdef __EMSCRIPTEN__
    return double(mallinfo().uordblks) / (1024.0 * 1024.0);
#else
    return proc_status_mb("VmRSS");
#endif
}

struct Row {
    std::string key;       // stable identifier for pairing runs: "obj.parse"
    std::string input;     // what was measured, for people: "OBJ parse"
    double size = 0;       // problem size in `unit`s (e.g. triangles)
    double seconds = 0;    // wall clock
    double cpu_seconds = 0;
    double memory_mb = std::nan("");
    std::string quality;   // correctness or accuracy figure of the result, as text
    double ratio = std::nan("");  // against the table's baseline (see Table::ratio_label)
};

class Table {
public:
    // bench: the benchmark's name; unit: what `size` counts; ratio_label: what `ratio` means.
    Table(std::string bench, std::string unit, std::string ratio_label)
        : bench_(std::move(bench)), unit_(std::move(unit)), ratio_label_(std::move(ratio_label)) {}

    void add(Row row) {
        print_machine_line(row);
        rows_.push_back(std::move(row));
    }

    void print() const {
        std::printf("\n%s benchmark (%s)\n", bench_.c_str(), platform_name());
        std::printf("%-28s %14s %10s %10s %11s  %-34s %s\n", "input", ("size (" + unit_ + ")").c_str(), "wall (s)",
                    "cpu (s)", "memory (MB)", "quality", ratio_label_.c_str());
        for (const Row& r : rows_) {
            std::printf("%-28s %14.0f %10.4f %10.4f %11.1f  %-34s ", r.input.c_str(), r.size, r.seconds, r.cpu_seconds,
                        r.memory_mb, r.quality.c_str());
            if (std::isfinite(r.ratio))
                std::printf("%.3f\n", r.ratio);
            else
                std::printf("-\n");
        }
        std::fflush(stdout);
    }

private:
    void print_machine_line(const Row& r) const {
        std::printf("BENCH bench=%s platform=%s row=%s size=%.0f seconds=%.6f cpu_seconds=%.6f memory_mb=%.2f ratio=%.6f\n",
                    bench_.c_str(), platform_name(), r.key.c_str(), r.size, r.seconds, r.cpu_seconds, r.memory_mb,
                    r.ratio);
        std::fflush(stdout);
    }

    std::string bench_;
    std::string unit_;
    std::string ratio_label_;
    std::vector<Row> rows_;
};

struct Measurement {
    double seconds = 0;      // wall clock
    double cpu_seconds = 0;
    double memory_mb = 0;    // peak during the run
};

// A row of what `m` measured.
inline Row measured_row(const std::string& key, const std::string& input, double size, const Measurement& m,
                        const std::string& quality = {}) {
    Row row;
    row.key = key;
    row.input = input;
    row.size = size;
    row.seconds = m.seconds;
    row.cpu_seconds = m.cpu_seconds;
    row.memory_mb = m.memory_mb;
    row.quality = quality;
    return row;
}

// Runs fn in a fresh peak-memory window.
template <class F>
Measurement measure(F&& fn) {
    reset_peak_memory();
    Timer timer;
    fn();
    Measurement m;
    m.seconds = timer.seconds();
    m.cpu_seconds = timer.cpu_seconds();
    m.memory_mb = peak_memory_mb();
    return m;
}

// Command line of the programs whose only option is --vertices N (at least 100): returns N, or
// -1 after printing the usage to stderr.
inline double vertices_option(int argc, char** argv, const char* program, double default_vertices) {
    double vertices = default_vertices;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--vertices" && i + 1 < argc) {
            vertices = std::strtod(argv[++i], nullptr);
        } else {
            std::fprintf(stderr, "usage: %s [--vertices N]\n", program);
            return -1;
        }
    }
    if (!(vertices >= 100)) {
        std::fprintf(stderr, "%s: --vertices must be at least 100\n", program);
        return -1;
    }
    return vertices;
}

// The real-mesh corpus: ../shared/meshes beside the checkout, for the programs whose CMake
// target defines SMAP_SOURCE_DIR (bench_corpus, bench_pants, bench_scale).
#ifdef SMAP_SOURCE_DIR
inline std::string default_corpus_directory() { return std::string(SMAP_SOURCE_DIR) + "/../shared/meshes"; }
#endif

// Whether the corpus folder is there; if not, says that `program` skipped its rows.
inline bool corpus_present(const std::string& directory, const char* program) {
    std::error_code missing;
    if (std::filesystem::is_directory(directory, missing)) return true;
    std::printf("%s: %s not found, skipped\n", program, directory.c_str());
    return false;
}

// A primitive with about `vertices` vertices, for primitives whose vertex count grows with the
// square of the resolution: a probe and two corrections at the estimated size find it.
inline Mesh sized(const std::function<Mesh(int)>& make, double vertices) {
    int resolution = 40;
    Mesh m = make(resolution);
    for (int round = 0; round < 2; ++round) {
        resolution = std::max(8, int(std::lround(resolution * std::sqrt(vertices / double(m.vertex_count())))));
        m = make(resolution);
    }
    return m;
}

// The boundary of the faces whose centroids satisfy `inside`, as a vertex cycle with the region
// on its left (one region, one loop expected): the curves the signature and curve-map benchmarks
// measure.
inline std::vector<int> region_boundary(const Mesh& mesh, const std::function<bool(const Vec3&)>& inside) {
    std::vector<int> faces;
    for (int f = 0; f < mesh.face_count(); ++f) {
        const Face& t = mesh.faces[size_t(f)];
        if (inside((mesh.positions[size_t(t[0])] + mesh.positions[size_t(t[1])] + mesh.positions[size_t(t[2])]) / 3.0))
            faces.push_back(f);
    }
    const SubMesh sub = extract_faces(mesh, faces);
    const std::vector<std::vector<int>> loops = Connectivity(sub.mesh).boundary_vertex_loops();
    std::vector<int> cycle;
    for (int v : loops.at(0)) cycle.push_back(sub.vertex_to_parent[size_t(v)]);
    return cycle;
}

}  // namespace smap::bench
