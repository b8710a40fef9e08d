// Unit tests of the physics module: box merging, mass properties, islands, the fixed-step
// loop, shapes and fracture bookkeeping, handles, determinism.

#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include "rubble/core/fixed_step.hpp"
#include "rubble/core/hash.hpp"
#include "rubble/core/profile.hpp"
#include "rubble/physics/simulation.hpp"
#include "rubble/physics/islands.hpp"
#include "rubble/physics/mass_properties.hpp"
#include "rubble/physics/physics_world.hpp"
#include "rubble/physics/scenarios.hpp"
#include "rubble/physics/voxel_boxes.hpp"
#include "rubble/voxel/edits.hpp"

namespace rubble::test {
namespace {

using namespace rubble::physics;

voxel::Volume8 random_volume(glm::ivec3 dims, double fill, std::uint64_t seed) {
  auto v = voxel::Volume8::create(dims).value();
  Rng rng(seed);
  for (auto& x : v.mutable_data()) x = rng.next_double() < fill ? 1 : 0;
  return v;
}

TEST(PhysicsBoxes, MergedBoxesCoverEverySolidVoxelExactlyOnce) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const voxel::Volume8 v = random_volume({9, 7, 5}, 0.3 + 0.03 * static_cast<double>(seed), seed);
    const auto boxes = merge_voxel_boxes(v);
    std::vector<int> cover(v.voxel_count(), 0);
    for (const VoxelBox& b : boxes)
      for (int z = b.min.z; z < b.max.z; ++z)
        for (int y = b.min.y; y < b.max.y; ++y)
          for (int x = b.min.x; x < b.max.x; ++x) ++cover[v.index(x, y, z)];
    for (std::size_t i = 0; i < cover.size(); ++i) ASSERT_EQ(cover[i], v.data()[i] != 0 ? 1 : 0);
  }
}

TEST(PhysicsBoxes, SolidCrateIsOneBoxAndAnLShapeIsTwo) {
  EXPECT_EQ(merge_voxel_boxes(solid_volume({8, 8, 8}).indices).size(), 1u);
  auto v = solid_volume({4, 4, 1}).indices;
  (void)voxel::set_box(v, {{2, 2, 0}, {4, 4, 1}}, std::uint8_t{0});
  EXPECT_EQ(merge_voxel_boxes(v).size(), 2u);
}

TEST(PhysicsMass, BoxSumsEqualVoxelSums) {
  const voxel::Volume8 v = random_volume({10, 6, 7}, 0.6, 42);
  const MassProperties a = mass_from_voxels(v, 0.1, 700.0);
  const MassProperties b = mass_from_boxes(merge_voxel_boxes(v), 0.1, 700.0);
  EXPECT_EQ(a.voxels, b.voxels);
  EXPECT_NEAR(a.mass, b.mass, 1e-9 * a.mass);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(a.centre[i], b.centre[i], 1e-9);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(a.inertia[i][j], b.inertia[i][j], 1e-9 * a.mass);
  }
}

TEST(PhysicsMass, SolidCubeHasTheTextbookInertia) {
  const MassProperties p = mass_from_voxels(solid_volume({4, 4, 4}).indices, 0.25, 1000.0);
  EXPECT_NEAR(p.mass, 1000.0, 1e-9);
  EXPECT_NEAR(p.centre.x, 0.5, 1e-12);
  EXPECT_NEAR(p.inertia[0][0], 1000.0 * 2.0 / 12.0, 1e-9);  // m (a^2 + a^2) / 12, a = 1
  EXPECT_NEAR(p.inertia[0][1], 0.0, 1e-9);
}

