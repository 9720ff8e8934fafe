// Harmonic volumetric maps by the MFS on a 5k-vertex boundary: factorization, re-solve for a
// new boundary condition, and evaluation throughput with Jacobians.
//
// Targets, natively: factorization of the 4000 x 3000 coefficient matrix under 5 s,
// re-solve under 20 ms, 100k interior points with Jacobians under 1 s; WebAssembly within 2x.
// The ratio column is wall time over that target. The boundary is a torus (genus 1) with about
// 5000 vertices, 3000 sources on its offset surface and 4000 collocation points.
//
// Baseline rows justify the choice of factorization (least_squares.h): the same system by
// normal equations (A^T A + alpha I, Cholesky, the fastest dense option) and, at a quarter of
// the size, by the SVD; their quality column is the fit they reach.
//
// Corpus rows: the largest closed meshes of ../shared/meshes with default settings
// (regularized QR, at most 3000 sources): factorization, re-solve of an affine map, evaluation
// of 100k interior points with Jacobians, the effective rank and the identity's held-out error.
//
//   bench_volume [--vertices N] [--sources N] [--collocation N] [--points N] [--threads N]
//                [--no-baselines] [--corpus DIR | --no-corpus]
#include "bench_util.h"

#include "io/io.h"
#include "mesh/primitives.h"
#include "volume/measures.h"
#include "volume/mfs_domain.h"
#include "volume/sampling.h"

#include <Eigen/Cholesky>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

using namespace smap;
using namespace smap::bench;
using namespace smap::volume;

namespace {

struct Options {
    int vertices = 5000;
    int sources = 3000;
    int collocation = 4000;
    int points = 100000;
    int threads = 0;
    bool baselines = true;
    std::string corpus = "../shared/meshes";
};

Options parse_options(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() -> int {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "bench_volume: %s needs a value\n", a.c_str());
                std::exit(2);
            }
            return std::atoi(argv[++i]);
        };
        if (a == "--vertices") o.vertices = next();
        else if (a == "--sources") o.sources = next();
        else if (a == "--collocation") o.collocation = next();
        else if (a == "--points") o.points = next();
        else if (a == "--threads") o.threads = next();
        else if (a == "--no-baselines") o.baselines = false;
        else if (a == "--no-corpus") o.corpus.clear();
        else if (a == "--corpus" && i + 1 < argc) o.corpus = argv[++i];
        else {
            std::fprintf(stderr,
                         "usage: bench_volume [--vertices N] [--sources N] [--collocation N] [--points N] "
                         "[--threads N] [--no-baselines] [--corpus DIR | --no-corpus]\n");
            std::exit(2);
        }
    }
    if (o.vertices < 100 || o.sources < 10 || o.collocation < o.sources || o.points < 1) {
        std::fprintf(stderr, "bench_volume: need vertices >= 100, sources >= 10, collocation >= sources\n");
        std::exit(2);
    }
    return o;
}

// A torus of about `vertices` vertices: the primitive's vertex count grows with resolution^2.
Mesh torus_with(int vertices) {
    int resolution = std::max(8, int(std::lround(48.0 * std::sqrt(vertices / 1056.0))));
    Mesh m = make_torus(1.0, 0.4, resolution);
    return m;
}

Vec3 deformation(const Vec3& x, double t) {
    return Vec3(x.x() + t * std::sin(2.0 * x.y()), x.y() + t * x.z() * x.z(), x.z() * (1.0 + t * x.x()));
}

Eigen::MatrixXd deformed(const Mesh& m, double t) {
    Eigen::MatrixXd v(m.vertex_count(), 3);
    for (int i = 0; i < m.vertex_count(); ++i) v.row(i) = deformation(m.positions[size_t(i)], t).transpose();
    return v;
}

std::string format(const char* pattern, double a, double b = 0.0) {
    char text[128];
    std::snprintf(text, sizeof text, pattern, a, b);
    return text;
}

Eigen::MatrixXd kernel_matrix(const PointMatrix& collocation, const PointMatrix& sources) {
    Eigen::MatrixXd a(collocation.rows(), sources.rows());
    for (Eigen::Index j = 0; j < sources.rows(); ++j)
        a.col(j) = (collocation.rowwise() - sources.row(j)).rowwise().norm().cwiseInverse() / (4.0 * 3.14159265358979323846);
    return a;
}

