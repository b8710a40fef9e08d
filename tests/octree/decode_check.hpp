#pragma once
// The exact rule's meaning, checked voxel by voxel: a complete tree at full depth decodes to its
// volume (a leaf's average is each of its voxels' alpha, a brick-level voxel is above the
// threshold, an empty voxel is not). Shared by the octree test suites.

#include <gtest/gtest.h>

#include "rubble/octree/inspect.hpp"
#include "rubble/octree/alpha_lut.hpp"
#include "rubble/voxel/dense_volume.hpp"

namespace rubble::test {

// Returns the voxels that decode wrong (and reports the first few).
template <class T>
std::size_t count_misdecoded(const voxel::DenseVolume<T>& v, const octree::AlphaLut& lut, const octree::Octree& tree) {
  const std::vector<std::int32_t> decoded = octree::decode_leaves(tree);
  const glm::ivec3 d = v.dims();
  std::size_t wrong = 0;
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x) {
        const std::uint8_t a = lut(v.get(x, y, z));
        const std::int32_t got = decoded[(static_cast<std::size_t>(z) * d.y + y) * d.x + x];
        const bool above = octree::exists_at(a, 1, tree.threshold);
        const bool ok = got == octree::kEmptyVoxel ? !above : got == octree::kBrickVoxel ? above : got == a * 257;
        if (!ok && ++wrong <= 3)
          ADD_FAILURE() << "voxel (" << x << "," << y << "," << z << ") alpha " << int(a) << " decodes as " << got;
      }
  return wrong;
}

}  // namespace rubble::test
