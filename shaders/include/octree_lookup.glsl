// The engine's octree as it is in memory (rubble/octree/octree.hpp): nodes are uvec2
// {first_child, child_mask | leaf_mask << 8 | average << 16}, children of a node stored
// together in octant order (bit = x | y << 1 | z << 2) and only those that exist; below level
// L-2 the tree is packed as 64-bit bit bricks (bit = x | y << 2 | z << 4 in a 4^3 cell).
//
// Traversal state (`OctWalk`), so that a ray's next lookup costs little:
// * a short stack of registers: the last three nodes the previous lookup went through (no
//   dynamically indexed array, which llvmpipe turns into memory). The next voxel restarts from
//   the deepest of them whose cell still contains it (found from the highest bit in which the
//   two voxels differ), else from the root;
// * the level grid (rubble/render/level_grid.hpp): where that node is above the grid's level
//   G, one texel fetch gives the node of level G there (or the empty or whole cell above it),
//   so a restart from the root, which every ray's first lookup is, reads one texel instead of
//   descending G levels;
// * the 4^3 brick of the last lookup as one 64-bit mask in registers, the level L-1 leaves
//   expanded into it: a voxel inside it is answered without reading memory, and an empty 2^3
//   octant of it is left in one step.
// A point lookup needs no child order by ray direction: the child is the octant the voxel is in.

// Read as buffer textures (one RG32UI texel per node or brick): a texel fetch is gathered for
// a whole SIMD group, where llvmpipe loads an SSBO lane by lane.
layout(binding = 2) uniform usamplerBuffer u_oct_nodes;
layout(binding = 3) uniform usamplerBuffer u_oct_bricks;  // (low, high) words

uvec2 oct_node(uint i) { return texelFetch(u_oct_nodes, int(i)).xy; }
uvec2 oct_brick(uint i) { return texelFetch(u_oct_bricks, int(i)).xy; }

uniform int u_oct_max_level;        // L: the cube has side 1 << L
uniform int u_oct_depth;            // the tree's depth: nodes there are leaves
uniform int u_oct_draw_level;       // deepest published level to descend to (<= depth)
uniform bool u_oct_root_subdivided;
uniform bool u_oct_uses_bricks;
uniform bool u_oct_root_filled;     // a root drawn as one block holds content (Octree::root_filled)
// The level grid (rubble/render/level_grid.hpp): per cell of level u_oct_grid_level (0: none)
// the node there, or (level | kind << 8, 0) for the empty (kind 1) or whole (2) cell above it.
layout(binding = 4) uniform usampler3D u_oct_grid;
uniform int u_oct_grid_level;

const int kNoLevel = 1 << 20;       // a stack entry that holds no node

struct OctWalk {
  uvec2 n0, n1, n2;  // nodes on the path of the last lookup, deepest first
  int l0, l1, l2;    // their levels (kNoLevel: empty)
  ivec3 last;        // the voxel of the last lookup (every stack node contains it)
  uvec2 brick;       // the last brick, leaves included: bit x | y << 2 | z << 4
  ivec3 brick_min;   // its first voxel (far outside when there is none)
  uvec2 root;        // read once per ray (not under BRICK_GRID, whose lookup reads no node)
};

OctWalk oct_walk() {
#ifdef BRICK_GRID
  const uvec2 root = uvec2(0u);  // not read: brick_grid_lookup needs no node
#else
  const uvec2 root = oct_node(0u);
#endif
  return OctWalk(uvec2(0u), uvec2(0u), uvec2(0u), kNoLevel, kNoLevel, kNoLevel, ivec3(0), uvec2(0u), ivec3(-1 << 20),
                 root);
}

// The 2^3 octants set in `m` (4 bits: x | y << 1 of one z half) as bits of a brick word.
uint expand_octants(uint m) {
  return (m & 1u) * 0x00330033u | ((m >> 1) & 1u) * 0x00cc00ccu | ((m >> 2) & 1u) * 0x33003300u |
         ((m >> 3) & 1u) * 0xcc00cc00u;
}

// Voxel v in the brick in registers: filled, or the size of the empty cell it is in (a voxel,
// or its whole 2^3 octant when that is empty).
bool brick_cell(OctWalk w, ivec3 v, out int size_log2) {
  uint word = (v.z & 2) != 0 ? w.brick.y : w.brick.x;
  uint vb = uint((v.x & 3) | ((v.y & 3) << 2) | ((v.z & 1) << 4));
  if (((word >> vb) & 1u) != 0u) {
    size_log2 = 0;
    return true;
  }
  uint octant = uint((v.x & 2) | ((v.y & 2) << 2));
  size_log2 = ((word >> octant) & 0x00330033u) == 0u ? 1 : 0;
  return false;
}

