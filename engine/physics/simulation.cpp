#include "rubble/physics/simulation.hpp"

#include <cmath>

#include "rubble/core/profile.hpp"

#include <glm/geometric.hpp>

namespace rubble::physics {

Simulation::Simulation(const SimulationSettings& settings)
    : settings_(settings), loop_([&] {
        FixedStepSettings s = settings.loop;
        s.step_seconds = settings.world.step_seconds;  // one clock for loop and world
        return s;
      }()) {}

PhysicsWorld& Simulation::world() {
  if (!world_) world_.emplace(settings_.world);
  return *world_;
}

void Simulation::set_projectile_damage_radius(float radius) {
  RUBBLE_ASSERT(radius > 0.0f && std::isfinite(radius), "a crater radius must be a positive finite number");
  settings_.projectile_damage_radius = radius;
}

SimulationFrame Simulation::frame(double frame_seconds) {
  SimulationFrame out;
  out.steps = loop_.advance(frame_seconds);
  for (int i = 0; i < out.steps.steps; ++i) {
    if (!world_) continue;  // nothing moves: no physics to run
    {
      RUBBLE_PROFILE_SCOPE("sim.physics");
      world_->step();
    }
    RUBBLE_PROFILE_SCOPE("sim.damage");
    applying_.swap(pending_damage_);
    pending_damage_.clear();
    if (settings_.projectile_hits_damage) {
      for (const ProjectileHit& hit : world_->projectile_hits()) {
        if (!world_->alive(hit.projectile)) continue;
        const float mass = static_cast<float>(world_->state(hit.projectile).mass);
        const float speed = glm::length(hit.velocity);
        const glm::dvec3 centre =
            speed > 0.0f ? hit.point + glm::dvec3(hit.velocity / speed * settings_.projectile_penetration) : hit.point;
        applying_.push_back({hit.target, centre, settings_.projectile_damage_radius, hit.velocity * mass});
        world_->remove_body(hit.projectile);
      }
    }
    for (const DamageEvent& e : applying_) {
      const FractureReport r = world_->apply_damage(e);
      out.new_bodies += r.new_bodies.size();
      out.debris.insert(out.debris.end(), r.debris.begin(), r.debris.end());
      ++out.damage_events;
    }
    applying_.clear();
  }
  return out;
}

}  // namespace rubble::physics
