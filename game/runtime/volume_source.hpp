#pragma once
// VolumeSource: a place where voxel objects live and change. Two provide them: the physics
// world's bodies (PhysicsVolumes) and the store of objects that never move or break
// (StaticObjects). A source names its objects by its own keys; the ObjectRegistry turns those
// into ObjectIds, so the octree jobs and the GPU objects never see where an object lives.

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>

#include "runtime/object_id.hpp"
#include "rubble/voxel/material_volume.hpp"

namespace rubble::runtime {

class VolumeSource {
 public:
  using Key = std::uint64_t;
  using Event = voxel::VolumeEvent<Key>;  // the object is the source's key

  virtual ~VolumeSource() = default;
  // Appends the changes since the last call, in order (an object's Created comes first).
  virtual void take_events(std::vector<Event>& out) = 0;
  // The object's voxels, or null once it is gone.
  virtual const voxel::MaterialVolume* volume(Key key) const = 0;
  // Voxel coordinates -> world (metres), or nullopt once it is gone.
  virtual std::optional<glm::mat4> model(Key key) const = 0;
};

}  // namespace rubble::runtime
