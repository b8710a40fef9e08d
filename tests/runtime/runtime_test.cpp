// The game loop without a renderer: volume events reach the octree jobs, finished builds are
// published, and what is published matches a full rebuild of the volume it claims to show.

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <limits>
#include <map>
#include <thread>
#include <type_traits>
#include <nlohmann/json.hpp>

#include "runtime/game.hpp"
#include "runtime/object_octrees.hpp"
#include "runtime/object_registry.hpp"
#include "runtime/physics_volumes.hpp"
#include "runtime/static_objects.hpp"
#include "rubble/core/clock.hpp"
#include "rubble/core/rng.hpp"
#include "rubble/octree/full_build.hpp"
#include "rubble/physics/scenarios.hpp"
#include "rubble/voxel/edits.hpp"
#include "test_support.hpp"

namespace rubble::runtime {
namespace {

// Decoded equality: an in-place edit's layout is compared breadth-first.
bool same_octree(const octree::Octree& edited, const octree::Octree& b) {
  const octree::Octree a = edited.breadth_first ? edited : octree::breadth_first_copy(edited);
  if (a.nodes.size() != b.nodes.size() || a.bricks != b.bricks || a.level_begin != b.level_begin) return false;
  for (std::size_t i = 0; i < a.nodes.size(); ++i)
    if (std::memcmp(&a.nodes[i], &b.nodes[i], sizeof(octree::Node)) != 0) return false;
  return true;
}

octree::Octree full_build(const voxel::Volume8& v) { return octree::build_octree(v, octree::AlphaLut::solid8(), {}); }

// A physics world whose voxel bodies reach the octree jobs as the game's do: through
// PhysicsVolumes and an ObjectRegistry.
struct WorldObjects {
  physics::PhysicsWorld world;
  PhysicsVolumes volumes{world};
  ObjectRegistry registry;
  std::vector<ObjectEvent> events;

  // The world's events since the last call, as object events.
  std::span<const ObjectEvent> take_events() {
    events.clear();
    registry.collect(volumes, events);
    return events;
  }
  ObjectOctrees::VolumeLookup lookup() {
    return [this](ObjectId id) { return registry.volume(id); };
  }
  ObjectId id(physics::BodyHandle h) const { return registry.find(volumes, PhysicsVolumes::key_of(h)).value(); }
};

physics::BodyHandle add_wall(physics::PhysicsWorld& world, glm::ivec3 dims) {
  physics::VoxelBodyDesc wall;
  wall.volume = physics::solid_volume(dims);
  wall.voxel_size = 0.05f;
  wall.is_static = true;
  return world.add_voxel_body(std::move(wall)).value();
}

// Hands the world's events to the octree jobs, waits for them and collects at `frame` + 1.
std::span<const OctreePublication> build_now(ObjectOctrees& octrees, WorldObjects& objects, std::uint64_t frame) {
  octrees.schedule(objects.take_events(), objects.lookup(), frame);
  octrees.wait_idle();
  return octrees.collect(frame + 1);
}

// A source whose objects the test creates and destroys by hand.
class HandSource final : public VolumeSource {
 public:
  void create(Key k) { volumes_[k] = physics::solid_volume({2, 2, 2}); events_.push_back({ObjectEvent::Kind::Created, k, {}, 1}); }
  void edit(Key k) { events_.push_back({ObjectEvent::Kind::Edited, k, {}, 2}); }
  void destroy(Key k) { volumes_.erase(k); events_.push_back({ObjectEvent::Kind::Destroyed, k, {}, 0}); }
  void take_events(std::vector<Event>& out) override {
    out.insert(out.end(), events_.begin(), events_.end());
    events_.clear();
  }
  const voxel::MaterialVolume* volume(Key k) const override {
    auto it = volumes_.find(k);
    return it == volumes_.end() ? nullptr : &it->second;
  }
  std::optional<glm::mat4> model(Key k) const override {
    return volumes_.contains(k) ? std::optional(glm::mat4(1.0f)) : std::nullopt;
  }