TEST(PhysicsIslands, TwoBlobsAndAnchor) {
  auto v = voxel::Volume8::create({10, 5, 3}).value();
  (void)voxel::set_box(v, {{0, 0, 0}, {3, 5, 3}}, std::uint8_t{1});
  (void)voxel::set_box(v, {{6, 2, 0}, {10, 4, 3}}, std::uint8_t{2});
  IslandMap map;
  find_islands(v, {{0, 0, 0}, {10, 1, 3}}, map);  // anchor: bottom layer
  ASSERT_EQ(map.islands.size(), 2u);
  EXPECT_EQ(map.islands[0].voxels, 45u);
  EXPECT_TRUE(map.islands[0].anchored);
  EXPECT_EQ(map.islands[1].voxels, 24u);
  EXPECT_FALSE(map.islands[1].anchored);
  EXPECT_EQ(map.islands[1].bounds, (voxel::DirtyBox{{6, 2, 0}, {10, 4, 3}}));
  voxel::MaterialVolume m;
  m.indices = v;
  const voxel::MaterialVolume piece = crop_island(m, map, map.islands[1]);
  EXPECT_EQ(piece.indices.dims(), glm::ivec3(4, 2, 3));
  EXPECT_EQ(piece.indices.get(0, 0, 0), 2);
}

TEST(PhysicsIslands, DiagonalNeighboursAreNotConnected) {
  auto v = voxel::Volume8::create({2, 2, 1}).value();
  v.set(0, 0, 0, 1);
  v.set(1, 1, 0, 1);
  IslandMap map;
  find_islands(v, {}, map);
  EXPECT_EQ(map.islands.size(), 2u);
}

TEST(FixedStep, SixtyHertzFramesGiveOneStepEach) {
  FixedStepLoop loop;
  for (int i = 0; i < 600; ++i) ASSERT_EQ(loop.advance(1.0 / 60.0).steps, 1);
  EXPECT_EQ(loop.total_steps(), 600u);
  EXPECT_EQ(loop.advance(0.0).steps, 0);
  EXPECT_EQ(loop.advance(-1.0).steps, 0);
  EXPECT_EQ(loop.advance(std::numeric_limits<double>::quiet_NaN()).steps, 0);
}

TEST(FixedStep, LongFrameCapsAndDropsOrCatchesUp) {
  FixedStepLoop drop({1.0 / 60.0, 4, OverrunPolicy::DropTime, 0.25});
  const FrameSteps f = drop.advance(1.0);
  EXPECT_EQ(f.steps, 4);
  EXPECT_TRUE(f.capped);
  EXPECT_NEAR(f.dropped_seconds, 1.0 - 4.0 / 60.0, 1e-9);
  FixedStepLoop catch_up({1.0 / 60.0, 4, OverrunPolicy::CatchUp, 0.1});
  const FrameSteps g = catch_up.advance(0.25);
  EXPECT_EQ(g.steps, 4);
  EXPECT_NEAR(g.dropped_seconds, 0.25 - 4.0 / 60.0 - 0.1, 1e-9);  // debt above 0.1 s dropped
  EXPECT_EQ(catch_up.advance(0.0).steps, 4);
  EXPECT_EQ(catch_up.advance(0.0).steps, 2);
}

TEST(PhysicsWorldBasics, HandlesDieWithTheirBody) {
  PhysicsWorld world;
  const BodyHandle a = world.add_box({});
  world.remove_body(a);
  EXPECT_FALSE(world.alive(a));
  const BodyHandle b = world.add_box({});
  EXPECT_EQ(b.index, a.index);  // slot reused...
  EXPECT_FALSE(world.alive(a));  // ...but the old handle stays dead
  EXPECT_TRUE(world.alive(b));
}

TEST(PhysicsWorldBasics, VoxelBodyRefusesBadContent) {
  PhysicsWorld world;
  VoxelBodyDesc empty;
  empty.volume.indices = voxel::Volume8::create({2, 2, 2}).value();
  empty.volume.name = "ghost";
  auto r = world.add_voxel_body(std::move(empty));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("ghost"), std::string::npos);
  VoxelBodyDesc bad;
  bad.volume = solid_volume({1, 1, 1});
  bad.voxel_size = 0.0f;
  EXPECT_FALSE(world.add_voxel_body(std::move(bad)).ok());
}

