#pragma once
// `rubble bench octree`'s `rubble-gpu` row: the octree generated on the GPU from the volume's
// 3D texture (render::GpuOctreeBuilder), timed both with a GL_TIME_ELAPSED timer query and as
// glFinish-fenced wall time, and checked node for node against the CPU build. On llvmpipe (no
// GPU) the "GPU" work is CPU work on the same cores, and the timer queries are not trustworthy
// (docs/octree.md, "Generation on the GPU").

#include <optional>
#include <string>

#include "bench/octree_results.hpp"
#include "rubble/octree/alpha_lut.hpp"
#include "rubble/octree/octree.hpp"
#include "rubble/voxel/dense_volume.hpp"

namespace rubble::bench {

// The row, or nullopt (with a message on stderr) when no GL 4.5 context can be made. The
// volume's texture upload is not timed: the builder starts from a volume already on the GPU.
template <class T>
std::optional<OctreeBuilderRow> bench_gpu_builder(const voxel::DenseVolume<T>& volume, const octree::AlphaLut& lut,
                                                  const octree::Octree& cpu_tree, int repeats,
                                                  std::optional<OctreeGpuBuild>& details);

}  // namespace rubble::bench
