#include "rubble/octree/build.hpp"

#include <thread>
#include <vector>

#include "rubble/core/profile.hpp"
#include "rubble/octree/octree_builder.hpp"

namespace rubble::octree {

template <class T>
Octree build_octree(const voxel::DenseVolume<T>& volume, const AlphaLut& alpha, const BuildSettings& settings) {
  RUBBLE_PROFILE_SCOPE("octree.build");
  OctreeBuilder builder(volume.dims(), settings);
  const VolumeAlphaReader<T> reader(volume, alpha);
  builder.compute_all(reader);
  return builder.emit(reader);
}

template <class T>
Octree build_octree_octants(const voxel::DenseVolume<T>& volume, const AlphaLut& alpha, const BuildSettings& settings) {
  OctreeBuilder builder(volume.dims(), settings);
  const VolumeAlphaReader<T> reader(volume, alpha);
  if (!builder.bricked()) {
    builder.compute_all(reader);
    return builder.emit(reader);
  }
  const glm::ivec3 n = builder.brick_counts();
  const glm::ivec3 half = (n + 1) / 2;
  std::vector<std::thread> workers;
  for (int o = 0; o < 8; ++o) {
    const glm::ivec3 lo(o & 1 ? half.x : 0, o & 2 ? half.y : 0, o & 4 ? half.z : 0);
    const glm::ivec3 hi(o & 1 ? n.x : half.x, o & 2 ? n.y : half.y, o & 4 ? n.z : half.z);
    workers.emplace_back([&builder, &reader, lo, hi, n] {
      for (int bz = lo.z; bz < hi.z; ++bz)
        for (int by = lo.y; by < hi.y; ++by) {
          const int row = bz * n.y + by;
          builder.compute_brick_rows(reader, row, row + 1, lo.x, hi.x);
        }
    });
  }
  for (auto& w : workers) w.join();
  for (int k = builder.max_level() - 3; k >= 0; --k) builder.reduce_level(k);
  return builder.emit(reader);
}

template Octree build_octree(const voxel::Volume8&, const AlphaLut&, const BuildSettings&);
template Octree build_octree(const voxel::Volume16&, const AlphaLut&, const BuildSettings&);
template Octree build_octree_octants(const voxel::Volume8&, const AlphaLut&, const BuildSettings&);
template Octree build_octree_octants(const voxel::Volume16&, const AlphaLut&, const BuildSettings&);

}  // namespace rubble::octree
