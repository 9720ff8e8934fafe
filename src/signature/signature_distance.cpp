#include "signature/signature_distance.h"

#include "core/complex_arithmetic.h"
#include "core/error.h"
#include "core/fourier.h"
#include "core/numbers.h"
#include "signature/curve_signature.h"
#include "surfacemap/moebius.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace smap::signature {

namespace {

constexpr double kLargestCentre = 0.999;  // |a| beyond this squeezes the circle to a point

struct Parameters {
    Complex a = 0.0;
    double t = 0.0, s = 0.0;
};

Complex unit(double angle) { return Complex(std::cos(angle), std::sin(angle)); }

// i z (products: core/complex_arithmetic.h, a factor of about 2 on the fit's inner loop in wasm).
Complex quarter_turn(Complex z) { return Complex(-z.imag(), z.real()); }

// e^{ix} for the small turns between neighbouring samples: the series to x^11 is exact to
// rounding for |x| < 0.1 (the next term is below 2e-20), and cos and sin are several times
// slower than this in wasm, where the fit spends most of its time.
Complex small_turn(double x) {
    if (std::abs(x) >= 0.1) return unit(x);
    const double x2 = x * x;
    const double c = 1.0 - x2 / 2.0 * (1.0 - x2 / 12.0 * (1.0 - x2 / 30.0 * (1.0 - x2 / 56.0 * (1.0 - x2 / 90.0))));
    const double s =
        x * (1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0 * (1.0 - x2 / 72.0 * (1.0 - x2 / 110.0)))));
    return Complex(c, s);
}

class Fit {
public:
    Fit(const std::vector<double>& psi1, const std::vector<double>& psi2, bool fit_rotation)
        : psi1_(psi1), density1_(signature_density(psi1)), fit_rotation_(fit_rotation) {
        // The fixed side of the residual and the unshifted source, on the circle once.
        target_.reserve(psi2.size());
        for (const double x : psi2) target_.push_back(unit(x));
        const size_t N = psi1.size();
        source_.reserve(N);
        step_.reserve(N);
        for (size_t k = 0; k < N; ++k) {
            source_.push_back(unit(psi1[k]));
            step_.push_back(k + 1 < N ? psi1[k + 1] - psi1[k] : psi1[0] + kTwoPi - psi1[k]);
        }
    }

    // unit(evaluate_signature(psi1, theta_k + s)) for every k: the shift is the same number of
    // samples plus the same fraction everywhere, so the interpolated angle is a neighbour's
    // point turned by a fraction of its step.
    Complex shifted_source(size_t k, size_t whole_steps, double fraction) const {
        const size_t j = (k + whole_steps) % source_.size();
        return plain_product(source_[j], small_turn(fraction * step_[j]));
    }

    int unknowns() const { return fit_rotation_ ? 4 : 3; }

