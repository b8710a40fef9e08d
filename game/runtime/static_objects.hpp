#pragma once
// StaticObjects: the store of voxel objects that never move or break (a scene's `static`
// objects, and every object of a scene with nothing that moves, which then makes no physics
// world). It is a VolumeSource of its own: an object added here is Created once and never
// destroyed; nothing in the game breaks it, only a replay's clip (the 2011 study's deformation
// of a viewed volume) edits it.

#include <optional>
#include <string>
#include <vector>

#include "scenes/scene.hpp"
#include "runtime/volume_source.hpp"

namespace rubble::runtime {

class StaticObjects final : public VolumeSource {
 public:
  // Keeps the object (its voxels are moved in) and announces it at the next take_events().
  void add(scenes::SceneObject object);
  std::size_t size() const { return objects_.size(); }
  const scenes::SceneObject& object(std::size_t i) const { return objects_[i].object; }
  // The object of that name, or none.
  std::optional<std::size_t> find(const std::string& name) const;
  // Empties the first `percent` of object `i` along `axis` (voxel::clip_along_axis) and
  // announces the edit. Returns whether any voxel changed.
  bool clip(std::size_t i, int axis, float percent);

  void take_events(std::vector<Event>& out) override;
  const voxel::MaterialVolume* volume(Key key) const override;
  std::optional<glm::mat4> model(Key key) const override;

 private:
  struct Stored {
    scenes::SceneObject object;
    glm::mat4 model{1.0f};
  };
  std::vector<Stored> objects_;
  std::size_t announced_ = 0;  // objects_[announced_..] are not yet Created
  std::vector<Event> edits_;   // since the last take_events()
};

// Voxel coordinates -> world for an object placed by its low corner and a yaw about +y.
glm::mat4 placed_model(const scenes::SceneObject& object);

}  // namespace rubble::runtime
