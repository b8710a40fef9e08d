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

// One brick row's alpha sums: the study's rule needs nothing else, so this is its tight loop.
template <class T>
void row_sums(const voxel::DenseVolume<T>& volume, const std::uint8_t* lut, int bx0, int bx1, int by, int bz,
              std::uint32_t* out) {
  const glm::ivec3 d = volume.dims();
  std::fill(out, out + (bx1 - bx0), 0u);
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
      for (; x + 4 <= x1; x += 4)
        o[x >> 2] += static_cast<std::uint32_t>(lut[row[x]]) + lut[row[x + 1]] + lut[row[x + 2]] + lut[row[x + 3]];
      for (; x < x1; ++x) o[x >> 2] += lut[row[x]];
    }
}

// The same with each brick's alpha min and max (the exact rule). The sums decide most bricks
// without a second look: an empty brick (sum 0) is 0..0 and a full one (64 * 255) 255..255.
// Only the others are read again, from cache since their row was just read, so a sparse volume
// costs about what the sums cost.
template <class T>
void row_sums_and_ranges(const voxel::DenseVolume<T>& volume, const std::uint8_t* lut, int bx0, int bx1, int by,
                         int bz, std::uint32_t* out, std::uint16_t* ranges) {
  row_sums(volume, lut, bx0, bx1, by, bz, out);
  const glm::ivec3 d = volume.dims();
  const T* data = volume.data().data();
  const int y1 = std::min(by * 4 + 4, d.y), z1 = std::min(bz * 4 + 4, d.z);
  // Rows or slices past the volume's edge are padding: alpha 0.
  const bool partial_rows = y1 - by * 4 < 4 || z1 - bz * 4 < 4;
  for (int b = 0; b < bx1 - bx0; ++b) {
    if (out[b] == 0) {
      ranges[b] = 0;
      continue;
    }
    if (out[b] == 64u * 255u) {  // only a brick wholly inside the volume can sum to this
      ranges[b] = 0xffff;
      continue;
    }
    const int x0 = (bx0 + b) * 4, x1 = std::min(x0 + 4, d.x);
    unsigned lo = partial_rows || x1 - x0 < 4 ? 0u : 255u, hi = 0;
    for (int z = bz * 4; z < z1; ++z)
      for (int y = by * 4; y < y1; ++y) {
        const T* row = data + volume.index(0, y, z);
        for (int x = x0; x < x1; ++x) {
          const unsigned a = lut[row[x]];
          lo = std::min(lo, a);
          hi = std::max(hi, a);
        }
      }
    ranges[b] = static_cast<std::uint16_t>(lo | (hi << 8));
  }
}

}  // namespace

template <class T>
void VolumeAlphaReader<T>::brick_sums(int bx0, int bx1, int by, int bz, std::uint32_t* out,
                                      std::uint16_t* ranges) const {
  if (ranges)
    row_sums_and_ranges(volume_, alpha_.table().data(), bx0, bx1, by, bz, out, ranges);
  else
    row_sums(volume_, alpha_.table().data(), bx0, bx1, by, bz, out);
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
