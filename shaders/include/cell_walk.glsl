// Walking a ray through axis-aligned cells of power-of-two size (single voxels for the
// brute-force marcher, octree nodes for the octree caster).

// Leaves the cell [cmin, cmax) the voxel v is in: returns the exit t, sets v to the voxel just
// past the exit face and axis to the exit axis. The other coordinates are clamped into the
// cell, so float error can never skip a cell (no holes along node borders) or step backwards.
float leave_cell(Ray r, ivec3 cmin, ivec3 cmax, inout ivec3 v, out int axis) {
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

bool inside_dims(ivec3 v) {
  return all(greaterThanEqual(v, ivec3(0))) && all(lessThan(v, u_dims));
}
