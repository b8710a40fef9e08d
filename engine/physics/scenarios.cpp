#include "rubble/physics/scenarios.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

namespace rubble::physics {
namespace {

glm::dquat yaw(double radians) { return glm::angleAxis(radians, glm::dvec3(0, 1, 0)); }

void remember(const PhysicsWorld& world, SceneBodies& scene, BodyHandle h) {
  scene.bodies.push_back(h);
  scene.start.push_back(world.state(h).position);
}

BodyHandle add_crate(PhysicsWorld& world, glm::ivec3 voxels, float voxel_size, float density,
                     glm::dvec3 centre, glm::dquat orientation) {
  VoxelBodyDesc d;
  d.volume = solid_volume(voxels);
  d.volume.name = "crate";
  d.voxel_size = voxel_size;
  d.density = density;
  // The corner sits half the crate's extent back from the centre, in the crate's own frame.
  const glm::dvec3 half = glm::dvec3(voxels) * (0.5 * voxel_size);
  d.position = centre - orientation * half;
  d.orientation = orientation;
  auto h = world.add_voxel_body(std::move(d));
  RUBBLE_ASSERT(h.ok(), "scenario crate refused");
  return h.value();
}

// One layer of n x n boxes of half extent 1 and `mass`, box (i, j) at position(i, j): the grid
// of both pyramids and of the 3008-box scene.
template <class PositionFn>
void add_box_layer(PhysicsWorld& world, SceneBodies& scene, int n, float mass, PositionFn position) {
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      BoxDesc b;
      b.half_extents = glm::vec3(1.0f);
      b.mass = mass;
      b.position = position(i, j);
      remember(world, scene, world.add_box(b));
    }
}

// Calls place(i, j, k, side) for the first `count` points of a cubic lattice of side
// ceil(cbrt(count)), x fastest: where the blast's pieces and the crate field's crates go.
template <class PlaceFn>
void fill_lattice(int count, PlaceFn place) {
  const int side = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(count))));
  int made = 0;
  for (int k = 0; k < side && made < count; ++k)
    for (int j = 0; j < side && made < count; ++j)
      for (int i = 0; i < side && made < count; ++i, ++made) place(i, j, k, side);
}

}  // namespace

voxel::MaterialVolume solid_volume(glm::ivec3 dims, std::uint8_t index) {
  voxel::MaterialVolume m;
  auto v = voxel::Volume8::create(dims);
  RUBBLE_ASSERT(v.ok(), "solid_volume: bad dims");
  m.indices = std::move(v).value();
  for (auto& x : m.indices.mutable_data()) x = index;
  m.palette.size = 256;
  m.palette.colours[index] = {200, 160, 100, 255};
  return m;
}

SceneBodies build_crate_stack(PhysicsWorld& world, int count, glm::dvec3 base, Rng& rng) {
  SceneBodies scene;
  const double size = 0.8;
  for (int i = 0; i < count; ++i) {
    const glm::dvec3 c = base + glm::dvec3(rng.uniform(-0.001f, 0.001f), size * (i + 0.5),
                                           rng.uniform(-0.001f, 0.001f));
    remember(world, scene,
             add_crate(world, glm::ivec3(8), 0.1f, 500.0f, c,
                       yaw(rng.uniform(-0.5f, 0.5f) * 3.14159265 / 180.0)));
  }
  return scene;
}

SceneBodies build_box_pyramid(PhysicsWorld& world, int layers, Rng& rng) {
  SceneBodies scene;
  const double size = 2.0, gap = 0.001;
  for (int layer = 0; layer < layers; ++layer) {
    const int n = layers - layer;
    const double offset = -0.5 * (n - 1) * (size + gap);
    add_box_layer(world, scene, n, 1.0f, [&](int i, int j) {
      return glm::dvec3(offset + i * (size + gap) + rng.uniform(-0.001f, 0.001f), size * (layer + 0.5),
                        offset + j * (size + gap) + rng.uniform(-0.001f, 0.001f));
    });
  }
  return scene;
}

SceneBodies build_bullet_pyramid(PhysicsWorld& world, int layers) {
  SceneBodies scene;
  const double space = 0.0001, diff = 1.02;
  double offset_x = -layers * (diff * 2.0 + space) * 0.5, offset_z = offset_x;
  double y = 1.0;
  for (int n = layers; n > 0; --n) {
    add_box_layer(world, scene, n, 1.0f, [&](int i, int j) {
      return glm::dvec3(offset_x + i * (diff * 2.0 + space), y, offset_z + j * (diff * 2.0 + space));
    });
    offset_x += diff;
    offset_z += diff;
    y += diff * 2.0 + space;
  }
  return scene;
}

