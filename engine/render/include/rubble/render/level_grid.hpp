#pragma once
// The level grid of an octree: one cell per node of one level G (2^G cells a side over the
// tree's cube), holding that node, or, where it does not exist, the empty or whole cell above
// it. A lookup that cannot restart from the ray's register stack reads the grid once instead of
// descending G levels from the root (shaders/include/octree_lookup.glsl).

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "rubble/octree/octree.hpp"

namespace rubble::render {

// What a grid cell that holds no node says of the voxels in it (a node of the grid's level
// that exists is not a leaf, so it has children: its child mask is never 0).
enum class LevelGridCell : std::uint32_t {
  Empty = 1,  // a missing child of level `level` <= G holds them: empty
  Whole = 2,  // a leaf of level `level` <= G holds them: filled
};

// The deepest level whose nodes are there with their child masks: a progressive build's nodes
// of its ready level are drawn as blocks and have none, and nodes at the depth are leaves
// (-1: none). The occupied box (GpuOctree) and the grid are taken from the levels down to it.
int deepest_masked_level(const octree::Octree& tree);

// The deepest level the grid may be taken at for `tree`: a level whose nodes exist with their
// child masks (a progressive build's ready level has none), at most the brick level L-2 and at
// most `cap`; 0 (no grid) for a tree whose root is not subdivided.
int level_grid_level(const octree::Octree& tree, int cap);

// The grid at `level` (>= 1, from level_grid_level), x fastest: per cell the node of that
// level there as stored (first_child, child_mask | leaf_mask << 8 | average << 16), or
// (level | kind << 8, 0) for the empty or whole cell of that level above it.
std::vector<glm::uvec2> level_grid(const octree::Octree& tree, int level);

// Whether `tree` has a brick mask grid: complete to its voxels, with bricks, and larger than one
// 4^3 cell (L >= 3).
bool has_brick_mask_grid(const octree::Octree& tree);

// Per 4^3 cell of the tree's cube (2^(L-2) cells a side, x fastest) what a lookup there finds:
// (low, high, 0, 0) with the cell's voxels as the 64-bit mask the bricks are stored as (bit
// x | y << 2 | z << 4): the brick of the node of level L-2 there with its level L-1 leaves set;
// or (0, 0, level | kind << 8, 0) for the empty or whole cell (LevelGridCell) of that level
// above it. The casters read it in one fetch instead of descending (BRICK_GRID in
// shaders/include/octree_lookup.glsl).
std::vector<glm::uvec4> brick_mask_grid(const octree::Octree& tree);

}  // namespace rubble::render
