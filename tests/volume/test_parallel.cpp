// The parallel loop under the volumetric kernels: every index is visited exactly once whatever
// the thread count, the work really is spread over threads where the build has them (natively
// and in the SMAP_WASM_THREADS build, where a silent fallback to one thread would pass every
// other test), and a worker's exception reaches the caller. (test_least_squares.cpp checks that a
// factorization split over threads gives the single-threaded answer.)
#include <doctest.h>

#include "core/parallel.h"

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

using namespace smap;
using namespace smap::volume;

#if !defined(__EMSCRIPTEN__) || defined(__EMSCRIPTEN_PTHREADS__)
constexpr bool kHasThreads = true;
#else
constexpr bool kHasThreads = false;
#endif

TEST_SUITE("volume") {

TEST_CASE("parallel_for visits every index once for any thread count and chunk size") {
    for (int threads : {1, 2, 3, 4, 7})
        for (std::ptrdiff_t count : {1, 5, 64, 1000, 1001})
            for (std::ptrdiff_t min_chunk : {1, 16, 256}) {
                std::vector<std::atomic<int>> visits(static_cast<size_t>(count));
                for (auto& v : visits) v = 0;
                parallel_for(count, threads, min_chunk, [&](std::ptrdiff_t b, std::ptrdiff_t e) {
                    for (std::ptrdiff_t i = b; i < e; ++i) ++visits[size_t(i)];
                });
                int wrong = 0;
                for (auto& v : visits) wrong += v != 1;
                CHECK_MESSAGE(wrong == 0, "threads ", threads, " count ", count, " min_chunk ", min_chunk);
            }
    parallel_for(0, 4, 1, [](std::ptrdiff_t, std::ptrdiff_t) { FAIL("called for an empty range"); });
}

TEST_CASE("parallel_for runs on several threads where the build has threads") {
    std::mutex lock;
    std::set<std::thread::id> ids;
    std::atomic<int> inside{0}, overlap{0};
    parallel_for(4, 2, 1, [&](std::ptrdiff_t, std::ptrdiff_t) {
        {
            std::lock_guard<std::mutex> guard(lock);
            ids.insert(std::this_thread::get_id());
        }
        // Both chunks in flight at once: the second thread ran, not the caller after the first.
        if (++inside == 2) ++overlap;
        for (int spin = 0; kHasThreads && spin < 2000 && inside < 2; ++spin) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        --inside;
    });
    if (kHasThreads) {
        CHECK(ids.size() == 2);
        CHECK(overlap == 1);
        CHECK(resolve_threads(2) == 2);
    } else {
        CHECK(ids.size() == 1);
        CHECK(resolve_threads(2) == 1);
    }
    CHECK(resolve_threads(0) >= 1);
#ifdef SMAP_WASM_MAX_THREADS
    // More threads than the build's Worker pool can serve would wait forever on a browser.
    CHECK(resolve_threads(1000) == SMAP_WASM_MAX_THREADS);
#endif
}

TEST_CASE("an exception thrown on a worker reaches the caller after every worker finished") {
    std::atomic<int> finished{0};
    CHECK_THROWS_AS(parallel_for(300, 3, 1,
                                 [&](std::ptrdiff_t b, std::ptrdiff_t e) {
                                     // The caller's chunk is the slow one, so a rethrow before
                                     // the join would be seen as finished < 3.
                                     if (b == 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
                                     ++finished;
                                     if (e == 300) throw std::runtime_error("worker");
                                 }),
                    std::runtime_error);
    CHECK(finished == (kHasThreads ? 3 : 1));
}

TEST_CASE("a team's members all see each other's writes after every barrier") {
    for (int threads : {1, 2, 3}) {
        CAPTURE(threads);
        std::vector<std::atomic<int>> slot(3);
        for (auto& v : slot) v = -1;
        std::atomic<int> stale{0}, sizes{0}, size_seen{0};
        constexpr int kPhases = 2000;
        parallel_team(threads, [&](int member, int size, TeamBarrier& barrier) {
            ++sizes;
            size_seen = size;
            for (int phase = 0; phase < kPhases; ++phase) {
                slot[size_t(member)].store(phase, std::memory_order_relaxed);
                barrier.arrive_and_wait();
                for (int other = 0; other < size; ++other)
                    if (slot[size_t(other)].load(std::memory_order_relaxed) != phase) ++stale;
                barrier.arrive_and_wait();
            }
        });
        const int expected = kHasThreads ? threads : 1;
        CHECK(sizes == expected);
        CHECK(size_seen == expected);
        CHECK(stale == 0);
    }
}

}  // TEST_SUITE
