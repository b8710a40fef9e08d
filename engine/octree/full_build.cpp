#include "rubble/octree/full_build.hpp"

#include <algorithm>
#include <memory>
#include <thread>
#include <vector>

#include "rubble/core/profile.hpp"
#include "rubble/octree/pyramid_builder.hpp"

namespace rubble::octree {

namespace {

// The pyramid's memory, kept per thread between build_octree calls of the same shape. A fresh
// builder's arrays (2.4 MB at 256^3) come from pages the allocator gives back to the system
// after each build, and faulting them in again cost more than the voxel pass on this machine
// (measured on bonsai 256^3, one thread: ~600 page faults and ~6 ms of CPU time a build).
// compute_all rewrites every cell, so a kept builder gives the same tree. Only volumes up to
// 2^26 voxels use it (a builder of at most ~15 MB: ~14 bytes per 4^3 brick).
// The emission's per-level arrays (cells, parents, octants) are kept the same way, and the
// output's nodes and bricks are reserved at the last build's sizes, so that a rebuild neither
// grows them by doubling (a copy and new pages each time) nor faults in new scratch.
struct KeptBuild {
  std::unique_ptr<OctreeBuilder> builder;
  OctreeEmission emission;
  std::size_t nodes = 0, bricks = 0;  // of the last tree this builder emitted
};
thread_local KeptBuild t_kept;

OctreeBuilder& builder_for(glm::ivec3 dims, const BuildSettings& settings) {
  const int levels = max_level_for(dims);
  const int depth = settings.depth < 0 ? levels : std::min(settings.depth, levels);
  const std::unique_ptr<OctreeBuilder>& b = t_kept.builder;
  if (!b || b->dims() != dims || b->depth() != depth || b->threshold() != settings.threshold ||
      b->rule() != settings.rule) {
    t_kept.builder = std::make_unique<OctreeBuilder>(dims, settings);
    t_kept.nodes = t_kept.bricks = 0;
  }
  return *t_kept.builder;
}

Octree emit_kept(const OctreeBuilder& builder, const AlphaReader& reader) {
  OctreeEmission& e = t_kept.emission;
  builder.begin_emit(e, reader.version());
  e.parallel = true;
  e.octree.nodes.reserve(t_kept.nodes);
  e.octree.bricks.reserve(t_kept.bricks);
  while (builder.emit_next_level(e, reader)) {
  }
  t_kept.nodes = e.octree.nodes.size();
  t_kept.bricks = e.octree.bricks.size();
  return std::move(e.octree);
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
  return emit_kept(builder, reader);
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
  // The study's thread model is what this build measures (against the pool's build_octree):
  // one std::thread per root octant, not the pool (core/parallel.hpp).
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
