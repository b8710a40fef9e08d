// The engine's octree as it is in memory (rubble/octree/octree.hpp): nodes are uvec2
// {first_child, child_mask | leaf_mask << 8 | average << 16}, children of a node stored
// together in octant order (bit = x | y << 1 | z << 2) and only those that exist; below level
// L-2 the tree is packed as 64-bit bit bricks (bit = x | y << 2 | z << 4 in a 4^3 cell).

layout(std430, binding = 0) readonly buffer OctreeNodes { uvec2 nodes[]; };
layout(std430, binding = 1) readonly buffer OctreeBricks { uvec2 bricks[]; };  // (low, high) words

uniform int u_oct_max_level;        // L: the cube has side 1 << L
uniform int u_oct_depth;            // the tree's depth: nodes there are leaves
uniform int u_oct_draw_level;       // deepest published level to descend to (<= depth)
uniform bool u_oct_root_subdivided;
uniform bool u_oct_uses_bricks;
uniform bool u_oct_root_filled;     // a root drawn as one block holds content (Octree::root_filled)

// The cell of voxel v at the deepest level reached: returns whether it is filled (an existing
// leaf, a node at the draw level, or a set brick bit) and its size as log2 voxels.
bool octree_lookup(ivec3 v, out int size_log2) {
  int L = u_oct_max_level;
  int limit = min(u_oct_draw_level, u_oct_depth);
  uvec2 n = nodes[0];
  if (!u_oct_root_subdivided || limit <= 0) {
    size_log2 = L;
    return u_oct_root_filled || (u_oct_root_subdivided && limit <= 0);
  }
  for (int level = 0; level < L; ++level) {
    int cs = L - level - 1;  // log2 size of the children
    uint bit = uint(((v.x >> cs) & 1) | (((v.y >> cs) & 1) << 1) | (((v.z >> cs) & 1) << 2));
    uint child_mask = n.y & 0xffu;
    uint leaf_mask = (n.y >> 8) & 0xffu;
    if ((child_mask & (1u << bit)) == 0u) {
      size_log2 = cs;
      return false;
    }
    bool child_is_leaf = (leaf_mask & (1u << bit)) != 0u || level + 1 >= limit;
    if (u_oct_uses_bricks && level == L - 2) {
      // The child is a 2^3 cell of level L-1; its voxels are bits of this node's brick.
      if (child_is_leaf) {
        size_log2 = 1;
        return true;
      }
      uvec2 b = bricks[n.x];
      uint vb = uint((v.x & 3) | ((v.y & 3) << 2) | ((v.z & 3) << 4));
      size_log2 = 0;
      return ((vb < 32u ? b.x >> vb : b.y >> (vb - 32u)) & 1u) != 0u;
    }
    if (child_is_leaf) {
      size_log2 = cs;
      return true;
    }
    n = nodes[n.x + uint(bitCount(child_mask & ((1u << bit) - 1u)))];
  }
  size_log2 = 0;
  return true;
}
