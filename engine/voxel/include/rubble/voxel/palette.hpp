#pragma once
// Palette: 256 RGBA colours for palette-indexed material volumes; index 0 means empty.

#include <array>
#include <cstdint>

namespace rubble::voxel {

struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 0;
  bool operator==(const Rgba8&) const = default;
};

struct Palette {
  std::array<Rgba8, 256> colours{};
  // Entries 0..size-1 are defined; a voxel whose index is >= size is out of range.
  int size = 256;

  // MagicaVoxel's built-in palette, used by .vox files without an RGBA chunk.
  static Palette magicavoxel_default();
};

}  // namespace rubble::voxel
