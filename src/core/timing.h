// smap core: wall-clock time of the stages that reports and benchmarks print.
#pragma once

#include <chrono>

namespace smap {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace smap
