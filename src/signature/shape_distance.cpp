#include "signature/shape_distance.h"

#include "core/error.h"
#include "core/fourier.h"
#include "surfacemap/torus_map.h"

#include <algorithm>
#include <cmath>
#include <complex>

namespace smap::signature {

namespace {

constexpr double kSignatureDegree = M_PI / 180.0;
constexpr double kDistinctRotation = 30.0 * kSignatureDegree;
constexpr int kMaxSearchEvaluations = 60;

struct Terms {
    double lambda = 0.0, curvature = 0.0;
};

Terms integrate(const SphereGrid& first, const SphereGrid& second, const Eigen::Matrix3d& R) {
    Terms t;
    for (size_t c = 0; c < first.centres.size(); ++c) {
        double l, h;
        second.sample(R * first.centres[c], l, h);
        const double dl = first.lambda[c] - l, dh = first.mean_curvature[c] - h;
        t.lambda += first.weights[c] * dl * dl;
        t.curvature += first.weights[c] * dh * dh;
    }
    return t;
}

double angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
    return std::acos(std::clamp(0.5 * ((a.transpose() * b).trace() - 1.0), -1.0, 1.0));
}

// A fixed order of representations, so that a pair is always searched the same way round.
bool precedes(const ConformalRepresentation& a, const ConformalRepresentation& b) {
    if (a.vertices != b.vertices) return a.vertices < b.vertices;
    if (a.faces != b.faces) return a.faces < b.faces;
    const auto values = [](const ConformalRepresentation& r) -> const std::vector<double>& {
        return r.genus == 0 ? r.fine.lambda : r.genus == 1 ? r.torus.lambda : r.canonical.lambda;
    };
    const std::vector<double>&x = values(a), &y = values(b);
    return std::lexicographical_compare(x.begin(), x.end(), y.begin(), y.end());
}

using Spectrum = std::vector<std::complex<double>>;

double sum_of_squares(const std::vector<double>& v) {
    double s = 0.0;
    for (const double x : v) s += x * x;
    return s;
}

// The energy on the flat torus of x -> C x + t, the second shape bilinearly interpolated.
Terms integrate_on_torus(const TorusGrid& first, const TorusGrid& second, const Eigen::Matrix2d& C,
                         const Eigen::Vector2d& t) {
    Terms terms;
    const int n = first.size;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const size_t c = size_t(i) * size_t(n) + size_t(j);
            double l, h;
            second.sample(C * Eigen::Vector2d(double(j) / n, double(i) / n) + t, l, h);
            const double dl = first.lambda[c] - l, dh = first.mean_curvature[c] - h;
            terms.lambda += dl * dl;
            terms.curvature += dh * dh;
        }
    const double cell = 4.0 * M_PI / (double(n) * n);
    terms.lambda *= cell;
    terms.curvature *= cell;
    return terms;
}

struct TorusAlignment {
    Eigen::Matrix2d change;
    Eigen::Vector2d translation;
    double score;
};

// Every grid translation for each basis change, scored at once by the FFT (header), the best
// translation refined to a fraction of a grid step by a parabola through its neighbours.
std::vector<TorusAlignment> torus_grid_alignments(const TorusGrid& first, const TorusGrid& second, double beta) {
    const int n = first.size;
    const size_t cells = size_t(n) * size_t(n);
    const double cell = 4.0 * M_PI / double(cells);
    const double first_norms = sum_of_squares(first.lambda) + beta * sum_of_squares(first.mean_curvature);
    const double second_norms = sum_of_squares(second.lambda) + beta * sum_of_squares(second.mean_curvature);
    const auto wrap = [n](long long k) { return size_t(((k % n) + n) % n); };
    std::vector<TorusAlignment> best;
    Spectrum product(cells);
    for (const Eigen::Matrix2d& C : surfacemap::small_unimodular_changes()) {
        // h(x) = f2(C x) has the coefficients H_k = F2_{C^-T k} (x -> C x permutes the nodes).
        const Eigen::Matrix2d D = C.inverse().transpose();
        const long long d00 = std::lround(D(0, 0)), d01 = std::lround(D(0, 1)), d10 = std::lround(D(1, 0)),
                        d11 = std::lround(D(1, 1));
        for (int ki = 0; ki < n; ++ki)
            for (int kj = 0; kj < n; ++kj) {
                const size_t from = wrap(d10 * kj + d11 * ki) * size_t(n) + wrap(d00 * kj + d01 * ki);
                const size_t k = size_t(ki) * size_t(n) + size_t(kj);
                product[k] = first.lambda_spectrum[k] * std::conj(second.lambda_spectrum[from]) +
                             beta * first.mean_curvature_spectrum[k] * std::conj(second.mean_curvature_spectrum[from]);
            }
        // sum_x f(x) h(x + s) = n^4 DFT(F conj(H))(s) for real f, h (fourier.h's normalization).
        const Spectrum correlation = fourier_coefficients_2d(product, n);
        size_t shift = 0;
        for (size_t k = 1; k < cells; ++k)
            if (correlation[k].real() > correlation[shift].real()) shift = k;
        const int si = int(shift / size_t(n)), sj = int(shift % size_t(n));
        const auto at = [&](int i, int j) { return correlation[wrap(i) * size_t(n) + wrap(j)].real(); };
        const auto vertex = [](double below, double centre, double above) {
            const double curvature = below - 2.0 * centre + above;
            return curvature < 0.0 ? std::clamp(0.5 * (below - above) / curvature, -0.5, 0.5) : 0.0;
        };
        const Eigen::Vector2d s((sj + vertex(at(si, sj - 1), at(si, sj), at(si, sj + 1))) / n,
                                (si + vertex(at(si - 1, sj), at(si, sj), at(si + 1, sj))) / n);
        const double scale = double(cells) * double(cells);
        const double score = cell * (first_norms + second_norms - 2.0 * scale * correlation[shift].real());
        // f2(C (x + s)) = f2(C x + C s): the translation is C s.
        best.push_back({C, C * s, score});
    }
    std::sort(best.begin(), best.end(),
              [](const TorusAlignment& x, const TorusAlignment& y) { return x.score < y.score; });
    return best;
}

