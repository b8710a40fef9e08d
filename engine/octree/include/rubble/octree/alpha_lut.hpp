#pragma once
// AlphaLut: maps a voxel value to the 8-bit alpha the octree reads. Scalar volumes go through
// a transfer function (16-bit values through its window); material volumes are solid wherever
// the palette index is not 0.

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
  // XXH3 of the table: identifies the transfer function in saved octrees.
  std::uint64_t hash() const;

 private:
  int bits_ = 8;
  std::vector<std::uint8_t> table_;  // 256 or 65536 entries
};

}  // namespace rubble::octree
