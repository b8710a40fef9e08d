#pragma once
// ObjectId: the game's name for one voxel object, wherever it lives (a physics body or the
// store of static objects). A Handle of its own tag: a slot that is reused gets a new
// generation, so a stale id never reaches the new object, and a physics::BodyHandle is not an
// ObjectId (the ObjectRegistry maps one to the other).

#include "rubble/core/handle.hpp"
#include "rubble/voxel/volume_event.hpp"

namespace rubble::runtime {

struct ObjectTag {};
using ObjectId = Handle<ObjectTag>;

// A change the octree jobs must hear about: a new object, voxels edited, an object gone.
using ObjectEvent = voxel::VolumeEvent<ObjectId>;

}  // namespace rubble::runtime
