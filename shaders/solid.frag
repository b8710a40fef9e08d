#version 450 core
// Solid mode for palette-indexed game objects: the first filled voxel along the ray, its
// palette colour, the normal of the face the ray entered through, diffuse + ambient.
// USE_OCTREE: walk the octree's cells (empty space skipped a node at a time) instead of every
// voxel; a node at the deepest published level is drawn as a block.
// SURFACE_BOXES (with USE_OCTREE): the fragment is where the ray enters the hull of the
// object's surface boxes (coarse cells that hold voxels, surface_boxes.vert): the walk starts
// there, not at the object's box (unless the ray only grazes that cell); a cell that is a
// whole leaf is a hit where it is entered.
// BRICK_GRID (with USE_OCTREE): a tree drawn to its voxels reads its brick mask grid instead of
// descending (brick_grid_lookup).
// DIAGONAL_SLABS (with USE_OCTREE): rays are also clipped to the occupied cells' diagonal slabs
// (GpuOctree::diagonal_slabs): a ray outside them is discarded, others start where they enter.

#include "include/ray_common.glsl"
#include "include/cell_walk.glsl"
#ifdef USE_OCTREE
#include "include/octree_lookup.glsl"
#endif

layout(binding = 0) uniform usampler3D u_volume;  // palette indices, 0 = empty
layout(binding = 1) uniform sampler1D u_palette;
uniform vec3 u_block_colour;  // a coarse block over empty voxels has no palette colour

#ifdef SURFACE_BOXES
flat in ivec3 v_cell_min;
flat in ivec3 v_cell_max;
flat in ivec3 v_cell_node;  // node, level, filled
#endif

void main() {
  Ray r = object_ray();
  RayWalk w = ray_walk(r);
  float t_enter, t_exit;
  int axis;
#ifdef SURFACE_BOXES
  // The ray enters the hull through this cell. A ray that grazes it (the rasterised face covers
  // the pixel, the slab test misses by float error) starts at the object's box instead: with
  // a discard there, 2 of 76,800 pixels of props_100 and 3 of the courtyard were background.
  ivec3 lo = v_cell_min, hi = v_cell_max;
  const bool in_cell = enter_box(r, w, vec3(lo), vec3(hi), t_enter, t_exit, axis);
  if (!in_cell) {
    lo = u_box_min;
    hi = u_box_max;
  }
#else
  const ivec3 lo = u_box_min, hi = u_box_max;
  const bool in_cell = false;
#endif
  if (!in_cell && !enter_box(r, w, vec3(lo), vec3(hi), t_enter, t_exit, axis)) discard;
  bool started_inside = t_enter < 0.0;
  float t = max(t_enter, 0.0);
  ivec3 v = started_inside ? clamp(ivec3(floor(r.o)), lo, hi - 1) : entry_voxel(r, w, t, axis, lo, hi);
#if defined(DIAGONAL_SLABS) && !defined(SURFACE_BOXES)
  // A ray outside the occupied cells' diagonal slabs misses them; one that enters them after
  // the box starts there, in the voxel the voxel walk is in at that t (empty: the slabs are
  // widened by 0.072-0.088 voxels).
  float slab_in = t_enter, slab_out = t_exit;
  clip_to_diagonal_slabs(r, slab_in, slab_out);
  if (slab_in > slab_out || slab_out < 0.0) discard;
  if (slab_in > t) {
    t = slab_in;
    v = clamp(ivec3(crossed_voxel(r, w, t, 3)), lo, hi - 1);
    started_inside = false;
  }
#endif
#ifdef USE_OCTREE
  OctWalk ow = oct_walk();
#endif
  int steps = 0;
  bool hit = false;
#ifdef SURFACE_BOXES
  if (in_cell && v_cell_node.z != 0) {  // a whole leaf: filled where the ray enters it
    steps = 1;
    hit = true;
  }
  while (!hit && steps < u_max_steps && inside_box(v)) {
#else
  while (steps < u_max_steps && inside_box(v)) {
#endif
#if defined(USE_OCTREE) && defined(BRICK_GRID)
    // A lookup is a bit test in the brick in registers or one texel of the brick mask grid,
    // so one loop does both: a loop of its own for the brick, as below, would cost every
    // iteration a pass through both loops' bodies (llvmpipe runs a loop body at least once).
    ++steps;
    int size_log2;
    bool filled = brick_grid_lookup(ow, v, size_log2);
    ivec3 cmin = (v >> size_log2) << size_log2;
    ivec3 cmax = cmin + (1 << size_log2);
#elif defined(USE_OCTREE)
    // The voxels of the brick in registers are bit tests, walked in a loop of their own so that
    // the lookup below (node reads, run for all lanes of a SIMD group) is paid once per brick.
    bool in_filled = false;
    while (steps < u_max_steps && inside_box(v) && all(equal(v >> 2, ow.brick_min >> 2))) {
      ++steps;
      int s;
      in_filled = brick_cell(ow, v, s);
      if (in_filled) break;
      started_inside = false;
      ivec3 bmin = (v >> s) << s;
      t = leave_cell(r, w, bmin, bmin + (1 << s), v, axis);
    }
    if (in_filled) {
      hit = true;
      break;
    }
    if (steps >= u_max_steps || !inside_box(v)) break;
    ++steps;
    int size_log2;
    bool filled = octree_lookup(ow, v, size_log2);
    ivec3 cmin = (v >> size_log2) << size_log2;
    ivec3 cmax = cmin + (1 << size_log2);
#else
    ++steps;
    bool filled = texelFetch(u_volume, v, 0).r != 0u;
    ivec3 cmin = v;
    ivec3 cmax = v + 1;
#endif
    if (filled) {
      hit = true;
      break;
    }
    started_inside = false;
    t = leave_cell(r, w, cmin, cmax, v, axis);
  }
  record_steps(steps);
  if (!hit) discard;

  uint index = texelFetch(u_volume, v, 0).r;
  vec3 albedo = index != 0u ? texelFetch(u_palette, int(index), 0).rgb : u_block_colour;
  // The camera inside a filled cell: face the viewer.
  o_color = vec4(started_inside ? shade(albedo, -r.d, false) : shade_face(albedo, axis, !(r.d[axis] > 0.0)), 1.0);
  gl_FragDepth = depth_at(r.o + r.d * t);
}
