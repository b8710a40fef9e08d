#pragma once
// Node-by-node views of octrees, so the production octree can be compared with the seed
// baseline and walked by tests, error metrics and the CPU ray caster.

#include <compare>
#include <cstdint>
#include <functional>
#include <vector>

#include "rubble/octree/octree.hpp"
#include "rubble/octree/seed_octree.hpp"

namespace rubble::octree {

// One node: its level, its cell at that level, whether it is subdivided, and its average
// alpha as unorm16, or -1 where the layout keeps none (the two bit-brick levels).
struct NodeRecord {
  int level = 0;
  glm::ivec3 cell{0};
  bool subdivided = false;
  int average = -1;
  auto operator<=>(const NodeRecord& o) const {
    if (auto c = level <=> o.level; c != 0) return c;
    if (auto c = cell.z <=> o.cell.z; c != 0) return c;
    if (auto c = cell.y <=> o.cell.y; c != 0) return c;
    if (auto c = cell.x <=> o.cell.x; c != 0) return c;
    if (auto c = subdivided <=> o.subdivided; c != 0) return c;
    return average <=> o.average;
  }
  bool operator==(const NodeRecord& o) const { return (*this <=> o) == 0; }
};

// Calls `visit` for every node present, parents before children.
void for_each_node(const Octree& tree, const std::function<void(const NodeRecord&)>& visit);

// Calls `visit` for every leaf that holds content: every leaf present but a root that is not
// filled (Octree::root_filled). With the brick levels, a leaf sub-cell and each set voxel bit.
void for_each_filled_leaf(const Octree& tree, const std::function<void(const NodeRecord&)>& visit);

// What a complete octree says of each voxel at full resolution, one entry per voxel of its dims
// (index x + X * (y + Y * z)): kEmptyVoxel where no leaf holds it, kBrickVoxel where a leaf of
// the two brick levels holds it (those keep no average), else the unorm16 average of the leaf
// that holds it. Under the exact rule this is the volume: a leaf's average is each of its
// voxels' alpha, and an empty voxel has alpha at most the threshold.
inline constexpr std::int32_t kEmptyVoxel = -1;
inline constexpr std::int32_t kBrickVoxel = -2;
std::vector<std::int32_t> decode_leaves(const Octree& tree);

// Which voxels the tree draws, one byte per voxel (1: filled, same order as decode_leaves): a
// complete tree's filled leaves; a partial one (a progressive build's levels so far) also
// draws every node of its ready level as one block, as the ray caster does.
std::vector<std::uint8_t> drawn_voxels(const Octree& tree);

// What a GPU range update sends after a re-emission into a new breadth-first array: every
// node and every brick of `after` from the first that differs from `before` (a change moves
// everything after it). The game's GpuObjects falls back to these ranges when a publication
// is not an in-place edit of what it holds (OctreeEdit's ranges are sent otherwise).
struct UploadRange {
  std::size_t first_node = 0, first_brick = 0;
  std::size_t bytes = 0;
};
UploadRange upload_range(const Octree& before, const Octree& after);

// Sorted records of every node.
std::vector<NodeRecord> node_records(const Octree& tree);
// Sorted records of the seed octree; averages of levels >= blank_from_level become -1 (pass
// L - 1 to compare with a bricked production octree).
std::vector<NodeRecord> node_records(const SeedOctree& tree, int blank_from_level);

}  // namespace rubble::octree