TEST(PhysicsWorldBasics, CentreOfMassOfAnLShapedPropIsTheVoxelCentre) {
  PhysicsWorld world;
  VoxelBodyDesc d;
  d.volume = solid_volume({4, 4, 1});
  (void)voxel::set_box(d.volume.indices, {{2, 2, 0}, {4, 4, 1}}, std::uint8_t{0});
  d.voxel_size = 0.1f;
  d.position = glm::dvec3(1.0, 2.0, 3.0);
  const MassProperties sums = mass_from_voxels(d.volume.indices, 0.1, d.density);
  auto h = world.add_voxel_body(std::move(d));
  ASSERT_TRUE(h.ok());
  const BodyState s = world.state(h.value());
  EXPECT_NEAR(s.mass, sums.mass, 1e-6);
  const glm::dvec3 expect = glm::dvec3(1.0, 2.0, 3.0) + sums.centre;
  EXPECT_LT(glm::length(s.position - expect), 1e-5);
  EXPECT_LT(glm::length(world.volume_corner(h.value()) - glm::dvec3(1.0, 2.0, 3.0)), 1e-5);
  EXPECT_EQ(world.shape_box_count(h.value()), 2u);
}

TEST(PhysicsWorld, RayCastsCollisionBoxesAndVolumePose) {
  PhysicsWorld world;
  world.add_ground_plane();
  VoxelBodyDesc d;
  d.volume = solid_volume({20, 10, 2});
  d.voxel_size = 0.1f;
  d.is_static = true;
  d.position = glm::dvec3(-1.0, 0.0, -0.1);
  d.orientation = glm::angleAxis(0.3, glm::dvec3(0.0, 1.0, 0.0));
  const BodyHandle wall = world.add_voxel_body(std::move(d)).value();
  // Straight at the wall's face from in front: the wall, on its surface.
  auto hit = world.ray_cast({0.0, 0.5, 5.0}, {0.0, 0.5, -5.0});
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->body, wall);
  EXPECT_LT(hit->point.z, 0.5);
  EXPECT_GT(hit->point.z, -0.5);
  // Down beside it: the ground, which is no body.
  auto ground = world.ray_cast({4.0, 2.0, 0.0}, {4.0, -2.0, 0.0});
  ASSERT_TRUE(ground.has_value());
  EXPECT_FALSE(ground->body.valid());
  EXPECT_NEAR(ground->point.y, 0.0, 1e-4);
  EXPECT_FALSE(world.ray_cast({4.0, 2.0, 0.0}, {4.0, 1.0, 0.0}).has_value());
  // The drawn pose is the one the volume was placed with; the collision boxes cover the voxels.
  const glm::dquat q = world.volume_orientation(wall);
  EXPECT_NEAR(std::abs(glm::dot(q, glm::angleAxis(0.3, glm::dvec3(0.0, 1.0, 0.0)))), 1.0, 1e-5);
  std::vector<ShapeBox> boxes;
  world.collision_boxes(wall, boxes);
  ASSERT_FALSE(boxes.empty());
  double volume = 0.0;
  for (const ShapeBox& b : boxes) volume += 8.0 * b.half_extents.x * b.half_extents.y * b.half_extents.z;
  EXPECT_NEAR(volume, 20 * 10 * 2 * 0.001, 0.05 * 20 * 10 * 2 * 0.001);  // margins aside
}

TEST(PhysicsFracture, WallPieceThatLosesItsAnchorFalls) {
  PhysicsWorld world;
  world.add_ground_plane(0.0);
  VoxelBodyDesc d;
  d.volume = solid_volume({20, 20, 2});
  d.voxel_size = 0.05f;
  d.is_static = true;  // anchored along its bottom row
  auto wall = world.add_voxel_body(std::move(d));
  ASSERT_TRUE(wall.ok());
  // Cut a horizontal band across at rows 8..11: the top part loses the ground.
  FractureReport total;
  for (int x = 0; x <= 20; x += 2) {
    const FractureReport r = world.apply_damage(
        {wall.value(), glm::dvec3(0.05 * x, 0.5, 0.05), 0.1f, glm::vec3(0.0f)});
    for (auto h : r.new_bodies) total.new_bodies.push_back(h);
  }
  ASSERT_GE(total.new_bodies.size(), 1u);
  const BodyHandle piece = total.new_bodies.back();
  ASSERT_TRUE(world.alive(piece));
  EXPECT_EQ(world.state(piece).kind, BodyKind::VoxelProp);
  const double y0 = world.state(piece).position.y;
  for (int i = 0; i < 30; ++i) world.step();
  EXPECT_LT(world.state(piece).position.y, y0 - 0.05);  // it falls
  EXPECT_EQ(world.state(wall.value()).kind, BodyKind::VoxelWall);
}

