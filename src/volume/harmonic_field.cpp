#include "volume/harmonic_field.h"

#include "core/error.h"
#include "volume/parallel.h"

#include <algorithm>
#include <string>

namespace smap::volume {

namespace {

constexpr double kInverseFourPi = 0.079577471545947667884441881686257;
constexpr Eigen::Index kPointBlock = 64;
constexpr Eigen::Index kSourceBlock = 256;

using Array = Eigen::Array<double, Eigen::Dynamic, Eigen::Dynamic>;

// Per-thread scratch, sized once: a point block x source block of each quantity.
struct Scratch {
    Array dx, dy, dz, kernel, cube;
    Eigen::MatrixXd values, gx, gy, gz;
};

constexpr int kMaxFused = 4;

// Few components (a map, texture coordinates): one point at a time against a source block that
// stays in L1, every sum reduced in registers. About 2.5 times faster than the matrix-product
// form for k = 3, which pays for packing operands it then uses for only three columns.
void evaluate_fused(const PointMatrix& s, const Eigen::MatrixXd& weights, const Eigen::Ref<const PointMatrix>& points,
                    Eigen::Index first, Eigen::Index last, bool with_jacobians, FieldEvaluation& out) {
    const Eigen::Index n = s.rows(), k = weights.cols();
    Eigen::ArrayXd dx(kSourceBlock), dy(kSourceBlock), dz(kSourceBlock), r(kSourceBlock), kernel(kSourceBlock);
    for (Eigen::Index i = first; i < last; ++i) {
        const double px = points(i, 0), py = points(i, 1), pz = points(i, 2);
        double value[kMaxFused] = {}, gx[kMaxFused] = {}, gy[kMaxFused] = {}, gz[kMaxFused] = {};
        for (Eigen::Index j0 = 0; j0 < n; j0 += kSourceBlock) {
            const Eigen::Index sc = std::min(kSourceBlock, n - j0);
            auto x = dx.head(sc), y = dy.head(sc), z = dz.head(sc), inverse = r.head(sc), kv = kernel.head(sc);
            x = s.col(0).segment(j0, sc).array() - px;
            y = s.col(1).segment(j0, sc).array() - py;
            z = s.col(2).segment(j0, sc).array() - pz;
            inverse = (x.square() + y.square() + z.square()).rsqrt();
            kv = kInverseFourPi * inverse;
            for (Eigen::Index c = 0; c < k; ++c) value[c] += (kv * weights.col(c).segment(j0, sc).array()).sum();
            if (!with_jacobians) continue;
            inverse = kv * inverse.square();  // 1 / (4 pi r^3): multiplications, cheaper than a division
            x *= inverse;
            y *= inverse;
            z *= inverse;
            for (Eigen::Index c = 0; c < k; ++c) {
                const auto w = weights.col(c).segment(j0, sc).array();
                gx[c] += (x * w).sum();
                gy[c] += (y * w).sum();
                gz[c] += (z * w).sum();
            }
        }
        for (Eigen::Index c = 0; c < k; ++c) {
            out.values(i, c) = value[c];
            if (with_jacobians) {
                out.gradient[0](i, c) = gx[c];
                out.gradient[1](i, c) = gy[c];
                out.gradient[2](i, c) = gz[c];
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
