// Shared by every ray-casting fragment shader: the ray in object (voxel) space, the box test,
// depth, lighting and the per-pixel step counter (COUNT_STEPS).

uniform mat4 u_model;          // voxel coordinates -> world
uniform mat4 u_inv_model;
uniform mat4 u_view_proj;
uniform mat3 u_normal_matrix;  // object-space normals -> world
uniform vec3 u_camera_world;
uniform ivec3 u_dims;
uniform int u_max_steps;       // every ray stops after this many steps (no infinite loops)
uniform vec3 u_light_dir;      // world space, unit, towards the light
uniform float u_ambient;
// Per object, so that a fragment does not redo them: the eye in voxel coordinates, the rows
// of (view_proj * model) that give clip z and w, and the diffuse term of each axis's +normal.
uniform vec3 u_eye_obj;
uniform vec4 u_clip_z;
uniform vec4 u_clip_w;
uniform vec3 u_axis_diffuse;
// The box rays are cast in: the volume's, or for the octree casters the box of the cells that
// hold content (GpuOctree::occupied_min/max), which proxy_box.vert rasterises.
uniform ivec3 u_box_min;
uniform ivec3 u_box_max;

layout(r32ui, binding = 0) uniform coherent uimage2D u_step_image;  // steps summed per pixel

in vec3 v_obj;
layout(location = 0) out vec4 o_color;

const float kBig = 3.0e38;

struct Ray {
  vec3 o;  // voxel coordinates
  vec3 d;  // unit length in voxel coordinates: t counts voxels
};

// The pixel's ray from its window position, not from the point of the box being drawn, so a
// pixel gets the same ray whichever box (the volume's, its occupied part, a surface cell)
// covers it: the direction in voxel coordinates is linear in the window position.
uniform vec3 u_ray_dx, u_ray_dy, u_ray_base;  // direction = dx * x + dy * y + base, unnormalised

Ray object_ray() {
  return Ray(u_eye_obj, normalize(fma(u_ray_dx, vec3(gl_FragCoord.x), fma(u_ray_dy, vec3(gl_FragCoord.y), u_ray_base))));
}

// The slab test from each axis's t at bmin and bmax (ta, tb): an axis-parallel component is
// tested by position instead, so no 0 * inf NaN can arise. t_enter < 0 when the origin is
// inside; the entry axis is the lowest of those that give t_enter.
bool slab_test(Ray r, vec3 bmin, vec3 bmax, bvec3 parallel, vec3 ta, vec3 tb, out float t_enter, out float t_exit,
               out int enter_axis) {
  vec3 tn = mix(min(ta, tb), vec3(-kBig), parallel);
  vec3 tf = mix(max(ta, tb), vec3(kBig), parallel);
  bvec3 off_slab = bvec3(uvec3(lessThan(r.o, bmin)) | uvec3(greaterThan(r.o, bmax)));
  t_enter = max(max(tn.x, tn.y), tn.z);
  t_exit = min(min(tf.x, tf.y), tf.z);
  enter_axis = tn.x == t_enter ? 0 : (tn.y == t_enter ? 1 : 2);
  return !any(bvec3(uvec3(parallel) & uvec3(off_slab))) && t_exit >= max(t_enter, 0.0);
}

// The occupied cells' diagonal slabs (GpuOctree::diagonal_slabs: lo <= n . p <= hi for each
// direction n below, in the same order), per object as (lo, hi) - n . eye and widened by 1/8
// in n . x units (0.072-0.088 voxels): with the box, a polytope that follows a round object
// far closer.
uniform vec2 u_diag_slabs[10];
const vec3 kDiagonals[10] = vec3[10](vec3(1, 1, 0), vec3(1, -1, 0), vec3(1, 0, 1), vec3(1, 0, -1), vec3(0, 1, 1),
                                     vec3(0, 1, -1), vec3(1, 1, 1), vec3(1, 1, -1), vec3(1, -1, 1), vec3(-1, 1, 1));

// Narrows [t_in, t_out] to the part of the ray (from the eye) inside the diagonal slabs:
// t_in > t_out when it misses them.
void clip_to_diagonal_slabs(Ray r, inout float t_in, inout float t_out) {
  for (int i = 0; i < 10; ++i) {
    float dn = dot(kDiagonals[i], r.d);
    vec2 s = u_diag_slabs[i];
    bool parallel = dn == 0.0;
    bool off = s.x > 0.0 || s.y < 0.0;  // the eye is outside this slab
    vec2 ts = s * (1.0 / (parallel ? 1.0 : dn));
    t_in = max(t_in, parallel ? (off ? kBig : -kBig) : min(ts.x, ts.y));
    t_out = min(t_out, parallel ? (off ? -kBig : kBig) : max(ts.x, ts.y));
  }
}

// Slab test against [bmin, bmax], all three axes at once (no per-axis branch).
bool intersect_box(Ray r, vec3 bmin, vec3 bmax, out float t_enter, out float t_exit, out int enter_axis) {
  bvec3 parallel = equal(r.d, vec3(0.0));
  vec3 inv = 1.0 / mix(r.d, vec3(1.0), parallel);
  return slab_test(r, bmin, bmax, parallel, (bmin - r.o) * inv, (bmax - r.o) * inv, t_enter, t_exit, enter_axis);
}

// Window depth of a point; 0 for a point at or behind the eye (camera inside a filled cell),
// where clip.w <= 0 would give NaN.
float depth_at(vec3 p_obj) {
  float w = dot(u_clip_w, vec4(p_obj, 1.0));
  if (w <= 1e-6) return 0.0;
  return clamp(dot(u_clip_z, vec4(p_obj, 1.0)) / w * 0.5 + 0.5, 0.0, 1.0);
}

// Diffuse + ambient; two-sided for volume data, whose gradients point either way.
vec3 shade(vec3 albedo, vec3 n_obj, bool two_sided) {
  vec3 n = normalize(u_normal_matrix * n_obj);
  float d = dot(n, u_light_dir);
  float diffuse = two_sided ? abs(d) : max(d, 0.0);
  return albedo * (u_ambient + (1.0 - u_ambient) * diffuse);
}

// shade() for the face of a cell whose normal is +axis (positive) or -axis, one-sided.
vec3 shade_face(vec3 albedo, int axis, bool positive) {
  float d = axis == 0 ? u_axis_diffuse.x : (axis == 1 ? u_axis_diffuse.y : u_axis_diffuse.z);
  return albedo * (u_ambient + (1.0 - u_ambient) * max(positive ? d : -d, 0.0));
}

// Only in the COUNT_STEPS variant (RenderSettings::count_steps): it costs an image atomic per
// fragment.
void record_steps(int steps) {
#ifdef COUNT_STEPS
  if (steps > 0) imageAtomicAdd(u_step_image, ivec2(gl_FragCoord.xy), uint(steps));
#endif
}
