#pragma once
// The seed baseline: the 2011 study's pointer-based octree and its builders, kept faithful and
// simple so every speed-up of the production octree is a ratio measured in the same run.
// Each node owns 8 child pointers and stores its centre, width, subdivided flag and average
// alpha; averages are recomputed from the voxels of each node, level after level.

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "rubble/octree/alpha_lut.hpp"
#include "rubble/octree/full_build.hpp"
#include "rubble/voxel/dense_volume.hpp"

namespace rubble::octree {

struct SeedNode {
  glm::vec3 centre{0.0f};      // in voxel units
  float width = 0.0f;          // cell side in voxels
  int level = 0;
  bool subdivided = false;
  float average = 0.0f;        // average alpha, 0..1
  std::uint64_t alpha_sum = 0; // the exact sum behind `average` (8-bit alphas)
  std::array<std::unique_ptr<SeedNode>, 8> children;
};

struct SeedOctree {
  std::unique_ptr<SeedNode> root;
  glm::ivec3 dims{0};
  int max_level = 0;
  int depth = 0;
  float threshold = 0.0f;
  std::size_t node_count = 0;
  // The study's node held about 90 bytes; ours is sizeof(SeedNode) plus allocator overhead.
  std::size_t bytes() const { return node_count * sizeof(SeedNode); }
};

enum class SeedBuilder { BfsRecursive, BfsQueue, Dfs, Octants };
const char* seed_builder_name(SeedBuilder b);  // "seed-bfs-recursive", ...

// Builds with one of the study's builders. Octants builds each root octant's subtree on its
// own thread (8 workers plus the calling thread, the study's 9 threads). These implement the
// study's subdivision rule only: `settings.rule` must be SubdivisionRule::Study, so that no
// comparison takes them for exact trees.
template <class T>
SeedOctree build_seed_octree(const voxel::DenseVolume<T>& volume, const AlphaLut& alpha,
                             const BuildSettings& settings, SeedBuilder builder);

}  // namespace rubble::octree
