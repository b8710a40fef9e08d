#pragma once
// Private helpers shared by the octree's builders and walkers.

#include <array>
#include <cstdint>

#include <glm/vec3.hpp>

namespace rubble::octree::detail {

// Child i of a cell sits at offset (i & 1, i >> 1 & 1, i >> 2 & 1).
inline glm::ivec3 octant_offset(int i) { return {i & 1, (i >> 1) & 1, (i >> 2) & 1}; }

inline glm::ivec3 ceil_div(glm::ivec3 a, int b) { return (a + (b - 1)) / b; }

// Voxels in a cell of level k when the cube has 2^max_level voxels per side.
inline std::uint64_t cell_voxels(int max_level, int k) {
  const std::uint64_t side = std::uint64_t{1} << (max_level - k);
  return side * side * side;
}

// average_unorm16 of a cell of 2^shift voxels: the same value without a 64-bit division by a
// variable (num / (510 * 2^shift) == (num >> shift) / 510, and the compiler turns / 510 into
// a multiply).
inline std::uint16_t average_unorm16_pow2(std::uint64_t alpha_sum, int shift) {
  const std::uint64_t num = alpha_sum * 65535u * 2u + (std::uint64_t{255} << shift);
  return static_cast<std::uint16_t>((num >> shift) / 510u);
}

inline std::uint8_t bit8(int i) { return static_cast<std::uint8_t>(1u << i); }

// Bit of voxel (x, y, z) inside a 4^3 brick.
inline int brick_bit(glm::ivec3 local) { return local.x | (local.y << 2) | (local.z << 4); }

// Bit masks of the 8 voxels of each 2^3 sub-cell of a 4^3 brick.
constexpr std::array<std::uint64_t, 8> make_sub_cell_masks() {
  std::array<std::uint64_t, 8> m{};
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x) {
        const int sub = (x >> 1) | ((y >> 1) << 1) | ((z >> 1) << 2);
        m[static_cast<std::size_t>(sub)] |= std::uint64_t{1} << (x | (y << 2) | (z << 4));
      }
  return m;
}
inline constexpr std::array<std::uint64_t, 8> kSubCellMask = make_sub_cell_masks();

}  // namespace rubble::octree::detail
