#include "rubble/voxel/dense_volume.hpp"

namespace rubble::voxel {

std::string dims_string(glm::ivec3 dims) { return str(dims.x, "x", dims.y, "x", dims.z); }

Result<void> check_volume_dims(glm::ivec3 dims, std::size_t bytes_per_voxel,
                               const VolumeLimits& limits, std::string_view what) {
  if (dims.x <= 0 || dims.y <= 0 || dims.z <= 0)
    return make_error(what, ": dimensions ", dims_string(dims), " must all be at least 1");
  if (dims.x > limits.max_axis || dims.y > limits.max_axis || dims.z > limits.max_axis)
    return make_error(what, ": dimensions ", dims_string(dims), " exceed the limit of ",
                      limits.max_axis, " voxels per axis");
  // x*y < 2^62 cannot overflow; comparing against max/z avoids forming x*y*z at all.
  const std::uint64_t xy = static_cast<std::uint64_t>(dims.x) * static_cast<std::uint64_t>(dims.y);
  const std::uint64_t max_voxels = limits.max_bytes / bytes_per_voxel;
  if (xy > max_voxels / static_cast<std::uint64_t>(dims.z))
    return make_error(what, ": dimensions ", dims_string(dims), " at ", bytes_per_voxel * 8,
                      " bits need more than the memory limit of ", limits.max_bytes >> 20,
                      " MiB");
  return success();
}

}  // namespace rubble::voxel
