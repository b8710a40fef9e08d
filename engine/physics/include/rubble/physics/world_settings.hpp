#pragma once
// WorldSettings: how a PhysicsWorld steps. The defaults are the ones the stability suite
// (tests/physics) passes with; docs/physics.md says why each was chosen.

#include <glm/vec3.hpp>

namespace rubble::physics {

struct WorldSettings {
  double step_seconds = 1.0 / 60.0;  // one fixed game step
  int substeps = 4;                  // internal Bullet steps per fixed step (4 = 240 Hz)
  int solver_iterations = 10;
  glm::vec3 gravity{0.0f, -9.81f, 0.0f};
  bool sleeping = true;                    // false: every dynamic body stays awake
  float linear_sleep_threshold = 0.05f;    // m/s
  float angular_sleep_threshold = 0.1f;    // rad/s
  float default_friction = 0.6f;
  // Solve contacts in a pseudo-random order each iteration (Bullet's SOLVER_RANDMIZE_ORDER,
  // seeded inside the solver, so still deterministic). A fixed order makes stacks creep one way:
  // a 10-crate stack drifted 9.7 mm in 10 s at 240 Hz x 10 with it off, 4.2 mm with it on.
  bool randomize_solver_order = true;
  // Bullet's split-impulse penetration recovery (true = its default).
  bool split_impulse = true;
  float linear_damping = 0.0f, angular_damping = 0.0f;
  // Bodies farther than this from the world origin on any axis are frozen and reported.
  double bounds_half_extent = 20000.0;
  // When the focus point (set_focus) is farther than this from the origin, the world rebases:
  // single-precision Bullet then always works near its own origin. 0 disables rebasing.
  double rebase_distance = 1000.0;
  // Content whose dynamic masses differ by more than this ratio is refused (add_* fails).
  double max_mass_ratio = 1000.0;
  // Islands smaller than this (voxels) become counted debris and vanish instead of bodies.
  int min_island_voxels = 8;
  // Static walls are cut into chunks of this many voxels per axis, each its own static
  // compound, so a crater rebuilds only the chunks it touched.
  int static_chunk_voxels = 16;
  // Dynamic props keep their merged boxes and mass sums per chunk of this many voxels per axis,
  // so a carve re-merges only the chunks it touched (boxes never cross a chunk border).
  int prop_chunk_voxels = 16;
  // After a carve: the local connectivity pass (find_detached_islands) and re-merging only the
  // chunks a prop's carve touched. false: the whole-object island pass (find_islands) and every
  // chunk re-merged, the reference that `rubble bench physics` times beside it.
  bool local_fracture = true;
  // A dynamic body moving more than this fraction of its CCD proxy radius (inscribed sphere) in
  // one internal step is swept as that sphere against static geometry and stopped at the hit:
  // Bullet has no CCD for compounds, and its own sphere CCD skips objects already touched.
  float proxy_ccd_fraction = 0.5f;
  // Collision margin of merged voxel boxes (metres), capped at a quarter of the box's smallest
  // half extent; Bullet's 4 cm default would swallow 5-10 cm voxels.
  float box_margin = 0.004f;
};

}  // namespace rubble::physics
