#include "volume/harmonic_field.h"

#include "core/error.h"
#include "core/numbers.h"
#include "core/parallel.h"

#include <algorithm>
#include <cmath>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#define SMAP_VOLUME_PAIRS 1
#elif defined(__wasm_simd128__)
#include <wasm_simd128.h>
#define SMAP_VOLUME_PAIRS 1
#endif

namespace smap::volume {

namespace {

constexpr Eigen::Index kPointBlock = 64;
constexpr Eigen::Index kSourceBlock = 256;

using Array = Eigen::Array<double, Eigen::Dynamic, Eigen::Dynamic>;

// Per-thread scratch, sized once: a point block x source block of each quantity.
struct Scratch {
    Array dx, dy, dz, kernel, cube;
    Eigen::MatrixXd values, gx, gy, gz;
};

constexpr int kMaxFused = 4;

#if defined(SMAP_VOLUME_PAIRS)
// Two doubles per register: SSE2 (baseline x86-64) or WebAssembly SIMD when it is enabled.
#if defined(__SSE2__)
struct Pair {
    __m128d v;
};
inline Pair pair_load(const double* p) { return {_mm_loadu_pd(p)}; }
inline Pair pair_set(double x) { return {_mm_set1_pd(x)}; }
inline Pair operator+(Pair a, Pair b) { return {_mm_add_pd(a.v, b.v)}; }
inline Pair operator-(Pair a, Pair b) { return {_mm_sub_pd(a.v, b.v)}; }
inline Pair operator*(Pair a, Pair b) { return {_mm_mul_pd(a.v, b.v)}; }
inline Pair pair_inverse_sqrt(Pair x) { return {_mm_div_pd(_mm_set1_pd(1.0), _mm_sqrt_pd(x.v))}; }
inline double pair_sum(Pair x) { return _mm_cvtsd_f64(_mm_add_sd(x.v, _mm_unpackhi_pd(x.v, x.v))); }
#else
struct Pair {
    v128_t v;
};
inline Pair pair_load(const double* p) { return {wasm_v128_load(p)}; }
inline Pair pair_set(double x) { return {wasm_f64x2_splat(x)}; }
inline Pair operator+(Pair a, Pair b) { return {wasm_f64x2_add(a.v, b.v)}; }
inline Pair operator-(Pair a, Pair b) { return {wasm_f64x2_sub(a.v, b.v)}; }
inline Pair operator*(Pair a, Pair b) { return {wasm_f64x2_mul(a.v, b.v)}; }
inline Pair pair_inverse_sqrt(Pair x) { return {wasm_f64x2_div(wasm_f64x2_splat(1.0), wasm_f64x2_sqrt(x.v))}; }
inline double pair_sum(Pair x) { return wasm_f64x2_extract_lane(x.v, 0) + wasm_f64x2_extract_lane(x.v, 1); }
#endif

// Two sources per step: every quantity stays in a register and each of the k components keeps
// its own accumulators, about 2.5 times faster than the array form below. The kernel's
// 1 / (4 pi) is applied once at the end.
template <int K>
void point_sums(const double* sx, const double* sy, const double* sz, const double* const* w, Eigen::Index n,
                const double* p, bool with_jacobians, double* value, double* gx, double* gy, double* gz) {
    const Pair px = pair_set(p[0]), py = pair_set(p[1]), pz = pair_set(p[2]);
    Pair v[K], ax[K], ay[K], az[K];
    for (int c = 0; c < K; ++c) v[c] = ax[c] = ay[c] = az[c] = pair_set(0.0);
    Eigen::Index j = 0;
    for (; j + 2 <= n; j += 2) {
        const Pair dx = pair_load(sx + j) - px, dy = pair_load(sy + j) - py, dz = pair_load(sz + j) - pz;
        const Pair inverse = pair_inverse_sqrt(dx * dx + dy * dy + dz * dz);
        for (int c = 0; c < K; ++c) v[c] = v[c] + inverse * pair_load(w[c] + j);
        if (!with_jacobians) continue;
        const Pair cube = inverse * inverse * inverse;
        for (int c = 0; c < K; ++c) {
            const Pair g = cube * pair_load(w[c] + j);
            ax[c] = ax[c] + dx * g;
            ay[c] = ay[c] + dy * g;
            az[c] = az[c] + dz * g;
        }
    }
    for (int c = 0; c < K; ++c) {
        value[c] = pair_sum(v[c]);
        gx[c] = pair_sum(ax[c]);
        gy[c] = pair_sum(ay[c]);
        gz[c] = pair_sum(az[c]);
    }
    for (; j < n; ++j) {  // odd source count: the last one
        const double dx = sx[j] - p[0], dy = sy[j] - p[1], dz = sz[j] - p[2];
        const double inverse = 1.0 / std::sqrt(dx * dx + dy * dy + dz * dz), cube = inverse * inverse * inverse;
        for (int c = 0; c < K; ++c) {
            value[c] += inverse * w[c][j];
            gx[c] += dx * cube * w[c][j];
            gy[c] += dy * cube * w[c][j];
            gz[c] += dz * cube * w[c][j];
        }
    }
}
#endif

// Few components (a map, texture coordinates): one point at a time against all sources, the
// sums reduced in registers. About 2.5 times faster than the matrix-product form for k = 3,
// which pays for packing operands it then uses for only three columns. Without two-lane SIMD,
// Eigen array expressions over source blocks that stay in L1.
void evaluate_fused(const PointMatrix& s, const Eigen::MatrixXd& weights, const Eigen::Ref<const PointMatrix>& points,
                    Eigen::Index first, Eigen::Index last, bool with_jacobians, FieldEvaluation& out) {
    const Eigen::Index n = s.rows(), k = weights.cols();
#if defined(SMAP_VOLUME_PAIRS)
    const double* w[kMaxFused] = {};
    for (Eigen::Index c = 0; c < k; ++c) w[c] = weights.col(c).data();
#else
    Eigen::ArrayXd dx(kSourceBlock), dy(kSourceBlock), dz(kSourceBlock), r(kSourceBlock);
#endif
    for (Eigen::Index i = first; i < last; ++i) {
        const double p[3] = {points(i, 0), points(i, 1), points(i, 2)};
        double value[kMaxFused] = {}, gx[kMaxFused] = {}, gy[kMaxFused] = {}, gz[kMaxFused] = {};
#if defined(SMAP_VOLUME_PAIRS)
        const double *sx = s.col(0).data(), *sy = s.col(1).data(), *sz = s.col(2).data();
        switch (k) {
            case 1: point_sums<1>(sx, sy, sz, w, n, p, with_jacobians, value, gx, gy, gz); break;
            case 2: point_sums<2>(sx, sy, sz, w, n, p, with_jacobians, value, gx, gy, gz); break;
            case 3: point_sums<3>(sx, sy, sz, w, n, p, with_jacobians, value, gx, gy, gz); break;
            default: point_sums<4>(sx, sy, sz, w, n, p, with_jacobians, value, gx, gy, gz); break;
        }
#else
        for (Eigen::Index j0 = 0; j0 < n; j0 += kSourceBlock) {
            const Eigen::Index sc = std::min(kSourceBlock, n - j0);
            auto x = dx.head(sc), y = dy.head(sc), z = dz.head(sc), inverse = r.head(sc);
            x = s.col(0).segment(j0, sc).array() - p[0];
            y = s.col(1).segment(j0, sc).array() - p[1];
            z = s.col(2).segment(j0, sc).array() - p[2];
            inverse = (x.square() + y.square() + z.square()).rsqrt();
            for (Eigen::Index c = 0; c < k; ++c) value[c] += (inverse * weights.col(c).segment(j0, sc).array()).sum();
            if (!with_jacobians) continue;
            inverse = inverse.cube();  // 1 / r^3 by multiplications, cheaper than a division
            x *= inverse;
            y *= inverse;
            z *= inverse;
            for (Eigen::Index c = 0; c < k; ++c) {
                const auto wc = weights.col(c).segment(j0, sc).array();
                gx[c] += (x * wc).sum();
                gy[c] += (y * wc).sum();
                gz[c] += (z * wc).sum();
            }
        }
#endif
        for (Eigen::Index c = 0; c < k; ++c) {
            out.values(i, c) = kInverseFourPi * value[c];
            if (with_jacobians) {
                out.gradient[0](i, c) = kInverseFourPi * gx[c];
                out.gradient[1](i, c) = kInverseFourPi * gy[c];
                out.gradient[2](i, c) = kInverseFourPi * gz[c];
            }
        }
    }
}

}  // namespace

FieldEvaluation HarmonicField::evaluate(const Eigen::Ref<const PointMatrix>& points, bool with_jacobians,
                                        int threads) const {
    if (!sources_) fail(SMAP_ERROR_INVALID_ARGUMENT, "the harmonic field has not been solved");
    const PointMatrix& s = *sources_;
    const Eigen::Index p = points.rows(), n = s.rows(), k = weights_.cols();
    FieldEvaluation out;
    out.values = Eigen::MatrixXd::Zero(p, k);
    if (with_jacobians)
        for (auto& g : out.gradient) g = Eigen::MatrixXd::Zero(p, k);
    if (p == 0) return out;
    if (!points.allFinite()) fail(SMAP_ERROR_NON_FINITE_COORDINATE, "evaluation points must be finite");

    const Eigen::Index blocks = (p + kPointBlock - 1) / kPointBlock;
    if (k <= kMaxFused) {
        parallel_for(blocks, resolve_threads(threads), 4, [&](std::ptrdiff_t first, std::ptrdiff_t last) {
            evaluate_fused(s, weights_, points, first * kPointBlock, std::min(p, Eigen::Index(last) * kPointBlock),
                           with_jacobians, out);
        });
        return out;
    }
    // Many components (frames of a sequence solved together): the kernel block is shared by all
    // of them through matrix products.
    parallel_for(blocks, resolve_threads(threads), 4, [&](std::ptrdiff_t first, std::ptrdiff_t last) {
        Scratch t;
        for (std::ptrdiff_t b = first; b < last; ++b) {
            const Eigen::Index i0 = b * kPointBlock, pc = std::min(kPointBlock, p - i0);
            t.values.setZero(pc, k);
            if (with_jacobians) {
                t.gx.setZero(pc, k);
                t.gy.setZero(pc, k);
                t.gz.setZero(pc, k);
            }
            const auto px = points.col(0).segment(i0, pc).array();
            const auto py = points.col(1).segment(i0, pc).array();
            const auto pz = points.col(2).segment(i0, pc).array();
            for (Eigen::Index j0 = 0; j0 < n; j0 += kSourceBlock) {
                const Eigen::Index sc = std::min(kSourceBlock, n - j0);
                // d = s - x, one row per point, one column per source.
                t.dx = s.col(0).segment(j0, sc).transpose().array().replicate(pc, 1) - px.replicate(1, sc);
                t.dy = s.col(1).segment(j0, sc).transpose().array().replicate(pc, 1) - py.replicate(1, sc);
                t.dz = s.col(2).segment(j0, sc).transpose().array().replicate(pc, 1) - pz.replicate(1, sc);
                t.cube = (t.dx.square() + t.dy.square() + t.dz.square()).rsqrt();  // 1 / r for now
                t.kernel = kInverseFourPi * t.cube;
                const auto w = weights_.middleRows(j0, sc);
                t.values.noalias() += t.kernel.matrix() * w;
                if (with_jacobians) {
                    t.cube = t.kernel * t.cube.square();  // 1 / (4 pi r^3)
                    t.dx *= t.cube;
                    t.dy *= t.cube;
                    t.dz *= t.cube;
                    t.gx.noalias() += t.dx.matrix() * w;
                    t.gy.noalias() += t.dy.matrix() * w;
                    t.gz.noalias() += t.dz.matrix() * w;
                }
            }
            out.values.middleRows(i0, pc) = t.values;
            if (with_jacobians) {
                out.gradient[0].middleRows(i0, pc) = t.gx;
                out.gradient[1].middleRows(i0, pc) = t.gy;
                out.gradient[2].middleRows(i0, pc) = t.gz;
            }
        }
    });
    return out;
}

PointMatrix HarmonicField::map_points(const Eigen::Ref<const PointMatrix>& points, int threads) const {
    if (dimension() != 3)
        fail(SMAP_ERROR_INVALID_ARGUMENT,
             "mapping points needs a 3-component field, this one has " + std::to_string(dimension()));
    return evaluate(points, false, threads).values;
}

}  // namespace smap::volume
