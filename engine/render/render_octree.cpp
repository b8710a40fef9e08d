#include "rubble/render/render_octree.hpp"

#include <algorithm>
#include <cmath>

#include "rubble/octree/alpha_lut.hpp"
#include "rubble/octree/full_build.hpp"

namespace rubble::render {
namespace {

// 1 where a voxel or one of its 26 neighbours is visible, else 0: a trilinear sample reads the
// 2^3 voxels around it, so a sample in a voxel that is 0 here reads only invisible voxels and an
// empty octree node of this mask can be skipped whole.
voxel::Volume8 dilated_mask(glm::ivec3 dims, const std::vector<std::uint8_t>& visible) {
  std::vector<std::uint8_t> a = visible, b(a.size());
  const auto idx = [&](int x, int y, int z) { return (static_cast<std::size_t>(z) * dims.y + y) * dims.x + x; };
  // Separable max filter, one axis at a time.
  for (int axis = 0; axis < 3; ++axis) {
    const glm::ivec3 step(axis == 0, axis == 1, axis == 2);
    for (int z = 0; z < dims.z; ++z)
      for (int y = 0; y < dims.y; ++y)
        for (int x = 0; x < dims.x; ++x) {
          const glm::ivec3 p(x, y, z);
          std::uint8_t m = a[idx(x, y, z)];
          const glm::ivec3 lo = p - step, hi = p + step;
          if (lo[axis] >= 0) m = std::max(m, a[idx(lo.x, lo.y, lo.z)]);
          if (hi[axis] < dims[axis]) m = std::max(m, a[idx(hi.x, hi.y, hi.z)]);
          b[idx(x, y, z)] = m;
        }
    std::swap(a, b);
  }
  auto mask = voxel::Volume8::create(dims).value();
  std::copy(a.begin(), a.end(), mask.mutable_data().begin());
  return mask;
}

}  // namespace

octree::Octree build_solid_octree(const voxel::Volume8& indices, octree::SubdivisionRule rule) {
  return octree::build_octree(indices, octree::AlphaLut::solid8(), {.rule = rule});
}

voxel::Volume8 scalar_render_mask(const voxel::ScalarVolume& volume, RenderMode mode,
                                  const voxel::TransferFunction& tf, float iso_value) {
  RUBBLE_ASSERT(mode != RenderMode::Solid, "scalar_render_mask: solid mode draws material volumes");
  return std::visit(
      [&](const auto& vol) {
        using T = typename std::decay_t<decltype(vol)>::value_type;
        const double range = sizeof(T) == 1 ? 255.0 : 65535.0;
        // Volume mode: visible where the transfer function gives alpha > 0. Iso mode: where the
        // value reaches the iso value (a crossing needs such a voxel in the footprint).
        const T iso_raw = static_cast<T>(std::clamp(std::ceil(double(iso_value) * range - 1e-6), 0.0, range));
        const auto data = vol.data();
        std::vector<std::uint8_t> visible(data.size());
        for (std::size_t i = 0; i < data.size(); ++i) {
          if (mode == RenderMode::Isosurface) {
            visible[i] = data[i] >= iso_raw ? 1 : 0;
          } else if constexpr (sizeof(T) == 1) {
            visible[i] = tf.alpha(data[i]) > 0.0f ? 1 : 0;
          } else {
            visible[i] = tf.alpha16(data[i]) > 0.0f ? 1 : 0;
          }
        }
        return dilated_mask(vol.dims(), visible);
      },
      volume);
}

octree::Octree build_scalar_octree(const voxel::ScalarVolume& volume, RenderMode mode,
                                   const voxel::TransferFunction& tf, float iso_value, octree::SubdivisionRule rule) {
  RUBBLE_ASSERT(mode != RenderMode::Solid, "build_scalar_octree: solid mode draws material volumes");
  return octree::build_octree(scalar_render_mask(volume, mode, tf, iso_value), octree::AlphaLut::solid8(), {.rule = rule});
}

}  // namespace rubble::render
