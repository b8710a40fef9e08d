#include "rubble/octree/alpha_lut.hpp"

#include "rubble/core/hash.hpp"

namespace rubble::octree {

AlphaLut AlphaLut::from_transfer_function8(const voxel::TransferFunction& tf) {
  AlphaLut lut;
  lut.bits_ = 8;
  const auto rgba = tf.to_rgba8();
  lut.table_.resize(256);
  for (std::size_t i = 0; i < 256; ++i) lut.table_[i] = rgba[i].a;
  return lut;
}

AlphaLut AlphaLut::from_transfer_function16(const voxel::TransferFunction& tf) {
  AlphaLut lut;
  lut.bits_ = 16;
  const auto rgba = tf.to_rgba8();
  lut.table_.resize(65536);
  for (std::uint32_t v = 0; v < 65536; ++v)
    lut.table_[v] = rgba[tf.index_of(static_cast<std::uint16_t>(v))].a;
  return lut;
}

AlphaLut AlphaLut::solid8() {
  AlphaLut lut;
  lut.bits_ = 8;
  lut.table_.assign(256, 255);
  lut.table_[0] = 0;
  return lut;
}

std::uint64_t AlphaLut::hash() const { return hash_bytes(table_.data(), table_.size(), 0x0c7); }

}  // namespace rubble::octree
