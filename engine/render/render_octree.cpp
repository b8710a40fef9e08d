#include "rubble/render/render_octree.hpp"

#include <algorithm>
#include <cmath>

#include "rubble/octree/alpha_lut.hpp"
#include "rubble/octree/build.hpp"

namespace rubble::render {
namespace {

// Alpha 1 from table entry `first` on: a voxel that could reach the iso value counts as full.
// 16-bit data lands on 256 entries, so the step is put at the entry holding the iso value,
// which can only keep more cells (never skip a crossing).
voxel::TransferFunction step_at(int first) {
  first = std::clamp(first, 0, 255);
  std::vector<voxel::ControlPoint> points;
  if (first > 0) {
    points.push_back({0.0f, glm::vec4(0.0f)});
    if (first > 1) points.push_back({float(first - 1), glm::vec4(0.0f)});
  }
  points.push_back({float(first), glm::vec4(1.0f)});
  if (first < 255) points.push_back({255.0f, glm::vec4(1.0f)});
  return voxel::TransferFunction::from_points(points).value();
}

}  // namespace

octree::Octree build_solid_octree(const voxel::Volume8& indices) {
  return octree::build_octree(indices, octree::AlphaLut::solid8(), {});
}

octree::Octree build_scalar_octree(const voxel::ScalarVolume& volume, RenderMode mode,
                                   const voxel::TransferFunction& tf, float iso_value) {
  RUBBLE_ASSERT(mode != RenderMode::Solid, "build_scalar_octree: solid mode draws material volumes");
  const int iso_entry = static_cast<int>(std::floor(iso_value * 255.0f));
  return std::visit(
      [&](const auto& vol) {
        using T = typename std::decay_t<decltype(vol)>::value_type;
        const voxel::TransferFunction classify = mode == RenderMode::Volume ? tf : step_at(iso_entry);
        const octree::AlphaLut lut = sizeof(T) == 1 ? octree::AlphaLut::from_transfer_function8(classify)
                                                    : octree::AlphaLut::from_transfer_function16(classify);
        return octree::build_octree(vol, lut, {});
      },
      volume);
}

}  // namespace rubble::render
