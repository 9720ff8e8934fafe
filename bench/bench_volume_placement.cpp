// Source placement of the MFS on the closed meshes of ../shared/meshes: the global offset
// surface against the feature-adaptive placement, with the same counts.
//
// Columns per mesh and placement: the identity's held-out error, the affine and harmonic
// polynomial reproduction (reproduction.h), and near fields: 1 / |x - p| with p two and five
// inner medial radii h outside a thin part (a leg, an ear, a finger), fitted at the collocation
// points and measured at the held-out boundary points (where a harmonic field's error is
// largest), relative to the field's largest boundary value: the largest and the median error
// of eight such p per mesh, spread by farthest points over the vertices whose inner radius is
// below a quarter of the offset. A third row repeats the offset surface with the adaptive
// placement's counts when refinement gave it more points.
//
//   bench_volume_placement [--corpus DIR] [--max-vertices N] [MESH...]
#include "bench_util.h"

#include "io/io.h"
#include "volume/feature_size.h"
#include "volume/mfs_domain.h"
#include "volume/reproduction.h"
#include "volume/sampling.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

using namespace smap;
using namespace smap::bench;
using namespace smap::volume;

namespace {

struct NearFields {
    std::vector<Vec3> poles;
};

// Poles `factor` inner radii outside eight thin vertices. Factors other than the placement's 3,
// so that no source lands on a pole.
NearFields near_fields(const Mesh& mesh, double offset, double factor) {
    const Solid solid(mesh);
    const std::vector<Vec3> normals = vertex_normals(mesh);
    const std::vector<double> radius = inner_medial_radii(solid, normals, offset, mean_edge_length(mesh), 0);
    std::vector<Vec3> thin;
    std::vector<int> thin_vertex;
    for (int v = 0; v < mesh.vertex_count(); ++v)
        if (radius[size_t(v)] < offset / 4.0) {
            thin.push_back(mesh.positions[size_t(v)]);
            thin_vertex.push_back(v);
        }
    NearFields out;
    for (int i : farthest_point_subset(thin, 8)) {
        const int v = thin_vertex[size_t(i)];
        const Vec3 p = mesh.positions[size_t(v)] + factor * radius[size_t(v)] * normals[size_t(v)];
        if (!solid.contains(p) && solid.tree().closest(p).distance > radius[size_t(v)]) out.poles.push_back(p);
    }
    return out;
}

struct NearError {
    double max = 0, median = 0;
};

struct PlacementRow {
    double held_out = 0, affine = 0, polynomial = 0, seconds = 0;
    NearError near2, near5;
    int sources = 0, near_sources = 0, collocation = 0;
};

NearError near_error(const MfsDomain& domain, const NearFields& fields) {
    NearError out;
    if (fields.poles.empty()) return out;
    const PointMatrix& c = domain.collocation_points();
    const PointMatrix& h = domain.held_out_points();
    const Eigen::Index k = Eigen::Index(fields.poles.size());
    Eigen::MatrixXd values(c.rows(), k), truth(h.rows(), k);
    for (Eigen::Index j = 0; j < k; ++j) {
        const Eigen::RowVector3d p = fields.poles[size_t(j)].transpose();
        values.col(j) = (c.rowwise() - p).rowwise().norm().cwiseInverse();
        truth.col(j) = (h.rowwise() - p).rowwise().norm().cwiseInverse();
    }
    const Eigen::MatrixXd got = domain.solve_collocation_values(values).evaluate(h, false, 0).values;
    std::vector<double> errors;
    for (Eigen::Index j = 0; j < k; ++j)
        errors.push_back((got.col(j) - truth.col(j)).cwiseAbs().maxCoeff() / truth.col(j).maxCoeff());
    std::sort(errors.begin(), errors.end());
    out.max = errors.back();
    out.median = errors[errors.size() / 2];
    return out;
}

PlacementRow measure_placement(const Mesh& mesh, SourcePlacement placement, const NearFields& two,
                               const NearFields& five, int sources = 0, int collocation = 0) {
    MfsOptions o;
    o.placement = placement;
    o.source_count = sources;
    o.collocation_count = collocation;
    o.held_out_tolerance = 0.0;
    PlacementRow row;
    const auto t0 = std::chrono::steady_clock::now();
    const MfsDomain domain(mesh, o);
    row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    row.held_out = domain.info().probe.held_out_max;
    row.sources = domain.info().source_count;
    row.near_sources = domain.info().near_source_count;
    row.collocation = domain.info().collocation_count;
    const ReproductionCheck check = reproduction_check(domain);
    row.affine = check.affine.interior_max;
    row.polynomial = check.harmonic_polynomial.interior_max;
    row.near2 = near_error(domain, two);
    row.near5 = near_error(domain, five);
    return row;
}

}  // namespace