 private:
  std::map<Key, voxel::MaterialVolume> volumes_;
  std::vector<Event> events_;
};

// A body's handle and an object's id share one shape but are two types: the registry is the
// only way from one to the other.
static_assert(!std::is_convertible_v<physics::BodyHandle, ObjectId> &&
                  !std::is_convertible_v<ObjectId, physics::BodyHandle>,
              "a physics body must never pass for a game object");
static_assert(!std::is_constructible_v<ObjectId, physics::BodyHandle>);

TEST(ObjectRegistry, IdsAreReusedUnderANewGenerationAndStaleOnesNeverResolve) {
  HandSource a, b;
  ObjectRegistry registry;
  std::vector<ObjectEvent> events;
  a.create(7);
  b.create(7);  // the same key in another source is another object
  registry.collect(a, events);
  registry.collect(b, events);
  ASSERT_EQ(events.size(), 2u);
  const ObjectId in_a = events[0].object, in_b = events[1].object;
  EXPECT_NE(in_a, in_b);
  EXPECT_EQ(registry.size(), 2u);
  EXPECT_EQ(registry.volume(in_a), a.volume(7));
  EXPECT_EQ(registry.volume(in_b), b.volume(7));
  EXPECT_EQ(registry.find(a, 7), in_a);
  EXPECT_FALSE(registry.find(a, 8).has_value());

  events.clear();
  a.edit(7);
  a.edit(99);  // never created: not an object of ours
  a.destroy(7);
  registry.collect(a, events);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, ObjectEvent::Kind::Edited);
  EXPECT_EQ(events[1].kind, ObjectEvent::Kind::Destroyed);
  EXPECT_EQ(events[1].object, in_a);
  EXPECT_EQ(registry.volume(in_a), nullptr);
  EXPECT_FALSE(registry.model(in_a).has_value());
  EXPECT_EQ(registry.size(), 1u);

  // The freed slot comes back with a new generation: the old id still resolves to nothing.
  events.clear();
  a.create(8);
  registry.collect(a, events);
  ASSERT_EQ(events.size(), 1u);
  const ObjectId reused = events[0].object;
  EXPECT_EQ(reused.index, in_a.index);
  EXPECT_NE(reused.generation, in_a.generation);
  EXPECT_EQ(registry.volume(in_a), nullptr);
  EXPECT_EQ(registry.volume(reused), a.volume(8));
}

TEST(StaticObjects, EachObjectIsCreatedOnceWhereTheScenePutsIt) {
  StaticObjects store;
  scenes::SceneObject o;
  o.volume = physics::solid_volume({4, 2, 2});
  o.voxel_size = 0.5f;
  o.position = {1.0, 2.0, 3.0};
  o.yaw_degrees = 90.0;
  store.add(o);
  std::vector<VolumeSource::Event> events;
  store.take_events(events);
  store.take_events(events);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, ObjectEvent::Kind::Created);
  EXPECT_EQ(events[0].dirty, (voxel::DirtyBox{glm::ivec3(0), glm::ivec3(4, 2, 2)}));
  // Voxel (4, 0, 0), the far end of the x edge, turned 90 degrees about +y: 2 m along -z.
  const glm::vec4 end = *store.model(0) * glm::vec4(4.0f, 0.0f, 0.0f, 1.0f);
  EXPECT_NEAR(end.x, 1.0f, 1e-5f);
  EXPECT_NEAR(end.y, 2.0f, 1e-5f);
  EXPECT_NEAR(end.z, 1.0f, 1e-5f);
  EXPECT_EQ(store.volume(1), nullptr);
}

