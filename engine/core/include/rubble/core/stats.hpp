#pragma once
// The project's one percentile, and medians of repeated timings, for benchmarks and reports.

#include <algorithm>
#include <cmath>
#include <vector>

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
