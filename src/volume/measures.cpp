#include "volume/measures.h"

#include "core/error.h"
#include "core/parallel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace smap::volume {

FitError fit_error(const Eigen::MatrixXd& expected, const Eigen::MatrixXd& actual) {
    FitError e;
    e.count = int(expected.rows());
    if (e.count == 0) return e;
    const Eigen::VectorXd squared = (expected - actual).rowwise().squaredNorm();
    e.sum_squared = squared.sum();
    e.rms = std::sqrt(e.sum_squared / e.count);
    e.max = std::sqrt(squared.maxCoeff());
    return e;
}

BoundaryFit boundary_fit(const MfsDomain& domain, const HarmonicField& field, const Eigen::MatrixXd& vertex_values) {
    if (vertex_values.cols() != field.dimension())
        fail(SMAP_ERROR_SIZE_MISMATCH, "boundary values have " + std::to_string(vertex_values.cols()) +
                                           " components, the field " + std::to_string(field.dimension()));
    BoundaryFit fit;
    fit.collocation = fit_error(domain.collocation_values(vertex_values),
                                field.evaluate(domain.collocation_points(), false, domain.threads()).values);
    fit.held_out = fit_error(domain.held_out_values(vertex_values),
                             field.evaluate(domain.held_out_points(), false, domain.threads()).values);
    return fit;
}

Eigen::Matrix3d green_strain(const Eigen::Matrix3d& jacobian) {
    return jacobian.transpose() * jacobian - Eigen::Matrix3d::Identity();
}

Eigen::Matrix3d linear_stress(const Eigen::Matrix3d& strain, const ElasticMaterial& material) {
    return material.lambda * strain.trace() * Eigen::Matrix3d::Identity() + 2.0 * material.mu * strain;
}

double elastic_density(const Eigen::Matrix3d& jacobian, const ElasticMaterial& material) {
    const Eigen::Matrix3d strain = green_strain(jacobian);
    return 0.5 * linear_stress(strain, material).cwiseProduct(strain).sum();
}

PointMeasures point_measures(const Eigen::Matrix3d& jacobian, const ElasticMaterial& material) {
    PointMeasures m;
    const Eigen::Matrix3d strain = green_strain(jacobian);
    m.harmonic_density = jacobian.squaredNorm();
    m.elastic_density = 0.5 * linear_stress(strain, material).cwiseProduct(strain).sum();
    m.jacobian_determinant = jacobian.determinant();
    m.strain_norm = strain.norm();
    return m;
}

SolidGrid solid_grid(const Solid& solid, int resolution, int threads) {
    if (resolution < 2 || resolution > 1024)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "grid resolution must be in [2, 1024], got " + std::to_string(resolution));
    SolidGrid grid;
    const Vec3 extent = solid.box().max - solid.box().min;
    grid.spacing = extent.maxCoeff() / resolution;
    for (int a = 0; a < 3; ++a) {
        grid.dims[a] = std::max(1, int(std::ceil(extent[a] / grid.spacing - 1e-9)));
        grid.origin[a] = solid.box().center()[a] - 0.5 * (grid.dims[a] - 1) * grid.spacing;
    }
    const int64_t total = int64_t(grid.dims[0]) * grid.dims[1] * grid.dims[2];
    std::vector<char> inside(size_t(total), 0);
    auto center = [&](int64_t c) {
        const int i = int(c % grid.dims[0]), j = int((c / grid.dims[0]) % grid.dims[1]),
                  k = int(c / (int64_t(grid.dims[0]) * grid.dims[1]));
        return Vec3(grid.origin + grid.spacing * Vec3(i, j, k));
    };
    parallel_for(std::ptrdiff_t(total), resolve_threads(threads), 256, [&](std::ptrdiff_t b, std::ptrdiff_t e) {
        for (std::ptrdiff_t c = b; c < e; ++c) inside[size_t(c)] = solid.contains(center(c)) ? 1 : 0;
    });
    const Eigen::Index count = std::count(inside.begin(), inside.end(), 1);
    grid.points.resize(count, 3);
    grid.cell_index.reserve(size_t(count));
    Eigen::Index row = 0;
    for (int64_t c = 0; c < total; ++c)
        if (inside[size_t(c)]) {
            grid.points.row(row++) = center(c).transpose();
            grid.cell_index.push_back(int(c));
        }
    return grid;
}