TEST(ObjectOctrees, CreatedThenEditedObjectsArePublishedAsFullRebuildsWouldBe) {
  WorldObjects objects;
  physics::PhysicsWorld& world = objects.world;
  world.add_ground_plane();
  const physics::BodyHandle h = add_wall(world, {40, 24, 6});

  ObjectOctrees octrees(octree::BuildScheduler::Backend::Pool, 1);
  auto first = build_now(octrees, objects, 0);
  ASSERT_FALSE(first.empty());
  const OctreePublication& p = first.back();
  EXPECT_TRUE(p.first);
  EXPECT_TRUE(p.octree->complete);
  EXPECT_EQ(p.dirty, (voxel::DirtyBox{glm::ivec3(0), glm::ivec3(40, 24, 6)}));
  EXPECT_TRUE(same_octree(*p.octree, full_build(world.volume(h)->indices)));

  // A hole through the wall near its base: the top stays (it still reaches the ground at the
  // sides), the octree is rebuilt incrementally and must equal a full rebuild.
  const glm::dvec3 hit = world.volume_corner(h) + glm::dvec3(1.0, 0.3, 0.15);
  const physics::FractureReport r = world.apply_damage({h, hit, 0.2f, {}});
  ASSERT_GT(r.voxels_removed, 0u);
  auto second = build_now(octrees, objects, 2);
  ASSERT_FALSE(second.empty());
  const OctreePublication& q = second.back();
  EXPECT_FALSE(q.first);
  EXPECT_TRUE(q.octree->complete);
  EXPECT_FALSE(q.dirty.empty());
  EXPECT_TRUE(same_octree(*q.octree, full_build(world.volume(h)->indices)));
  EXPECT_EQ(octrees.stats().incremental_builds, 1u);
  ASSERT_EQ(octrees.stats().edit_to_complete_frames.size(), 1u);
  EXPECT_EQ(octrees.stats().edit_to_complete_frames[0], 1);
}

TEST(ObjectOctrees, ANewerEditSupersedesTheBuildInFlight) {
  WorldObjects objects;
  physics::PhysicsWorld& world = objects.world;
  const physics::BodyHandle h = add_wall(world, {64, 64, 8});
  ObjectOctrees octrees(octree::BuildScheduler::Backend::DedicatedThread);
  octrees.schedule(objects.take_events(), objects.lookup(), 0);
  const ObjectId id = objects.id(h);
  // Edits in quick succession, each scheduled before the last build could be collected.
  for (int i = 0; i < 5; ++i) {
    const glm::dvec3 hit = world.volume_corner(h) + glm::dvec3(0.4 + 0.5 * i, 1.5, 0.2);
    (void)world.apply_damage({h, hit, 0.15f, {}});
    octrees.schedule(objects.take_events(), objects.lookup(), static_cast<std::uint64_t>(i + 1));
  }
  octrees.wait_idle();
  (void)octrees.collect(10);
  ASSERT_NE(octrees.published(id), nullptr);
  // Whatever was cancelled or finished late, the object ends on its current voxels.
  EXPECT_EQ(octrees.published(id)->volume_version, world.volume(h)->indices.version());
  EXPECT_TRUE(same_octree(*octrees.published(id), full_build(world.volume(h)->indices)));
  EXPECT_EQ(octrees.stats().builds_submitted, 6u);
}

