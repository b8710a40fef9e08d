#pragma once
// Scenes shared by the stability suite (tests/physics) and `rubble bench physics`, so the
// benchmark measures exactly what the tests judge. Lengths in metres, y up, ground at y = 0.

#include <cstdint>
#include <string_view>
#include <vector>

#include "rubble/core/rng.hpp"
#include "rubble/physics/physics_world.hpp"

namespace rubble::physics {

// A solid box of voxels, all palette index `index`.
voxel::MaterialVolume solid_volume(glm::ivec3 dims, std::uint8_t index = 1);

struct SceneBodies {
  std::vector<BodyHandle> bodies;
  std::vector<glm::dvec3> start;  // centres of mass right after creation
};

// Case 1: a stack of `count` 8^3-voxel crates (0.1 m voxels, 0.8 m, 500 kg/m^3) standing on the
// ground at `base` (x, z; y is the ground height), each nudged by up to 1 mm and 0.5 deg.
SceneBodies build_crate_stack(PhysicsWorld& world, int count, glm::dvec3 base, Rng& rng);

// Case 2: a square pyramid of `layers` layers of 2 m boxes (1240 boxes for 15 layers), flush
// layers, 1 mm gaps within a layer, each nudged by up to 1 mm.
SceneBodies build_box_pyramid(PhysicsWorld& world, int layers, Rng& rng);

// Bullet's own BenchmarkDemo scenes, as built there: the 3D pyramid (createPyramid, 2 m
// cubes spaced 1.02, 15 layers = 1240 boxes) and the "3000 fall" grid (8 x 8 x 47 = 3008).
SceneBodies build_bullet_pyramid(PhysicsWorld& world, int layers);
SceneBodies build_bullet_3008(PhysicsWorld& world);

// Case 3: a light 0.4 m voxel crate on the ground with a heavy one, `ratio` times its mass, on
// top. bodies[0] light, bodies[1] heavy.
SceneBodies build_heavy_on_light(PhysicsWorld& world, double ratio, Rng& rng);

// Case 7: `count` voxel debris pieces (1 to 4 voxels of 5 cm per axis) packed around (0, 1.5,
// 0) and sent outward at 10..30 m/s.
SceneBodies build_blast(PhysicsWorld& world, int count, Rng& rng);

// Case 8: `count` crates in a grid (6 x 6 x 6 for 216), dropped from a few centimetres.
SceneBodies build_crate_field(PhysicsWorld& world, int count, Rng& rng);

// The stability scenarios by name, as the work-precision table runs them (Box2D's
// benchmark/main.c names its scenes, it does not number them): crate_stack (case 1, 10 crates),
// box_pyramid (case 2, 15 layers), heavy_on_light (case 3, 100:1), blast (case 7, 300 pieces).
struct NamedScenario {
  const char* name;
  SceneBodies (*build)(PhysicsWorld& world, Rng& rng);
  bool resting;     // a structure that should stay put: judged by its drift, awake
  bool drift_of_top;  // drift of the last body only (the top of a stack)
};
const std::vector<NamedScenario>& stability_scenarios();
// The scenario of that name, or null.
const NamedScenario* find_stability_scenario(std::string_view name);

// Largest horizontal / vertical displacement of any body from its start (after settling).
struct Drift {
  double horizontal = 0.0;
  double vertical = 0.0;  // positive = down
  double max_move = 0.0;  // 3D
};
Drift measure_drift(const PhysicsWorld& world, const SceneBodies& scene);

}  // namespace rubble::physics
