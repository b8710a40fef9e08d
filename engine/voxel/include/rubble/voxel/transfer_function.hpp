#pragma once
// TransferFunction: a 256-entry RGBA table built from cubic-spline control points (as the 2011
// study did). The alpha channel is what the octree reads. 8-bit data indexes the table
// directly; 16-bit data maps through an intensity window [lo, hi] onto 0..255.

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec4.hpp>

#include "rubble/core/result.hpp"
#include "rubble/voxel/palette.hpp"

namespace rubble::voxel {

struct ControlPoint {
  float x = 0.0f;                // table position, 0..255
  glm::vec4 rgba{0.0f};          // each channel 0..1
};

// 16-bit values in [lo, hi] map linearly onto table entries 0..255; outside they clamp.
struct IntensityWindow {
  float lo = 0.0f;
  float hi = 65535.0f;
};

class TransferFunction {
 public:
  // Control points must be finite, strictly increasing in x within 0..255, channels in 0..1;
  // at least one. Between points each channel follows a monotone cubic (Fritsch-Carlson), so
  // the curve never overshoots: alpha stays in 0..1 and is flat where the points are flat.
  static Result<TransferFunction> from_points(std::vector<ControlPoint> points,
                                              IntensityWindow window = {});
  // A linear alpha ramp from 0 at 0 to 1 at 255, grey to white.
  static TransferFunction ramp();

  const std::array<glm::vec4, 256>& table() const { return table_; }
  const std::vector<ControlPoint>& points() const { return points_; }
  IntensityWindow window() const { return window_; }

  float alpha(std::uint8_t value) const { return table_[value].a; }
  std::uint8_t index_of(std::uint16_t value16) const;
  float alpha16(std::uint16_t value16) const { return table_[index_of(value16)].a; }
  // The table as 8-bit RGBA, for a GPU texture.
  std::array<Rgba8, 256> to_rgba8() const;

 private:
  std::vector<ControlPoint> points_;
  IntensityWindow window_;
  std::array<glm::vec4, 256> table_{};
};

// {"points": [{"x": 0, "rgba": [0, 0, 0, 0]}, {"x": 255, "rgba": [1, 1, 1, 1]}],
//  "window": [0, 65535]}   ("window" optional)
Result<TransferFunction> parse_transfer_function(std::string_view json_text, std::string_view source);
std::string transfer_function_json(const TransferFunction& tf);
Result<TransferFunction> load_transfer_function(const std::filesystem::path& path);
Result<void> save_transfer_function(const std::filesystem::path& path, const TransferFunction& tf);

}  // namespace rubble::voxel
