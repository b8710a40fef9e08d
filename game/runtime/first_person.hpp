#pragma once
// The player's first-person camera in `rubble play`: mouse look, WASD on the ground plane,
// jump and crouch. The player is a point at eye height with gravity against the ground (y = 0)
// and no body of its own, so the scenes' physics stay exactly what their replays measure; a
// step that `blocked` says runs into something is not taken (walls and props stop the player).

#include <functional>

#include <glm/vec3.hpp>

#include "rubble/render/camera.hpp"

namespace rubble::runtime {

struct MoveKeys {
  bool forward = false, back = false, left = false, right = false, jump = false, crouch = false;
};

struct FirstPersonCamera {
  static constexpr float kEyeHeight = 1.6f, kCrouchHeight = 0.9f;
  static constexpr float kWalkSpeed = 4.0f, kCrouchSpeed = 1.8f;  // m/s
  static constexpr float kJumpSpeed = 4.5f;                       // m/s up
  static constexpr float kDegreesPerPixel = 0.15f;

  glm::vec3 feet{0.0f};
  float yaw_degrees = 0.0f;    // 0: looking along -z
  float pitch_degrees = 0.0f;  // up positive, within +-89
  float vertical_speed = 0.0f;
  bool crouched = false;

  // Standing where `view` looks from (on the ground), looking where it looks.
  static FirstPersonCamera from(const render::Camera& view);
  void look(float dx_pixels, float dy_pixels);
  // `blocked(from, to)`: whether the straight path from -> to meets something (null: nothing does).
  using Blocked = std::function<bool(glm::vec3 from, glm::vec3 to)>;
  static constexpr float kBodyRadius = 0.3f;  // how close the player comes to what blocks it
  void step(double seconds, const MoveKeys& keys, const Blocked& blocked = nullptr);
  bool on_ground() const { return feet.y <= 0.0f; }
  glm::vec3 eye() const;
  glm::vec3 forward() const;  // unit view direction
  render::Camera camera() const;
};

}  // namespace rubble::runtime
