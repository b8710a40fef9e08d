#version 450 core
// The solid octree caster as it was when the ray-casting work of issue 16 began (commit
// 0249bae), kept frozen as `bench render`'s baseline for "render time against the proxy-box
// caster of that day" (Traversal::OctreeV1): do not improve it. From the root at every step,
// a brick voxel read from memory per step, the octree read as storage buffers (llvmpipe loads
// those lane by lane), divisions in every box test and cell exit, and every fragment's steps
// added to the step image, as every draw did then.
// Shared with today's casters: the uniforms and the step counter (ray_common.glsl); the ray,
// depth and shading are those of that day too (per fragment, from the matrices).

#ifndef COUNT_STEPS
#define COUNT_STEPS 1
#endif
#include "../include/ray_common.glsl"

layout(binding = 0) uniform usampler3D u_volume;  // palette indices, 0 = empty
layout(binding = 1) uniform sampler1D u_palette;
uniform vec3 u_block_colour;

layout(std430, binding = 0) readonly buffer OctreeNodes { uvec2 nodes[]; };
layout(std430, binding = 1) readonly buffer OctreeBricks { uvec2 bricks[]; };

uniform int u_oct_max_level;
uniform int u_oct_depth;
uniform int u_oct_draw_level;
uniform bool u_oct_root_subdivided;
uniform bool u_oct_uses_bricks;
uniform bool u_oct_root_filled;

Ray v1_object_ray() {
  vec3 o = (u_inv_model * vec4(u_camera_world, 1.0)).xyz;
  return Ray(o, normalize(v_obj - o));
}

float v1_depth_at(vec3 p_obj) {
  vec4 clip = u_view_proj * (u_model * vec4(p_obj, 1.0));
  if (clip.w <= 1e-6) return 0.0;
  return clamp(clip.z / clip.w * 0.5 + 0.5, 0.0, 1.0);
}

vec3 v1_shade(vec3 albedo, vec3 n_obj) {
  vec3 n = normalize(u_normal_matrix * n_obj);
  return albedo * (u_ambient + (1.0 - u_ambient) * max(dot(n, u_light_dir), 0.0));
}

bool v1_intersect_box(Ray r, vec3 bmin, vec3 bmax, out float t_enter, out float t_exit, out int enter_axis) {
  t_enter = -kBig;
  t_exit = kBig;
  enter_axis = 0;
  for (int i = 0; i < 3; ++i) {
    if (r.d[i] == 0.0) {
      if (r.o[i] < bmin[i] || r.o[i] > bmax[i]) return false;
      continue;
    }
    float ta = (bmin[i] - r.o[i]) / r.d[i];
    float tb = (bmax[i] - r.o[i]) / r.d[i];
    float tn = min(ta, tb);
    if (tn > t_enter) {
      t_enter = tn;
      enter_axis = i;
    }
    t_exit = min(t_exit, max(ta, tb));
  }
  return t_exit >= max(t_enter, 0.0);
}

float v1_leave_cell(Ray r, ivec3 cmin, ivec3 cmax, inout ivec3 v, out int axis) {
  vec3 t;
  for (int i = 0; i < 3; ++i) {
    if (r.d[i] > 0.0) t[i] = (float(cmax[i]) - r.o[i]) / r.d[i];
    else if (r.d[i] < 0.0) t[i] = (float(cmin[i]) - r.o[i]) / r.d[i];
    else t[i] = kBig;
  }
  axis = t.x <= t.y ? (t.x <= t.z ? 0 : 2) : (t.y <= t.z ? 1 : 2);
  float te = t[axis];
  ivec3 next = clamp(ivec3(floor(r.o + r.d * te)), cmin, cmax - 1);
  next[axis] = r.d[axis] > 0.0 ? cmax[axis] : cmin[axis] - 1;
  v = next;
  return te;
}

bool v1_inside_dims(ivec3 v) { return all(greaterThanEqual(v, ivec3(0))) && all(lessThan(v, u_dims)); }

bool v1_octree_lookup(ivec3 v, out int size_log2) {
  int L = u_oct_max_level;
  int limit = min(u_oct_draw_level, u_oct_depth);
  uvec2 n = nodes[0];
  if (!u_oct_root_subdivided || limit <= 0) {
    size_log2 = L;
    return u_oct_root_filled || (u_oct_root_subdivided && limit <= 0);
  }
  for (int level = 0; level < L; ++level) {
    int cs = L - level - 1;
    uint bit = uint(((v.x >> cs) & 1) | (((v.y >> cs) & 1) << 1) | (((v.z >> cs) & 1) << 2));
    uint child_mask = n.y & 0xffu;
    uint leaf_mask = (n.y >> 8) & 0xffu;
    if ((child_mask & (1u << bit)) == 0u) {
      size_log2 = cs;
      return false;
    }
    bool child_is_leaf = (leaf_mask & (1u << bit)) != 0u || level + 1 >= limit;
    if (u_oct_uses_bricks && level == L - 2) {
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

void main() {
  Ray r = v1_object_ray();
  float t_enter, t_exit;
  int axis;
  if (!v1_intersect_box(r, vec3(0.0), vec3(u_dims), t_enter, t_exit, axis)) discard;
  bool started_inside = t_enter < 0.0;
  float t = max(t_enter, 0.0);
  ivec3 v = clamp(ivec3(floor(r.o + r.d * t)), ivec3(0), u_dims - 1);
  int steps = 0;
  bool hit = false;
  while (steps < u_max_steps && v1_inside_dims(v)) {
    ++steps;
    int size_log2;
    bool filled = v1_octree_lookup(v, size_log2);
    ivec3 cmin = (v >> size_log2) << size_log2;
    ivec3 cmax = cmin + (1 << size_log2);
    if (filled) {
      hit = true;
      break;
    }
    started_inside = false;
    t = v1_leave_cell(r, cmin, cmax, v, axis);
  }
  record_steps(steps);
  if (!hit) discard;

  uint index = texelFetch(u_volume, v, 0).r;
  vec3 albedo = index != 0u ? texelFetch(u_palette, int(index), 0).rgb : u_block_colour;
  vec3 n = vec3(0.0);
  if (started_inside) {
    n = -r.d;
  } else {
    n[axis] = r.d[axis] > 0.0 ? -1.0 : 1.0;
  }
  o_color = vec4(v1_shade(albedo, n), 1.0);
  gl_FragDepth = v1_depth_at(r.o + r.d * t);
}
