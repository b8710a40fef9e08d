#include "rubble/render/camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

namespace rubble::render {

glm::mat4 Camera::view() const { return glm::lookAt(eye, target, up); }

glm::mat4 Camera::projection(float aspect) const {
  return glm::perspective(glm::radians(fov_y_degrees), aspect, near_plane, far_plane);
}

Camera Camera::orbit(glm::vec3 center, float radius, float azimuth_degrees, float elevation_degrees,
                     float distance, float fov_y_degrees) {
  const float az = glm::radians(azimuth_degrees);
  const float el = glm::radians(elevation_degrees);
  Camera c;
  c.target = center;
  c.eye = center + distance * glm::vec3(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
  // Straight up or down: any up vector not parallel to the view direction.
  c.up = std::abs(std::sin(el)) > 0.999f ? glm::vec3(0.0f, 0.0f, -1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  c.fov_y_degrees = fov_y_degrees;
  // The casters write their own depth, so the planes only have to keep the box from being
  // clipped: near small enough for a camera inside it, far beyond its back.
  c.near_plane = std::max(1e-3f, std::min(0.05f * radius, 0.5f * (distance - radius)));
  c.far_plane = distance + 4.0f * radius + 1.0f;
  return c;
}

WindowRays window_rays(const Camera& camera, int width, int height) {
  // The view's rows are the camera's right, up and backward axes (glm::lookAt).
  const glm::mat4 view = camera.view();
  const glm::vec3 right(view[0][0], view[1][0], view[2][0]);
  const glm::vec3 up(view[0][1], view[1][1], view[2][1]);
  const glm::vec3 forward(-view[0][2], -view[1][2], -view[2][2]);
  const float aspect = float(width) / float(height);
  const float tan_half = std::tan(0.5f * glm::radians(camera.fov_y_degrees));
  // ndc = 2 * window / size - 1 on each axis, scaled by the half extent of the view plane.
  return {right * (2.0f * tan_half * aspect / float(width)), up * (2.0f * tan_half / float(height)),
          forward - right * (tan_half * aspect) - up * tan_half};
}

Ray pixel_ray(const Camera& camera, int width, int height, int px, int py) {
  // The GPU casters' ray (window_rays at the pixel's centre, GL's y up), so that the CPU caster
  // and picking cast exactly the rays the GPU casts. Unprojecting the far plane through the
  // inverse view-projection instead lost precision to a near plane of 1e-3 (an orbit camera
  // at its scene's radius): the CPU picture drifted at the edges (RMSE 16.7 of 255).
  const WindowRays w = window_rays(camera, width, height);
  const glm::vec3 d = w.dx * (float(px) + 0.5f) + w.dy * (float(height - py) - 0.5f) + w.base;
  Ray r;
  r.origin = camera.eye;
  r.direction = glm::normalize(d);
  return r;
}

}  // namespace rubble::render
