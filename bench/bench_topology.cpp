// Topology benchmarks:
//  - system of loops plus cut to disk on a 100k-vertex genus-3 surface (target < 1 s);
//  - handle and tunnel loops on a 50k-vertex genus-4 surface (target < 3 s);
//  - shortest cycle homotopic to a boundary on a 50k-vertex tube with a narrow waist;
//  - handle and tunnel loops on the corpus meshes of genus >= 1 in ../shared/meshes
//    (3holes, fertility, rocker-arm; skipped when absent) and on a trefoil tube, whose tunnel
//    class (the Seifert longitude) no sampled loop has: time against 1 s, loop lengths, the
//    tunnel-by-handle linking determinant (must be +-1) and the classes built algebraically.
// WebAssembly should stay within 2x of native. Ratios are CPU time over the target.
//
//   bench_topology [--scale S] [--corpus DIR]   (vertex counts times S; 1 gives the issue's
//                                               sizes; DIR defaults to ../shared/meshes)
//
// Quality: loop counts and lengths; for the system of loops the ratio of its total length to
// the raw greedy loops (which share segments; the separated loops can only be longer) and the
// splits the separation needed; for the waist its length over the analytic circumference and
// the vertices the divide and conquer settled over k * n (one full search per slice point).
#include "bench_util.h"

#include "io/io.h"
#include "mesh/primitives.h"
#include "topology/topology.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numeric>
#include <string>

#ifndef SMAP_SOURCE_DIR
#define SMAP_SOURCE_DIR "."
#endif

using namespace smap;
using namespace smap::bench;
using namespace smap::topology;

