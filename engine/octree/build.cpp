#include "rubble/octree/build.hpp"

#include <algorithm>
#include <memory>
#include <thread>
#include <vector>

#include "rubble/core/profile.hpp"
#include "rubble/octree/octree_builder.hpp"

namespace rubble::octree {

namespace {

// The pyramid's memory, kept per thread between build_octree calls of the same shape. A fresh
// builder's arrays (2.4 MB at 256^3) come from pages the allocator gives back to the system
// after each build, and faulting them in again cost more than the voxel pass on this machine
// (measured on bonsai 256^3, one thread: ~600 page faults and ~6 ms of CPU time a build).
// compute_all rewrites every cell, so a kept builder gives the same tree. Only volumes up to
// 2^26 voxels use it (a builder of at most ~15 MB: ~14 bytes per 4^3 brick).
thread_local std::unique_ptr<OctreeBuilder> t_builder;

OctreeBuilder& builder_for(glm::ivec3 dims, const BuildSettings& settings) {
  const int levels = max_level_for(dims);
  const int depth = settings.depth < 0 ? levels : std::min(settings.depth, levels);
  if (!t_builder || t_builder->dims() != dims || t_builder->depth() != depth ||
      t_builder->threshold() != settings.threshold || t_builder->rule() != settings.rule)
    t_builder = std::make_unique<OctreeBuilder>(dims, settings);
  return *t_builder;
}

}  // namespace

template <class T>
Octree build_octree(const voxel::DenseVolume<T>& volume, const AlphaLut& alpha, const BuildSettings& settings) {
  RUBBLE_PROFILE_SCOPE("octree.build");
  const VolumeAlphaReader<T> reader(volume, alpha);
  // Larger volumes get a builder of their own, freed when the build ends.
  if (volume.voxel_count() > (std::size_t{1} << 26)) {
    OctreeBuilder builder(volume.dims(), settings);
    builder.compute_all(reader);
    return builder.emit(reader);
  }
  OctreeBuilder& builder = builder_for(volume.dims(), settings);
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
