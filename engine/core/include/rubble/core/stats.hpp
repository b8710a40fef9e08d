#pragma once
// The project's one percentile, and medians of repeated timings, for benchmarks and reports;
// and, apart, the quantile CapFrameX's figures are defined with.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "rubble/core/assert.hpp"
#include "rubble/core/clock.hpp"

namespace rubble {

// The p-th percentile (0..100) by linear interpolation between the closest ranks (the
// definition of NumPy's default and of Excel's PERCENTILE.INC): rank p/100 * (n - 1) of the
// sorted values. 0 for no values.
inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double rank = p / 100.0 * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (rank - static_cast<double>(lo));
}
inline double median(const std::vector<double>& v) { return percentile(v, 50.0); }

// A second definition, used ONLY where a figure must equal another tool's: the tau-quantile
// (0..1) of Hyndman and Fan's definition 8 (R's type 8, NumPy's "median_unbiased"), as Math.NET
// Numerics computes it (Statistics.Quantile, ArrayStatistics.QuantileInplace), which CapFrameX
// takes its "x% low average" thresholds with. h = (n + 1/3) tau + 1/3 is a 1-based rank into the
// sorted values x_1..x_n: x_1 where h < 1 or tau = 0, x_n where h >= n or tau = 1, else
// x_floor(h) + (h - floor(h)) (x_floor(h)+1 - x_floor(h)). Same arithmetic, same order as
// Math.NET's, so the result is the same double. 0 for no values (Math.NET: NaN).
inline double quantile_r8(std::vector<double> v, double tau) {
  RUBBLE_ASSERT(tau >= 0.0 && tau <= 1.0, "quantile_r8: tau must be in [0, 1]");
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) + 1.0 / 3.0) * tau + 1.0 / 3.0;
  const std::int64_t hf = static_cast<std::int64_t>(h);  // C#'s (int)h: truncation, h > 0
  if (hf <= 0 || tau == 0.0) return v.front();
  if (hf >= static_cast<std::int64_t>(v.size()) || tau == 1.0) return v.back();
  const double a = v[static_cast<std::size_t>(hf - 1)], b = v[static_cast<std::size_t>(hf)];
  return a + (h - static_cast<double>(hf)) * (b - a);
}

// Runs f() `repeats` times and returns the median wall time in milliseconds.
template <class F>
double median_ms(int repeats, F&& f) {
  std::vector<double> times;
  for (int i = 0; i < std::max(1, repeats); ++i) {
    const std::int64_t t0 = now_ns();
    f();
    times.push_back(ns_to_ms(now_ns() - t0));
  }
  return median(times);
}

// Timings of `f`, which returns the milliseconds of its own work: one untimed warm-up call (the
// first call pays for scratch that later ones keep, and threads that were asleep), then
// `repeats` calls and, where they are quick, more until the timed calls add up to
// `min_total_ms`, at most `max_calls` in all. A median of three sub-millisecond builds is
// mostly the machine's noise; one of a few hundred is the build.
template <class F>
std::vector<double> timed_calls(int repeats, double min_total_ms, F&& f, int max_calls = 1000) {
  f();
  std::vector<double> times;
  double total = 0.0;
  while (static_cast<int>(times.size()) < std::max(1, repeats) ||
         (total < min_total_ms && static_cast<int>(times.size()) < max_calls)) {
    times.push_back(f());
    total += times.back();
  }
  return times;
}

// The median wall time of `f` in milliseconds over timed_calls.
template <class F>
double warm_median_ms(int repeats, double min_total_ms, F&& f) {
  return median(timed_calls(repeats, min_total_ms, [&] {
    const std::int64_t t0 = now_ns();
    f();
    return ns_to_ms(now_ns() - t0);
  }));
}

}  // namespace rubble
