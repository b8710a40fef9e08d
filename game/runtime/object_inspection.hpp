#pragma once
// What the object inspector shows of one voxel object: its volume (dimensions, voxels, edit
// version), the octree on screen (depth, the level drawn, nodes, bytes, complete or not), the
// last complete build (its time, how many) and, for a physics body, its collision boxes.
// Gathered from the game on demand (the inspector is open), never in the frame's own work.

#include <cstdint>
#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "runtime/game.hpp"

namespace rubble::runtime {

struct ObjectInspection {
  std::string name;
  glm::ivec3 dims{0};
  std::uint64_t voxels = 0;         // non-empty
  std::uint64_t volume_version = 0;
  float voxel_size_m = 0.0f;
  const char* spacing_unit = "m";   // the viewer's volumes are in their data's units
  // The octree drawn now (none before its first level is published).
  bool has_octree = false;
  int depth = 0, ready_level = -1;
  bool complete = false;
  std::uint64_t octree_version = 0;  // the volume version it was built from
  std::size_t nodes = 0, bricks = 0, bytes = 0;
  double last_build_ms = 0.0;
  std::uint64_t builds = 0;
  std::size_t builds_in_flight = 0;
  std::size_t collision_boxes = 0;  // 0 for objects without a body
  std::string kind;                 // "prop", "wall"; "volume" in the viewer
};

// The last filled-voxel count, so that an inspector open every frame counts an object's voxels
// again only after it changed (same object, same volume version).
struct InspectionCache {
  ObjectId id;
  std::uint64_t volume_version = ~0ull;
  std::uint64_t voxels = 0;
};

// The object a physics ray from `from` along `direction` meets first, within `reach` metres.
std::optional<ObjectInspection> inspect_at(const Game& game, glm::vec3 from, glm::vec3 direction, float reach,
                                           InspectionCache* cache = nullptr);
std::optional<ObjectInspection> inspect(const Game& game, ObjectId id, const physics::BodyHandle* body,
                                        InspectionCache* cache = nullptr);

}  // namespace rubble::runtime
