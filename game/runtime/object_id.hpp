#pragma once
// ObjectId: the game's name for one voxel object, wherever it lives (a physics body or the
// store of static objects). Index + generation, as Jolt's BodyID and Box2D's b2BodyId: a slot
// that is reused gets a new generation, so a stale id never reaches the new object.

#include <cstdint>
#include <limits>

#include "rubble/voxel/dirty_box.hpp"

namespace rubble::runtime {

struct ObjectId {
  std::uint32_t index = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t generation = 0;

  bool valid() const { return index != std::numeric_limits<std::uint32_t>::max(); }
  bool operator==(const ObjectId&) const = default;
  // One number for hash maps.
  std::uint64_t key() const { return (static_cast<std::uint64_t>(generation) << 32) | index; }
  static ObjectId from_key(std::uint64_t k) {
    return {static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(k >> 32)};
  }
};

// A change the octree jobs must hear about: a new object, voxels edited, an object gone.
struct ObjectEvent {
  enum class Kind : std::uint8_t { Created, Edited, Destroyed };
  Kind kind = Kind::Created;
  ObjectId object;
  voxel::DirtyBox dirty;      // Edited: the voxels that changed; Created: the whole volume
  std::uint64_t version = 0;  // the volume's edit version after the change
};

}  // namespace rubble::runtime
