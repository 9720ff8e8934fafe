// smap core: a minimal parallel loop for the dense kernels (evaluation, factorization updates,
// grid sampling), and a team of threads that meets at barriers (the re-solve of
// volume/least_squares.h, the two sides of a curve signature).
//
// Natively, and in the threaded WebAssembly build (SMAP_WASM_THREADS: Emscripten pthreads, Web
// Workers over a shared heap), the work is split into contiguous chunks run on std::thread. The
// default WebAssembly build has no threads (pages without cross-origin isolation get no
// SharedArrayBuffer), so everything runs on the calling thread there. A thread that cannot be
// created (resource limits; an exhausted worker pool in wasm) is no error: the team is smaller and
// the work is split over the threads that did start. Workers must not call Progress::report (cancellation belongs to the caller,
// between calls); an exception thrown by a worker (std::bad_alloc) is carried to the caller and
// rethrown there after all workers joined.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <memory>

#if !defined(__EMSCRIPTEN__) || defined(__EMSCRIPTEN_PTHREADS__)
#define SMAP_PARALLEL_THREADS 1
#include <system_error>
#include <thread>
#include <vector>
#endif

namespace smap {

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

// The members of a team wait for each other at arrive_and_wait(). Spinning, not a condition
// variable: the team's phases (one panel of a triangular factor, a millisecond) are too short
// for a sleeping thread to be woken in time; after a while of spinning a waiter yields, so a
// loaded machine (more threads than cores) still makes progress.
class TeamBarrier {
public:
    explicit TeamBarrier(int size) : size_(size) {}
    void arrive_and_wait() {
        if (size_ <= 1) return;
        const int generation = generation_.load(std::memory_order_acquire);
        if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == size_) {
            arrived_.store(0, std::memory_order_relaxed);
            generation_.fetch_add(1, std::memory_order_acq_rel);
            return;
        }
        for (int spins = 0; generation_.load(std::memory_order_acquire) == generation; ++spins) {
#ifdef SMAP_PARALLEL_THREADS
            if (spins > 4000) std::this_thread::yield();
#endif
        }
    }
    int size() const { return size_; }

private:
    int size_;
    std::atomic<int> arrived_{0};
    std::atomic<int> generation_{0};
};

// Runs body(member, team_size, barrier) on a team of up to `threads` threads, member 0 being the
// calling thread. The team is as large as the threads that could be started (1 where none can,
// and always in the wasm build without threads), so a body must split its work by team_size,
// not by `threads`. Every member must pass the same barriers; an exception is rethrown on the
// caller after all members finished, so a body that can throw must not leave the others waiting
// (the bodies here only compute).
template <class Body>
void parallel_team(int threads, Body&& body) {
#ifdef SMAP_PARALLEL_THREADS
    if (threads > 1) {
        // Members start only once the team's size is known: a thread that fails to start
        // shrinks the team instead of leaving the barrier one short.
        std::atomic<int> team_size{0};
        std::vector<std::thread> pool;
        pool.reserve(size_t(threads - 1));
        std::vector<std::exception_ptr> errors(static_cast<size_t>(threads));
        std::unique_ptr<TeamBarrier> barrier;
        std::atomic<TeamBarrier*> shared_barrier{nullptr};
        auto run = [&](int member) {
            int size = 0;
            while ((size = team_size.load(std::memory_order_acquire)) == 0) std::this_thread::yield();
            try {
                body(member, size, *shared_barrier.load(std::memory_order_acquire));
            } catch (...) {
                errors[size_t(member)] = std::current_exception();
            }
        };
        for (int member = 1; member < threads; ++member) {
            try {
                pool.emplace_back(run, int(pool.size()) + 1);
            } catch (const std::system_error&) {
                break;
            }
        }
        barrier = std::make_unique<TeamBarrier>(int(pool.size()) + 1);
        shared_barrier.store(barrier.get(), std::memory_order_release);
        team_size.store(int(pool.size()) + 1, std::memory_order_release);
        run(0);
        for (auto& t : pool) t.join();
        for (auto& error : errors)
            if (error) std::rethrow_exception(error);
        return;
    }
#else
    (void)threads;
#endif
    TeamBarrier alone(1);
    body(0, 1, alone);
}

// Calls body(begin, end) on disjoint chunks covering [0, count), each at least min_chunk long
// (except possibly the last), on up to `threads` threads: one chunk per member of a team
// (parallel_team), so a thread that cannot start shrinks the chunking instead of failing.
template <class Body>
void parallel_for(std::ptrdiff_t count, int threads, std::ptrdiff_t min_chunk, Body&& body) {
    if (count <= 0) return;
    const std::ptrdiff_t max_workers = std::max<std::ptrdiff_t>(1, count / std::max<std::ptrdiff_t>(1, min_chunk));
    const int workers = int(std::min<std::ptrdiff_t>(std::max(1, threads), max_workers));
    parallel_team(workers, [&](int member, int size, TeamBarrier&) {
        const std::ptrdiff_t chunk = (count + size - 1) / size;
        const std::ptrdiff_t b = std::min(count, member * chunk), e = std::min(count, (member + 1) * chunk);
        if (b < e) body(b, e);
    });
}

}  // namespace smap
