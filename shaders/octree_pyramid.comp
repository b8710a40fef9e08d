#version 450
// Pass 2.. of the GPU octree build: one level of the sum/range pyramid from the level below,
// over the cells of a box (the whole grid for a full build). A child outside the grid holds
// no voxel: sum 0, range 0..0 (padding counts, as on the CPU).
layout(local_size_x = 64) in;
#include "include/octree_gen.glsl"

uniform int level;      // the level written; level + 1 is read
uniform ivec3 box_min;  // in cells of `level`
uniform ivec3 box_count;

void main() {
  const int n = box_count.x * box_count.y * box_count.z;
  const int k = int(gl_GlobalInvocationID.x);
  if (k >= n) return;
  const ivec3 c = box_min + ivec3(k % box_count.x, (k / box_count.x) % box_count.y, k / (box_count.x * box_count.y));
  uvec2 sum = uvec2(0u);
  uint lo = 255u, hi = 0u;
  for (uint i = 0u; i < 8u; ++i) {
    const ivec3 cc = c * 2 + octant_offset(i);
    if (!cell_in_grid(level + 1, cc)) {
      lo = 0u;
      continue;
    }
    const uvec4 child = cells[cell_index(level + 1, cc)];
    sum = add64(sum, child.xy);
    lo = min(lo, child.z & 255u);
    hi = max(hi, child.z >> 8);
  }
  cells[cell_index(level, c)] = uvec4(sum, lo | (hi << 8), 0u);
}