int main(int argc, char** argv) {
    std::string corpus = "../shared/meshes";
    int max_vertices = 12000;
    std::vector<std::string> names;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--corpus" && i + 1 < argc)
            corpus = argv[++i];
        else if (a == "--max-vertices" && i + 1 < argc)
            max_vertices = std::atoi(argv[++i]);
        else
            names.push_back(a);
    }
    if (names.empty())
        for (const char* n : {"3holes.off",
                              "arm.obj",
                              "beast.obj",
                              "bunny.off",
                              "camelhead.off",
                              "cheburashka.off",
                              "decimated-knight.off",
                              "elephant.obj",
                              "fandisk.off",
                              "fertility.off",
                              "horse_quad.obj",
                              "rocker-arm.obj",
                              "screwdriver.off",
                              "spot.obj",
                              "stanford-bunny.obj",
                              "suzanne.obj",
                              "teapot.obj",
                              "woody.obj",
                              "alligator.obj",
                              "camel_b.obj",
                              "ogre.obj"})
            names.push_back(n);
    std::printf("%-20s %-16s %5s %5s %5s %8s %8s %8s %8s %8s %8s %8s %6s\n", "mesh", "placement", "src", "near", "coll",
                "held-out", "affine", "poly", "2h-max", "2h-med", "5h-max", "5h-med", "sec");
    for (const std::string& name : names) {
        Mesh mesh;
        try {
            mesh = io::load_mesh(corpus + "/" + name);
            if (mesh.vertex_count() > max_vertices) continue;
            const Solid solid(mesh);
            const NearFields two = near_fields(mesh, 0.1 * solid.size(), 2.0);
            const NearFields five = near_fields(mesh, 0.1 * solid.size(), 5.0);
            const PlacementRow adaptive = measure_placement(mesh, SourcePlacement::FeatureAdaptive, two, five);
            const PlacementRow uniform = measure_placement(mesh, SourcePlacement::OffsetSurface, two, five);
            for (int variant = 0; variant < 3; ++variant) {
                if (variant == 2 && adaptive.sources == uniform.sources) continue;  // the same as the row above
                const SourcePlacement p =
                    variant == 0 ? SourcePlacement::FeatureAdaptive : SourcePlacement::OffsetSurface;
                const PlacementRow r =
                    variant == 0   ? adaptive
                    : variant == 1 ? uniform
                                   : measure_placement(mesh, p, two, five, adaptive.sources, adaptive.collocation);
                std::printf("%-20s %-16s %5d %5d %5d %8.1e %8.1e %8.1e %8.1e %8.1e %8.1e %8.1e %6.2f\n", name.c_str(),
                            placement_name(p), r.sources, r.near_sources, r.collocation, r.held_out, r.affine,
                            r.polynomial, r.near2.max, r.near2.median, r.near5.max, r.near5.median, r.seconds);
                std::fflush(stdout);
            }
        } catch (const std::exception& e) {
            std::printf("%-20s skipped: %s\n", name.c_str(), e.what());
        }
    }
}
