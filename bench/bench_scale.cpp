// Scanned-mesh sizes (issue 21): the sphere map of nefertiti.obj, the disk map of face.obj and
// the uniformization of fertility.off (genus 4), each at the corpus size and its 1-to-4
// midpoint subdivisions (the same surface at 4x, 16x the vertices), with the time of every
// stage: load and validation of the file, connectivity, the Laplacian (intrinsic Delaunay
// cotangent weights), the Cholesky factorization of M + 10 L split into ordering with symbolic
// analysis and numeric factorization, one solve with three right-hand sides, the whole map as
// the library runs it, and writing the result.
//
//   bench_scale [--levels K] [--uniformization-levels K] [--corpus DIR]
//
// Defaults: subdivision levels 0..2 for the genus-0 maps (nefertiti 50k, 200k, 800k vertices),
// 0..2 for uniformization (4.5k, 18k, 72k). Targets at 1M vertices natively on 2 cores:
// sphere map 3 s, disk map 2 s, genus-3 uniformization 8 s, load and validate 0.5 s; the
// ratio column is the whole map's time over the target scaled linearly to the row's size.
// Without the corpus (../shared/meshes beside the checkout) it says so and prints no rows.
#include "bench_util.h"

#include "conformal/certificate.h"
#include "conformal/cholesky.h"
#include "conformal/conformal.h"
#include "io/io.h"
#include "mesh/editing.h"
#include "mesh/geometry.h"
#include "uniformization/uniformize.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

using namespace smap;
using namespace smap::bench;

namespace {

enum class Job { sphere, disk, uniformization };

struct Family {
    Job job;
    const char* key;
    const char* file;
    double target_seconds_per_million;  // the whole map's target at 1M vertices
};

std::string distortion_text(int iterations, const conformal::DistortionSummary& d) {
    char text[160];
    std::snprintf(text, sizeof text, "it %d D' %.4f flip %d", iterations, d.mean_dilatation, d.flipped_count);
    return text;
}

// Every stage of one input; `path` is the subdivided mesh written out, so loading reads a file.
void measure_stages(Table& table, const Family& family, const std::string& path, const std::string& scratch) {
    Mesh mesh;
    const Measurement load = measure([&] { mesh = io::load_mesh(path); });
    const int n = mesh.vertex_count();
    const std::string key = std::string(family.key) + "." + std::to_string(n);
    const std::string name = std::string(family.key) + " " + std::to_string((n + 500) / 1000) + "k";
    table.add(measured_row(key + ".load", name + ": load+validate", n, load, ""));
    std::unique_ptr<Connectivity> c;
    table.add(measured_row(key + ".connectivity", name + ": connectivity", n,
                           measure([&] { c = std::make_unique<Connectivity>(mesh); }), ""));
    if (family.job != Job::uniformization) {
        std::unique_ptr<conformal::LaplaceOperators> ops;
        table.add(measured_row(key + ".laplacian", name + ": Laplacian", n,
                               measure([&] { ops = std::make_unique<conformal::LaplaceOperators>(mesh, *c); }), ""));
        SparseMatrix K = 10.0 * ops->laplacian;
        for (Eigen::Index i = 0; i < K.rows(); ++i) K.coeffRef(i, i) += ops->areas[size_t(i)];
        K = SparseMatrix(K.triangularView<Eigen::Lower>());
        K.makeCompressed();
        conformal::SparseCholesky cholesky;
        const Measurement first = measure([&] { cholesky.compute(K); });
        const Measurement numeric = measure([&] { cholesky.compute(K); });
        Measurement ordering = first;
        ordering.seconds = std::max(0.0, first.seconds - numeric.seconds);
        ordering.cpu_seconds = std::max(0.0, first.cpu_seconds - numeric.cpu_seconds);
        char factor[64];
        std::snprintf(factor, sizeof factor, "nnz(L) %.1fM", double(cholesky.factor_nonzeros()) / 1e6);
        table.add(measured_row(key + ".ordering", name + ": order+symbolic", n, ordering, ""));
        table.add(measured_row(key + ".factor", name + ": numeric factor", n, numeric, factor));
        const Eigen::MatrixXd b = Eigen::MatrixXd::Ones(n, 3);
        table.add(measured_row(key + ".solve3", name + ": solve, 3 columns", n,
                               measure([&] { (void)cholesky.solve(b); }), ""));
    }
    Row whole;
    std::vector<Vec3> out_positions;
    Mesh out_mesh = mesh;
    if (family.job == Job::sphere) {
        conformal::SphereMapResult r;
        const Measurement t = measure([&] { r = conformal::sphere_map(mesh, *c); });
        whole =
            measured_row(key + ".map", name + ": sphere map (" + r.method + ")", n, t,
                         distortion_text(r.iterations, conformal::measure_distortion(mesh, *c, r.positions).summary));
        if (!r.refinement) out_mesh.positions = r.positions;
    } else if (family.job == Job::disk) {
        conformal::DiskMapResult r;
        const Measurement t = measure([&] { r = conformal::disk_map(mesh, *c); });
        whole = measured_row(key + ".map", name + ": disk map (" + r.method + ")", n, t,
                             distortion_text(r.iterations, conformal::measure_distortion(mesh, *c, r.uv).summary));
        if (!r.refinement)
            for (int v = 0; v < n; ++v)
                out_mesh.positions[size_t(v)] = Vec3(r.uv[size_t(v)].x(), r.uv[size_t(v)].y(), 0.0);
    } else {
        uniformization::Uniformization u;
        const Measurement t = measure([&] { u = uniformization::uniformize(mesh); });
        char text[160];
        std::snprintf(text, sizeof text, "it %d residual %.1e", u.metric.iterations, u.metric.residual);
        whole = measured_row(key + ".map", name + ": uniformize", n, t, text);
    }
    whole.ratio = whole.seconds / (family.target_seconds_per_million * double(n) / 1e6);
    table.add(whole);
    if (family.job != Job::uniformization)
        table.add(measured_row(key + ".save", name + ": write OBJ", n,
                               measure([&] { io::save_mesh(out_mesh, scratch + "/mapped.obj"); }), ""));
}

}  // namespace

