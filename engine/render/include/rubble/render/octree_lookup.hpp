#pragma once
// The CPU twin of shaders/include/octree_lookup.glsl: which octree cell a voxel lies in, at
// the deepest level reached, and whether it is filled. The CPU ray caster and the tests use it.

#include <glm/vec3.hpp>

#include "rubble/octree/octree.hpp"

namespace rubble::render {

struct OctreeCell {
  bool filled = false;
  int size_log2 = 0;  // the cell is the aligned cube of side 1 << size_log2 around the voxel
};

// `draw_level` caps the descent (the deepest published level); nodes there are blocks.
OctreeCell lookup_octree_cell(const octree::Octree& tree, glm::ivec3 voxel, int draw_level = 1 << 20);

}  // namespace rubble::render
