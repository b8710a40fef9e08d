#include "runtime/static_objects.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "rubble/core/assert.hpp"
#include "rubble/voxel/edits.hpp"

namespace rubble::runtime {

glm::mat4 placed_model(const scenes::SceneObject& o) {
  const glm::dquat yaw = glm::angleAxis(glm::radians(o.yaw_degrees), glm::dvec3(0.0, 1.0, 0.0));
  glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(o.position));
  m = m * glm::mat4_cast(glm::quat(yaw));
  return glm::scale(m, glm::vec3(o.voxel_size));
}

void StaticObjects::add(scenes::SceneObject object) {
  const glm::mat4 m = placed_model(object);
  objects_.push_back({std::move(object), m});
}

void StaticObjects::take_events(std::vector<Event>& out) {
  for (; announced_ < objects_.size(); ++announced_) {
    const voxel::Volume8& v = objects_[announced_].object.volume.indices;
    out.push_back({ObjectEvent::Kind::Created, announced_, {glm::ivec3(0), v.dims()}, v.version()});
  }
  out.insert(out.end(), edits_.begin(), edits_.end());
  edits_.clear();
}

std::optional<std::size_t> StaticObjects::find(const std::string& name) const {
  for (std::size_t i = 0; i < objects_.size(); ++i)
    if (objects_[i].object.volume.name == name) return i;
  return std::nullopt;
}

bool StaticObjects::clip(std::size_t i, int axis, float percent) {
  RUBBLE_ASSERT(i < objects_.size() && axis >= 0 && axis <= 2, "StaticObjects::clip: no such object or axis");
  voxel::Volume8& v = objects_[i].object.volume.indices;
  const voxel::DirtyBox dirty = voxel::clip_along_axis(v, static_cast<voxel::Axis>(axis), percent);
  if (dirty.empty()) return false;
  edits_.push_back({ObjectEvent::Kind::Edited, i, dirty, v.version()});
  return true;
}

const voxel::MaterialVolume* StaticObjects::volume(Key key) const {
  return key < objects_.size() ? &objects_[key].object.volume : nullptr;
}

std::optional<glm::mat4> StaticObjects::model(Key key) const {
  if (key >= objects_.size()) return std::nullopt;
  return objects_[key].model;
}

}  // namespace rubble::runtime
