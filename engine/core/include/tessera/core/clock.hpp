#pragma once
// Wall-clock milliseconds, the one unit every timing in Tessera reports.
#include <chrono>

namespace tessera {

using Clock = std::chrono::steady_clock;

[[nodiscard]] inline double millisecondsBetween(Clock::time_point start, Clock::time_point end) {
    return std::chrono::duration<double, std::milli>(end - start).count();
}

[[nodiscard]] inline double millisecondsSince(Clock::time_point start) { return millisecondsBetween(start, Clock::now()); }

}  // namespace tessera
