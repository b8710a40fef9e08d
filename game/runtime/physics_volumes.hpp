#pragma once
// PhysicsVolumes: the physics world's voxel bodies as a VolumeSource. It passes on the world's
// volume events (a prop, a wall, a piece that broke off, a carve, a body gone) under the
// body's handle as key; the world itself knows nothing of ObjectIds.

#include "rubble/physics/physics_world.hpp"
#include "runtime/volume_source.hpp"

namespace rubble::runtime {

class PhysicsVolumes final : public VolumeSource {
 public:
  explicit PhysicsVolumes(physics::PhysicsWorld& world) : world_(world) {}

  static Key key_of(physics::BodyHandle h) { return h.key(); }
  static physics::BodyHandle body_of(Key key) { return physics::BodyHandle::from_key(key); }

  void take_events(std::vector<Event>& out) override;
  const voxel::MaterialVolume* volume(Key key) const override;
  std::optional<glm::mat4> model(Key key) const override;

 private:
  physics::PhysicsWorld& world_;
};

}  // namespace rubble::runtime
