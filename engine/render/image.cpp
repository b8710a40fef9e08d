#include "rubble/render/image.hpp"

#include <algorithm>

#include <cmath>
#include <cstdlib>

#include <stb_image.h>
#include <stb_image_write.h>

#include "rubble/core/file.hpp"

namespace rubble::render {

void Image::flip_rows() {
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height / 2; ++y)
    std::swap_ranges(rgba.begin() + static_cast<std::ptrdiff_t>(y * row),
                     rgba.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                     rgba.begin() + static_cast<std::ptrdiff_t>((height - 1 - y) * row));
}

Image Image::filled(int width, int height, std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a) {
  Image im;
  im.width = width;
  im.height = height;
  im.rgba.resize(static_cast<std::size_t>(width) * height * 4);
  for (std::size_t i = 0; i < im.rgba.size(); i += 4) {
    im.rgba[i] = r;
    im.rgba[i + 1] = g;
    im.rgba[i + 2] = b;
    im.rgba[i + 3] = a;
  }
  return im;
}

Result<void> write_png(const std::filesystem::path& path, const Image& image) {
  RUBBLE_ASSERT(image.rgba.size() == static_cast<std::size_t>(image.width) * image.height * 4,
                "write_png: pixel buffer does not match the size");
  if (path.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
  }
  // Encoded in memory, then written by the one checked writer (never stb's own fopen).
  std::vector<std::uint8_t> png;
  const auto append = [](void* context, void* data, int size) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(context);
    out->insert(out->end(), static_cast<const std::uint8_t*>(data), static_cast<const std::uint8_t*>(data) + size);
  };
  if (stbi_write_png_to_func(append, &png, image.width, image.height, 4, image.rgba.data(), image.width * 4) == 0)
    return make_error(path.string(), ": cannot encode the PNG");
  return write_file_bytes(path, png);
}

Result<Image> read_png(const std::filesystem::path& path) {
  int w = 0, h = 0, channels = 0;
  stbi_uc* data = stbi_load(path.string().c_str(), &w, &h, &channels, 4);
  if (data == nullptr) return make_error(path.string(), ": cannot read the PNG (", stbi_failure_reason(), ")");
  Image im;
  im.width = w;
  im.height = h;
  im.rgba.assign(data, data + static_cast<std::size_t>(w) * h * 4);
  stbi_image_free(data);
  return im;
}

ImageDifference compare_images(const Image& a, const Image& b) {
  RUBBLE_ASSERT(a.width == b.width && a.height == b.height, "compare_images: sizes differ");
  ImageDifference d;
  double sum = 0.0;
  std::size_t differing = 0;
  const std::size_t pixels = static_cast<std::size_t>(a.width) * a.height;
  for (std::size_t p = 0; p < pixels; ++p) {
    int worst = 0;
    for (std::size_t c = 0; c < 3; ++c) {
      const int diff = std::abs(int(a.rgba[p * 4 + c]) - int(b.rgba[p * 4 + c]));
      sum += double(diff) * diff;
      worst = std::max(worst, diff);
    }
    d.max_channel_diff = std::max(d.max_channel_diff, worst);
    if (worst > 16) ++differing;
  }
  d.rmse = pixels ? std::sqrt(sum / double(pixels * 3)) : 0.0;
  d.differing_fraction = pixels ? double(differing) / double(pixels) : 0.0;
  return d;
}

}  // namespace rubble::render
