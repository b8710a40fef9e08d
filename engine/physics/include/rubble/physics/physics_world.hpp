#pragma once
// PhysicsWorld: the Bullet dynamics world of a scene, stepped at a fixed rate with internal
// substeps. Voxel props and walls are compound bodies of merged boxes with exact voxel mass
// properties; damage carves their volumes and breaks off islands into new bodies. Bullet never
// appears in this header: callers see handles, glm values and voxel volumes. Not thread-safe:
// only the main thread touches a world (workers get copies of volumes, never Bullet state).

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "rubble/core/hash.hpp"
#include "rubble/core/result.hpp"
#include "rubble/physics/body_handle.hpp"
#include "rubble/physics/stability.hpp"
#include "rubble/physics/world_settings.hpp"
#include "rubble/voxel/dirty_box.hpp"
#include "rubble/voxel/material_volume.hpp"
#include "rubble/voxel/volume_event.hpp"

namespace rubble::physics {

enum class BodyKind : std::uint8_t { Box, Projectile, VoxelProp, VoxelWall };

// A plain box (peer benchmarks, test props). mass 0 = static.
struct BoxDesc {
  glm::vec3 half_extents{0.5f};
  float mass = 1.0f;
  glm::dvec3 position{0.0};  // centre, world
  glm::dquat orientation{1.0, 0.0, 0.0, 0.0};
  glm::vec3 linear_velocity{0.0f};
  float friction = -1.0f;  // < 0: the world's default
};

// A small fast sphere with Bullet's CCD (swept sphere); projectiles never collide with each
// other.
struct ProjectileDesc {
  float radius = 0.01f;
  float mass = 0.01f;
  glm::dvec3 position{0.0};
  glm::vec3 linear_velocity{0.0f};
};

// A voxel prop (dynamic) or wall (static), from its material volume.
struct VoxelBodyDesc {
  voxel::MaterialVolume volume;
  float voxel_size = 0.1f;   // metres per voxel edge
  float density = 500.0f;    // kg/m^3
  glm::dvec3 position{0.0};  // world position of the volume's corner (voxel 0,0,0's low corner)
  glm::dquat orientation{1.0, 0.0, 0.0, 0.0};
  glm::vec3 linear_velocity{0.0f};
  glm::vec3 angular_velocity{0.0f};
  bool is_static = false;    // a wall: static compounds per chunk, breaks but never moves
  // Voxels of a wall inside this box hold it up; islands that lose it fall. Empty: the
  // bottom layer (y == 0) is the anchor.
  voxel::DirtyBox anchor;
  float friction = -1.0f;
};

// Where a body is and how it moves. position is the centre of mass in world coordinates.
struct BodyState {
  BodyKind kind = BodyKind::Box;
  glm::dvec3 position{0.0};
  glm::dquat orientation{1.0, 0.0, 0.0, 0.0};
  glm::vec3 linear_velocity{0.0f};
  glm::vec3 angular_velocity{0.0f};
  double mass = 0.0;  // 0 for static
  bool asleep = false;
  bool frozen = false;  // stopped by a stability monitor
};

// One child box of a body's collision shape, in world space (debug drawing).
struct ShapeBox {
  glm::dvec3 centre{0.0};
  glm::dquat orientation{1.0, 0.0, 0.0, 0.0};
  glm::vec3 half_extents{0.0f};
};

// What a ray met first: a body (invalid handle for the ground) and where.
struct RayHit {
  BodyHandle body;
  glm::dvec3 point{0.0};
};

// A hit or an explosion on one voxel object: carve a sphere and push.
struct DamageEvent {
  BodyHandle target;
  glm::dvec3 point{0.0};     // world
  float radius = 0.2f;       // metres
  glm::vec3 impulse{0.0f};   // N s, applied at `point` to the target (if it is dynamic)
};

// An island too small to become a body (WorldSettings::min_island_voxels): it leaves the
// object, and the game may show it as short-lived debris particles.
struct DebrisPiece {
  glm::dvec3 position{0.0};   // world, the island's box centre
  glm::vec3 velocity{0.0f};   // the object's velocity there when it broke off
  std::uint64_t voxels = 0;
  std::uint32_t colour = 0;   // RGBA8 (r in the low byte) of one of its voxels
};

// What one damage event did.
struct FractureReport {
  std::uint64_t voxels_removed = 0;
  std::vector<BodyHandle> new_bodies;
  std::uint64_t debris_islands = 0;
  std::uint64_t debris_voxels = 0;
  std::vector<DebrisPiece> debris;  // one per debris island
  bool target_destroyed = false;
  double carve_ms = 0.0, connectivity_ms = 0.0, shape_rebuild_ms = 0.0;
};

// A change an octree scheduler must hear about: a new object, voxels edited, an object gone.
using VolumeEvent = voxel::VolumeEvent<BodyHandle>;

// A projectile touching a voxel object during the last step (the game turns it into damage).
struct ProjectileHit {
  BodyHandle projectile;
  BodyHandle target;
  glm::dvec3 point{0.0};
  glm::vec3 velocity{0.0f};  // the projectile's, before the hit was resolved
};

class PhysicsWorld {
 public:
  explicit PhysicsWorld(const WorldSettings& settings = {});
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  const WorldSettings& settings() const;

