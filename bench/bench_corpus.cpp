// The real-mesh corpus (../shared/meshes): per operation, time, mean D' and flips on the five
// largest valid meshes of the kind it takes.
//
//   bench_corpus [--corpus DIR] [--count N]
//
// Operations: disk map (one boundary loop), annulus map (two), sphere map (closed genus 0),
// uniformization (closed genus >= 1: Newton iterations, Delaunay flips, vertices added by the
// loops' splits and the refinement) and handle and tunnel loops (closed genus >= 1). D' and
// flips are those of the map onto its domain (conformal/distortion.h); for the uniformization,
// of the fundamental domain's layout, whose triangles are straight in the plane or the
// Poincare disk (a conformal model, so D' is still the angle distortion of small triangles).
// Invalid files are listed and left out; the corpus stage of scripts/test.sh judges them.
//
// For reference (on this machine): libigl's LSCM, mean D' 1.036 to 1.072 on real disks
// of 2k to 13k vertices in 22 to 117 ms; BFF's sphere map flips 2 to 1219 triangles on real
// closed meshes. With no corpus (a clone outside CI) the program says so and exits 0.
#include "bench_util.h"

#include "conformal/conformal.h"
#include "core/error.h"
#include "io/io.h"
#include "mesh/connectivity.h"
#include "mesh/topology_summary.h"
#include "mesh/validation.h"
#include "topology/topology.h"
#include "uniformization/uniformization.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

using namespace smap;
using namespace smap::bench;

namespace {

struct CorpusMesh {
    std::string name;
    Mesh mesh;
    TopologySummary topology;
};

// Every file of `dir` that loads as a valid mesh of one component, largest first.
std::vector<CorpusMesh> load_corpus(const std::string& dir) {
    std::vector<std::string> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        const std::string ext = entry.path().extension().string();
        if (ext == ".obj" || ext == ".off" || ext == ".ply" || ext == ".gltf" || ext == ".glb") files.push_back(name);
    }
    std::sort(files.begin(), files.end());
    std::vector<CorpusMesh> meshes;
    for (const std::string& name : files) {
        try {
            CorpusMesh m;
            m.name = name;
            m.mesh = prepare_mesh(io::load_mesh(dir + "/" + name), MeshOptions{});
            m.topology = summarize_topology(m.mesh, Connectivity(m.mesh));
            if (m.topology.component_count != 1) {
                std::printf("skipped %s: %d components\n", name.c_str(), m.topology.component_count);
                continue;
            }
            meshes.push_back(std::move(m));
        } catch (const Error& e) {
            std::printf("skipped %s: %s\n", name.c_str(), e.what());
        }
    }
    std::stable_sort(meshes.begin(), meshes.end(), [](const CorpusMesh& a, const CorpusMesh& b) {
        return a.mesh.vertex_count() > b.mesh.vertex_count();
    });
    return meshes;
}

std::string distortion_quality(const conformal::DistortionSummary& d, const std::string& extra = "") {
    char text[160];
    std::snprintf(text, sizeof text, "D' %.4f flips %d%s%s", d.mean_dilatation, d.flipped_count,
                  d.bijective ? "" : " NOT BIJECTIVE", extra.c_str());
    return text;
}

// Whether a map result type carries a refinement: the common subdivision of the input that the
// map was drawn on where the input's own faces could not hold it bijectively.
template <class Result, class = void>
struct carries_refinement : std::false_type {};
template <class Result>
struct carries_refinement<Result, std::void_t<decltype(std::declval<Result>().refinement)>> : std::true_type {};

// D' and flips of a conformal map's image, on the mesh it indexes.
template <class Result, class Image>
std::string map_quality(const Mesh& input, const Connectivity& connectivity, const Result& r,
                        const std::vector<Image>& image, const std::string& extra = "") {
    if constexpr (carries_refinement<Result>::value) {
        if (r.refinement) {
            const Mesh& refined = r.refinement->mesh;
            return distortion_quality(conformal::measure_distortion(refined, Connectivity(refined), image).summary,
                                      extra + " added " + std::to_string(refined.vertex_count() - input.vertex_count()));
        }
    }
    return distortion_quality(conformal::measure_distortion(input, connectivity, image).summary, extra);
}