ShapeDistance torus_distance(const ConformalRepresentation& first, const ConformalRepresentation& second,
                             const ShapeDistanceOptions& o) {
    const std::vector<TorusAlignment> candidates = torus_grid_alignments(first.torus, second.torus, o.beta);
    ShapeDistance result;
    result.evaluations = int(candidates.size());
    TorusAlignment best{Eigen::Matrix2d::Identity(), Eigen::Vector2d::Zero(), INFINITY};
    Terms best_terms;
    for (size_t k = 0; k < candidates.size() && int(k) < o.refined; ++k) {
        const TorusAlignment& c = candidates[k];
        const Terms t = integrate_on_torus(first.torus, second.torus, c.change, c.translation);
        ++result.evaluations;
        const double e = t.lambda + o.beta * t.curvature;
        if (e < best.score) {
            best = {c.change, c.translation, e};
            best_terms = t;
        }
    }
    result.lattice_change = best.change;
    result.translation = best.translation.unaryExpr([](double x) { return x - std::floor(x); });
    result.lambda_energy = best_terms.lambda;
    result.curvature_energy = best_terms.curvature;
    result.energy = best.score;
    result.distance = std::sqrt(result.energy);
    return result;
}

// A value of C's vertices at a point of C.
double value_at(const CanonicalSurfaceValues& c, const std::vector<double>& values, const SurfacePoint& p) {
    const Face& f = c.faces[size_t(p.face)];
    return p.bary[0] * values[size_t(f[0])] + p.bary[1] * values[size_t(f[1])] + p.bary[2] * values[size_t(f[2])];
}

// Per vertex of C, the integrand at symmetry s.
std::vector<Terms> canonical_integrand(const CanonicalSurfaceValues& first, const CanonicalSurfaceValues& second,
                                       int symmetry) {
    std::vector<Terms> terms(size_t(first.vertex_count));
    for (size_t v = 0; v < terms.size(); ++v) {
        const SurfacePoint& p = second.symmetries[size_t(symmetry)][v];
        const double dl = first.lambda[v] - value_at(second, second.lambda, p);
        const double dh = first.mean_curvature[v] - value_at(second, second.mean_curvature, p);
        terms[v] = {dl * dl, dh * dh};
    }
    return terms;
}

ShapeDistance canonical_distance(const ConformalRepresentation& first, const ConformalRepresentation& second,
                                 const ShapeDistanceOptions& o) {
    const CanonicalSurfaceValues &c1 = first.canonical, &c2 = second.canonical;
    if (c1.resolution != c2.resolution || c1.vertex_count != c2.vertex_count)
        fail(SMAP_ERROR_SIZE_MISMATCH, "shape distance: the representations' canonical surfaces differ (resolution " +
                                           std::to_string(c1.resolution) + " and " + std::to_string(c2.resolution) +
                                           "); compute them with one canonical_resolution");
    ShapeDistance result;
    result.energy = INFINITY;
    for (int s = 0; s < int(c2.symmetries.size()); ++s) {
        Terms t;
        const std::vector<Terms> integrand = canonical_integrand(c1, c2, s);
        for (size_t v = 0; v < integrand.size(); ++v) {
            t.lambda += c1.weights[v] * integrand[v].lambda;
            t.curvature += c1.weights[v] * integrand[v].curvature;
        }
        ++result.evaluations;
        const double e = t.lambda + o.beta * t.curvature;
        if (e < result.energy) {
            result.energy = e;
            result.lambda_energy = t.lambda;
            result.curvature_energy = t.curvature;
            result.symmetry = s;
        }
    }
    result.distance = std::sqrt(result.energy);
    return result;
}

}  // namespace

