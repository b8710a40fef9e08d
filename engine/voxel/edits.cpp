#include "rubble/voxel/edits.hpp"

#include <algorithm>
#include <cmath>

namespace rubble::voxel {
namespace {

// Grows `changed` to hold voxel (x, y, z).
void include_voxel(DirtyBox& changed, int x, int y, int z) {
  const glm::ivec3 p(x, y, z);
  if (changed.empty()) {
    changed = {p, p + 1};
  } else {
    changed.min = glm::min(changed.min, p);
    changed.max = glm::max(changed.max, p + 1);
  }
}

// Sets every voxel of [lo, hi) for which inside(x, y, z) holds to `value`; returns the box of
// those that changed. The one loop of set_box and set_sphere.
template <class T, class InsideFn>
DirtyBox set_where(DenseVolume<T>& volume, glm::ivec3 lo, glm::ivec3 hi, T value, InsideFn inside) {
  DirtyBox changed;
  auto data = volume.mutable_data();  // bumps the version
  for (int z = lo.z; z < hi.z; ++z)
    for (int y = lo.y; y < hi.y; ++y)
      for (int x = lo.x; x < hi.x; ++x) {
        if (!inside(x, y, z)) continue;
        T& v = data[volume.index(x, y, z)];
        if (v == value) continue;
        v = value;
        include_voxel(changed, x, y, z);
      }
  return changed;
}

}  // namespace

template <class T>
DirtyBox set_box(DenseVolume<T>& volume, const DirtyBox& box, T value) {
  const DirtyBox b = box.clamped(volume.dims());
  return set_where(volume, b.min, b.max, value, [](int, int, int) { return true; });
}

template <class T>
DirtyBox set_sphere(DenseVolume<T>& volume, glm::vec3 centre, float radius, T value) {
  RUBBLE_ASSERT(std::isfinite(radius) && std::isfinite(centre.x) && std::isfinite(centre.y) &&
                    std::isfinite(centre.z),
                "set_sphere needs a finite centre and radius");
  if (radius <= 0.0f) {
    (void)volume.mutable_data();  // bumps the version, as every edit does
    return {};
  }
  const glm::ivec3 dims = volume.dims();
  // Voxels whose centre can be inside: floor(c - r - 0.5) .. ceil(c + r - 0.5), clamped.
  const glm::vec3 lo_f = glm::floor(centre - radius - 0.5f);
  const glm::vec3 hi_f = glm::ceil(centre + radius - 0.5f) + 1.0f;
  const glm::vec3 dims_f(dims);
  const glm::ivec3 lo(glm::clamp(lo_f, glm::vec3(0.0f), dims_f));
  const glm::ivec3 hi(glm::clamp(hi_f, glm::vec3(0.0f), dims_f));
  const float r2 = radius * radius;
  return set_where(volume, lo, hi, value, [&](int x, int y, int z) {
    const float dx = static_cast<float>(x) + 0.5f - centre.x;
    const float dy = static_cast<float>(y) + 0.5f - centre.y;
    const float dz = static_cast<float>(z) + 0.5f - centre.z;
    return dx * dx + dy * dy + dz * dz <= r2;
  });
}

template <class T>
DirtyBox clip_along_axis(DenseVolume<T>& volume, Axis axis, float percent) {
  RUBBLE_ASSERT(std::isfinite(percent), "clip_along_axis needs a finite percentage");
  const int a = static_cast<int>(axis);
  const glm::ivec3 dims = volume.dims();
  const float p = std::clamp(percent, 0.0f, 100.0f);
  const int cut = static_cast<int>(std::lround(p / 100.0f * static_cast<float>(dims[a])));
  DirtyBox box{glm::ivec3(0), dims};
  box.max[a] = cut;
  return set_box(volume, box, T{0});
}

template DirtyBox set_box(Volume8&, const DirtyBox&, std::uint8_t);
template DirtyBox set_box(Volume16&, const DirtyBox&, std::uint16_t);
template DirtyBox set_sphere(Volume8&, glm::vec3, float, std::uint8_t);
template DirtyBox set_sphere(Volume16&, glm::vec3, float, std::uint16_t);
template DirtyBox clip_along_axis(Volume8&, Axis, float);
template DirtyBox clip_along_axis(Volume16&, Axis, float);

}  // namespace rubble::voxel
