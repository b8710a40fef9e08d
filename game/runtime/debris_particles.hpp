#pragma once
// Debris particles: the islands a crater breaks off that are too small to be bodies
// (WorldSettings::min_island_voxels) would just vanish; here each becomes a few short-lived
// particles that fly off with the object's velocity, fall, bounce on the ground and fade.
// They are looks only: no physics body, no octree, no effect on a replay's state hashes.
// A cap bounds the cost (the oldest go first) and the counts go in the overlay and cost.json.

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "rubble/physics/physics_world.hpp"
#include "rubble/render/debug_lines.hpp"

namespace rubble::runtime {

struct DebrisStats {
  std::uint64_t spawned = 0;  // particles made
  std::uint64_t capped = 0;   // retired early because the cap was reached
  std::size_t live = 0;
  std::size_t max_live = 0;
};

class DebrisParticles {
 public:
  static constexpr std::size_t kCap = 1500;
  static constexpr double kLifetimeS = 2.5;

  // Particles for each piece (one per voxel, at most 6 a piece), from `seed` so runs repeat.
  void spawn(std::span<const physics::DebrisPiece> pieces, double now_s);
  // Moves them by `dt` seconds of scene time (gravity, a ground bounce at y = 0) and retires
  // the expired.
  void step(double dt, double now_s);
  // Each as a small cross in its colour.
  void draw(render::DebugLines& lines) const;
  void clear();
  const DebrisStats& stats() const { return stats_; }

 private:
  struct Particle {
    glm::vec3 position, velocity;
    glm::vec3 colour;
    double born_s = 0.0;
  };
  std::vector<Particle> live_;
  DebrisStats stats_;
  std::uint64_t rng_ = 0x9e3779b97f4a7c15ull;
};

}  // namespace rubble::runtime
