#include "rubble/voxel/palette.hpp"

namespace rubble::voxel {

// The default palette of the MagicaVoxel file format, generated rather than tabulated:
// entries 1..215 are the 6x6x6 web-safe cube {ff,cc,99,66,33,00} without black, red slowest
// and blue fastest; then ten tones {ee,dd,bb,aa,88,77,55,44,22,11} of blue, of green, of red,
// and of grey; entry 0 is transparent black.
Palette Palette::magicavoxel_default() {
  Palette p;
  int i = 1;
  for (int r = 0; r < 6; ++r)
    for (int g = 0; g < 6; ++g)
      for (int b = 0; b < 6; ++b) {
        if (r == 5 && g == 5 && b == 5) continue;  // black is left out of the cube
        auto level = [](int k) { return static_cast<std::uint8_t>(0xff - 0x33 * k); };
        p.colours[i++] = Rgba8{level(r), level(g), level(b), 0xff};
      }
  constexpr std::uint8_t tones[10] = {0xee, 0xdd, 0xbb, 0xaa, 0x88, 0x77, 0x55, 0x44, 0x22, 0x11};
  for (std::uint8_t t : tones) p.colours[i++] = Rgba8{0, 0, t, 0xff};
  for (std::uint8_t t : tones) p.colours[i++] = Rgba8{0, t, 0, 0xff};
  for (std::uint8_t t : tones) p.colours[i++] = Rgba8{t, 0, 0, 0xff};
  for (std::uint8_t t : tones) p.colours[i++] = Rgba8{t, t, t, 0xff};
  p.size = 256;
  return p;
}

}  // namespace rubble::voxel
