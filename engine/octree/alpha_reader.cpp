#include "rubble/octree/alpha_reader.hpp"

#include <algorithm>
#include <cstring>

namespace rubble::octree {

template <class T>
VolumeAlphaReader<T>::VolumeAlphaReader(const voxel::DenseVolume<T>& volume, const AlphaLut& alpha)
    : volume_(volume), alpha_(alpha) {
  RUBBLE_ASSERT(alpha.bits() == 8 * static_cast<int>(sizeof(T)), "AlphaLut bit depth must match the volume");
}

template <class T>
void VolumeAlphaReader<T>::read_bricks(int bx0, int bx1, int by, int bz, std::uint8_t* out) const {
  const glm::ivec3 d = volume_.dims();
  const std::size_t bytes = static_cast<std::size_t>(bx1 - bx0) * 64;
  const int x0 = bx0 * 4;
  const int x1 = std::min(bx1 * 4, d.x);
  if (x1 < bx1 * 4 || by * 4 + 4 > d.y || bz * 4 + 4 > d.z) std::memset(out, 0, bytes);
  const auto data = volume_.data();
  const std::uint8_t* lut = alpha_.table().data();
  for (int z = 0; z < 4; ++z) {
    const int vz = bz * 4 + z;
    if (vz >= d.z) break;
    for (int y = 0; y < 4; ++y) {
      const int vy = by * 4 + y;
      if (vy >= d.y) break;
      const T* row = data.data() + volume_.index(0, vy, vz);
      std::uint8_t* o = out + 4 * y + 16 * z;
      // Rows are contiguous along x: read them in order, scatter into the bricks.
      for (int x = x0; x < x1; ++x) o[((x - x0) >> 2) * 64 + (x & 3)] = lut[row[x]];
    }
  }
}

template class VolumeAlphaReader<std::uint8_t>;
template class VolumeAlphaReader<std::uint16_t>;

}  // namespace rubble::octree
