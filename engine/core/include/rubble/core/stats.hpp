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

}  // namespace rubble
