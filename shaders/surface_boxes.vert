#version 450 core
// Rasterises the hull of an object's surface boxes (GpuOctree::surface_boxes: the existing
// cells of a coarse level, sorted nearest first on the CPU), clipped to the volume's dims and
// placed by u_model. Per box only its hull faces that face the eye are emitted, 18 vertices
// (box gl_VertexID / 18: one plain draw, as llvmpipe pays a pipeline setup per instance); a
// face the eye is level with collapses to a point. A fragment is so the point
// where its pixel's ray enters the cell. The caller uses this only with the eye outside the
// object's box (else the proxy box), so no face is behind the eye.

uniform mat4 u_model;      // voxel coordinates -> world
uniform mat4 u_view_proj;
uniform ivec3 u_dims;
uniform vec3 u_eye_voxel;  // the eye in voxel coordinates

// Per box: (min.xyz, size_log2), (node, level, filled, hull faces: bit 2 * axis + max side).
layout(std430, binding = 2) readonly buffer SurfaceBoxes { ivec4 surface_boxes[]; };

invariant gl_Position;     // the depth pre-pass and the box pass must rasterise the same depths
out vec3 v_obj;            // the fragment's point on the cell, in voxel coordinates
flat out ivec3 v_cell_min;
flat out ivec3 v_cell_max;
flat out ivec3 v_cell_node;  // node, level, filled

const ivec2 kQuad[6] = ivec2[6](ivec2(0, 0), ivec2(1, 0), ivec2(1, 1), ivec2(0, 0), ivec2(1, 1), ivec2(0, 1));

void main() {
  const int box = 2 * (gl_VertexID / 18);
  const ivec4 a = surface_boxes[box];
  const ivec4 b = surface_boxes[box + 1];
  v_cell_min = a.xyz;
  v_cell_max = min(a.xyz + (1 << a.w), u_dims);
  v_cell_node = b.xyz;
  const vec3 lo = vec3(v_cell_min), hi = vec3(v_cell_max);
  const int corner = gl_VertexID % 18;
  const int axis = corner / 6;
  const ivec2 q = kQuad[corner % 6];
  vec3 p;
  p[axis] = u_eye_voxel[axis] < lo[axis] ? lo[axis] : hi[axis];
  const int ax1 = (axis + 1) % 3, ax2 = (axis + 2) % 3;
  const bool low = u_eye_voxel[axis] < lo[axis];
  const bool facing = (low || u_eye_voxel[axis] > hi[axis]) && (b.w & (1 << (2 * axis + (low ? 0 : 1)))) != 0;
  p[ax1] = q.x != 0 && facing ? hi[ax1] : lo[ax1];
  p[ax2] = q.y != 0 && facing ? hi[ax2] : lo[ax2];
  v_obj = p;
  gl_Position = u_view_proj * (u_model * vec4(p, 1.0));
}
