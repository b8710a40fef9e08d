#pragma once
// Private: the state behind PhysicsWorld, shared by physics_world.cpp (bodies),
// world_step.cpp (stepping and monitors) and world_damage.cpp (fracture).

#include <memory>
#include <vector>

#include <btBulletDynamicsCommon.h>

#include "rubble/physics/islands.hpp"
#include "rubble/physics/physics_world.hpp"
#include "voxel_shape.hpp"

namespace rubble::physics {

// Collision groups: projectiles ignore each other.
inline constexpr int kGroupDefault = 1;
inline constexpr int kGroupStatic = 2;
inline constexpr int kGroupProjectile = 4;
inline constexpr int kMaskAll = -1;

// One static chunk of a wall: its own static compound.
struct StaticChunk {
  voxel::DirtyBox region;
  VoxelCompound compound;
  std::unique_ptr<btRigidBody> object;  // null when the chunk holds no voxels
};

// A chunk of a dynamic prop: its merged boxes and their mass sums, kept so that a carve
// re-merges only the chunks it touched. Its Bullet boxes are
// VoxelData::compound.boxes[first_shape, first_shape + boxes.size()).
struct PropChunk {
  voxel::DirtyBox region;
  std::vector<VoxelBox> boxes;
  MassSums sums;
  std::size_t first_shape = 0;
  bool touched = true;  // re-merged since the compound was last built
};

struct VoxelData {
  voxel::MaterialVolume volume;
  float voxel_size = 0.1f;
  float density = 500.0f;
  voxel::DirtyBox anchor;
  // Maps body coordinates to the volume's metres (principal frame; identity for walls).
  btTransform volume_from_body;
  VoxelCompound compound;            // dynamic props
  std::vector<StaticChunk> chunks;   // static walls
  std::vector<PropChunk> prop_chunks;  // dynamic props
  // Every island reaches the anchor (walls) or there is one island (props): what the local
  // connectivity pass assumes before a carve. Checked at creation, kept by every fracture.
  bool connected = false;
  std::uint64_t solid_voxels = 0;
  btTransform wall_transform;        // static walls: volume -> Bullet world
};

struct Body {
  std::uint32_t generation = 1;
  bool alive = false;
  bool frozen = false;
  BodyKind kind = BodyKind::Box;
  std::unique_ptr<btCollisionShape> shape;  // box / sphere shapes
  std::unique_ptr<btRigidBody> rigid;       // null for walls
  std::unique_ptr<VoxelData> voxels;
  double mass = 0.0;
  float proxy_radius = 0.0f;                // CCD sphere proxy (0: never swept)
  btTransform last_good;                    // the last finite transform the monitor saw
  btVector3 substep_start;                  // centre at the start of the current substep
};

struct PhysicsWorld::Impl {
  explicit Impl(const WorldSettings& s);
  ~Impl();

  WorldSettings settings;
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  std::vector<std::unique_ptr<btCollisionShape>> ground_shapes;
  std::vector<std::unique_ptr<btRigidBody>> ground_objects;  // the plane and scenery (user index -1)
  std::vector<VoxelCompound> scenery_shapes;

  std::vector<Body> bodies;
  std::vector<std::uint32_t> free_slots;
  std::size_t living = 0;
  glm::dvec3 origin{0.0};
  StabilityCounters counters;
  std::vector<StabilityIncident> incidents;
  std::vector<VolumeEvent> volume_events;
  std::vector<ProjectileHit> hits;
  std::vector<std::uint32_t> dynamic_slots;  // rebuilt each step: slots with a dynamic body
  IslandMap islands;
  BoxMergeScratch merge_scratch;
  std::vector<VoxelBox> boxes_scratch;
  double min_dynamic_mass = 0.0, max_dynamic_mass = 0.0;

  BodyHandle allocate(BodyKind kind);
  // A static collider that is no body (the ground plane, scenery); `shape` must outlive it.
  void add_ground_object(btCollisionShape* shape, const btTransform& t);
  Body* get(BodyHandle h);
  const Body* get(BodyHandle h) const;
  BodyHandle handle_of(std::uint32_t slot) const { return {slot, bodies[slot].generation}; }
  void release(std::uint32_t slot);
  void add_rigid(Body& body, std::uint32_t slot, int group, int mask);
  Result<void> check_mass(double mass) const;
  void note_mass(double mass);

  btVector3 to_bullet(glm::dvec3 world_point) const;
  glm::dvec3 to_world(const btVector3& local) const;

  // Voxel bodies (world_damage.cpp).
  // Re-merges the prop chunks that `dirty` touches (marking them touched); the summed mass.
  MassSums remerge_prop_chunks(VoxelData& data, const voxel::DirtyBox& dirty);
  // The compound from the chunks' boxes: untouched chunks reuse their Bullet boxes.
  VoxelCompound compound_from_chunks(VoxelData& data, const btTransform& volume_from_body) const;
  void rebuild_dynamic_shape(std::uint32_t slot, const btTransform& volume_to_world_old,
                             const voxel::DirtyBox& dirty);
  void rebuild_wall_chunks(VoxelData& data, std::uint32_t slot, const voxel::DirtyBox& dirty);
  BodyHandle spawn_piece(voxel::MaterialVolume volume, const VoxelData& parent,
                         const btTransform& parent_volume_to_world, const Island& island,
                         const btVector3& lin_vel, const btVector3& ang_vel,
                         const btVector3& parent_com);
  btTransform volume_to_world(const Body& body) const;

  // Stepping (world_step.cpp).
  void pre_substep(btScalar dt);
  void sweep_ahead(Body& b, btRigidBody& r, const btVector3& from, btScalar dt);
  // Sweeps the body's proxy sphere from -> to against static geometry, stopping it at a hit;
  // false when the sweep met nothing at all.
  bool sweep_path(Body& b, btRigidBody& r, const btVector3& from, const btVector3& to,
                  bool from_contact);
  void post_substep();
  void monitor_after_step();
  void note_hit(std::uint32_t projectile, std::uint32_t target, const btVector3& point,
                const btVector3& velocity);
  void freeze(std::uint32_t slot, IncidentKind why);
  void rebase(glm::dvec3 new_origin);
};

// Bullet <-> glm.
inline btVector3 bt(glm::vec3 v) { return {v.x, v.y, v.z}; }
inline glm::vec3 gl(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
inline btQuaternion bt(glm::dquat q) {
  return {static_cast<btScalar>(q.x), static_cast<btScalar>(q.y), static_cast<btScalar>(q.z),
          static_cast<btScalar>(q.w)};
}
inline glm::dquat gl(const btQuaternion& q) { return {q.w(), q.x(), q.y(), q.z()}; }

}  // namespace rubble::physics