int main(int argc, char** argv) {
    double scale = 1.0;
    std::string corpus = std::string(SMAP_SOURCE_DIR) + "/../shared/meshes";
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--scale" && i + 1 < argc)
            scale = std::strtod(argv[++i], nullptr);
        else if (a == "--corpus" && i + 1 < argc)
            corpus = argv[++i];
        else {
            std::fprintf(stderr, "usage: bench_topology [--scale S] [--corpus DIR]\n");
            return 2;
        }
    }
    if (!(scale > 0.0 && scale <= 10.0)) {
        std::fprintf(stderr, "bench_topology: --scale must be in (0, 10]\n");
        return 2;
    }
    // make_genus_surface: resolution 265 gives 102k vertices at genus 3, 163 about 50k at genus 4.
    const int resolution = std::max(30, int(std::lround(265.0 * std::sqrt(scale))));
    Table table("topology", "vertices", "time/target");
    auto add = [&](const std::string& key, const std::string& input, double size, const Measurement& t, double target,
                   const std::string& q) {
        Row row = measured_row(key, input, size, t, q);
        row.ratio = t.cpu_seconds / target;
        table.add(row);
    };

    const Mesh genus3 = make_genus_surface(3, resolution);
    {
        LoopOptions raw;
        raw.separate_loops = false;
        SystemOfLoops greedy;
        const Measurement tg = measure([&] { greedy = system_of_loops(genus3, raw); });
        const double greedy_total = std::accumulate(greedy.lengths.begin(), greedy.lengths.end(), 0.0);
        char q[160];
        std::snprintf(q, sizeof q, "%zu loops, total %.3f", greedy.loops.size(), greedy_total);
        add("loops.greedy", "greedy loops (shared), g=3", genus3.vertex_count(), tg, 1.0, q);

        SystemOfLoops system;
        DiskCut cut;
        const Measurement tl = measure([&] { system = system_of_loops(genus3); });
        const Measurement tc = measure([&] { cut = cut_to_disk(system); });
        const double total = std::accumulate(system.lengths.begin(), system.lengths.end(), 0.0);
        std::snprintf(q, sizeof q, "%zu loops, total %.3f (x%.3f), %d splits", system.loops.size(), total,
                      total / greedy_total, system.split_count);
        add("loops.system", "system of loops, g=3", genus3.vertex_count(), tl, 1.0, q);
        std::snprintf(q, sizeof q, "%zu corners, %d boundary vertices", cut.corners.size(), int(cut.boundary.size()));
        add("loops.cut", "cut to disk, g=3", system.mesh.vertex_count(), tc, 1.0, q);
        Measurement both = tl;
        both.seconds += tc.seconds;
        both.cpu_seconds += tc.cpu_seconds;
        both.memory_mb = std::max(tl.memory_mb, tc.memory_mb);
        add("loops.system_and_cut", "system of loops + cut, g=3", genus3.vertex_count(), both, 1.0, "target < 1 s");
    }
    {
        const Mesh genus4 = make_genus_surface(4, std::max(30, int(std::lround(163.0 * std::sqrt(scale)))));
        HandleTunnelLoops loops;
        const Measurement t = measure([&] { loops = handle_tunnel_loops(genus4); });
        double handles = 0, tunnels = 0;
        for (double l : loops.handle_lengths) handles += l;
        for (double l : loops.tunnel_lengths) tunnels += l;
        char q[160];
        std::snprintf(q, sizeof q, "%zu+%zu loops, mean %.3f / %.3f%s", loops.handles.size(), loops.tunnels.size(),
                      handles / double(loops.genus), tunnels / double(loops.genus), loops.paired ? "" : " UNPAIRED");
        add("loops.handle_tunnel", "handle + tunnel loops, g=4", genus4.vertex_count(), t, 3.0, q);
    }
    {
        // Real meshes and a knotted tube: lengths of every loop, the determinant that makes them dual bases.
        auto handle_tunnel_row = [&](const std::string& key, const std::string& input, const Mesh& mesh) {
            HandleTunnelLoops loops;
            const Measurement t = measure([&] { loops = handle_tunnel_loops(mesh); });
            std::string q = "det " + std::to_string(loops.linking_determinant) + ", h";
            char number[32];
            for (double l : loops.handle_lengths) {
                std::snprintf(number, sizeof number, " %.3g", l);
                q += number;
            }
            q += ", t";
            for (double l : loops.tunnel_lengths) {
                std::snprintf(number, sizeof number, " %.3g", l);
                q += number;
            }
            q += ", " + std::to_string(loops.completed_classes) + " completed";
            if (!loops.simple) q += " NOT SIMPLE";
            add(key, input, mesh.vertex_count(), t, 1.0, q);
        };
        for (const char* name : {"rocker-arm.obj", "3holes.off", "fertility.off"}) {
            const std::string path = corpus + "/" + name;
            if (!std::ifstream(path).good()) {
                std::fprintf(stderr, "bench_topology: %s absent, row skipped\n", path.c_str());
                continue;
            }
            handle_tunnel_row(std::string("loops.ht.") + name, std::string("handle + tunnel, ") + name, io::load_mesh(path));
        }
        handle_tunnel_row("loops.ht.trefoil", "handle + tunnel, trefoil tube",
                          make_trefoil_tube(0.35, std::max(60, int(std::lround(240.0 * std::sqrt(scale))))));
    }
    {
        // A tube of radius 1, z in [0, 4], pinched to radius 0.5 at z = 2 (circumference pi).
        const int ring = std::max(24, int(std::lround(std::sqrt(scale * 5e4 / 0.735))));
        Mesh tube = make_cylinder(1.0, 4.0, ring);
        for (Vec3& p : tube.positions) {
            const double r = 1.0 - 0.5 * std::exp(-std::pow((p.z() - 2.0) / 0.4, 2.0));
            p.x() *= r;
            p.y() *= r;
        }
        const Connectivity c(tube);
        int bottom = 0;
        const auto boundary = c.boundary_vertex_loops();
        if (tube.positions[size_t(boundary[1][0])].z() < tube.positions[size_t(boundary[0][0])].z()) bottom = 1;
        HomotopicCycle w;
        const Measurement t = measure([&] { w = shortest_cycle_homotopic_to_boundary(tube, bottom); });
        char q[160];
        std::snprintf(q, sizeof q, "waist %.4f (x%.4f of pi), k=%d, settled %.2f k*n", w.length, w.length / 3.14159265358979,
                      w.slice_points, double(w.settled_vertices) / (double(w.slice_points) * tube.vertex_count()));
        add("cycle.waist", "shortest homotopic cycle, tube", tube.vertex_count(), t, 1.0, q);
    }
    table.print();
    return 0;
}