TEST(PhysicsFracture, TinyIslandsBecomeCountedDebris) {
  PhysicsWorld world;
  VoxelBodyDesc d;
  d.volume = solid_volume({9, 1, 1});
  d.voxel_size = 0.1f;
  auto prop = world.add_voxel_body(std::move(d));
  ASSERT_TRUE(prop.ok());
  // Carve voxel 2: voxels 0..1 (2 voxels) break off; below min_island_voxels (8) -> debris.
  const FractureReport r = world.apply_damage(
      {prop.value(), world.volume_corner(prop.value()) + glm::dvec3(0.25, 0.05, 0.05), 0.04f, {}});
  EXPECT_EQ(r.voxels_removed, 1u);
  EXPECT_EQ(r.debris_islands, 1u);
  EXPECT_EQ(r.debris_voxels, 2u);
  EXPECT_TRUE(r.new_bodies.empty());
  EXPECT_EQ(world.counters().debris_voxels, 2u);
  // The piece the game shows as particles: where voxels 0..1 were (world x 0..0.2 from the
  // corner), their count and a colour from the volume's palette.
  ASSERT_EQ(r.debris.size(), 1u);
  const glm::dvec3 corner = world.volume_corner(prop.value());
  EXPECT_NEAR(r.debris[0].position.x - corner.x, 0.1, 1e-4);
  EXPECT_NEAR(r.debris[0].position.y - corner.y, 0.05, 1e-4);
  EXPECT_EQ(r.debris[0].voxels, 2u);
  EXPECT_NE(r.debris[0].colour, 0u);
}

std::uint64_t blast_hash(std::uint64_t seed) {
  PhysicsWorld world;
  world.add_ground_plane(0.0);
  Rng rng(seed);
  (void)build_blast(world, 60, rng);
  for (int i = 0; i < 60; ++i) world.step();
  StateHasher h;
  world.hash_state(h);
  return h.digest();
}

TEST(PhysicsDeterminism, SameSeedSameStateHash) {
  EXPECT_EQ(blast_hash(5), blast_hash(5));
  EXPECT_NE(blast_hash(5), blast_hash(6));
}

TEST(PhysicsSimulation, ProjectileHitCarvesTheWallAndEveryPhaseIsTimed) {
  FrameProfiler profiler;
  profiler.make_current();
  Simulation sim;
  EXPECT_FALSE(sim.has_world());  // nothing moves yet: no physics world
  sim.frame(1.0 / 60.0);
  EXPECT_FALSE(sim.has_world());
  PhysicsWorld& world = sim.world();
  VoxelBodyDesc d;
  d.volume = solid_volume({2, 20, 20});
  d.voxel_size = 0.05f;
  d.is_static = true;
  auto wall = world.add_voxel_body(std::move(d));
  ASSERT_TRUE(wall.ok());
  ProjectileDesc p;
  p.position = glm::dvec3(-1.0, 0.5, 0.5);
  p.linear_velocity = glm::vec3(300.0f, 0.0f, 0.0f);
  const BodyHandle shot = world.add_projectile(p);
  world.clear_volume_events();
  std::size_t damage = 0;
  for (int i = 0; i < 10; ++i) {
    profiler.begin_frame();
    damage += sim.frame(1.0 / 60.0).damage_events;
    profiler.end_frame();
  }
  EXPECT_EQ(damage, 1u);
  EXPECT_FALSE(world.alive(shot));  // a projectile is spent on its hit
  ASSERT_FALSE(world.volume_events().empty());
  EXPECT_EQ(world.volume_events()[0].kind, VolumeEvent::Kind::Edited);
  EXPECT_FALSE(world.volume_events()[0].dirty.empty());
  bool timed = false;
  for (std::size_t age = 0; age < profiler.frame_count(); ++age)
    timed = timed || (profiler.frame(age).total_ms("sim.physics") > 0.0 &&
                      profiler.frame(age).total_ms("physics.step") > 0.0);
  EXPECT_TRUE(timed);
  FrameProfiler::clear_current();
}

}  // namespace
}  // namespace rubble::test
