// Sampling scanned scalar volumes: trilinear value, transfer function, gradient, and the
// octree's empty-space skipping shared by the volume and isosurface programs.

layout(binding = 0) uniform sampler3D u_volume;  // normalised 8- or 16-bit scalars
layout(binding = 1) uniform sampler1D u_transfer;
uniform float u_step;        // sample spacing in voxels
uniform float u_window_lo;   // 16-bit intensity window as fractions of 65535 (0, 1 for 8-bit)
uniform float u_window_hi;

float sample_value(vec3 p) { return texture(u_volume, p / vec3(u_dims)).r; }

vec4 classify(float value) {
  float x = clamp((value - u_window_lo) / max(u_window_hi - u_window_lo, 1e-9), 0.0, 1.0);
  return texture(u_transfer, (x * 255.0 + 0.5) / 256.0);
}

// Central differences, one voxel apart: points from low to high values.
vec3 gradient(vec3 p) {
  return vec3(sample_value(p + vec3(1, 0, 0)) - sample_value(p - vec3(1, 0, 0)),
              sample_value(p + vec3(0, 1, 0)) - sample_value(p - vec3(0, 1, 0)),
              sample_value(p + vec3(0, 0, 1)) - sample_value(p - vec3(0, 0, 1)));
}

// The position of sample k on a ray that starts sampling at t_start.
float sample_t(float t_start, int k) { return t_start + (float(k) + 0.5) * u_step; }

#ifdef USE_OCTREE
#include "cell_walk.glsl"
#include "octree_lookup.glsl"

// Samples outside the tree's occupied cells (their box, and with DIAGONAL_SLABS their diagonal
// slabs) read only invisible voxels: the ray's samples are from the one before it enters them
// to the one just past where it leaves them (k_first and t_exit, narrowed). False when it
// misses them.
bool occupied_samples(Ray r, float t_start, inout float t_exit, out int k_first) {
  float box_enter, box_exit;
  int axis;
  k_first = 0;
  if (!intersect_box(r, vec3(u_box_min), vec3(u_box_max), box_enter, box_exit, axis)) return false;
#ifdef DIAGONAL_SLABS
  clip_to_diagonal_slabs(r, box_enter, box_exit);
  if (box_enter > box_exit || box_exit < 0.0) return false;
#endif
  k_first = max(0, int(ceil((box_enter - t_start) / u_step - 0.5)) - 1);
  t_exit = min(t_exit, box_exit + u_step);
  return true;
}

// Empty-space skipping over the octree of the dilated visible voxels (render_octree.hpp): a
// sample in an empty node reads only invisible voxels, so the whole node is skipped.
// `known_min/max` is the last filled cell looked up, inside which samples are taken without
// another lookup. Returns the index of the next sample to take (> k) after a skip, or k.
int skip_empty(Ray r, RayWalk rw, inout OctWalk w, float t_start, int k, inout ivec3 known_min, inout ivec3 known_max,
               inout int steps) {
  vec3 p = r.o + r.d * sample_t(t_start, k);
  ivec3 v = clamp(ivec3(floor(p)), ivec3(0), u_dims - 1);
  if (all(greaterThanEqual(v, known_min)) && all(lessThan(v, known_max))) return k;
  ++steps;
  int size_log2;
#ifdef BRICK_GRID
  bool filled = brick_grid_lookup(w, v, size_log2);
#else
  bool filled = octree_lookup(w, v, size_log2);
#endif
  ivec3 cmin = (v >> size_log2) << size_log2;
  ivec3 cmax = cmin + (1 << size_log2);
  if (filled) {
    known_min = cmin;
    known_max = cmax;
    return k;
  }
  float te = exit_t(rw, vec3(cmin), vec3(cmax));
  return max(k + 1, int(ceil((te - t_start) / u_step - 0.5)));
}
#endif
