// smap core: Eigen's cache-blocking sizes in WebAssembly.
//
// Natively Eigen reads the caches' sizes from the CPU; in wasm it cannot, and falls back to
// 16 KB / 512 KB / 512 KB, for which its matrix products choose blocks that run 1.4 times slower
// than with the sizes of a typical desktop core's share (measured under Node on 4000 x 96 by
// 96 x 1500 products: 6.7 -> 10.0 GFlop/s for A^T B, 5.4 -> 7.4 for C -= A B; larger last-level
// sizes were slower again). The dense kernels call this first; the setting is made once
// (a function-local static, so thread-safe) and is the same for every caller.
#pragma once

#include <Eigen/Core>

namespace smap {

inline void tune_eigen_blocking() {
#ifdef __EMSCRIPTEN__
    static const bool done = [] {
        Eigen::setCpuCacheSizes(32 * 1024, 256 * 1024, 1024 * 1024);
        return true;
    }();
    (void)done;
#endif
}

}  // namespace smap