ShapeDistance shape_distance(const ConformalRepresentation& a, const ConformalRepresentation& b,
                             const ShapeDistanceOptions& o) {
    if (!(o.beta >= 0.0) || !std::isfinite(o.beta))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "shape distance: beta must be a finite number >= 0");
    if (o.spread_rotations < 0 || o.refined < 1)
        fail(SMAP_ERROR_INVALID_ARGUMENT, "shape distance: spread_rotations must be >= 0 and refined >= 1");
    if (a.genus != b.genus)
        fail(SMAP_ERROR_WRONG_TOPOLOGY, "shape distance: the shapes have genus " + std::to_string(a.genus) + " and " +
                                            std::to_string(b.genus) +
                                            "; shapes are compared on the canonical domain of their common genus");
    if (a.log_conformal_factor != b.log_conformal_factor)
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "shape distance: one representation holds log lambda, the other lambda; "
             "compute them with the same log_conformal_factor");
    const auto latitudes = [](const ConformalRepresentation& r) {
        return r.genus == 0 ? r.fine.rows : r.genus == 1 ? r.torus.size / 2 : r.canonical.resolution;
    };
    const int rows_a = latitudes(a), rows_b = latitudes(b);
    if (rows_a != rows_b || a.coarse.rows != b.coarse.rows || rows_a == 0)
        fail(SMAP_ERROR_SIZE_MISMATCH, "shape distance: the representations' grids differ (" + std::to_string(rows_a) +
                                           " and " + std::to_string(rows_b) +
                                           " latitudes, or canonical resolutions); compute them with the same options");
    const bool swapped = precedes(b, a);
    const ConformalRepresentation& first = swapped ? b : a;
    const ConformalRepresentation& second = swapped ? a : b;
    if (first.genus >= 2) return canonical_distance(first, second, o);  // the half turns are their own inverses
    if (first.genus == 1) {
        ShapeDistance result = torus_distance(first, second, o);
        if (swapped) {
            // x2 = C x1 + t, so x1 = C^-1 x2 - C^-1 t.
            result.lattice_change = result.lattice_change.inverse().eval().array().round().matrix();
            result.translation =
                (-(result.lattice_change * result.translation)).unaryExpr([](double x) { return x - std::floor(x); });
        }
        return result;
    }
    const auto energy = [&](const SphereGrid& g1, const SphereGrid& g2) {
        return [&g1, &g2, beta = o.beta](const Eigen::Matrix3d& R) {
            const Terms t = integrate(g1, g2, R);
            return t.lambda + beta * t.curvature;
        };
    };
    const auto coarse = energy(first.coarse, second.coarse);

    struct Candidate {
        Eigen::Matrix3d rotation;
        double score;
    };
    std::vector<Candidate> candidates;
    const Eigen::Matrix3d from_first = first.axes.axes.transpose() * first.frame;
    const Eigen::Matrix3d to_second = second.frame.transpose() * second.axes.axes;
    for (const Eigen::Matrix3d& G : surfacemap::signed_permutations())
        candidates.push_back({to_second * G * from_first, 0.0});
    for (const Eigen::Matrix3d& R : surfacemap::spread_rotations(o.spread_rotations)) candidates.push_back({R, 0.0});
    for (Candidate& c : candidates) c.score = coarse(c.rotation);
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& x, const Candidate& y) { return x.score < y.score; });

    ShapeDistance result;
    result.evaluations = int(candidates.size());
    const std::vector<Vec3> axes = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
    surfacemap::RotationSearch best{Eigen::Matrix3d::Identity(), INFINITY, 0};
    std::vector<Eigen::Matrix3d> refined;
    for (const Candidate& c : candidates) {
        if (int(refined.size()) >= o.refined) break;
        bool distinct = true;
        for (const Eigen::Matrix3d& R : refined)
            distinct = distinct && angle_between(R, c.rotation) >= kDistinctRotation;
        if (!distinct) continue;
        refined.push_back(c.rotation);
        const surfacemap::RotationSearch rough = surfacemap::pattern_search_rotation(
            coarse, c.rotation, axes, 8.0 * kSignatureDegree, 1.0 * kSignatureDegree, kMaxSearchEvaluations);
        result.evaluations += rough.evaluations;
        if (rough.score < best.score) best = rough;
    }
    // Only the best is refined further, on the medium grid.
    const auto medium = energy(first.medium, second.medium);
    const surfacemap::RotationSearch close = surfacemap::pattern_search_rotation(
        medium, best.rotation, axes, 1.0 * kSignatureDegree, 0.1 * kSignatureDegree, kMaxSearchEvaluations);
    result.evaluations += close.evaluations;
    result.rotation = close.rotation;
    const Terms t = integrate(first.fine, second.fine, result.rotation);
    result.lambda_energy = t.lambda;
    result.curvature_energy = t.curvature;
    result.energy = t.lambda + o.beta * t.curvature;
    result.distance = std::sqrt(result.energy);
    if (swapped) result.rotation.transposeInPlace();
    return result;
}