PointMatrix interior_points(const Solid& solid, int count) {
    PointMatrix points(count, 3);
    Random random(17);
    const Vec3 lo = solid.box().min, extent = solid.box().max - lo;
    for (int i = 0; i < count;) {
        const Vec3 q = lo + Vec3(random.uniform(), random.uniform(), random.uniform()).cwiseProduct(extent);
        if (solid.contains(q)) points.row(i++) = q.transpose();
    }
    return points;
}

// One mesh of the corpus with default settings: four rows.
void corpus_rows(Table& table, const std::string& folder, const std::string& name, const Options& o) {
    Mesh mesh;
    try {
        mesh = io::load_mesh(folder + "/" + name);
    } catch (const std::exception&) {
        std::printf("bench_volume: %s/%s is absent; its rows are skipped\n", folder.c_str(), name.c_str());
        return;
    }
    MfsOptions mfs;
    mfs.threads = o.threads;
    std::unique_ptr<MfsDomain> domain;
    const Measurement build = measure([&] { domain = std::make_unique<MfsDomain>(mesh, mfs); });
    const MfsInfo& info = domain->info();
    const std::string label = "corpus." + name;
    table.add({label + ".factor",
               format("%.0f vertices, ", mesh.vertex_count()) + format("%.0f x %.0f", info.collocation_count, info.source_count),
               double(info.collocation_count) * info.source_count, info.factorization.seconds, build.cpu_seconds,
               build.memory_mb,
               format("eff. rank %.0f, held-out %.2e", info.factorization.effective_rank, info.probe.held_out_max),
               info.factorization.seconds / 5.0});
    Eigen::Matrix3d a;
    a << 1.1, 0.2, -0.1, 0.05, 0.9, 0.15, -0.1, 0.1, 1.2;
    Eigen::MatrixXd bc(mesh.vertex_count(), 3);
    for (int v = 0; v < mesh.vertex_count(); ++v) bc.row(v) = (a * mesh.positions[size_t(v)]).transpose();
    HarmonicField map;
    const int repeats = 10;
    const Measurement resolve = measure([&] {
        for (int r = 0; r < repeats; ++r) map = domain->solve(bc);
    });
    const PointMatrix points = interior_points(domain->solid(), o.points);
    FieldEvaluation e;
    const Measurement evaluation = measure([&] { e = map.evaluate(points, true, o.threads); });
    const double error = (e.values - points * a.transpose()).rowwise().norm().maxCoeff() / info.model_size;
    table.add({label + ".resolve", "re-solve (3 columns)", double(info.collocation_count), resolve.seconds / repeats,
               resolve.cpu_seconds / repeats, resolve.memory_mb, "affine map", resolve.seconds / repeats / 0.02});
    table.add({label + ".eval", "evaluate + Jacobians", double(o.points), evaluation.seconds, evaluation.cpu_seconds,
               evaluation.memory_mb, format("affine error %.2e of size", error), evaluation.seconds / (o.points / 1e5)});
    table.add({label + ".placement", "offset surface + points", double(info.source_count), info.placement_seconds, 0,
               build.memory_mb, format("%.0f held-out points", info.held_out_count), std::nan("")});
}

}  // namespace