    // The normal equations are at most 4 x 4: fixed-size, no allocation per evaluation (the fit
    // runs 100 times per matching of 10 curves against 10).
    double cost(const Parameters& p, Eigen::Matrix4d* jtj = nullptr, Eigen::Vector4d* jtr = nullptr) const {
        const int n = unknowns();
        if (jtj) jtj->setZero();
        if (jtr) jtr->setZero();
        const size_t N = psi1_.size();
        const Complex rotation = unit(p.t);
        const double shift_in_steps = p.s / kTwoPi * double(N);
        const double whole = std::floor(shift_in_steps);
        const double fraction = shift_in_steps - whole;
        const double wrapped = std::fmod(whole, double(N));
        const size_t whole_steps = size_t(wrapped < 0.0 ? wrapped + double(N) : wrapped) % N;
        double total = 0.0;
        for (size_t k = 0; k < N; ++k) {
            const double theta = kTwoPi * double(k) / double(N);
            const Complex u = p.s == 0.0 ? source_[k] : shifted_source(k, whole_steps, fraction);
            const Complex D = 1.0 - plain_product(std::conj(p.a), u);
            // Division by D as multiplication by its conjugate: |D| >= 1 - |a| > 1e-3 here.
            const double norm_D = std::norm(D);
            const Complex inverse_D(D.real() / norm_D, -D.imag() / norm_D);
            const Complex tau = plain_product(rotation, plain_product(u - p.a, inverse_D));
            const Complex r = tau - target_[k];
            total += std::norm(r);
            if (!jtj) continue;
            const Complex d_a = -plain_product(rotation, inverse_D),
                          d_conj_a = plain_product(plain_product(tau, u), inverse_D);
            Complex column[4];
            column[0] = d_a + d_conj_a;
            column[1] = quarter_turn(d_a - d_conj_a);
            column[2] = quarter_turn(tau);
            if (fit_rotation_) {
                const double slope = p.s == 0.0 ? density1_[k] : evaluate_density(density1_, theta + p.s);
                column[3] =
                    quarter_turn(plain_product(plain_product(rotation, plain_product(inverse_D, inverse_D)), u)) *
                    ((1.0 - std::norm(p.a)) * slope);
            }
            for (int i = 0; i < n; ++i) {
                (*jtr)(i) += column[i].real() * r.real() + column[i].imag() * r.imag();
                for (int j = i; j < n; ++j)
                    (*jtj)(i, j) += column[i].real() * column[j].real() + column[i].imag() * column[j].imag();
            }
        }
        if (jtj)
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < i; ++j) (*jtj)(i, j) = (*jtj)(j, i);
        return total;
    }

    struct Run {
        Parameters p;
        double cost = 0.0;
        int iterations = 0;
        bool converged = false;
    };

    Run levenberg_marquardt(Parameters p, int max_iterations, double tolerance) const {
        Run run;
        Eigen::Matrix4d jtj;
        Eigen::Vector4d jtr;
        double current = cost(p, &jtj, &jtr);
        double lambda = 1e-3;
        const int n = unknowns();
        bool fresh = true;  // jtj and jtr are at p, and no trial has been refused since
        for (int it = 0; it < max_iterations; ++it) {
            run.iterations = it + 1;
            Eigen::MatrixXd damped = jtj.topLeftCorner(n, n);
            for (int i = 0; i < n; ++i) damped(i, i) += lambda * std::max(jtj(i, i), 1e-12);
            const Eigen::VectorXd step = damped.ldlt().solve(-jtr.head(n));
            // The Gauss-Newton model's decrease of sum |r|^2 for this step (gradient 2 J^T r,
            // Hessian 2 J^T J), judged only on the lightly damped step after an accepted one:
            // below the tolerance, no step can lower the cost by more than rounding, so the run
            // has converged. Deciding on the model rather than on trial evaluations stops every
            // platform at the same point (libm's last bits differ between native and wasm) and
            // saves the tail of refused trials at every minimum; after a refusal the damping
            // alone shrinks the step, so the test waits for the next accepted one.
            const double predicted = -2.0 * step.dot(jtr.head(n)) - step.dot(jtj.topLeftCorner(n, n) * step);
            if (fresh && predicted <= tolerance * std::max(current, 1e-300)) {
                run.converged = true;
                break;
            }
            Parameters q = p;
            q.a += Complex(step(0), step(1));
            q.t += step(2);
            if (fit_rotation_) q.s += step(3);
            const double trial = std::abs(q.a) < kLargestCentre ? cost(q) : INFINITY;
            if (trial < current) {
                const double decrease = current - trial;
                p = q;
                current = cost(p, &jtj, &jtr);
                lambda = std::max(lambda / 3.0, 1e-12);
                fresh = true;
                if (decrease <= tolerance * std::max(current, 1e-300) || current == 0.0) {
                    run.converged = true;
                    break;
                }
            } else {
                lambda *= 4.0;
                fresh = false;
                if (lambda > 1e12) {  // no step lowers the cost: a minimum to rounding
                    run.converged = true;
                    break;
                }
            }
        }
        run.p = p;
        run.cost = current;
        return run;
    }

private:
    const std::vector<double>& psi1_;
    std::vector<double> density1_;
    std::vector<Complex> target_, source_;
    std::vector<double> step_;  // psi1[k + 1] - psi1[k], the last one across the seam (+2 pi)
    bool fit_rotation_;
};

// A start from the linearized fit: Psi2 = tau(Psi1) with tau(z) = e^{it} (z - a) / (1 - conj(a) z)
// is w - conj(a) w z - e^{it} z + e^{it} a = 0 for z = e^{i Psi1}, w = e^{i Psi2}, which is linear
// in (conj(a), e^{it}, e^{it} a): a 3 x 3 complex least-squares problem, O(N). Its solution need
// not have |e^{it}| = 1; only a and the argument of e^{it} are kept.
bool algebraic_start(const std::vector<double>& psi1, const std::vector<double>& psi2, Parameters& p) {
    Eigen::Matrix3cd normal = Eigen::Matrix3cd::Zero();
    Eigen::Vector3cd right = Eigen::Vector3cd::Zero();
    for (size_t k = 0; k < psi1.size(); ++k) {
        const Complex z = unit(psi1[k]), w = unit(psi2[k]);
        const Eigen::Vector3cd row(-w * z, -z, Complex(1.0));
        normal += row.conjugate() * row.transpose();
        right += row.conjugate() * (-w);
    }
    const Eigen::Vector3cd x = normal.ldlt().solve(right);
    if (!x.allFinite() || std::abs(x(1)) < 1e-12) return false;
    p.a = x(2) / x(1);
    p.t = std::arg(x(1));
    return std::abs(p.a) < kLargestCentre;
}

