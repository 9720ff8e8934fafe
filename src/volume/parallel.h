// smap volume: a minimal parallel loop for the dense kernels (evaluation, factorization updates,
// grid sampling).
//
// Natively, and in the threaded WebAssembly build (SMAP_WASM_THREADS: Emscripten pthreads, Web
// Workers over a shared heap), the work is split into contiguous chunks run on std::thread. The
// default WebAssembly build has no threads (pages without cross-origin isolation get no
// SharedArrayBuffer), so everything runs on the calling thread there. A thread that cannot be
// created (resource limits; an exhausted worker pool in wasm) is no error: its chunk runs on the
// calling thread. Workers must not call Progress::report (cancellation belongs to the caller,
// between calls); an exception thrown by a worker (std::bad_alloc) is carried to the caller and
// rethrown there after all workers joined.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>

#if !defined(__EMSCRIPTEN__) || defined(__EMSCRIPTEN_PTHREADS__)
#define SMAP_PARALLEL_THREADS 1
#include <system_error>
#include <thread>
#include <vector>
#endif

namespace smap::volume {

// Number of worker threads to use for `requested` (0 = all hardware threads); always 1 in the
// wasm build without threads.
inline int resolve_threads(int requested) {
#ifdef SMAP_PARALLEL_THREADS
    const unsigned hw = std::thread::hardware_concurrency();
    int threads = requested > 0 ? requested : hw == 0 ? 1 : int(hw);
#ifdef __EMSCRIPTEN__
#ifndef SMAP_WASM_MAX_THREADS
#error "the threaded wasm build defines SMAP_WASM_MAX_THREADS (CMake option SMAP_WASM_THREADS)"
#endif
    // Only the Workers started with the module can run a thread while the caller waits for it
    // (CMakeLists.txt makes SMAP_WASM_MAX_THREADS - 1 of them): the chunks of more threads would
    // fail to start and run on the caller after its own.
    threads = std::min(threads, SMAP_WASM_MAX_THREADS);
#endif
    return threads;
#else
    (void)requested;
    return 1;
#endif
}

// Calls body(begin, end) on disjoint chunks covering [0, count), each at least min_chunk long
// (except possibly the last), on up to `threads` threads.
template <class Body>
void parallel_for(std::ptrdiff_t count, int threads, std::ptrdiff_t min_chunk, Body&& body) {
    if (count <= 0) return;
#ifdef SMAP_PARALLEL_THREADS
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
            if (b >= e) continue;
            try {
                pool.emplace_back(run, w, b, e);
            } catch (const std::system_error&) {
                run(w, b, e);
            }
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
