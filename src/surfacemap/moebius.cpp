#include "surfacemap/moebius.h"

#include "core/error.h"

#include <Eigen/Dense>

#include <cmath>
#include <string>

namespace smap::surfacemap {

namespace {

// Scales to determinant 1; false if the matrix is (numerically) singular.
bool normalize(Moebius& m) {
    const Complex det = m.a * m.d - m.b * m.c;
    const double size = std::norm(m.a) + std::norm(m.b) + std::norm(m.c) + std::norm(m.d);
    if (!(std::abs(det) > 1e-12 * size)) return false;
    const Complex s = 1.0 / std::sqrt(det);
    m.a *= s;
    m.b *= s;
    m.c *= s;
    m.d *= s;
    return true;
}

Moebius from_parameters(const Eigen::Matrix<double, 8, 1>& x) {
    return Moebius{Complex(x[0], x[1]), Complex(x[2], x[3]), Complex(x[4], x[5]), Complex(x[6], x[7])};
}

Eigen::Matrix<double, 8, 1> parameters(const Moebius& m) {
    Eigen::Matrix<double, 8, 1> x;
    x << m.a.real(), m.a.imag(), m.b.real(), m.b.imag(), m.c.real(), m.c.imag(), m.d.real(), m.d.imag();
    return x;
}

Eigen::VectorXd residuals(const Moebius& m, const std::vector<Vec3>& source, const std::vector<Vec3>& target) {
    Eigen::VectorXd r(3 * Eigen::Index(source.size()));
    for (size_t i = 0; i < source.size(); ++i) r.segment<3>(3 * Eigen::Index(i)) = m(source[i]) - target[i];
    return r;
}

void check_distinct(const std::vector<Vec3>& points, const char* which) {
    for (size_t i = 0; i < points.size(); ++i)
        for (size_t j = i + 1; j < points.size(); ++j)
            if ((points[i] - points[j]).norm() < 1e-9)
                fail(SMAP_ERROR_BAD_GEOMETRY, std::string("landmark pairs ") + std::to_string(i) + " and " +
                                                  std::to_string(j) + " have the same " + which +
                                                  " point on the sphere; a Moebius fit needs distinct points");
}

}  // namespace

MoebiusFit fit_moebius(const std::vector<Vec3>& source, const std::vector<Vec3>& target) {
    if (source.size() != target.size())
        fail(SMAP_ERROR_SIZE_MISMATCH, "Moebius fit: " + std::to_string(source.size()) + " source points and " +
                                           std::to_string(target.size()) + " target points");
    if (source.size() < 3)
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "Moebius fit needs at least 3 point pairs, got " + std::to_string(source.size()));
    check_distinct(source, "source");
    check_distinct(target, "target");

    const Eigen::Index n = Eigen::Index(source.size());
    Eigen::MatrixXcd A(n, 4);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Homogeneous p = to_homogeneous(source[size_t(i)]);
        const Homogeneous q = to_homogeneous(target[size_t(i)]);
        A(i, 0) = p[0] * q[1];
        A(i, 1) = p[1] * q[1];
        A(i, 2) = -p[0] * q[0];
        A(i, 3) = -p[1] * q[0];
    }
    Eigen::JacobiSVD<Eigen::MatrixXcd> svd(A, Eigen::ComputeFullV);
    const Eigen::Vector4cd x = svd.matrixV().col(3);
    MoebiusFit fit;
    fit.transform = Moebius{x[0], x[1], x[2], x[3]};
    if (!normalize(fit.transform))
        fail(SMAP_ERROR_BAD_GEOMETRY, "Moebius fit: the landmarks determine no invertible transformation");

    if (n > 3) {
        // Levenberg-Marquardt on the 8 real parameters. The scale of (a, b, c, d) does not change
        // the map, so J^T J is singular along it; the damping term keeps the steps finite, and
        // renormalizing after each step removes the drift.
        Eigen::VectorXd r = residuals(fit.transform, source, target);
        double cost = r.squaredNorm();
        double lambda = 1e-3;
        for (int iteration = 0; iteration < 100 && cost > 1e-30; ++iteration) {
            const Eigen::Matrix<double, 8, 1> x0 = parameters(fit.transform);
            Eigen::MatrixXd J(r.size(), 8);
            for (int k = 0; k < 8; ++k) {
                const double h = 1e-7 * std::max(1.0, std::abs(x0[k]));
                Eigen::Matrix<double, 8, 1> xp = x0, xm = x0;
                xp[k] += h;
                xm[k] -= h;
                J.col(k) =
                    (residuals(from_parameters(xp), source, target) - residuals(from_parameters(xm), source, target)) /
                    (2.0 * h);
            }
            const Eigen::Matrix<double, 8, 8> JtJ = J.transpose() * J;
            const Eigen::Matrix<double, 8, 1> g = J.transpose() * r;
            bool improved = false;
            for (int attempt = 0; attempt < 20; ++attempt) {
                Eigen::Matrix<double, 8, 8> H = JtJ;
                for (int k = 0; k < 8; ++k) H(k, k) += lambda * (JtJ(k, k) + 1e-12);
                const Eigen::Matrix<double, 8, 1> step = H.ldlt().solve(-g);
                Moebius trial = from_parameters(x0 + step);
                if (normalize(trial)) {
                    const Eigen::VectorXd rt = residuals(trial, source, target);
                    const double trial_cost = rt.squaredNorm();
                    if (std::isfinite(trial_cost) && trial_cost < cost) {
                        const double gain = cost - trial_cost;
                        fit.transform = trial;
                        r = rt;
                        cost = trial_cost;
                        lambda = std::max(lambda * 0.3, 1e-12);
                        improved = true;
                        fit.iterations = iteration + 1;
                        if (gain < 1e-15 * (1.0 + cost)) iteration = 100;  // converged
                        break;
                    }
                }
                lambda *= 10.0;
            }
            if (!improved) break;
        }
    }

    const Eigen::VectorXd r = residuals(fit.transform, source, target);
    double sum = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
        const double e = r.segment<3>(3 * i).norm();
        sum += e * e;
        fit.max_residual = std::max(fit.max_residual, e);
    }
    fit.rms_residual = std::sqrt(sum / double(n));
    return fit;
}

}  // namespace smap::surfacemap
