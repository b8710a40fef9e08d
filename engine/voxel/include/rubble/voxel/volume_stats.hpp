#pragma once
// What a volume holds, for `rubble info` and for checks in tests and benchmarks.

#include <cstdint>

#include "rubble/voxel/dense_volume.hpp"

namespace rubble::voxel {

struct VolumeStats {
  std::uint64_t voxels = 0;
  std::uint64_t nonzero = 0;
  std::uint32_t min = 0, max = 0;    // over all voxels
  std::uint32_t distinct_nonzero = 0;  // distinct non-zero values (palette indices in use)
};

template <class T>
VolumeStats compute_stats(const DenseVolume<T>& volume) {
  VolumeStats s;
  const auto data = volume.data();
  s.voxels = data.size();
  if (data.empty()) return s;
  std::vector<bool> seen(std::size_t{1} << (8 * sizeof(T)), false);
  T lo = data[0], hi = data[0];
  for (T v : data) {
    lo = v < lo ? v : lo;
    hi = v > hi ? v : hi;
    if (v != 0) {
      ++s.nonzero;
      if (!seen[v]) {
        seen[v] = true;
        ++s.distinct_nonzero;
      }
    }
  }
  s.min = lo;
  s.max = hi;
  return s;
}

inline VolumeStats compute_stats(const ScalarVolume& v) {
  return std::visit([](const auto& vol) { return compute_stats(vol); }, v);
}

}  // namespace rubble::voxel