// Edits every frame, each far faster than a build: builds younger than kMaxCancelAgeFrames
// are cancelled, an older one is left to finish, so the object still reaches the screen
// complete. Timed in work units per tick (the replays' budget), not wall time: a build takes
// about 16 ticks on every machine and under any load (sized by a first build counted unit by
// unit), so without the rule none would ever finish. Wall-time frames were flaky: a loaded
// machine that preempted this thread let the first build finish inside one frame.
TEST(ObjectOctrees, AnObjectEditedEveryFrameStillCompletes) {
  voxel::MaterialVolume object = physics::solid_volume({128, 128, 64});
  {
    // Random voxels: nothing is uniform, so the tree is as big as it gets.
    Rng rng(5);
    for (auto& v : object.indices.mutable_data()) v = (rng.next_u64() & 1) ? 1 : 0;
  }
  const ObjectId h{0, 1};
  const ObjectOctrees::VolumeLookup lookup = [&](ObjectId) { return &object; };
  const std::vector<ObjectEvent> created{
      {ObjectEvent::Kind::Created, h, {glm::ivec3(0), object.indices.dims()}, object.indices.version()}};
  auto settings_with = [](std::uint32_t units) {
    ObjectOctreesSettings s;
    s.threads = 1;
    s.octree_budget = units;
    return s;
  };
  // The build's size in units: ticks of one unit each until it is complete.
  std::uint32_t units = 0;
  {
    ObjectOctrees probe(settings_with(1));
    probe.schedule(created, lookup, 0);
    for (std::uint64_t tick = 0; probe.stats().complete_publications == 0 && tick < 1000000; ++tick) {
      (void)probe.collect(tick);
      probe.schedule({}, lookup, tick + 1);
      ++units;
    }
  }
  ASSERT_GT(units, 16u);
  ObjectOctrees octrees(settings_with(std::max<std::uint32_t>(1, units / 16)));
  std::vector<ObjectEvent> events = created;
  std::uint64_t frame = 0;
  for (; frame < 400 && octrees.stats().complete_publications == 0; ++frame) {
    octrees.schedule(events, lookup, frame);
    (void)octrees.collect(frame);
    const glm::vec3 centre(4.0f + static_cast<float>(frame % 120), 64.0f, 32.0f);
    const voxel::DirtyBox dirty = voxel::set_sphere(object.indices, centre, 2.0f, std::uint8_t{1});
    events = {{ObjectEvent::Kind::Edited, h, dirty, object.indices.version()}};
  }
  EXPECT_GT(octrees.stats().builds_superseded, 0u);
  EXPECT_GT(octrees.stats().complete_publications, 0u) << "every build was cancelled by the next edit";
  EXPECT_GT(frame, ObjectOctrees::kMaxCancelAgeFrames) << "a build finished before the rule could matter";
  octrees.schedule(events, lookup, frame);
  octrees.finish(lookup, frame);  // the edits that waited go out too
  (void)octrees.collect(frame);
  EXPECT_TRUE(same_octree(*octrees.published(h), full_build(object.indices)));
}

TEST(Game, DemoWithoutARendererBreaksThingsAndKeepsEveryOctreeTrue) {
  auto scene = scenes::make_scene("demo", test::testdata_dir());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  GameSettings settings;
  settings.render = false;
  auto created = Game::create(std::move(scene).value(), settings);
  ASSERT_TRUE(created.ok()) << created.error().message;
  Game& game = *created.value();
  EXPECT_FALSE(game.has_renderer());
  EXPECT_EQ(game.gl_context(), nullptr);
  ASSERT_TRUE(game.has_physics());
  // Past the slot cut across the wall: shots have landed and pieces broke off.
  for (int i = 0; i < 270; ++i) ASSERT_TRUE(game.frame(1.0 / 60.0).ok());
  EXPECT_GT(game.counters().shots, 30u);
  EXPECT_GT(game.counters().damage_events, 10u);
  EXPECT_GT(game.counters().new_bodies, 0u);
  EXPECT_EQ(game.costs().frames(), 270u);
  ASSERT_NE(game.costs().series("simulation"), nullptr);
  ASSERT_NE(game.costs().series("octree.schedule"), nullptr);

  game.finish_octrees();
  physics::PhysicsWorld& w = *game.world();
  std::vector<physics::BodyHandle> bodies;
  w.living_bodies(bodies);
  int checked = 0;
  for (const physics::BodyHandle h : bodies) {
    const voxel::MaterialVolume* v = w.volume(h);
    if (v == nullptr) continue;
    const auto id = game.object_of(h);
    ASSERT_TRUE(id.has_value()) << v->name;
    auto tree = game.octrees().published(*id);
    ASSERT_NE(tree, nullptr) << v->name;
    EXPECT_EQ(tree->volume_version, v->indices.version()) << v->name;
    EXPECT_TRUE(same_octree(*tree, full_build(v->indices))) << v->name;
    ++checked;
  }
  EXPECT_GT(checked, 7);
  const nlohmann::json report = game.report_json();
  EXPECT_TRUE(report["renderer"].is_null());
  // Edits led to rebuilds (whether they could be incremental depends on how fast the first
  // full builds finished on this machine; ObjectOctrees' own tests pin that down).
  EXPECT_GT(report["octrees"]["builds_submitted"].get<int>(), checked);
}

