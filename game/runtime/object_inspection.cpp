#include "runtime/object_inspection.hpp"

#include <algorithm>

namespace rubble::runtime {

std::optional<ObjectInspection> inspect(const Game& game, ObjectId id, const physics::BodyHandle* body,
                                        InspectionCache* cache) {
  const voxel::MaterialVolume* v = game.objects().volume(id);
  if (v == nullptr) return std::nullopt;
  ObjectInspection o;
  o.name = v->name;
  o.dims = v->indices.dims();
  o.volume_version = v->indices.version();
  if (cache != nullptr && cache->id == id && cache->volume_version == o.volume_version) {
    o.voxels = cache->voxels;
  } else {
    const auto data = v->indices.data();
    o.voxels = static_cast<std::uint64_t>(data.size() - std::count(data.begin(), data.end(), std::uint8_t{0}));
    if (cache != nullptr) *cache = {id, o.volume_version, o.voxels};
  }
  if (auto tree = game.octrees().shown(id)) {
    o.has_octree = true;
    o.depth = tree->depth;
    o.ready_level = tree->ready_level;
    o.complete = tree->complete;
    o.octree_version = tree->volume_version;
    o.nodes = tree->nodes.size();
    o.bricks = tree->bricks.size();
    o.bytes = tree->bytes();
  }
  if (auto info = game.octrees().info(id)) {
    o.last_build_ms = info->last_build_ms;
    o.builds = info->builds;
    o.builds_in_flight = info->builds_in_flight;
  }
  if (body != nullptr) {
    if (const physics::PhysicsWorld* w = game.simulation().existing_world(); w && w->alive(*body)) {
      o.collision_boxes = w->shape_box_count(*body);
      o.voxel_size_m = w->voxel_size(*body);
      o.kind = w->state(*body).kind == physics::BodyKind::VoxelWall ? "wall" : "prop";
    }
  }
  return o;
}

std::optional<ObjectInspection> inspect_at(const Game& game, glm::vec3 from, glm::vec3 direction, float reach,
                                           InspectionCache* cache) {
  const physics::PhysicsWorld* w = game.simulation().existing_world();
  if (w == nullptr) return std::nullopt;
  const auto hit = w->ray_cast(glm::dvec3(from), glm::dvec3(from) + glm::dvec3(direction) * double(reach));
  if (!hit || !w->alive(hit->body)) return std::nullopt;
  const auto id = game.object_of(hit->body);
  if (!id) return std::nullopt;
  return inspect(game, *id, &hit->body, cache);
}

}  // namespace rubble::runtime
