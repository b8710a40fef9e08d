#pragma once
// Image: 8-bit RGBA pixels, top row first. PNG screenshots (stb_image_write) and the
// comparison the golden-image tests and the benchmark use.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "rubble/core/result.hpp"

namespace rubble::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4, top row first

  static Image filled(int width, int height, std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a = 255);
  // Reverses the row order: GL reads the bottom row first, images keep the top row first.
  void flip_rows();
  const std::uint8_t* pixel(int x, int y) const { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
  std::uint8_t* pixel(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
};

Result<void> write_png(const std::filesystem::path& path, const Image& image);
Result<Image> read_png(const std::filesystem::path& path);

// How far apart two images of the same size are, over the RGB channels in 0..255 units.
struct ImageDifference {
  double rmse = 0.0;           // root mean square over all channels of all pixels
  int max_channel_diff = 0;    // the largest difference of one channel
  double differing_fraction = 0.0;  // pixels with any channel off by more than 16
};
// Asserts that both images have the same size.
ImageDifference compare_images(const Image& a, const Image& b);

}  // namespace rubble::render
