#include "runtime/first_person.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace rubble::runtime {

FirstPersonCamera FirstPersonCamera::from(const render::Camera& view) {
  FirstPersonCamera c;
  c.feet = glm::vec3(view.eye.x, 0.0f, view.eye.z);
  // At eye height, looking at what the orbit looked at.
  const glm::vec3 d = glm::normalize(view.target - c.eye());
  c.yaw_degrees = glm::degrees(std::atan2(d.x, -d.z));
  c.pitch_degrees = std::clamp(glm::degrees(std::asin(std::clamp(d.y, -1.0f, 1.0f))), -89.0f, 89.0f);
  return c;
}

void FirstPersonCamera::look(float dx, float dy) {
  yaw_degrees = std::fmod(yaw_degrees + dx * kDegreesPerPixel, 360.0f);
  pitch_degrees = std::clamp(pitch_degrees - dy * kDegreesPerPixel, -89.0f, 89.0f);
}

void FirstPersonCamera::step(double seconds, const MoveKeys& keys, const Blocked& blocked) {
  const float t = static_cast<float>(seconds);
  const float yaw = glm::radians(yaw_degrees);
  const glm::vec3 ahead(std::sin(yaw), 0.0f, -std::cos(yaw)), side(std::cos(yaw), 0.0f, std::sin(yaw));
  glm::vec3 move(0.0f);
  if (keys.forward) move += ahead;
  if (keys.back) move -= ahead;
  if (keys.right) move += side;
  if (keys.left) move -= side;
  crouched = keys.crouch;
  if (glm::length(move) > 0.0f) {
    const glm::vec3 delta = glm::normalize(move) * ((crouched ? kCrouchSpeed : kWalkSpeed) * t);
    const glm::vec3 reach = delta + glm::normalize(delta) * kBodyRadius;
    // Knee and eye height: a low wall and an overhang both stop the step.
    const glm::vec3 knee = feet + glm::vec3(0.0f, 0.3f, 0.0f), head = eye();
    if (!blocked || (!blocked(knee, knee + reach) && !blocked(head, head + reach))) feet += delta;
  }
  if (keys.jump && on_ground()) vertical_speed = kJumpSpeed;
  vertical_speed -= 9.81f * t;
  feet.y += vertical_speed * t;
  if (feet.y <= 0.0f) {
    feet.y = 0.0f;
    vertical_speed = 0.0f;
  }
}

glm::vec3 FirstPersonCamera::eye() const { return feet + glm::vec3(0.0f, crouched ? kCrouchHeight : kEyeHeight, 0.0f); }

glm::vec3 FirstPersonCamera::forward() const {
  const float yaw = glm::radians(yaw_degrees), pitch = glm::radians(pitch_degrees);
  return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), -std::cos(yaw) * std::cos(pitch)};
}

render::Camera FirstPersonCamera::camera() const {
  render::Camera c;
  c.eye = eye();
  c.target = c.eye + forward();
  c.fov_y_degrees = 60.0f;
  c.near_plane = 0.05f;
  c.far_plane = 500.0f;
  return c;
}

}  // namespace rubble::runtime
