// Shared by the octree generation passes (octree_*.comp, render::GpuOctreeBuilder): 64-bit
// sums as uvec2 (lo, hi) without GL_ARB_gpu_shader_int64, the CPU's unorm16 average, the
// volume's alpha through the table the CPU builder uses, and the pyramid's cells.

// The volume (R8UI palette indices, R8 or R16 scalars) and its alpha table: 256 or 65536
// entries, one per uint (octree::AlphaLut's table as it is, so the GPU's alpha is the CPU's
// bit for bit, 16-bit windows included).
#if VOLUME_KIND == 0
layout(binding = 0) uniform usampler3D volume_tex;
#else
layout(binding = 0) uniform sampler3D volume_tex;
#endif
layout(std430, binding = 0) readonly buffer AlphaTable { uint alpha_table[]; };

uniform ivec3 dims;  // the volume's
uniform int a_min;   // the smallest alpha above the threshold (256: none)

uint voxel_value(ivec3 p) {
#if VOLUME_KIND == 0
  return texelFetch(volume_tex, p, 0).r;
#elif VOLUME_KIND == 1
  return uint(round(texelFetch(volume_tex, p, 0).r * 255.0));
#else
  return uint(round(texelFetch(volume_tex, p, 0).r * 65535.0));
#endif
}

// Padding (outside the volume) has alpha 0, as on the CPU.
uint alpha_at(ivec3 p) {
  if (any(greaterThanEqual(p, dims))) return 0u;
  return alpha_table[voxel_value(p)];
}

uvec2 add64(uvec2 a, uvec2 b) {
  uint carry;
  const uint lo = uaddCarry(a.x, b.x, carry);
  return uvec2(lo, a.y + b.y + carry);
}

// octree::average_unorm16(sum, 2^m) exactly: (sum * 131070 + 255 * c) / (510 * c) with c a
// power of two is ((sum * 131070 + 255 * c) >> m) / 510, and the shifted value fits 32 bits.
uint average_unorm16(uvec2 s, uint m) {
  uint hi, lo;
  umulExtended(s.x, 131070u, hi, lo);
  hi += s.y * 131070u;
  const uvec2 bias = m == 0u ? uvec2(255u, 0u)
                   : m < 32u ? uvec2(255u << m, 255u >> (32u - m))
                             : uvec2(0u, 255u << (m - 32u));
  const uvec2 x = add64(uvec2(lo, hi), bias);
  const uint y = m == 0u ? x.x : m < 32u ? (x.x >> m) | (x.y << (32u - m)) : x.y >> (m - 32u);
  return y / 510u;
}

ivec3 octant_offset(uint i) { return ivec3(int(i & 1u), int((i >> 1) & 1u), int((i >> 2) & 1u)); }

// Cells of the pyramid: (sum lo, sum hi, alpha range lo | hi << 8, base level: sub-cell
// uniformity bits), levels 0..base packed in one buffer, x fastest within a level.
struct LevelInfo {
  int offset;  // first cell of the level in `cells`
  int pad0, pad1, pad2;
  ivec4 grid;  // cells per axis that overlap the volume
};
layout(std430, binding = 1) buffer Pyramid { uvec4 cells[]; };
layout(std140, binding = 0) uniform Levels { LevelInfo levels[16]; };

int cell_index(int level, ivec3 c) {
  const ivec3 g = levels[level].grid.xyz;
  return levels[level].offset + (c.z * g.y + c.y) * g.x + c.x;
}

bool cell_in_grid(int level, ivec3 c) { return all(lessThan(c, levels[level].grid.xyz)); }

uint pack_cell(ivec3 c) { return uint(c.x) | (uint(c.y) << 10) | (uint(c.z) << 20); }
ivec3 unpack_cell(uint p) { return ivec3(int(p & 1023u), int((p >> 10) & 1023u), int((p >> 20) & 1023u)); }
