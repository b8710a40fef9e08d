#version 450
// Emission of one octree level on the GPU (render::GpuOctreeBuilder), top-down, in two
// passes per level over the level's N nodes (their cells in `node_cells`):
//   EMIT_COUNT: how many entries each node adds to the next level (its existing children if
//               subdivided; at the brick level 1 if it needs a bit brick) -> counts[0..N],
//               counts[N] = 0, so the exclusive scan's entry N is the total;
//   EMIT_WRITE: after the scan, the node itself (first_child from the scan), the next level's
//               cells, and the bit bricks.
// The rule is the CPU's exact one (octree.hpp): a node is subdivided when d < depth and its
// alpha range is not one value and reaches above the threshold; a child exists when one of its
// voxels is above the threshold; a leaf bit is an existing child that is not subdivided.
layout(local_size_x = 64) in;
#include "include/octree_gen.glsl"

layout(std430, binding = 2) readonly buffer BaseBits { uvec2 base_bits[]; };
layout(std430, binding = 3) readonly buffer NodeCells { uint node_cells[]; };
layout(std430, binding = 4) buffer Scan { uint scan[]; };
#ifdef EMIT_WRITE
layout(std430, binding = 5) writeonly buffer NextCells { uint next_cells[]; };
layout(std430, binding = 6) writeonly buffer Nodes { uvec2 nodes[]; };
layout(std430, binding = 7) writeonly buffer Bricks { uvec2 bricks[]; };
layout(std430, binding = 8) writeonly buffer Header { uint header[]; };
#endif

uniform int level;        // d
uniform int max_level;    // L
uniform int depth;
uniform int base_level;   // the deepest pyramid level (L - 2, or 0 for L < 2)
uniform int brick_level;  // 1: d is L - 2 and the tree uses bricks
uniform int node_count;   // N
uniform int level_begin;  // first node of level d
uniform int next_begin;   // first node of level d + 1

// Sum and range of a cell; below the pyramid (volumes of side 2 only) a voxel.
uvec3 cell_info(int lv, ivec3 c) {
  if (lv <= base_level) {
    if (!cell_in_grid(lv, c)) return uvec3(0u);
    return cells[cell_index(lv, c)].xyz;
  }
  const uint a = alpha_at(c);
  return uvec3(a, 0u, a | (a << 8));
}

void main() {
  const int j = int(gl_GlobalInvocationID.x);
#ifdef EMIT_COUNT
  if (j == node_count) scan[j] = 0u;
#endif
  if (j >= node_count) return;
  const ivec3 c = unpack_cell(node_cells[j]);
  const uvec3 me = cell_info(level, c);
  const uint lo = me.z & 255u, hi = me.z >> 8;
  const bool filled = int(hi) >= a_min;
  const bool subdivided = level < depth && lo != hi && filled;
  uint child_mask = 0u, leaf_mask = 0u;
  uvec2 brick = uvec2(0u);
  if (subdivided && brick_level != 0) {
    const int index = cell_index(level, c);
    const uvec2 bits = base_bits[index - levels[level].offset];
    const uint uniform_bits = cells[index].w;
    for (uint i = 0u; i < 8u; ++i) {
      const uint m = 0x00330033u << ((i & 1u) * 2u + ((i >> 1) & 1u) * 8u);
      const uvec2 mask = (i & 4u) != 0u ? uvec2(0u, m) : uvec2(m, 0u);
      if (((bits.x & mask.x) | (bits.y & mask.y)) == 0u) continue;
      child_mask |= 1u << i;
      const bool child_subdivided = depth >= max_level && (uniform_bits & (1u << i)) == 0u;
      if (child_subdivided) brick |= bits & mask;
      else leaf_mask |= 1u << i;
    }
  } else if (subdivided) {
    for (uint i = 0u; i < 8u; ++i) {
      const uvec3 ch = cell_info(level + 1, c * 2 + octant_offset(i));
      const uint clo = ch.z & 255u, chi = ch.z >> 8;
      if (int(chi) < a_min) continue;
      child_mask |= 1u << i;
      if (!(level + 1 < depth && clo != chi)) leaf_mask |= 1u << i;
    }
  }
  const bool needs_brick = brick_level != 0 && subdivided && leaf_mask != child_mask;
#ifdef EMIT_COUNT
  scan[j] = brick_level != 0 ? (needs_brick ? 1u : 0u) : uint(bitCount(child_mask));
#else
  const uint offset = scan[j];
  uint first_child = brick_level != 0 ? 0xffffffffu : 0u;
  if (needs_brick) {
    first_child = offset;
    bricks[offset] = brick;
  } else if (brick_level == 0 && subdivided) {
    first_child = uint(next_begin) + offset;
    uint rank = 0u;
    for (uint i = 0u; i < 8u; ++i)
      if ((child_mask & (1u << i)) != 0u) next_cells[offset + rank++] = pack_cell(c * 2 + octant_offset(i));
  }
  const uint average = average_unorm16(me.xy, uint(3 * (max_level - level)));
  nodes[level_begin + j] = uvec2(first_child, child_mask | (leaf_mask << 8) | (average << 16));
  if (level == 0) {
    header[0] = subdivided ? 1u : 0u;
    header[1] = filled ? 1u : 0u;
  }
#endif
}
