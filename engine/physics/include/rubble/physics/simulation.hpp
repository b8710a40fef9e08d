#pragma once
// Simulation: the fixed-step game loop's simulation half. Each frame it asks a FixedStepLoop
// how many 60 Hz steps are due and runs, per step: physics, then the damage queued by the game
// and by projectile hits (carve, connectivity, shape rebuilds), leaving the volume events for
// the octree scheduler. Every phase is a RUBBLE_PROFILE_SCOPE. The PhysicsWorld is created
// only when a scene first needs one: a scene where nothing moves has none.

#include <optional>
#include <vector>

#include "rubble/core/fixed_step.hpp"
#include "rubble/physics/physics_world.hpp"

namespace rubble::physics {

struct SimulationSettings {
  FixedStepSettings loop;
  WorldSettings world;
  // Projectile hits on voxel objects become damage of this radius, and the projectile goes.
  float projectile_damage_radius = 0.15f;
  // The carve is centred this far past the hit point along the projectile's path: a shot
  // goes into a wall rather than scooping a hemisphere from its face.
  float projectile_penetration = 0.0f;
  bool projectile_hits_damage = true;
};

// What one frame did.
struct SimulationFrame {
  FrameSteps steps;
  std::size_t damage_events = 0;
  std::size_t new_bodies = 0;
  std::vector<DebrisPiece> debris;  // the islands too small to be bodies, this frame
};

class Simulation {
 public:
  explicit Simulation(const SimulationSettings& settings = {});

  // The world, created on first use.
  PhysicsWorld& world();
  bool has_world() const { return world_.has_value(); }
  // The world if one was made, else null (never creates one).
  const PhysicsWorld* existing_world() const { return world_ ? &*world_ : nullptr; }

  // Shots from now on carve this radius (the player's gun; metres, > 0).
  void set_projectile_damage_radius(float radius);
  float projectile_damage_radius() const { return settings_.projectile_damage_radius; }

  // Damage applied at the next step (after that step's physics).
  void queue_damage(const DamageEvent& event) { pending_damage_.push_back(event); }

  // One rendered frame of `frame_seconds` real time.
  SimulationFrame frame(double frame_seconds);

  const FixedStepLoop& loop() const { return loop_; }

 private:
  SimulationSettings settings_;
  FixedStepLoop loop_;
  std::optional<PhysicsWorld> world_;
  std::vector<DamageEvent> pending_damage_;
  std::vector<DamageEvent> applying_;
};

}  // namespace rubble::physics