  // An infinite static ground plane at y = height (world).
  void add_ground_plane(double height = 0.0);
  // Static scenery from a volume: collides like a wall but is no body, never breaks and sends
  // no events (hits on it are the ground's). `corner`: world position of voxel 0's low corner.
  // Fails on a non-positive voxel size or a volume with no solid voxels.
  Result<void> add_scenery(const voxel::Volume8& volume, float voxel_size, glm::dvec3 corner,
                           glm::dquat orientation);
  BodyHandle add_box(const BoxDesc& desc);
  BodyHandle add_projectile(const ProjectileDesc& desc);
  // Fails (with a message for the content author) on an empty volume, a non-positive voxel
  // size or density, or a dynamic mass outside max_mass_ratio of the bodies already there.
  Result<BodyHandle> add_voxel_body(VoxelBodyDesc desc);
  void remove_body(BodyHandle body);
  bool alive(BodyHandle body) const;
  std::size_t body_count() const;
  // Every living body, in slot order.
  void living_bodies(std::vector<BodyHandle>& out) const;

  // One fixed step: settings().substeps internal Bullet steps, then the monitors.
  void step();

  BodyState state(BodyHandle body) const;
  void set_velocity(BodyHandle body, glm::vec3 linear, glm::vec3 angular);
  void apply_impulse(BodyHandle body, glm::vec3 impulse, glm::dvec3 world_point);

  // Carves, pushes, splits off islands, rebuilds shapes (see FractureReport).
  FractureReport apply_damage(const DamageEvent& event);

  // The voxel volume of a voxel body (nullptr for other kinds or dead handles), its voxel size
  // and the world position of its corner voxel's low corner.
  const voxel::MaterialVolume* volume(BodyHandle body) const;
  float voxel_size(BodyHandle body) const;
  glm::dvec3 volume_corner(BodyHandle body) const;
  // The rotation from the volume's axes to the world's (the renderer places objects with it).
  glm::dquat volume_orientation(BodyHandle body) const;
  // The first thing the segment from -> to meets (any body, or the ground), if any.
  std::optional<RayHit> ray_cast(glm::dvec3 from, glm::dvec3 to) const;
  // Appends the boxes of a voxel body's compound shape(s) (walls: every chunk), as Bullet
  // sees them now, to `out`.
  void collision_boxes(BodyHandle body, std::vector<ShapeBox>& out) const;
  // Children of the body's compound shape(s): the greedy-merged box count.
  std::size_t shape_box_count(BodyHandle body) const;

  // Events since the last clear, in order (octree jobs are scheduled from these).
  std::span<const VolumeEvent> volume_events() const;
  void clear_volume_events();
  std::span<const ProjectileHit> projectile_hits() const;  // from the last step

  const StabilityCounters& counters() const;
  std::span<const StabilityIncident> incidents() const;
  void reset_max_penetration();

  // Origin rebasing: Bullet works in coordinates relative to origin(). set_focus tells the
  // world where the action is; past settings().rebase_distance it rebases to the focus.
  glm::dvec3 origin() const;
  void set_focus(glm::dvec3 focus);

  // Kinetic + gravitational potential energy of the dynamic bodies (J), gravity along y.
  double total_energy() const;
  // Positions, orientations and velocities of every body, in slot order.
  void hash_state(StateHasher& hasher) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace rubble::physics
