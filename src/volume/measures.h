// smap volume: how good and how costly a volumetric map is (sections 6.3.3 and 6.3.7).
//
//  - Boundary fit: C-Error, the sum over the collocation points of |f'(p) - f(p)|^2, with its
//    RMS and maximum; the same at held-out boundary points (face centroids, where the boundary
//    condition is interpolated linearly) shows the fit between collocation points.
//  - On a regular grid of cell centres inside M1 (spacing = longest box side / resolution; a
//    sample stands for its cube, of volume h^3, as in equation 11):
//      harmonic energy       sum |J|_F^2 h^3                                   (equation 11)
//      normalized            the same with both solids scaled to unit volume: E * s1 * s2^2,
//                            s_i = vol(M_i)^(-1/3) (vol(M2) from the target boundary), so the
//                            identity scores 3 and an affine map A scores |A|_F^2 / |det A|^(2/3)
//      Green strain          eps = J^T J - I (the dissertation's form, without the 1/2)
//      stress                sigma = lambda tr(eps) I + 2 mu eps (rubber: 0.0335, 0.0224)
//      elastic density       eta = 1/2 sum_ij sigma_ij eps_ij
//      deformation energy    sum eta h^3 in the input's units (equation 12); zero exactly
//                            when J^T J = I, i.e. for rigid motions
//      fold-overs            samples with det J <= 0, and their fraction.
#pragma once

#include "core/progress.h"
#include "volume/harmonic_field.h"
#include "volume/mfs_domain.h"

#include <Eigen/Core>

#include <vector>

namespace smap::volume {

struct FitError {
    int count = 0;
    double sum_squared = 0.0;  // the C-Error
    double rms = 0.0;
    double max = 0.0;
};

struct BoundaryFit {
    FitError collocation;
    FitError held_out;
};

// Errors between expected and actual values, one row per point.
FitError fit_error(const Eigen::MatrixXd& expected, const Eigen::MatrixXd& actual);

BoundaryFit boundary_fit(const MfsDomain& domain, const HarmonicField& field, const Eigen::MatrixXd& vertex_values);

struct ElasticMaterial {
    double lambda = 0.0335;
    double mu = 0.0224;
};

Eigen::Matrix3d green_strain(const Eigen::Matrix3d& jacobian);
Eigen::Matrix3d linear_stress(const Eigen::Matrix3d& strain, const ElasticMaterial& material);
double elastic_density(const Eigen::Matrix3d& jacobian, const ElasticMaterial& material);

// Per-sample quantities, for export and colour maps.
struct PointMeasures {
    double harmonic_density = 0.0;  // |J|_F^2
    double elastic_density = 0.0;   // eta
    double jacobian_determinant = 0.0;
    double strain_norm = 0.0;       // |eps|_F
};
PointMeasures point_measures(const Eigen::Matrix3d& jacobian, const ElasticMaterial& material);

// Cell centres of a regular grid that lie inside the solid.
struct SolidGrid {
    double spacing = 0.0;
    Vec3 origin = Vec3::Zero();       // centre of cell (0, 0, 0)
    int dims[3] = {0, 0, 0};
    PointMatrix points;               // inside samples
    std::vector<int> cell_index;      // per sample: i + dims[0] * (j + dims[1] * k)
};
SolidGrid solid_grid(const Solid& solid, int resolution, int threads = 0);

struct EnergyReport {
    int sample_count = 0;
    double spacing = 0.0;
    double grid_volume = 0.0;          // sample_count * spacing^3
    double source_volume = 0.0;        // enclosed by the source boundary
    double target_volume = 0.0;        // enclosed by the target boundary (NaN if unknown)
    double harmonic_energy = 0.0;
    double normalized_harmonic_energy = 0.0;  // NaN if target_volume <= 0
    double deformation_energy = 0.0;
    double max_elastic_density = 0.0;
    double max_strain = 0.0;
    double min_jacobian_determinant = 0.0;
    int folded_count = 0;
    double fold_fraction = 0.0;
};

// Energies of components first..first+2 of an evaluation at grid.points (with Jacobians).
EnergyReport grid_energies(const SolidGrid& grid, const FieldEvaluation& evaluation, Eigen::Index first,
                           double source_volume, double target_volume, const ElasticMaterial& material,
                           std::vector<PointMeasures>* per_point = nullptr);

struct GridOptions {
    int resolution = 32;
    ElasticMaterial material;
};

// Grid energies of a 3-component field whose boundary condition was `targets` (vertex positions
// on the source boundary's connectivity; they give the target volume).
EnergyReport map_energies(const MfsDomain& domain, const HarmonicField& field, const Eigen::MatrixXd& targets,
                          const GridOptions& options, std::vector<PointMeasures>* per_point = nullptr,
                          SolidGrid* grid_out = nullptr);

}  // namespace smap::volume
