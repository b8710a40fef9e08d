#include "rubble/octree/alpha_reader.hpp"

#include <algorithm>
#include <cstring>

#include <glm/common.hpp>

namespace rubble::octree {

template <class T>
VolumeAlphaReader<T>::VolumeAlphaReader(const voxel::DenseVolume<T>& volume, const AlphaLut& alpha)
    : volume_(volume), alpha_(alpha) {
  RUBBLE_ASSERT(alpha.bits() == 8 * static_cast<int>(sizeof(T)), "AlphaLut bit depth must match the volume");
}

template <class T>
void VolumeAlphaReader<T>::brick_sums(int bx0, int bx1, int by, int bz, std::uint32_t* out) const {
  const glm::ivec3 d = volume_.dims();
  std::fill(out, out + (bx1 - bx0), 0u);
  const int x0 = bx0 * 4;
  const int x1 = std::min(bx1 * 4, d.x);
  const T* data = volume_.data().data();
  const std::uint8_t* lut = alpha_.table().data();
  const int y1 = std::min(by * 4 + 4, d.y), z1 = std::min(bz * 4 + 4, d.z);
  for (int z = bz * 4; z < z1; ++z)
    for (int y = by * 4; y < y1; ++y) {
      // Rows are contiguous along x: one pass, four voxels to a brick.
      const T* row = data + volume_.index(0, y, z);
      std::uint32_t* o = out - bx0;
      int x = x0;
      for (; x + 4 <= x1; x += 4)
        o[x >> 2] += static_cast<std::uint32_t>(lut[row[x]]) + lut[row[x + 1]] + lut[row[x + 2]] + lut[row[x + 3]];
      for (; x < x1; ++x) o[x >> 2] += lut[row[x]];
    }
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
