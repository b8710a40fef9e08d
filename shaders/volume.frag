#version 450 core
// Volume mode for scanned scalar data (the 2011 study's GPU ray caster): front-to-back
// compositing through the transfer function, opacity corrected for the step length, gradient
// diffuse + ambient, early termination at opacity 0.95. USE_OCTREE skips empty space.

#include "include/ray_common.glsl"
#include "include/scalar_sampling.glsl"

uniform vec4 u_background;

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
  vec4 acc = vec4(0.0);
  float first_depth = 1.0;
  int steps = 0;
#ifdef USE_OCTREE
  ivec3 known_min = ivec3(0), known_max = ivec3(0);
  RayWalk rw = ray_walk(r);
  OctWalk ow = oct_walk();
#endif
  for (int k = k_first; steps < u_max_steps; ++k) {
#ifdef USE_OCTREE
    // Empty nodes are skipped in a loop of their own: the sampling and shading below, which a
    // SIMD group runs for all of its lanes, is then paid once per sample taken, not per skip.
    while (steps < u_max_steps && sample_t(t_start, k) < t_exit) {
      int next = skip_empty(r, rw, ow, t_start, k, known_min, known_max, steps);
      if (next == k) break;
      k = next;
    }
    if (steps >= u_max_steps) break;
#endif
    float t = sample_t(t_start, k);
    if (t >= t_exit) break;
    ++steps;
    vec3 p = r.o + r.d * t;
    vec4 c = classify(sample_value(p));
    if (c.a <= 0.0) continue;
    // The table's alpha is per voxel of distance; a step of u_step voxels lets through
    // (1 - alpha)^u_step.
    float a = 1.0 - pow(1.0 - min(c.a, 0.9999), u_step);
    vec3 g = gradient(p);
    vec3 n = dot(g, g) > 1e-12 ? -g : -r.d;
    vec3 colour = shade(c.rgb, n, true);
    if (acc.a == 0.0) first_depth = depth_at(p);
    acc.rgb += (1.0 - acc.a) * a * colour;
    acc.a += (1.0 - acc.a) * a;
    if (acc.a >= 0.95) break;
  }
  record_steps(steps);
  if (acc.a <= 0.0) discard;
  o_color = vec4(acc.rgb + (1.0 - acc.a) * u_background.rgb, 1.0);
  gl_FragDepth = first_depth;
}
