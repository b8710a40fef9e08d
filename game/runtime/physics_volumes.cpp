#include "runtime/physics_volumes.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace rubble::runtime {

void PhysicsVolumes::take_events(std::vector<Event>& out) {
  for (const physics::VolumeEvent& e : world_.volume_events())
    out.push_back({e.kind, key_of(e.object), e.dirty, e.version});
  world_.clear_volume_events();
}

const voxel::MaterialVolume* PhysicsVolumes::volume(Key key) const {
  const physics::BodyHandle h = body_of(key);
  return world_.alive(h) ? world_.volume(h) : nullptr;
}

std::optional<glm::mat4> PhysicsVolumes::model(Key key) const {
  const physics::BodyHandle h = body_of(key);
  if (!world_.alive(h) || world_.volume(h) == nullptr) return std::nullopt;
  glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(world_.volume_corner(h)));
  m = m * glm::mat4_cast(glm::quat(world_.volume_orientation(h)));
  return glm::scale(m, glm::vec3(world_.voxel_size(h)));
}

}  // namespace rubble::runtime