// Same replay, same state, whatever runs the octree jobs: they read snapshots and never feed
// back into the simulation.
TEST(Game, TheReplayEndsInTheSameStateWhateverRunsTheOctreeJobs) {
  auto run = [](octree::BuildScheduler::Backend backend, int threads) {
    GameSettings settings;
    settings.render = false;
    settings.octree_backend = backend;
    settings.octree_threads = threads;
    auto game = Game::create(scenes::make_scene("demo", test::testdata_dir()).value(), settings).value();
    for (int i = 0; i < 200; ++i) EXPECT_TRUE(game->frame(1.0 / 60.0).ok());
    StateHasher hasher;
    game->world()->hash_state(hasher);
    return hasher.digest();
  };
  const auto pool = run(octree::BuildScheduler::Backend::Pool, 1);
  EXPECT_EQ(pool, run(octree::BuildScheduler::Backend::DedicatedThread, 1));
  EXPECT_EQ(pool, run(octree::BuildScheduler::Backend::Pool, 2));
}

TEST(Game, ASceneWhereNothingMovesCreatesNoPhysics) {
  auto scene = scenes::make_scene("gallery", test::testdata_dir());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_FALSE(scene.value().needs_physics());
  GameSettings settings;
  settings.render = false;
  auto game = Game::create(std::move(scene).value(), settings);
  ASSERT_TRUE(game.ok()) << game.error().message;
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(game.value()->frame(1.0 / 60.0).ok());
  game.value()->finish_octrees();
  EXPECT_FALSE(game.value()->has_physics());
  EXPECT_EQ(game.value()->world(), nullptr);
  EXPECT_EQ(game.value()->octrees().tracked(), 3u);
  EXPECT_EQ(game.value()->objects().size(), 3u);
  EXPECT_EQ(game.value()->static_objects().size(), 3u);
  for (std::uint32_t i = 0; i < 3; ++i) EXPECT_NE(game.value()->octrees().published({i, 1}), nullptr);
}

TEST(Game, UnknownScenesAndMissingAssetsAreClearErrors) {
  auto unknown = scenes::make_scene("castle", test::testdata_dir());
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("demo"), std::string::npos) << unknown.error().message;
  auto missing = scenes::make_scene("demo", "/nonexistent");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("chr_knight.vox"), std::string::npos) << missing.error().message;
}

TEST(CostReport, SummarisesPhasesAgainstTheBudget) {
  FrameProfiler profiler(8, 16);
  profiler.make_current();
  CostReport report;
  for (int i = 0; i < 3; ++i) {
    profiler.begin_frame();
    { RUBBLE_PROFILE_SCOPE("simulation"); }
    profiler.end_frame();
    report.add_frame(profiler.frame(0));
  }
  FrameProfiler::clear_current();
  EXPECT_EQ(report.frames(), 3u);
  ASSERT_NE(report.series("simulation"), nullptr);
  EXPECT_EQ(report.series("simulation")->size(), 3u);
  const SeriesSummary s = summarise({1.0, 2.0, 30.0, 4.0});
  EXPECT_EQ(s.over_budget, 1u);
  EXPECT_DOUBLE_EQ(s.max, 30.0);
  EXPECT_NE(report.table().find("simulation"), std::string::npos);
}

}  // namespace
}  // namespace rubble::runtime
