// Walking a ray through axis-aligned cells of power-of-two size (single voxels for the
// brute-force marcher, octree nodes for the octree caster).
//
// No division per step: the ray's inverse direction is taken once (`ray_walk`), and the exit
// t of a cell on each axis is one multiply-add, t = bound * inv + bias with bias = -o * inv.
// An axis-parallel component has inv 0 and bias kBig, so it never gives the exit (no 0 * inf).

struct RayWalk {
  vec3 inv;    // 1 / d (0 where d is 0)
  vec3 bias;   // -o / d (kBig where d is 0)
  bvec3 pos;   // d > 0: cells are left through their max face
};

RayWalk ray_walk(Ray r) {
  RayWalk w;
  for (int i = 0; i < 3; ++i) {
    bool zero = r.d[i] == 0.0;
    w.inv[i] = zero ? 0.0 : 1.0 / r.d[i];
    w.bias[i] = zero ? kBig : -r.o[i] * w.inv[i];
  }
  w.pos = greaterThan(r.d, vec3(0.0));
  return w;
}

// Leaves the cell [cmin, cmax) the voxel v is in: returns the exit t, sets v to the voxel just
// past the exit face and axis to the exit axis. The other coordinates are clamped into the
// cell, so float error can never skip a cell (no holes along node borders) or step backwards.
float leave_cell(Ray r, RayWalk w, ivec3 cmin, ivec3 cmax, inout ivec3 v, out int axis) {
  vec3 bound = mix(vec3(cmin), vec3(cmax), w.pos);
  vec3 t = fma(bound, w.inv, w.bias);
  axis = t.x <= t.y ? (t.x <= t.z ? 0 : 2) : (t.y <= t.z ? 1 : 2);
  float te = axis == 0 ? t.x : (axis == 1 ? t.y : t.z);
  ivec3 next = clamp(ivec3(floor(r.o + r.d * te)), cmin, cmax - 1);
  int past = w.pos[axis] ? cmax[axis] : cmin[axis] - 1;
  next = ivec3(axis == 0 ? past : next.x, axis == 1 ? past : next.y, axis == 2 ? past : next.z);
  v = next;
  return te;
}

// The voxel the voxel walk is in just after the ray crosses, at te, a voxel boundary on
// `axis` (that coordinate is the caller's to set), decided as the voxel walk decides it: on
// each other axis, the boundaries whose crossing t is before te (at the same t: those of the
// axes leave_cell takes first, x before y before z) have been crossed. floor() of the
// crossing point can be one voxel off for a ray that grazes a voxel edge; this cannot, so a
// walk started at the occupied box is in the voxel that the brute-force marcher, started at
// the volume's box, is in there (with floor() the courtyard's octree image had RMSE 0.034
// against brute force, with this 0). With axis 3 (a t that is on no boundary, as where a ray
// enters the diagonal slabs) a tie on any axis counts as crossed.
vec3 crossed_voxel(Ray r, RayWalk w, float te, int axis) {
  vec3 f = floor(r.o + r.d * te);
  vec3 dir = mix(vec3(-1.0), vec3(1.0), w.pos);
  vec3 b_in = f + vec3(not(w.pos));  // the boundary through which the walk enters voxel f
  vec3 t_in = fma(b_in, w.inv, w.bias);
  vec3 t_out = fma(b_in + dir, w.inv, w.bias);  // the one through which it leaves it
  uvec3 first = uvec3(lessThan(ivec3(0, 1, 2), ivec3(axis)));
  bvec3 in_crossed = bvec3(uvec3(lessThan(t_in, vec3(te))) | (uvec3(equal(t_in, vec3(te))) & first));
  bvec3 out_crossed = bvec3(uvec3(lessThan(t_out, vec3(te))) | (uvec3(equal(t_out, vec3(te))) & first));
  vec3 v = mix(mix(f - dir, f, in_crossed), f + dir, out_crossed);
  return mix(v, f, equal(w.inv, vec3(0.0)));  // an axis-parallel component crosses nothing
}

// intersect_box for the walk: the slabs' t from the walk's own multiply-add, so the entry t
// and axis are those at which the voxel walk would cross the same plane.
bool enter_box(Ray r, RayWalk w, vec3 bmin, vec3 bmax, out float t_enter, out float t_exit, out int enter_axis) {
  return slab_test(r, bmin, bmax, equal(w.inv, vec3(0.0)), fma(bmin, w.inv, w.bias), fma(bmax, w.inv, w.bias), t_enter,
                   t_exit, enter_axis);
}

// The voxel a ray entering the box [lo, hi) at t_enter > 0 through its face on `axis` is in.
ivec3 entry_voxel(Ray r, RayWalk w, float t_enter, int axis, ivec3 lo, ivec3 hi) {
  ivec3 v = clamp(ivec3(crossed_voxel(r, w, t_enter, axis)), lo, hi - 1);
  int face = w.pos[axis] ? lo[axis] : hi[axis] - 1;
  return ivec3(axis == 0 ? face : v.x, axis == 1 ? face : v.y, axis == 2 ? face : v.z);
}

// The t at which the ray leaves the box [bmin, bmax] it is in.
float exit_t(RayWalk w, vec3 bmin, vec3 bmax) {
  vec3 t = fma(mix(bmin, bmax, w.pos), w.inv, w.bias);
  return min(t.x, min(t.y, t.z));
}

bool inside_box(ivec3 v) {
  return all(greaterThanEqual(v, u_box_min)) && all(lessThan(v, u_box_max));
}
