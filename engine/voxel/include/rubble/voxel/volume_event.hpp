#pragma once
// VolumeEvent<Id>: a change to a voxel object that its octree jobs must hear about (a new
// object, voxels edited, an object gone). One shape for every owner of voxel objects: the
// physics world names its bodies (physics::VolumeEvent), a volume source its keys, the game
// its objects (runtime::ObjectEvent).

#include <cstdint>

#include "rubble/voxel/dirty_box.hpp"

namespace rubble::voxel {

enum class VolumeChange : std::uint8_t { Created, Edited, Destroyed };

template <class Id>
struct VolumeEvent {
  using Kind = VolumeChange;
  Kind kind = Kind::Created;
  Id object{};
  DirtyBox dirty;             // Edited: the voxels that changed; Created: the whole volume
  std::uint64_t version = 0;  // the volume's edit version after the change
};

}  // namespace rubble::voxel
