#version 450
// Exclusive prefix sum for the GPU octree build, in blocks of 256 (render::GpuOctreeBuilder
// recurses on the block totals):
//   SCAN_BLOCKS: data[i] becomes the sum of the block's entries before i; sums[b] the block's total;
//   SCAN_ADD:    data[i] += sums[its block] (the scanned totals of the blocks before it).
layout(local_size_x = 256) in;
layout(std430, binding = 4) buffer Scan { uint scan[]; };

uniform int data_offset;  // the entries, in `scan`
uniform int sums_offset;  // one per block, in `scan`
uniform int count;

#ifdef SCAN_BLOCKS
shared uint partial[256];
#endif

void main() {
  const uint i = gl_GlobalInvocationID.x;
  const uint t = gl_LocalInvocationID.x;
#ifdef SCAN_BLOCKS
  const uint own = i < uint(count) ? scan[data_offset + i] : 0u;
  partial[t] = own;
  barrier();
  // Hillis-Steele: inclusive sums in 8 steps.
  for (uint stride = 1u; stride < 256u; stride <<= 1) {
    const uint add = t >= stride ? partial[t - stride] : 0u;
    barrier();
    partial[t] += add;
    barrier();
  }
  if (i < uint(count)) scan[data_offset + i] = partial[t] - own;
  if (t == 255u) scan[sums_offset + gl_WorkGroupID.x] = partial[255];
#else
  if (i < uint(count)) scan[data_offset + i] += scan[sums_offset + gl_WorkGroupID.x];
#endif
}
