// smap volume: a minimal parallel loop for the dense kernels (evaluation, factorization updates,
// grid sampling).
//
// Natively the work is split into contiguous chunks run on std::thread; under Emscripten (no
// threads in our wasm build) everything runs on the calling thread. Workers must not call
// Progress::report (cancellation belongs to the caller, between calls); an exception thrown by a
// worker (std::bad_alloc) is carried to the caller and rethrown there after all workers joined.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>

#ifndef __EMSCRIPTEN__
#include <thread>
#include <vector>
#endif

namespace smap::volume {

// Number of worker threads to use for `requested` (0 = all hardware threads); always 1 in wasm.
inline int resolve_threads(int requested) {
#ifdef __EMSCRIPTEN__
    (void)requested;
    return 1;
#else
    if (requested > 0) return requested;
    const unsigned hw = std::thread::hardware_concurrency();
    return hw == 0 ? 1 : int(hw);
#endif
}

// Calls body(begin, end) on disjoint chunks covering [0, count), each at least min_chunk long
// (except possibly the last), on up to `threads` threads.
template <class Body>
void parallel_for(std::ptrdiff_t count, int threads, std::ptrdiff_t min_chunk, Body&& body) {
    if (count <= 0) return;
#ifndef __EMSCRIPTEN__
    const std::ptrdiff_t max_workers = std::max<std::ptrdiff_t>(1, count / std::max<std::ptrdiff_t>(1, min_chunk));
    const int workers = int(std::min<std::ptrdiff_t>(std::max(1, threads), max_workers));
    if (workers > 1) {
        std::vector<std::thread> pool;
        std::vector<std::exception_ptr> errors(static_cast<size_t>(workers));
        pool.reserve(size_t(workers - 1));
        const std::ptrdiff_t chunk = (count + workers - 1) / workers;
        auto run = [&body, &errors](int w, std::ptrdiff_t b, std::ptrdiff_t e) {
            try {
                body(b, e);
            } catch (...) {
                errors[size_t(w)] = std::current_exception();
            }
        };
        for (int w = 1; w < workers; ++w) {
            const std::ptrdiff_t b = std::min(count, w * chunk), e = std::min(count, (w + 1) * chunk);
            if (b < e) pool.emplace_back(run, w, b, e);
        }
        run(0, std::ptrdiff_t(0), std::min(count, chunk));
        for (auto& t : pool) t.join();
        for (auto& error : errors)
            if (error) std::rethrow_exception(error);
        return;
    }
#else
    (void)threads;
    (void)min_chunk;
#endif
    body(std::ptrdiff_t(0), count);
}

}  // namespace smap::volume