SignatureDistance one_way(const std::vector<double>& psi1, const std::vector<double>& psi2,
                          const SignatureDistanceOptions& o) {
    const Fit fit(psi1, psi2, o.fit_rotation);
    std::vector<Parameters> starts;
    Parameters algebraic;
    if (algebraic_start(psi1, psi2, algebraic)) starts.push_back(algebraic);
    for (int j = 0; j < o.starts; ++j) {
        Parameters p;
        p.t = kTwoPi * j / o.starts;
        starts.push_back(p);
    }
    Fit::Run best;
    best.cost = INFINITY;
    for (const Parameters& start : starts) {
        const Fit::Run run = fit.levenberg_marquardt(start, o.max_iterations, o.tolerance);
        if (run.cost < best.cost) best = run;
    }
    SignatureDistance d;
    d.distance = std::sqrt(best.cost / double(psi1.size()));
    d.a = best.p.a;
    d.rotation = std::remainder(best.p.t, kTwoPi);
    d.domain_shift = std::remainder(best.p.s, kTwoPi);
    d.tau = Moebius::disk_recentre(d.a, unit(d.rotation));
    d.iterations = best.iterations;
    d.converged = best.converged;
    return d;
}

// v = phi - id at the angles theta_k, phi = tau^{-1} o Psi2 o (Psi1 o R_s)^{-1} (the tangent
// vector whose Weil-Petersson norm is d_WP, signature_distance.h). The samples give phi's graph
// exactly at the nodes x_j = Psi1(theta_j): phi(x_j) = tau^{-1}(Psi2(theta_j - s)); v is known
// there and interpolated linearly (periodically) onto the uniform angles. A Moebius image of
// Psi1 thus gives v = 0 at every node, and no composition of interpolants is needed.
std::vector<double> wp_tangent_samples(const std::vector<double>& psi1, const std::vector<double>& psi2,
                                       const SignatureDistance& fit) {
    const size_t N = psi1.size();
    const double h = kTwoPi / double(N);
    const Moebius back = fit.tau.inverse();
    std::vector<double> node(N), value(N);
    double lifted = 0.0, previous_angle = 0.0;
    for (size_t j = 0; j < N; ++j) {
        const double psi =
            fit.domain_shift == 0.0 ? psi2[j] : evaluate_signature(psi2, h * double(j) - fit.domain_shift);
        const double angle = std::arg(back(unit(psi)));
        lifted = j == 0 ? psi1[0] + std::remainder(angle - psi1[0], kTwoPi)
                        : lifted + std::remainder(angle - previous_angle, kTwoPi);
        previous_angle = angle;
        node[j] = psi1[j];
        value[j] = lifted - psi1[j];
    }
    // v is periodic: v(x + 2 pi) = v(x). Interpolate at theta_k brought into [x_0, x_0 + 2 pi).
    std::vector<double> v(N);
    for (size_t k = 0; k < N; ++k) {
        const double theta = h * double(k);
        const double target = theta - std::floor((theta - node[0]) / kTwoPi) * kTwoPi;
        const size_t j = size_t(std::upper_bound(node.begin(), node.end(), target) - node.begin()) - 1;
        const double low = node[j], high = j + 1 < N ? node[j + 1] : node[0] + kTwoPi;
        const double next = j + 1 < N ? value[j + 1] : value[0];
        const double f = high > low ? (target - low) / (high - low) : 0.0;
        v[k] = (1.0 - f) * value[j] + f * next;
    }
    return v;
}

}  // namespace

double weil_petersson_norm(const std::vector<double>& v) {
    const std::vector<Complex> c = fourier_coefficients(v);
    double total = 0.0;
    for (size_t n = 2; 2 * n < c.size(); ++n) {
        const double f = double(n);
        total += (f * f * f - f) * std::norm(c[n]);
    }
    return std::sqrt(total);
}

SignatureDistance signature_distance(const std::vector<double>& psi1, const std::vector<double>& psi2,
                                     const SignatureDistanceOptions& o) {
    check_signature_samples(psi1, "the first signature");
    check_signature_samples(psi2, "the second signature");
    if (psi1.size() != psi2.size())
        fail(SMAP_ERROR_SIZE_MISMATCH, "the signatures have " + std::to_string(psi1.size()) + " and " +
                                           std::to_string(psi2.size()) + " samples; resample them to one count");
    if (o.starts < 1 || o.max_iterations < 1 || !(o.tolerance > 0.0))
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "signature distance: starts and max_iterations must be >= 1 and the "
             "tolerance positive");
    const auto measured = [&](const std::vector<double>& a, const std::vector<double>& b) {
        SignatureDistance d = one_way(a, b, o);
        d.l2_distance = d.distance;
        if (o.metric == SignatureMetric::WeilPetersson) d.distance = weil_petersson_norm(wp_tangent_samples(a, b, d));
        return d;
    };
    SignatureDistance d = measured(psi1, psi2);
    if (o.symmetric) {
        const SignatureDistance back = measured(psi2, psi1);
        d.distance = 0.5 * (d.distance + back.distance);
        d.l2_distance = 0.5 * (d.l2_distance + back.l2_distance);
        d.converged = d.converged && back.converged;
    }
    return d;
}

}  // namespace smap::signature
