// smap volume: a harmonic field in the MFS form f(x) = sum_j w_j K(x, s_j) with the Laplace
// kernel K(x, s) = 1 / (4 pi |x - s|) (equation 9), evaluated in batches with its gradient.
//
// A field has k components (3 for a volumetric map, 2 for solid texture coordinates, any k for
// transferred data, 3N for N frames of a deformation sequence solved together); each component
// is harmonic away from the sources, so the map is harmonic inside the solid. Evaluation works
// on blocks of points x blocks of sources: the kernel and its gradient (s - x) / (4 pi |x - s|^3)
// are formed with vectorized array operations and contracted with the weights by matrix
// products, so all k components share one kernel evaluation; point blocks run on all cores.
// For up to four components each point is instead reduced against a block of sources held in L1
// (about 5 ns per point-source pair with gradients natively). Points at a source give
// infinities; the field is meant to be evaluated in and near the solid.
#pragma once

#include <Eigen/Core>

#include <memory>

namespace smap::volume {

using PointMatrix = Eigen::Matrix<double, Eigen::Dynamic, 3>;  // one point per row

struct FieldEvaluation {
    Eigen::MatrixXd values;       // points x k
    Eigen::MatrixXd gradient[3];  // d/dx, d/dy, d/dz: points x k each (empty without Jacobians)

    bool has_jacobians() const { return gradient[0].size() > 0 || values.size() == 0; }
    // 3 x 3 Jacobian of components first..first+2 at a point: J(c, j) = d f_(first+c) / d x_j.
    Eigen::Matrix3d jacobian(Eigen::Index point, Eigen::Index first = 0) const {
        Eigen::Matrix3d j;
        for (int c = 0; c < 3; ++c)
            for (int d = 0; d < 3; ++d) j(c, d) = gradient[d](point, first + c);
        return j;
    }
};

class HarmonicField {
public:
    HarmonicField() = default;
    HarmonicField(std::shared_ptr<const PointMatrix> sources, Eigen::MatrixXd weights)
        : sources_(std::move(sources)), weights_(std::move(weights)) {}

    int dimension() const { return int(weights_.cols()); }
    int source_count() const { return int(weights_.rows()); }
    const PointMatrix& sources() const { return *sources_; }
    const Eigen::MatrixXd& weights() const { return weights_; }

    // Values (and gradients if asked) at every row of `points`. threads: 0 = all cores.
    FieldEvaluation evaluate(const Eigen::Ref<const PointMatrix>& points, bool with_jacobians,
                             int threads = 0) const;
    // Values only, for k = 3 fields used as maps.
    PointMatrix map_points(const Eigen::Ref<const PointMatrix>& points, int threads = 0) const;

private:
    std::shared_ptr<const PointMatrix> sources_;
    Eigen::MatrixXd weights_;  // sources x k
};

}  // namespace smap::volume
