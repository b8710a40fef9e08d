#version 450 core
// Rasterises an object's oriented bounding box: the 36 vertices of the unit cube scaled to the
// box in voxel coordinates, then placed by u_model. Only back faces are drawn (front
// faces are culled), so the box also covers the screen when the camera is inside it.

uniform mat4 u_model;      // voxel coordinates -> world
uniform mat4 u_view_proj;
uniform ivec3 u_box_min;    // the box in voxel coordinates (the volume's, or its occupied part)
uniform ivec3 u_box_max;

out vec3 v_obj;  // the fragment's point on the box, in voxel coordinates

// Corner i is (i & 1, (i >> 1) & 1, (i >> 2) & 1); triangles wind counter-clockwise seen from outside.
const int kCorners[36] = int[36](4, 6, 2, 4, 2, 0, 1, 3, 7, 1, 7, 5, 0, 1, 5, 0, 5, 4,
                                 6, 7, 3, 6, 3, 2, 2, 3, 1, 2, 1, 0, 4, 5, 7, 4, 7, 6);

void main() {
  const int c = kCorners[gl_VertexID];
  v_obj = mix(vec3(u_box_min), vec3(u_box_max), vec3(float(c & 1), float((c >> 1) & 1), float((c >> 2) & 1)));
  gl_Position = u_view_proj * (u_model * vec4(v_obj, 1.0));
}
