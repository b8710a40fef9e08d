#include "static_objects.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace rubble::game {

glm::mat4 placed_model(const SceneObject& o) {
  const glm::dquat yaw = glm::angleAxis(glm::radians(o.yaw_degrees), glm::dvec3(0.0, 1.0, 0.0));
  glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(o.position));
  m = m * glm::mat4_cast(glm::quat(yaw));
  return glm::scale(m, glm::vec3(o.voxel_size));
}

void StaticObjects::add(SceneObject object) {
  const glm::mat4 m = placed_model(object);
  objects_.push_back({std::move(object), m});
}

void StaticObjects::take_events(std::vector<Event>& out) {
  for (; announced_ < objects_.size(); ++announced_) {
    const voxel::Volume8& v = objects_[announced_].object.volume.indices;
    out.push_back({ObjectEvent::Kind::Created, announced_, {glm::ivec3(0), v.dims()}, v.version()});
  }
}

const voxel::MaterialVolume* StaticObjects::volume(Key key) const {
  return key < objects_.size() ? &objects_[key].object.volume : nullptr;
}

std::optional<glm::mat4> StaticObjects::model(Key key) const {
  if (key >= objects_.size()) return std::nullopt;
  return objects_[key].model;
}

}  // namespace rubble::game
