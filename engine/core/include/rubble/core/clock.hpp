#pragma once
// Monotonic time in nanoseconds, the one clock every timer in Rubble reads.

#include <chrono>
#include <cstdint>

namespace rubble {

inline std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

inline double ns_to_ms(std::int64_t ns) { return static_cast<double>(ns) * 1e-6; }

}  // namespace rubble
