#pragma once
// Private helpers shared by the octree's builders and walkers.

#include <array>
#include <cstdint>

#include <glm/vec3.hpp>

#include "rubble/octree/octree.hpp"  // sub_cells_mask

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

// The set bits of a voxel word. Inline arithmetic: the baseline x86-64 target has no popcnt
// instruction, and __builtin_popcountll there is a call into libgcc (5 % of a menger build).
constexpr unsigned popcount64(std::uint64_t x) {
  x -= (x >> 1) & 0x5555555555555555ull;
  x = (x & 0x3333333333333333ull) + ((x >> 2) & 0x3333333333333333ull);
  x = (x + (x >> 4)) & 0x0f0f0f0f0f0f0f0full;
  return static_cast<unsigned>((x * 0x0101010101010101ull) >> 56);
}
static_assert(popcount64(0) == 0 && popcount64(~0ull) == 64 && popcount64(0x8000000000000001ull) == 2 &&
              popcount64(0x00ff00ff00ff00ffull) == 32);

// Bit i set iff voxel word `bits` has a bit in sub-cell i (bits & kSubCellMask[i]): ORs each
// 2^3 sub-cell into its lowest voxel (bit 2sx + 8sy + 32sz), then packs those 8 bits. The
// same as the loop over kSubCellMask, without its 8 data-dependent branches.
constexpr std::uint8_t sub_cells_any(std::uint64_t bits) {
  std::uint64_t t = bits | (bits >> 1);  // x pairs
  t |= t >> 4;                           // y pairs
  t |= t >> 16;                          // z pairs
  t &= 0x0000050500000505ull;            // bits 0, 2, 8, 10, 32, 34, 40, 42
  t = (t | (t >> 1)) & 0x0000030300000303ull;
  t = (t | (t >> 6)) & 0x0000000f0000000full;
  return static_cast<std::uint8_t>((t | (t >> 28)) & 0xffu);
}

// Both checked against kSubCellMask at compile time: every voxel bit alone (sub_cells_any is
// made of shifts, ORs and ANDs with constants, so it distributes over OR: single bits cover
// every word) and every set of sub-cells.
constexpr bool sub_cell_helpers_agree() {
  for (int v = 0; v < 64; ++v) {
    const int sub = ((v >> 1) & 1) | (((v >> 3) & 1) << 1) | (((v >> 5) & 1) << 2);
    if (sub_cells_any(std::uint64_t{1} << v) != (1u << sub)) return false;
  }
  for (unsigned c = 0; c < 256; ++c) {
    std::uint64_t m = 0;
    for (int i = 0; i < 8; ++i)
      if (c & (1u << i)) m |= kSubCellMask[static_cast<std::size_t>(i)];
    if (sub_cells_mask(static_cast<std::uint8_t>(c)) != m) return false;
  }
  return true;
}
static_assert(sub_cell_helpers_agree(), "sub_cells_any / sub_cells_mask disagree with kSubCellMask");

}  // namespace rubble::octree::detail