// The cell of voxel v at the deepest level reached: returns whether it is filled (an existing
// leaf, a node at the draw level, or a set brick bit) and its size as log2 voxels.
bool octree_lookup(inout OctWalk w, ivec3 v, out int size_log2) {
  int L = u_oct_max_level;
  int limit = min(u_oct_draw_level, u_oct_depth);
  if (!u_oct_root_subdivided || limit <= 0) {
    size_log2 = L;
    return u_oct_root_filled || (u_oct_root_subdivided && limit <= 0);
  }
  if (all(equal(v >> 2, w.brick_min >> 2))) return brick_cell(w, v, size_log2);
  // The deepest level whose cell holds both v and the last voxel.
  ivec3 diff = v ^ w.last;
  int shared_level = L - 1 - findMSB(diff.x | diff.y | diff.z);
  if (w.l0 <= shared_level) {
  } else if (w.l1 <= shared_level) {
    w.n0 = w.n1; w.l0 = w.l1;
    w.n1 = w.n2; w.l1 = w.l2;
    w.l2 = kNoLevel;
  } else if (w.l2 <= shared_level) {
    w.n0 = w.n2; w.l0 = w.l2;
    w.l1 = kNoLevel;
    w.l2 = kNoLevel;
  } else {
    w.n0 = w.root; w.l0 = 0;
    w.l1 = kNoLevel;
    w.l2 = kNoLevel;
  }
  w.last = v;
  // A start above the grid's level: the grid's cell instead of the descent to it. llvmpipe
  // runs both sides of a branch, so every lane pays the fetch anyway: it is taken whenever
  // the grid's node is deeper than the stack's. Not at or below the draw level (blocks).
  int grid_level = u_oct_grid_level;
  if (grid_level > w.l0 && limit > grid_level) {
    uvec2 g = texelFetch(u_oct_grid, v >> (L - grid_level), 0).xy;
    if ((g.y & 0xffu) == 0u) {  // no node: a node there has children
      size_log2 = L - int(g.x & 0xffu);
      return (g.x >> 8) == 2u;
    }
    w.n2 = w.n1; w.l2 = w.l1;
    w.n1 = w.n0; w.l1 = w.l0;
    w.n0 = g; w.l0 = grid_level;
  }
  // Descend to the cell of v; the bricks' level is handled after the loop, so that the loop
  // body (run for every lane of a SIMD group until the last is done) stays small.
  uvec2 n = w.n0;
  int stop = u_oct_uses_bricks ? L - 2 : L;
  int level = w.l0;
  for (; level < stop; ++level) {
    int cs = L - level - 1;  // log2 size of the children
    uint child_mask = n.y & 0xffu;
    uint bit = uint(((v.x >> cs) & 1) | (((v.y >> cs) & 1) << 1) | (((v.z >> cs) & 1) << 2));
    if ((child_mask & (1u << bit)) == 0u) {
      size_log2 = cs;
      return false;
    }
    if ((n.y & (0x100u << bit)) != 0u || level + 1 >= limit) {
      size_log2 = cs;
      return true;
    }
    n = oct_node(n.x + uint(bitCount(child_mask & ((1u << bit) - 1u))));
    w.n2 = w.n1; w.l2 = w.l1;
    w.n1 = w.n0; w.l1 = w.l0;
    w.n0 = n; w.l0 = level + 1;
  }
  if (u_oct_uses_bricks) {
    // A node of level L-2: its 4^3 cell into registers, its level L-1 children that are drawn
    // whole (leaves, or at the draw level) expanded, the voxels of the others from its brick.
    uint child_mask = n.y & 0xffu;
    uint whole = level + 1 >= limit ? child_mask : (n.y >> 8) & 0xffu;
    uvec2 b = (child_mask & ~whole) != 0u ? oct_brick(n.x) : uvec2(0u);
    w.brick = b | uvec2(expand_octants(whole & 15u), expand_octants(whole >> 4));
    w.brick_min = (v >> 2) << 2;
    return brick_cell(w, v, size_log2);
  }
  size_log2 = 0;
  return true;
}

#ifdef BRICK_GRID
// A tree drawn to its voxels that has a brick mask grid (GpuOctree::brick_grid_texture): the
// texel of the voxel's 4^3 cell is the whole lookup, its voxels as a mask or the empty or
// whole cell above it. One texel fetch, no node read and no register stack: the descent's loop,
// its stack and the brick's expansion, which every lane of a SIMD group pays, are gone.
layout(binding = 5) uniform usampler3D u_oct_brick_grid;

bool brick_grid_lookup(inout OctWalk w, ivec3 v, out int size_log2) {
  if (all(equal(v >> 2, w.brick_min >> 2))) return brick_cell(w, v, size_log2);
  uvec4 c = texelFetch(u_oct_brick_grid, v >> 2, 0);
  if (c.z != 0u) {  // no node of level L-2: the empty or whole cell above
    size_log2 = u_oct_max_level - int(c.z & 0xffu);
    return (c.z >> 8) == 2u;
  }
  w.brick = c.xy;
  w.brick_min = (v >> 2) << 2;
  return brick_cell(w, v, size_log2);
}
#endif
