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

// The t at which the ray leaves the box [bmin, bmax] it is in.
float exit_t(RayWalk w, vec3 bmin, vec3 bmax) {
  vec3 t = fma(mix(bmin, bmax, w.pos), w.inv, w.bias);
  return min(t.x, min(t.y, t.z));
}

bool inside_dims(ivec3 v) {
  return all(greaterThanEqual(v, ivec3(0))) && all(lessThan(v, u_dims));
}
