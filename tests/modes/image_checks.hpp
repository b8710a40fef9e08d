#pragma once
// Whether a screenshot shows something: the share of pixels that differ from its top-left
// pixel (the background) by more than a few levels. A renderer that draws nothing scores 0.

#include <cstdlib>
#include <filesystem>
#include <string>

#include "rubble/render/image.hpp"
#include "run_rubble.hpp"  // test::shell_quoted

namespace rubble::test {

inline double drawn_fraction(const render::Image& image) {
  if (image.width == 0 || image.height == 0) return 0.0;
  const std::uint8_t* bg = image.pixel(0, 0);
  std::size_t differing = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(static_cast<int>(p[c]) - static_cast<int>(bg[c])));
      differing += d > 6 ? 1 : 0;
    }
  return static_cast<double>(differing) / (static_cast<double>(image.width) * image.height);
}

// The drawn fraction of a PNG file, or -1 when it cannot be read.
inline double drawn_fraction(const std::filesystem::path& png) {
  auto image = render::read_png(png);
  return image ? drawn_fraction(image.value()) : -1.0;
}

}  // namespace rubble::test
