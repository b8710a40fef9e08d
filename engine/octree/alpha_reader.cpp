#include "rubble/octree/alpha_reader.hpp"

#include <algorithm>
#include <array>
#include <cstring>

#include <glm/common.hpp>

namespace rubble::octree {

template <class T>
VolumeAlphaReader<T>::VolumeAlphaReader(const voxel::DenseVolume<T>& volume, const AlphaLut& alpha)
    : volume_(volume), alpha_(alpha) {
  RUBBLE_ASSERT(alpha.bits() == 8 * static_cast<int>(sizeof(T)), "AlphaLut bit depth must match the volume");
}

namespace {

// One brick row's sums, and with `kRanges` its per-brick alpha min and max as well. A template
// so that the sums-only pass (the study's rule) keeps its tight loop.
template <bool kRanges, class T>
void row_sums(const voxel::DenseVolume<T>& volume, const std::uint8_t* lut, int bx0, int bx1, int by, int bz,
              std::uint32_t* out, std::uint16_t* ranges) {
  const glm::ivec3 d = volume.dims();
  const int n = bx1 - bx0;
  std::fill(out, out + n, 0u);
  std::array<std::uint8_t, 256> lo, hi;  // bricks per call are at most 256 (OctreeBuilder's unit)
  if constexpr (kRanges) {
    RUBBLE_ASSERT(n <= 256, "brick_sums: at most 256 bricks per call when ranges are wanted");
    lo.fill(255);
    hi.fill(0);
  }
  const int x0 = bx0 * 4;
  const int x1 = std::min(bx1 * 4, d.x);
  const T* data = volume.data().data();
  const int y1 = std::min(by * 4 + 4, d.y), z1 = std::min(bz * 4 + 4, d.z);
  for (int z = bz * 4; z < z1; ++z)
    for (int y = by * 4; y < y1; ++y) {
      // Rows are contiguous along x: one pass, four voxels to a brick.
      const T* row = data + volume.index(0, y, z);
      std::uint32_t* o = out - bx0;
      int x = x0;
      for (; x + 4 <= x1; x += 4) {
        const std::uint8_t a0 = lut[row[x]], a1 = lut[row[x + 1]], a2 = lut[row[x + 2]], a3 = lut[row[x + 3]];
        o[x >> 2] += static_cast<std::uint32_t>(a0) + a1 + a2 + a3;
        if constexpr (kRanges) {
          const auto b = static_cast<std::size_t>((x >> 2) - bx0);
          lo[b] = std::min({lo[b], a0, a1, a2, a3});
          hi[b] = std::max({hi[b], a0, a1, a2, a3});
        }
      }
      for (; x < x1; ++x) {
        const std::uint8_t a = lut[row[x]];
        o[x >> 2] += a;
        if constexpr (kRanges) {
          const auto b = static_cast<std::size_t>((x >> 2) - bx0);
          lo[b] = std::min(lo[b], a);
          hi[b] = std::max(hi[b], a);
        }
      }
    }
  if constexpr (kRanges) {
    // A brick that reaches past the volume holds padding voxels of alpha 0.
    const bool rows_partial = y1 - by * 4 < 4 || z1 - bz * 4 < 4;
    for (int b = 0; b < n; ++b) {
      const bool partial = rows_partial || (bx0 + b) * 4 + 4 > d.x;
      const std::uint8_t mn = partial ? std::uint8_t{0} : lo[static_cast<std::size_t>(b)];
      ranges[b] = static_cast<std::uint16_t>(mn | (hi[static_cast<std::size_t>(b)] << 8));
    }
  }
}

}  // namespace

template <class T>
void VolumeAlphaReader<T>::brick_sums(int bx0, int bx1, int by, int bz, std::uint32_t* out,
                                      std::uint16_t* ranges) const {
  if (ranges)
    row_sums<true>(volume_, alpha_.table().data(), bx0, bx1, by, bz, out, ranges);
  else
    row_sums<false>(volume_, alpha_.table().data(), bx0, bx1, by, bz, out, nullptr);
}

template <class T>
void VolumeAlphaReader<T>::read_brick(glm::ivec3 brick, std::uint8_t* out) const {
  const glm::ivec3 d = volume_.dims();
  const glm::ivec3 o = brick * 4;
  std::memset(out, 0, 64);
  const T* data = volume_.data().data();
  const std::uint8_t* lut = alpha_.table().data();
  const glm::ivec3 hi = glm::min(o + 4, d);
  for (int z = o.z; z < hi.z; ++z)
    for (int y = o.y; y < hi.y; ++y) {
      const T* row = data + volume_.index(0, y, z);
      for (int x = o.x; x < hi.x; ++x) out[(x - o.x) + 4 * (y - o.y) + 16 * (z - o.z)] = lut[row[x]];
    }
}

template class VolumeAlphaReader<std::uint8_t>;
template class VolumeAlphaReader<std::uint16_t>;

}  // namespace rubble::octree