int main(int argc, char** argv) {
    std::string corpus = default_corpus_directory();
    int levels = 2, uniformization_levels = 2;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--levels" && i + 1 < argc) {
            levels = std::atoi(argv[++i]);
        } else if (a == "--uniformization-levels" && i + 1 < argc) {
            uniformization_levels = std::atoi(argv[++i]);
        } else if (a == "--corpus" && i + 1 < argc) {
            corpus = argv[++i];
        } else {
            std::fprintf(stderr, "usage: bench_scale [--levels K] [--uniformization-levels K] [--corpus DIR]\n");
            return 2;
        }
    }
    if (!corpus_present(corpus, "bench_scale")) return 0;
    const std::string scratch = (std::filesystem::temp_directory_path() / "smap-bench-scale").string();
    std::filesystem::create_directories(scratch);
    const Family families[] = {{Job::sphere, "sphere", "nefertiti.obj", 3.0},
                               {Job::disk, "disk", "face.obj", 2.0},
                               {Job::uniformization, "uniformize", "fertility.off", 8.0}};
    Table table("scale", "vertices", "map time/target");
    for (const Family& family : families) {
        Mesh mesh = io::load_mesh(corpus + "/" + family.file);
        const int last = family.job == Job::uniformization ? uniformization_levels : levels;
        for (int level = 0; level <= last; ++level) {
            if (level > 0) mesh = subdivide_midpoints(mesh, Connectivity(mesh));
            const std::string path = scratch + "/input.obj";
            io::save_mesh(mesh, path);
            measure_stages(table, family, path, scratch);
        }
    }
    std::error_code ignored;
    std::filesystem::remove_all(scratch, ignored);
    table.print();
    return 0;
}
