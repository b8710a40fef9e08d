#include "rubble/physics/voxel_boxes.hpp"

namespace rubble::physics {

void merge_voxel_boxes(const voxel::Volume8& volume, const voxel::DirtyBox& region_in,
                       std::vector<VoxelBox>& out, BoxMergeScratch& scratch) {
  const voxel::DirtyBox region = region_in.clamped(volume.dims());
  if (region.empty()) return;
  const glm::ivec3 size = region.size();
  scratch.used.assign(static_cast<std::size_t>(size.x) * size.y * size.z, 0);
  const auto data = volume.data();
  // Free = solid and not yet covered by a box.
  auto local = [&](int x, int y, int z) {
    return (static_cast<std::size_t>(z - region.min.z) * size.y + (y - region.min.y)) * size.x +
           (x - region.min.x);
  };
  auto is_free = [&](int x, int y, int z) {
    return data[volume.index(x, y, z)] != 0 && scratch.used[local(x, y, z)] == 0;
  };
  for (int z = region.min.z; z < region.max.z; ++z)
    for (int y = region.min.y; y < region.max.y; ++y)
      for (int x = region.min.x; x < region.max.x; ++x) {
        if (!is_free(x, y, z)) continue;
        int x1 = x + 1;
        while (x1 < region.max.x && is_free(x1, y, z)) ++x1;
        auto row_free = [&](int yy, int zz) {
          for (int xx = x; xx < x1; ++xx)
            if (!is_free(xx, yy, zz)) return false;
          return true;
        };
        int y1 = y + 1;
        while (y1 < region.max.y && row_free(y1, z)) ++y1;
        int z1 = z + 1;
        auto slab_free = [&](int zz) {
          for (int yy = y; yy < y1; ++yy)
            if (!row_free(yy, zz)) return false;
          return true;
        };
        while (z1 < region.max.z && slab_free(z1)) ++z1;
        for (int zz = z; zz < z1; ++zz)
          for (int yy = y; yy < y1; ++yy)
            for (int xx = x; xx < x1; ++xx) scratch.used[local(xx, yy, zz)] = 1;
        out.push_back({glm::ivec3(x, y, z), glm::ivec3(x1, y1, z1)});
      }
}

std::vector<VoxelBox> merge_voxel_boxes(const voxel::Volume8& volume) {
  std::vector<VoxelBox> out;
  BoxMergeScratch scratch;
  merge_voxel_boxes(volume, {glm::ivec3(0), volume.dims()}, out, scratch);
  return out;
}

}  // namespace rubble::physics
