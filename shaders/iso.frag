#version 450 core
// Isosurface mode (a separate program, as in the 2011 study): the first crossing of u_iso from
// below along the ray, refined linearly between the two samples around it, gradient normal,
// diffuse + ambient. USE_OCTREE skips cells whose voxels and their neighbours are all below
// the value (render_octree.hpp builds that octree).

#include "include/ray_common.glsl"
#include "include/scalar_sampling.glsl"

uniform float u_iso;         // normalised like the texture (value / 255 or / 65535)
uniform vec3 u_iso_colour;

void main() {
  Ray r = object_ray();
  float t_enter, t_exit;
  int axis;
  if (!intersect_box(r, vec3(0.0), vec3(u_dims), t_enter, t_exit, axis)) discard;
  float t_start = max(t_enter, 0.0);  // samples are where the brute-force marcher takes them
  int k_first = 0;
#ifdef USE_OCTREE
  if (!occupied_samples(r, t_start, t_exit, k_first)) discard;
#endif
  int steps = 0;
  bool have_prev = false;
  float prev = 0.0;
  float t_prev = 0.0;
  bool hit = false;
  float t_hit = 0.0;
  float f_hit = 0.0;
#ifdef USE_OCTREE
  ivec3 known_min = ivec3(0), known_max = ivec3(0);
  bool prev_pending = k_first > 0;  // prev is at t_prev but not sampled yet
  if (prev_pending) {
    t_prev = sample_t(t_start, k_first - 1);
    have_prev = true;
  }
  RayWalk rw = ray_walk(r);
  OctWalk ow = oct_walk();
#endif
  for (int k = k_first; steps < u_max_steps; ++k) {
#ifdef USE_OCTREE
    // Empty nodes are skipped in a loop of their own, so that the sample below (which a SIMD
    // group takes for all of its lanes) is paid once per sample, not once per skip.
    while (steps < u_max_steps && sample_t(t_start, k) < t_exit) {
      int next = skip_empty(r, rw, ow, t_start, k, known_min, known_max, steps);
      if (next == k) break;
      // The sample before the next one is what the brute-force marcher compares with; it is
      // only needed at a crossing, so it is taken there, after the loop.
      k = next;
      t_prev = sample_t(t_start, k - 1);
      prev_pending = true;
      have_prev = true;
    }
    if (steps >= u_max_steps) break;
#endif
    float t = sample_t(t_start, k);
    if (t >= t_exit) break;
    ++steps;
    float f = sample_value(r.o + r.d * t);
    if (f >= u_iso) {
      hit = true;
      t_hit = t;
      f_hit = f;
      break;
    }
    prev = f;
    t_prev = t;
    have_prev = true;
#ifdef USE_OCTREE
    prev_pending = false;
#endif
  }
  record_steps(steps);
  if (!hit) discard;
#ifdef USE_OCTREE
  if (prev_pending) prev = sample_value(r.o + r.d * t_prev);
#endif
  if (have_prev) t_hit = mix(t_prev, t_hit, (u_iso - prev) / max(f_hit - prev, 1e-9));
  vec3 p = r.o + r.d * t_hit;
  vec3 g = gradient(p);
  vec3 n = dot(g, g) > 1e-12 ? -g : -r.d;
  o_color = vec4(shade(u_iso_colour, n, true), 1.0);
  gl_FragDepth = depth_at(p);
}