int main(int argc, char** argv) {
    const Options o = parse_options(argc, argv);
    Table table("volume", "items", "wall/target");
    const Mesh boundary = torus_with(o.vertices);

    MfsOptions mfs;
    mfs.source_count = o.sources;
    mfs.collocation_count = o.collocation;
    mfs.threads = o.threads;
    std::unique_ptr<MfsDomain> domain;
    const Measurement build = measure([&] { domain = std::make_unique<MfsDomain>(boundary, mfs); });
    const MfsInfo& info = domain->info();
    table.add({"build.placement", "place sources+collocation", double(info.source_count), info.placement_seconds, 0,
               build.memory_mb, format("offset %.3g, %.0f offset faces", info.offset_distance, info.offset_face_count),
               std::nan("")});
    table.add({"build.factorization", method_name(info.factorization.method),
               double(info.collocation_count) * info.source_count, info.factorization.seconds, build.cpu_seconds,
               build.memory_mb,
               format("eff. rank %.0f, cond ~%.2g", info.factorization.effective_rank, info.factorization.condition_number) +
                   format(", held-out %.2e", info.probe.held_out_max),
               info.factorization.seconds / 5.0});

    // Re-solve: a new boundary condition is one application of the stored factorization.
    const Eigen::MatrixXd first = deformed(boundary, 0.1);
    HarmonicField map = domain->solve(first);
    const int repeats = 10;
    Eigen::MatrixXd bc = deformed(boundary, 0.15);
    const Measurement resolve = measure([&] {
        for (int r = 0; r < repeats; ++r) map = domain->solve(bc);
    });
    const BoundaryFit fit = boundary_fit(*domain, map, bc);
    table.add({"solve.reuse", "re-solve (3 columns)", double(info.collocation_count), resolve.seconds / repeats,
               resolve.cpu_seconds / repeats, resolve.memory_mb,
               format("C-Error rms %.2e, held-out %.2e", fit.collocation.rms, fit.held_out.rms),
               resolve.seconds / repeats / 0.02});

    // Evaluation at interior points.
    const PointMatrix points = interior_points(domain->solid(), o.points);
    FieldEvaluation e;
    const Measurement with_jacobians = measure([&] { e = map.evaluate(points, true, o.threads); });
    double det_min = 1e300;
    for (Eigen::Index i = 0; i < points.rows(); ++i) det_min = std::min(det_min, e.jacobian(i).determinant());
    table.add({"eval.jacobians", "evaluate + Jacobians", double(o.points), with_jacobians.seconds,
               with_jacobians.cpu_seconds, with_jacobians.memory_mb,
               format("%.3g points/s, min det J %.3f", o.points / with_jacobians.seconds, det_min),
               with_jacobians.seconds / (o.points / 1e5)});
    const Measurement values_only = measure([&] { e = map.evaluate(points, false, o.threads); });
    table.add({"eval.values", "evaluate values only", double(o.points), values_only.seconds, values_only.cpu_seconds,
               values_only.memory_mb, format("%.3g points/s", o.points / values_only.seconds), std::nan("")});

    GridOptions grid;
    EnergyReport energy;
    const Measurement energies = measure([&] { energy = map_energies(*domain, map, bc, grid); });
    table.add({"measure.energies", "grid energies (32 cells)", double(energy.sample_count), energies.seconds,
               energies.cpu_seconds, energies.memory_mb,
               format("deformation %.4g, folded %.0f", energy.deformation_energy, energy.folded_count), std::nan("")});

    if (o.baselines) {
        // Normal equations on the same matrix: A^T A + alpha I by Cholesky, alpha the smallest
        // shift that keeps the factor meaningful in double precision.
        const Eigen::MatrixXd a = kernel_matrix(domain->collocation_points(), domain->sources());
        const Eigen::MatrixXd b = domain->collocation_values(bc);
        Eigen::MatrixXd w;
        bool failed = false;
        const Measurement normal = measure([&] {
            Eigen::MatrixXd gram = a.transpose() * a;
            gram.diagonal().array() += 1e-14 * gram.diagonal().maxCoeff();
            const Eigen::LLT<Eigen::MatrixXd> llt(gram);
            failed = llt.info() != Eigen::Success;
            w = llt.solve(a.transpose() * b);
        });
        const double rms = std::sqrt((a * w - b).rowwise().squaredNorm().mean());
        table.add({"baseline.normal_equations", "normal equations + LLT", double(a.size()), normal.seconds,
                   normal.cpu_seconds, normal.memory_mb,
                   failed || !std::isfinite(rms) ? std::string("Cholesky failed") : format("C-Error rms %.2e", rms),
                   normal.seconds / 5.0});

        // The dissertation's SVD, at a quarter of the size (it scales with n^3).
        MfsOptions svd = mfs;
        svd.source_count = o.sources / 2;
        svd.collocation_count = o.collocation / 2;
        svd.method = LeastSquaresMethod::TruncatedSvd;
        std::unique_ptr<MfsDomain> small;
        const Measurement svd_time = measure([&] { small = std::make_unique<MfsDomain>(boundary, svd); });
        MfsOptions qr = svd;
        qr.method = LeastSquaresMethod::HouseholderQr;
        const MfsDomain same(boundary, qr);
        table.add({"baseline.svd_half", "SVD, half size (reference)", double(svd.source_count) * svd.collocation_count,
                   small->info().factorization.seconds, svd_time.cpu_seconds, svd_time.memory_mb,
                   format("cond %.2g; QR at this size %.3f s", small->info().factorization.condition_number,
                          same.info().factorization.seconds),
                   std::nan("")});
    }
    if (!o.corpus.empty())
        for (const char* name : {"nefertiti.obj", "bumpy-cube.obj", "rocker-arm.obj", "arm.obj"})
            corpus_rows(table, o.corpus, name, o);
    table.print();
    return 0;
}