std::vector<double> difference_field(const ConformalRepresentation& first, const ConformalRepresentation& second,
                                     const ShapeDistance& distance, double beta) {
    if (!(beta >= 0.0) || !std::isfinite(beta))
        fail(SMAP_ERROR_INVALID_ARGUMENT, "difference field: beta must be a finite number >= 0");
    if (first.genus >= 2) {
        const std::vector<Terms> integrand = canonical_integrand(first.canonical, second.canonical, distance.symmetry);
        std::vector<double> on_c(integrand.size());
        for (size_t v = 0; v < on_c.size(); ++v) on_c[v] = integrand[v].lambda + beta * integrand[v].curvature;
        std::vector<double> field(first.vertex_canonical.size());
        for (size_t w = 0; w < field.size(); ++w) field[w] = value_at(first.canonical, on_c, first.vertex_canonical[w]);
        return field;
    }
    if (first.genus == 1) {
        std::vector<double> field(first.vertex_torus.size());
        for (size_t v = 0; v < field.size(); ++v) {
            const Eigen::Vector2d& x = first.vertex_torus[v];
            double l1, h1, l2, h2;
            first.torus.sample(x, l1, h1);
            second.torus.sample(distance.lattice_change * x + distance.translation, l2, h2);
            field[v] = (l1 - l2) * (l1 - l2) + beta * (h1 - h2) * (h1 - h2);
        }
        return field;
    }
    std::vector<double> field(first.vertex_sphere.size());
    for (size_t v = 0; v < field.size(); ++v) {
        const Vec3& x = first.vertex_sphere[v];
        double l1, h1, l2, h2;
        first.fine.sample(x, l1, h1);
        second.fine.sample(distance.rotation * x, l2, h2);
        field[v] = (l1 - l2) * (l1 - l2) + beta * (h1 - h2) * (h1 - h2);
    }
    return field;
}

nlohmann::ordered_json shape_distance_json(const ConformalRepresentation& first, const ConformalRepresentation& second,
                                           const ShapeDistance& d, double beta, bool log_conformal_factor) {
    const auto number = [](double x) {
        return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json();
    };
    nlohmann::ordered_json r;
    r["distance"] = number(d.distance);
    r["energy"] = number(d.energy);
    r["lambda_energy"] = number(d.lambda_energy);
    r["curvature_energy"] = number(d.curvature_energy);
    r["beta"] = beta;
    r["genus"] = first.genus;
    r["domain"] = first.domain;
    r["conformal_factor"] = log_conformal_factor ? "log lambda" : "lambda";
    if (first.genus == 0) {
        nlohmann::ordered_json rotation = nlohmann::ordered_json::array();
        for (int i = 0; i < 3; ++i) rotation.push_back({d.rotation(i, 0), d.rotation(i, 1), d.rotation(i, 2)});
        r["rotation"] = std::move(rotation);
    } else if (first.genus == 1) {
        r["lattice_change"] = {{d.lattice_change(0, 0), d.lattice_change(0, 1)},
                               {d.lattice_change(1, 0), d.lattice_change(1, 1)}};
        r["translation"] = {d.translation.x(), d.translation.y()};
        r["moduli"] = {first.modulus, second.modulus};
    } else {
        static const char* const kSymmetries[] = {"identity", "half turn about x", "half turn about y",
                                                  "half turn about z"};
        r["symmetry"] = kSymmetries[std::clamp(d.symmetry, 0, 3)];
        r["pairings"] = {first.canonical.pairing, second.canonical.pairing};
        r["canonical_resolution"] = first.canonical.resolution;
    }
    r["domain_maps_converged"] = first.sphere_converged && second.sphere_converged;
    return r;
}

}  // namespace smap::signature
