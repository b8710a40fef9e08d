#version 450
// Pass 1 of the GPU octree build (render::GpuOctreeBuilder): one invocation per cell of the
// base level (4^3 bricks; the whole cube for volumes of side 1 or 2): alpha sum, range,
// voxel bits above the threshold (bit = x | y << 2 | z << 4) and the uniformity of its 2^3
// sub-cells, over the bricks of a box (the whole grid for a full build).
layout(local_size_x = 64) in;
#include "include/octree_gen.glsl"

layout(std430, binding = 2) writeonly buffer BaseBits { uvec2 base_bits[]; };

uniform int base_level;
uniform int base_size;     // voxels per side of a base cell: 4, or 1 or 2 for tiny volumes
uniform ivec3 box_min;     // in base cells
uniform ivec3 box_count;

void main() {
  const int n = box_count.x * box_count.y * box_count.z;
  const int k = int(gl_GlobalInvocationID.x);
  if (k >= n) return;
  const ivec3 c = box_min + ivec3(k % box_count.x, (k / box_count.x) % box_count.y, k / (box_count.x * box_count.y));
  const ivec3 origin = c * base_size;
  uint sum = 0u, lo = 255u, hi = 0u, uniform_bits = 0u;
  uvec2 bits = uvec2(0u);
  if (base_size == 4) {
    for (uint s = 0u; s < 8u; ++s) {
      const ivec3 so = octant_offset(s) * 2;
      uint first = 0u;
      bool same = true;
      for (uint v = 0u; v < 8u; ++v) {
        const ivec3 o = so + octant_offset(v);
        const uint a = alpha_at(origin + o);
        if (v == 0u) first = a;
        else if (a != first) same = false;
        sum += a;
        lo = min(lo, a);
        hi = max(hi, a);
        if (int(a) >= a_min) {
          const uint bit = uint(o.x) | (uint(o.y) << 2) | (uint(o.z) << 4);
          if (bit < 32u) bits.x |= 1u << bit;
          else bits.y |= 1u << (bit - 32u);
        }
      }
      if (same) uniform_bits |= 1u << s;
    }
  } else {
    for (int z = 0; z < base_size; ++z)
      for (int y = 0; y < base_size; ++y)
        for (int x = 0; x < base_size; ++x) {
          const uint a = alpha_at(origin + ivec3(x, y, z));
          sum += a;
          lo = min(lo, a);
          hi = max(hi, a);
          if (int(a) >= a_min) bits.x |= 1u << (uint(x) | (uint(y) << 2) | (uint(z) << 4));
        }
    uniform_bits = 0xffu;
  }
  const int index = cell_index(base_level, c);
  cells[index] = uvec4(sum, 0u, lo | (hi << 8), uniform_bits);
  base_bits[index - levels[base_level].offset] = bits;
}
