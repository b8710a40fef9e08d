#pragma once
// A 16-bit test scan made in the test: a 32^3 little-endian ball, 4000 at the centre voxel (16, 16, 16) falling
// to 0 at radius 14 (or `radius`) and beyond, so its values span 0..4000 (a 0..65535 default would miss it).

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "rubble/core/file.hpp"

namespace rubble::test {

inline std::filesystem::path write_ball16(const std::filesystem::path& dir, double radius = 14.0,
                                          const std::string& name = "ball16.raw") {
  constexpr int n = 32;
  std::vector<std::uint8_t> bytes;
  bytes.reserve(n * n * n * 2);
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const double r = std::sqrt(static_cast<double>((x - 16) * (x - 16) + (y - 16) * (y - 16) + (z - 16) * (z - 16)));
        const auto v = static_cast<std::uint16_t>(std::lround(4000.0 * std::max(0.0, 1.0 - r / radius)));
        bytes.push_back(static_cast<std::uint8_t>(v & 0xff));
        bytes.push_back(static_cast<std::uint8_t>(v >> 8));
      }
  const auto path = dir / name;
  if (!write_file_bytes(path, bytes)) return {};
  return path;
}

}  // namespace rubble::test
