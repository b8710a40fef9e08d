#pragma once
// Stability monitors, on in every build: counters a report can show and the incidents that
// froze a body. Filled by PhysicsWorld::step().

#include <cstdint>

#include "rubble/physics/body_handle.hpp"

namespace rubble::physics {

struct StabilityCounters {
  std::uint64_t steps = 0;                 // fixed steps taken
  float max_penetration_m = 0.0f;          // deepest contact in the last fixed step
  float max_penetration_ever_m = 0.0f;     // deepest contact since creation (or reset)
  int bodies_active = 0;                   // dynamic bodies awake after the last step
  int bodies_asleep = 0;
  std::uint64_t tunnelling_events = 0;     // a body's centre crossed static geometry
  std::uint64_t proxy_ccd_clamps = 0;      // fast compounds stopped by the sphere proxy
  std::uint64_t frozen_non_finite = 0;     // bodies frozen for a NaN/inf state
  std::uint64_t frozen_out_of_bounds = 0;  // bodies frozen outside the world bounds
  std::uint64_t debris_islands = 0;        // islands too small to become bodies
  std::uint64_t debris_voxels = 0;
  std::uint64_t rebases = 0;               // origin shifts
};

enum class IncidentKind : std::uint8_t { NonFinite, OutOfBounds, Tunnelled };

// One event the monitors saw: which body, what, and at which fixed step.
struct StabilityIncident {
  BodyHandle body;
  IncidentKind kind = IncidentKind::NonFinite;
  std::uint64_t step = 0;
};

}  // namespace rubble::physics
