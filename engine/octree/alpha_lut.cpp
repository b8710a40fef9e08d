#include "rubble/octree/alpha_lut.hpp"

#include "rubble/core/hash.hpp"

namespace rubble::octree {

AlphaLut AlphaLut::from_transfer_function8(const voxel::TransferFunction& tf) {
  AlphaLut lut;
  lut.bits_ = 8;
  const auto rgba = tf.to_rgba8();
  lut.table_.resize(256);
  for (std::size_t i = 0; i < 256; ++i) lut.table_[i] = rgba[i].a;
  lut.make_ranges();
  return lut;
}

AlphaLut AlphaLut::from_transfer_function16(const voxel::TransferFunction& tf) {
  AlphaLut lut;
  lut.bits_ = 16;
  const auto rgba = tf.to_rgba8();
  lut.table_.resize(65536);
  for (std::uint32_t v = 0; v < 65536; ++v)
    lut.table_[v] = rgba[tf.index_of(static_cast<std::uint16_t>(v))].a;
  lut.make_ranges();
  return lut;
}

AlphaLut AlphaLut::solid8() {
  AlphaLut lut;
  lut.bits_ = 8;
  lut.table_.assign(256, 255);
  lut.table_[0] = 0;
  lut.make_ranges();
  return lut;
}

void AlphaLut::make_ranges() {
  const std::size_t n = table_.size();
  identity_ = two_valued_ = n == 256;
  for (std::size_t v = 0; v < n && identity_; ++v) identity_ = table_[v] == v;
  for (std::size_t v = 2; v < n && two_valued_; ++v) two_valued_ = table_[v] == table_[1];
  const int levels = static_cast<int>(std::bit_width(n));  // runs of 1 .. n values
  ranges_.resize(static_cast<std::size_t>(levels) * n);
  for (std::size_t v = 0; v < n; ++v) ranges_[v] = static_cast<std::uint16_t>(table_[v] | (table_[v] << 8));
  for (int k = 1; k < levels; ++k) {
    const std::uint16_t* below = ranges_.data() + static_cast<std::size_t>(k - 1) * n;
    std::uint16_t* level = ranges_.data() + static_cast<std::size_t>(k) * n;
    const std::size_t half = std::size_t{1} << (k - 1);
    for (std::size_t v = 0; v < n; ++v) {
      if (v + half >= n) {
        level[v] = below[v];
        continue;
      }
      const std::uint16_t a = below[v], b = below[v + half];
      level[v] = static_cast<std::uint16_t>(std::min(a & 0xff, b & 0xff) | (std::max(a >> 8, b >> 8) << 8));
    }
  }
}

std::uint64_t AlphaLut::hash() const { return hash_bytes(table_.data(), table_.size(), 0x0c7); }

}  // namespace rubble::octree