SceneBodies build_bullet_3008(PhysicsWorld& world) {
  SceneBodies scene;
  const int size = 8;
  const double cube = 1.0, spacing = cube;
  double offset = -size * (cube * 2.0 + spacing) * 0.5;
  double y = cube * 2.0;
  for (int k = 0; k < 47; ++k) {
    add_box_layer(world, scene, size, 2.0f, [&](int i, int j) {
      return glm::dvec3(offset + i * (cube * 2.0 + spacing), y, offset + j * (cube * 2.0 + spacing));
    });
    offset -= 0.05 * spacing * (size - 1);
    y += cube * 2.0 + spacing;
  }
  return scene;
}

SceneBodies build_heavy_on_light(PhysicsWorld& world, double ratio, Rng& rng) {
  SceneBodies scene;
  const float light_density = 100.0f;
  remember(world, scene,
           add_crate(world, glm::ivec3(4), 0.1f, light_density, glm::dvec3(0, 0.2, 0), yaw(0)));
  const glm::dvec3 top(rng.uniform(-0.001f, 0.001f), 0.6, rng.uniform(-0.001f, 0.001f));
  remember(world, scene,
           add_crate(world, glm::ivec3(4), 0.1f, static_cast<float>(light_density * ratio), top,
                     yaw(rng.uniform(-0.5f, 0.5f) * 3.14159265 / 180.0)));
  return scene;
}

SceneBodies build_blast(PhysicsWorld& world, int count, Rng& rng) {
  SceneBodies scene;
  const glm::dvec3 centre(0.0, 1.5, 0.0);
  // Pieces on a loose cubic lattice around the centre so none overlap at the start.
  const double pitch = 0.25;
  fill_lattice(count, [&](int i, int j, int k, int side) {
    const glm::dvec3 p = centre + (glm::dvec3(i, j, k) - 0.5 * (side - 1)) * pitch;
    const glm::ivec3 dims(static_cast<int>(rng.uniform_int(1, 4)),
                          static_cast<int>(rng.uniform_int(1, 4)),
                          static_cast<int>(rng.uniform_int(1, 4)));
    glm::dvec3 dir = p - centre + glm::dvec3(rng.uniform(-0.1f, 0.1f), rng.uniform(-0.1f, 0.1f),
                                             rng.uniform(-0.1f, 0.1f));
    if (glm::length(dir) < 1e-6) dir = glm::dvec3(0, 1, 0);
    dir = glm::normalize(dir);
    VoxelBodyDesc d;
    d.volume = solid_volume(dims);
    d.volume.name = "debris";
    d.voxel_size = 0.05f;
    d.density = 800.0f;
    d.position = p - glm::dvec3(dims) * 0.025;
    d.linear_velocity = glm::vec3(dir * static_cast<double>(rng.uniform(10.0f, 30.0f)));
    auto h = world.add_voxel_body(std::move(d));
    RUBBLE_ASSERT(h.ok(), "scenario debris refused");
    remember(world, scene, h.value());
  });
  return scene;
}

SceneBodies build_crate_field(PhysicsWorld& world, int count, Rng& rng) {
  SceneBodies scene;
  fill_lattice(count, [&](int i, int j, int k, int side) {
    const glm::dvec3 c((i - 0.5 * (side - 1)) * 1.2, 0.45 + k * 0.85 + rng.uniform(0.0f, 0.03f),
                       (j - 0.5 * (side - 1)) * 1.2);
    remember(world, scene,
             add_crate(world, glm::ivec3(8), 0.1f, 500.0f, c, yaw(rng.uniform(-2.0f, 2.0f) * 3.14159265 / 180.0)));
  });
  return scene;
}

Drift measure_drift(const PhysicsWorld& world, const SceneBodies& scene) {
  Drift d;
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    if (!world.alive(scene.bodies[i])) continue;
    const glm::dvec3 delta = world.state(scene.bodies[i]).position - scene.start[i];
    d.horizontal = std::max(d.horizontal, std::hypot(delta.x, delta.z));
    d.vertical = std::max(d.vertical, -delta.y);
    d.max_move = std::max(d.max_move, glm::length(delta));
  }
  return d;
}

const std::vector<NamedScenario>& stability_scenarios() {
  static const std::vector<NamedScenario> table = {
      {"crate_stack", [](PhysicsWorld& w, Rng& rng) { return build_crate_stack(w, 10, glm::dvec3(0.0), rng); }, true, true},
      {"box_pyramid", [](PhysicsWorld& w, Rng& rng) { return build_box_pyramid(w, 15, rng); }, true, false},
      {"heavy_on_light", [](PhysicsWorld& w, Rng& rng) { return build_heavy_on_light(w, 100.0, rng); }, true, false},
      {"blast", [](PhysicsWorld& w, Rng& rng) { return build_blast(w, 300, rng); }, false, false},
  };
  return table;
}

const NamedScenario* find_stability_scenario(std::string_view name) {
  for (const NamedScenario& s : stability_scenarios())
    if (name == s.name) return &s;
  return nullptr;
}

}  // namespace rubble::physics
