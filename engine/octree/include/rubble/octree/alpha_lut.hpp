#pragma once
// AlphaLut: maps a voxel value to the 8-bit alpha the octree reads. Scalar volumes go through
// a transfer function (16-bit values through its window); material volumes are solid wherever
// the palette index is not 0.

#include <algorithm>
#include <bit>
#include <cstdint>
#include <span>
#include <vector>

#include "rubble/voxel/transfer_function.hpp"

namespace rubble::octree {

class AlphaLut {
 public:
  // 8-bit scalar data: alpha of table entry v.
  static AlphaLut from_transfer_function8(const voxel::TransferFunction& tf);
  // 16-bit scalar data: alpha of the entry the window maps v to.
  static AlphaLut from_transfer_function16(const voxel::TransferFunction& tf);
  // Palette-indexed material volumes: 0 for index 0, 255 otherwise.
  static AlphaLut solid8();

  int bits() const { return bits_; }
  std::uint8_t operator()(std::uint32_t value) const { return table_[value]; }
  std::span<const std::uint8_t> table() const { return table_; }
  // The alpha range over the values lo..hi (lo <= hi, both in the table), as min | max << 8:
  // two lookups in a sparse table of ranges over power-of-two runs of values, so a brick's
  // value range decides whether its alphas are all equal without touching its voxels.
  std::uint16_t alpha_range(std::uint32_t lo, std::uint32_t hi) const {
    const unsigned k = static_cast<unsigned>(std::bit_width(hi - lo + 1)) - 1u;
    const std::uint16_t* level = ranges_.data() + static_cast<std::size_t>(k) * table_.size();
    const std::uint16_t a = level[lo], b = level[hi + 1 - (1u << k)];
    const unsigned mn = std::min(a & 0xffu, b & 0xffu), mx = std::max(a >> 8, b >> 8);
    return static_cast<std::uint16_t>(mn | (mx << 8));
  }
  // 8-bit tables a brick's alphas are computed from its values by, without a lookup each:
  // alpha = value (the ramp transfer function), or one alpha for 0 and one for every other
  // value (solid8, material volumes).
  bool identity() const { return identity_; }
  bool two_valued() const { return two_valued_; }
  // XXH3 of the table: identifies the transfer function in saved octrees.
  std::uint64_t hash() const;

 private:
  int bits_ = 8;
  void make_ranges();
  std::vector<std::uint8_t> table_;  // 256 or 65536 entries
  bool identity_ = false, two_valued_ = false;
  // Level k, entry v: the alpha range (min | max << 8) over values v..v + 2^k - 1 (clipped to
  // the table); 9 levels for 8-bit data (4.5 KiB), 17 for 16-bit (2.1 MiB).
  std::vector<std::uint16_t> ranges_;
};

}  // namespace rubble::octree