// The layout's triangles as a planar map of the cut disk.
conformal::DistortionSummary layout_distortion(const uniformization::FundamentalDomain& domain) {
    std::vector<Vec2> points;
    points.reserve(domain.position.size());
    for (const uniformization::Complex& z : domain.position) points.emplace_back(z.real(), z.imag());
    const Mesh& disk = domain.cut.disk;
    return conformal::measure_distortion(disk, Connectivity(disk), points).summary;
}

}  // namespace

int main(int argc, char** argv) {
    std::string corpus = default_corpus_directory();
    int count = 5;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--corpus" && i + 1 < argc) {
            corpus = argv[++i];
        } else if (a == "--count" && i + 1 < argc) {
            count = std::atoi(argv[++i]);
        } else {
            std::fprintf(stderr, "usage: bench_corpus [--corpus DIR] [--count N]\n");
            return 2;
        }
    }
    if (!corpus_present(corpus, "bench_corpus")) return 0;
    const std::vector<CorpusMesh> meshes = load_corpus(corpus);
    Table table("corpus", "vertices", "-");

    // Runs `operation` on the `count` largest meshes that `takes` accepts.
    auto each = [&](const char* key, const char* label, auto takes, auto operation) {
        int done = 0;
        for (const CorpusMesh& m : meshes) {
            if (done == count) break;
            if (!takes(m.topology)) continue;
            ++done;
            const std::string row_key = std::string(key) + "." + m.name;
            const std::string input = std::string(label) + " " + m.name;
            try {
                std::string quality;
                const Measurement t = measure([&] { quality = operation(m); });
                table.add(measured_row(row_key, input, m.mesh.vertex_count(), t, quality));
            } catch (const Error& e) {
                std::printf("%s: %s\n", input.c_str(), e.what());
                table.add(measured_row(row_key, input, m.mesh.vertex_count(), Measurement{}, "FAILED"));
            }
        }
        if (done == 0) std::printf("no mesh of the corpus takes the %s\n", label);
    };
    auto genus0_with = [](int boundaries) {
        return [boundaries](const TopologySummary& t) { return t.genus == 0 && t.boundary_loop_count == boundaries; };
    };
    auto closed_higher_genus = [](const TopologySummary& t) { return t.genus >= 1 && t.boundary_loop_count == 0; };

    each("disk", "disk map", genus0_with(1), [](const CorpusMesh& m) {
        const Connectivity c(m.mesh);
        const conformal::DiskMapResult r = conformal::disk_map(m.mesh, c);
        return map_quality(m.mesh, c, r, r.uv);
    });
    each("annulus", "annulus map", genus0_with(2), [](const CorpusMesh& m) {
        const Connectivity c(m.mesh);
        const conformal::AnnulusMapResult r = conformal::annulus_map(m.mesh, c);
        return map_quality(m.mesh, c, r, r.uv);
    });
    each("sphere", "sphere map", genus0_with(0), [](const CorpusMesh& m) {
        const Connectivity c(m.mesh);
        const conformal::SphereMapResult r = conformal::sphere_map(m.mesh, c);
        return map_quality(m.mesh, c, r, r.positions, " " + r.method + (r.converged ? "" : " NOT CONVERGED"));
    });
    each("uniformize", "uniformize", closed_higher_genus, [](const CorpusMesh& m) {
        const uniformization::Uniformization u = uniformization::uniformize(m.mesh);
        char extra[160];
        std::snprintf(extra, sizeof extra, " it %d Delaunay %d added %d%s", u.metric.iterations, u.metric.flips,
                      u.loops.mesh.vertex_count() - m.mesh.vertex_count(), u.metric.converged ? "" : " NOT CONVERGED");
        return distortion_quality(layout_distortion(u.domain), extra);
    });
    each("loops", "loops", closed_higher_genus, [](const CorpusMesh& m) {
        const topology::HandleTunnelLoops l = topology::handle_tunnel_loops(m.mesh);
        char text[160];
        std::snprintf(text, sizeof text, "genus %d: %zu handles %zu tunnels%s", l.genus, l.handles.size(),
                      l.tunnels.size(), l.paired ? "" : " NOT PAIRED");
        return std::string(text);
    });
    table.print();
    return 0;
}
