#pragma once
// Camera: a perspective pinhole in world space (y up, right-handed), and the ray through a pixel
// centre that both the GPU casters (implicitly, by rasterising) and the CPU caster use.

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace rubble::render {

struct Camera {
  glm::vec3 eye{0.0f, 0.0f, 5.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fov_y_degrees = 45.0f;
  float near_plane = 0.01f;
  float far_plane = 1000.0f;

  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;

  // Looks at `center` from `distance` away, azimuth about +y (0 = from +z) and elevation above
  // the xz plane, in degrees; near and far planes fit a scene of `radius` around the centre.
  static Camera orbit(glm::vec3 center, float radius, float azimuth_degrees, float elevation_degrees,
                      float distance, float fov_y_degrees = 45.0f);
};

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit length
};

// The world direction of the ray through window position (x, y) of a width x height target
// (GL window coordinates: y up, pixel centres at .5) is dx * x + dy * y + base, unnormalised:
// linear in the position, from the view's basis and the field of view. The GPU casters take
// their rays from it, so a pixel's ray does not depend on the box being rasterised.
struct WindowRays {
  glm::vec3 dx{0.0f}, dy{0.0f}, base{0.0f};
};
WindowRays window_rays(const Camera& camera, int width, int height);

// The ray through the centre of pixel (px, py) of a width x height image, py = 0 the top row.
Ray pixel_ray(const Camera& camera, int width, int height, int px, int py);

}  // namespace rubble::render