EnergyReport grid_energies(const SolidGrid& grid, const FieldEvaluation& evaluation, Eigen::Index first,
                           double source_volume, double target_volume, const ElasticMaterial& material,
                           std::vector<PointMeasures>* per_point) {
    if (!evaluation.has_jacobians() || evaluation.values.rows() != grid.points.rows() ||
        evaluation.values.cols() < first + 3)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "grid energies need Jacobians of 3 components at every grid sample");
    EnergyReport r;
    r.sample_count = int(grid.points.rows());
    r.spacing = grid.spacing;
    const double cell = grid.spacing * grid.spacing * grid.spacing;
    r.grid_volume = r.sample_count * cell;
    r.source_volume = source_volume;
    r.target_volume = target_volume;
    r.min_jacobian_determinant = std::numeric_limits<double>::infinity();
    if (per_point) per_point->resize(size_t(r.sample_count));
    double harmonic = 0.0, deformation = 0.0;
    for (Eigen::Index i = 0; i < grid.points.rows(); ++i) {
        const PointMeasures m = point_measures(evaluation.jacobian(i, first), material);
        harmonic += m.harmonic_density;
        deformation += m.elastic_density;
        r.max_elastic_density = std::max(r.max_elastic_density, m.elastic_density);
        r.max_strain = std::max(r.max_strain, m.strain_norm);
        r.min_jacobian_determinant = std::min(r.min_jacobian_determinant, m.jacobian_determinant);
        if (!(m.jacobian_determinant > 0.0)) ++r.folded_count;
        if (per_point) (*per_point)[size_t(i)] = m;
    }
    r.harmonic_energy = harmonic * cell;
    r.deformation_energy = deformation * cell;
    r.fold_fraction = r.sample_count > 0 ? double(r.folded_count) / r.sample_count : 0.0;
    if (source_volume > 0.0 && target_volume > 0.0)
        r.normalized_harmonic_energy =
            r.harmonic_energy * std::cbrt(1.0 / source_volume) * std::pow(target_volume, -2.0 / 3.0);
    else
        r.normalized_harmonic_energy = std::numeric_limits<double>::quiet_NaN();
    return r;
}

EnergyReport map_energies(const MfsDomain& domain, const HarmonicField& field, const Eigen::MatrixXd& targets,
                          const GridOptions& options, std::vector<PointMeasures>* per_point, SolidGrid* grid_out) {
    if (field.dimension() != 3 || targets.cols() != 3)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "energies need a volumetric map (3 components); this field has " +
                                              std::to_string(field.dimension()));
    if (targets.rows() != domain.info().boundary_vertex_count)
        fail(SMAP_ERROR_SIZE_MISMATCH, "target positions: " + std::to_string(targets.rows()) + " rows for " +
                                           std::to_string(domain.info().boundary_vertex_count) + " vertices");
    SolidGrid grid = solid_grid(domain.solid(), options.resolution, domain.threads());
    double six_volume = 0.0;
    for (const Face& f : domain.solid().boundary().faces) {
        const Eigen::Vector3d a = targets.row(f[0]).transpose(), b = targets.row(f[1]).transpose(),
                              c = targets.row(f[2]).transpose();
        six_volume += a.dot(b.cross(c));
    }
    const FieldEvaluation evaluation = field.evaluate(grid.points, true, domain.threads());
    const EnergyReport report = grid_energies(grid, evaluation, 0, domain.solid().volume(), six_volume / 6.0,
                                              options.material, per_point);
    if (grid_out) *grid_out = std::move(grid);
    return report;
}

}  // namespace smap::volume
