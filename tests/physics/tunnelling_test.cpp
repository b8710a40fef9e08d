// Cases 4 and 5: projectiles and compound debris fired at a 10 cm voxel wall never pass it.

#include <glm/gtc/quaternion.hpp>

#include "stability_support.hpp"

namespace rubble::test {
namespace {

using namespace rubble::physics;

// A static voxel wall 10 cm thick (two 5 cm voxels) facing -x, its front face at x = 0.
BodyHandle add_wall(PhysicsWorld& world, glm::ivec3 size_voxels) {
  VoxelBodyDesc d;
  d.volume = solid_volume(glm::ivec3(2, size_voxels.y, size_voxels.z));
  d.volume.name = "wall";
  d.voxel_size = 0.05f;
  d.is_static = true;
  d.position = glm::dvec3(0.0, 0.0, -0.025 * size_voxels.z);
  auto h = world.add_voxel_body(std::move(d));
  EXPECT_TRUE(h.ok());
  return h.value();
}

struct ShotResult {
  int shots = 0;
  int through = 0;   // ended beyond the wall's back face
  std::uint64_t tunnel_events = 0;
};

ShotResult fire_projectiles(float speed, int shots, std::uint64_t seed) {
  PhysicsWorld world;
  world.add_ground_plane(0.0);
  add_wall(world, glm::ivec3(2, 40, 40));  // 2 m x 2 m
  Rng rng(seed);
  ShotResult r;
  const int batch = 250;
  for (int fired = 0; fired < shots; fired += batch) {
    std::vector<BodyHandle> shots_now;
    for (int i = 0; i < batch; ++i) {
      ProjectileDesc p;
      p.radius = 0.01f;
      p.mass = 0.01f;
      // Aimed at a point inside the wall's face, from 0.5..3 m away, up to ~11 deg off normal.
      const glm::dvec3 target(0.0, rng.uniform(0.2f, 1.8f), rng.uniform(-0.8f, 0.8f));
      glm::vec3 dir = glm::normalize(glm::vec3(1.0f, rng.uniform(-0.2f, 0.2f), rng.uniform(-0.2f, 0.2f)));
      const double distance = rng.uniform(0.5f, 3.0f);
      if (target.y - dir.y * distance < 0.05) dir.y = -dir.y;  // start above the ground
      p.position = target - glm::dvec3(dir) * distance;
      p.linear_velocity = dir * speed;
      shots_now.push_back(world.add_projectile(p));
    }
    for (int s = 0; s < 20; ++s) world.step();
    for (BodyHandle h : shots_now) {
      if (world.state(h).position.x > 0.1) ++r.through;
      world.remove_body(h);
      ++r.shots;
    }
  }
  r.tunnel_events = world.counters().tunnelling_events;
  return r;
}

TEST(StabilityTunnelling, ProjectilesAt300And1000MetresPerSecondNeverPassA10cmWall) {
  for (float speed : {300.0f, 1000.0f}) {
    int through = 0, shots = 0;
    std::uint64_t events = 0;
    for (std::uint64_t seed : {1u, 2u}) {
      const ShotResult r = fire_projectiles(speed, 500, seed);
      through += r.through;
      shots += r.shots;
      events += r.tunnel_events;
    }
    const std::string tag = "case4." + std::to_string(static_cast<int>(speed)) + "mps";
    report((tag + ".shots").c_str(), shots, "");
    report((tag + ".through_wall").c_str(), through, "");
    report((tag + ".tunnel_events").c_str(), static_cast<double>(events), "");
    EXPECT_EQ(shots, 1000);
    EXPECT_EQ(through, 0);
    EXPECT_EQ(events, 0u);
  }
}

ShotResult fire_debris(std::uint64_t seed, int shots, WorldSettings settings = {}) {
  PhysicsWorld world(settings);
  add_wall(world, glm::ivec3(2, 120, 120));  // 6 m x 6 m, no gravity needed
  Rng rng(seed);
  ShotResult r;
  const int batch = 25;
  for (int fired = 0; fired < shots; fired += batch) {
    std::vector<BodyHandle> now;
    for (int i = 0; i < batch; ++i) {
      VoxelBodyDesc d;
      d.volume = solid_volume(glm::ivec3(4));  // 20 cm of 5 cm voxels
      d.volume.name = "debris";
      d.voxel_size = 0.05f;
      d.density = 800.0f;
      // A 5 x 5 grid across the wall, 1 m apart, so pieces of one batch never meet.
      const double y = 0.5 + (i % 5) * 1.2, z = -2.5 + (i / 5) * 1.2;
      d.position = glm::dvec3(-rng.uniform(0.5f, 3.0f), y, z);
      d.orientation = glm::normalize(glm::dquat(rng.uniform(-1, 1), rng.uniform(-1, 1),
                                                rng.uniform(-1, 1), rng.uniform(-1, 1)));
      const float speed = rng.uniform(30.0f, 100.0f);
      d.linear_velocity = glm::normalize(glm::vec3(1.0f, rng.uniform(-0.1f, 0.1f), rng.uniform(-0.1f, 0.1f))) * speed;
      d.angular_velocity = glm::vec3(rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-20, 20));
      auto h = world.add_voxel_body(std::move(d));
      EXPECT_TRUE(h.ok());
      now.push_back(h.value());
    }
    for (int s = 0; s < 15; ++s) world.step();
    for (BodyHandle h : now) {
      if (world.state(h).position.x > 0.1) ++r.through;
      world.remove_body(h);
      ++r.shots;
    }
  }
  r.tunnel_events = world.counters().tunnelling_events;
  return r;
}

TEST(StabilityTunnelling, CompoundDebrisAt30To100MetresPerSecondNeverPassesA10cmWall) {
  WorldSettings s;
  s.gravity = glm::vec3(0.0f);
  int through = 0, shots = 0;
  std::uint64_t events = 0;
  for (auto seed : seeds()) {
    const ShotResult r = fire_debris(seed, 100, s);
    through += r.through;
    shots += r.shots;
    events += r.tunnel_events;
  }
  report("case5.shots", shots, "");
  report("case5.through_wall", through, "");
  report("case5.tunnel_events", static_cast<double>(events), "");
  EXPECT_EQ(through, 0);
  EXPECT_EQ(events, 0u);
  // For the record: without the sphere proxy (fraction so high it never triggers).
  s.proxy_ccd_fraction = 1e9f;
  const ShotResult raw = fire_debris(1, 100, s);
  report("case5.without_proxy.through_wall", raw.through, "");
  report("case5.without_proxy.tunnel_events", static_cast<double>(raw.tunnel_events), "");
  // The detector is independent of the proxy: it sees the tunnels the proxy would have stopped.
  EXPECT_GT(raw.through, 0);
  EXPECT_GT(raw.tunnel_events, 0u);
}

}  // namespace
}  // namespace rubble::test
