#pragma once
// DirtyBox: the half-open box of voxels [min, max) an edit touched. Octree and GPU updates
// recompute and upload only this box.

#include <glm/vec3.hpp>
#include <glm/common.hpp>

namespace rubble::voxel {

struct DirtyBox {
  glm::ivec3 min{0};
  glm::ivec3 max{0};  // exclusive

  bool empty() const { return min.x >= max.x || min.y >= max.y || min.z >= max.z; }
  glm::ivec3 size() const { return empty() ? glm::ivec3(0) : max - min; }
  long long voxel_count() const {
    const glm::ivec3 s = size();
    return static_cast<long long>(s.x) * s.y * s.z;
  }
  bool contains(glm::ivec3 p) const {
    return p.x >= min.x && p.y >= min.y && p.z >= min.z && p.x < max.x && p.y < max.y &&
           p.z < max.z;
  }
  // Smallest box holding both (an empty box adds nothing).
  DirtyBox merged(const DirtyBox& other) const {
    if (empty()) return other;
    if (other.empty()) return *this;
    return {glm::min(min, other.min), glm::max(max, other.max)};
  }
  // This box cut to [0, dims).
  DirtyBox clamped(glm::ivec3 dims) const {
    DirtyBox b{glm::clamp(min, glm::ivec3(0), dims), glm::clamp(max, glm::ivec3(0), dims)};
    return b.empty() ? DirtyBox{} : b;
  }
  bool operator==(const DirtyBox&) const = default;
};

}  // namespace rubble::voxel
