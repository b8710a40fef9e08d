// Progressive builds: bounded units, levels published in order, the same final octree as a
// full build, cancellation, stale versions never published, and the schedulers.

#include <gtest/gtest.h>

#include <thread>

#include "octree_test_volumes.hpp"
#include "rubble/core/clock.hpp"
#include "rubble/octree/full_build.hpp"
#include "rubble/octree/build_scheduler.hpp"
#include "rubble/octree/progressive_build.hpp"

namespace rubble::octree {
namespace {

AlphaLut ramp() { return AlphaLut::from_transfer_function8(voxel::TransferFunction::ramp()); }

TEST(ProgressiveBuild, PublishesLevelsInOrderAndEndsWithTheFullOctree) {
  const AlphaLut lut = ramp();
  const auto v = test::random_blobs({70, 50, 64}, 4);
  auto reader = std::make_shared<VolumeAlphaReader<std::uint8_t>>(v, lut);
  ProgressiveBuild build(reader, BuildSettings{}, ProgressiveSettings{1024, 256, 32});
  int last_level = -1;
  std::uint64_t steps = 0;
  while (build.step()) {
    ++steps;
    if (auto t = build.latest()) {
      EXPECT_GE(t->ready_level, last_level);
      last_level = t->ready_level;
      EXPECT_EQ(t->level_begin.size(), static_cast<std::size_t>(t->ready_level) + 2);
    }
  }
  EXPECT_TRUE(build.done());
  EXPECT_GT(steps, 50u);  // really cut into many units
  const Octree full = build_octree(v, lut, {});
  const auto last = build.latest();
  ASSERT_TRUE(last);
  EXPECT_TRUE(last->complete);
  EXPECT_TRUE(last->nodes == full.nodes);
  EXPECT_TRUE(last->bricks == full.bricks);
  EXPECT_EQ(last->volume_version, v.version());
}

TEST(ProgressiveBuild, RunUntilStopsAtTheDeadline) {
  const AlphaLut lut = ramp();
  const auto v = test::random_blobs({128, 128, 128}, 8);
  auto reader = std::make_shared<VolumeAlphaReader<std::uint8_t>>(v, lut);
  ProgressiveBuild build(reader, BuildSettings{});
  // A deadline already passed runs no unit.
  EXPECT_FALSE(build.run_until(now_ns() - 1));
  EXPECT_EQ(build.units_done(), 0u);
  // 0.2 ms slices: a call returns unfinished only once its deadline has passed. (No count of
  // slices is asserted: how many a build needs is the machine's speed, and a warm build of
  // 128^3 can fit in a few.)
  for (int slices = 0; slices < 1'000'000; ++slices) {
    const std::int64_t deadline = now_ns() + 200'000;
    if (build.run_until(deadline)) break;
    EXPECT_GE(now_ns(), deadline);
  }
  EXPECT_TRUE(build.done());
  EXPECT_TRUE(build.latest()->complete);
  EXPECT_GT(build.units_done(), 1u);  // cut into units
}

TEST(ProgressiveBuild, CancelStopsBetweenUnits) {
  const AlphaLut lut = ramp();
  const auto v = test::random_blobs({64, 64, 64}, 1);
  auto reader = std::make_shared<VolumeAlphaReader<std::uint8_t>>(v, lut);
  ProgressiveBuild build(reader, BuildSettings{}, ProgressiveSettings{512, 64, 16});
  for (int i = 0; i < 5; ++i) build.step();
  build.cancel();
  EXPECT_FALSE(build.step());
  EXPECT_FALSE(build.done());
}

template <BuildScheduler::Backend backend>
void many_objects_edited_every_frame() {
  // 6 objects, an edit to one of them every "frame" for 1000 frames, builds on workers; the
  // main thread publishes only builds of the current version and ends with octrees identical
  // to full rebuilds.
  const AlphaLut lut = ramp();
  struct Object {
    voxel::Volume8 volume;
    std::shared_ptr<const Octree> published;
  };
  std::vector<Object> objects;
  for (int i = 0; i < 6; ++i) objects.push_back({test::random_blobs({24 + 4 * i, 20, 28}, static_cast<std::uint64_t>(i)), nullptr});
  BuildScheduler scheduler(backend, 0);
  Rng rng(3);
  int stale_dropped = 0, published = 0;
  auto publish_finished = [&] {
    for (auto& f : scheduler.collect()) {
      Object& o = objects[f.object_id];
      if (f.build->version() != o.volume.version()) {
        ++stale_dropped;
        continue;
      }
      o.published = f.build->latest();
      ++published;
    }
  };
  for (int frame = 0; frame < 1000; ++frame) {
    const std::size_t id = static_cast<std::size_t>(rng.uniform_int(0, 5));
    Object& o = objects[id];
    voxel::carve_sphere(o.volume, glm::vec3(rng.uniform(0, 30), rng.uniform(0, 20), rng.uniform(0, 28)), rng.uniform(1, 4));
    // The worker reads an immutable snapshot; the game keeps editing its own copy.
    auto snapshot = std::make_shared<const voxel::Volume8>(o.volume);
    auto reader = std::make_shared<SnapshotAlphaReader<std::uint8_t>>(snapshot, std::make_shared<const AlphaLut>(lut));
    scheduler.submit(id, std::make_shared<ProgressiveBuild>(reader, BuildSettings{}),
                     static_cast<float>(rng.uniform_int(1, 100)), now_ns());
    publish_finished();
  }
  scheduler.wait_idle();
  publish_finished();
  EXPECT_GT(published, 0);
  for (const Object& o : objects) {
    ASSERT_TRUE(o.published);
    EXPECT_EQ(o.published->volume_version, o.volume.version());
    EXPECT_TRUE(o.published->nodes == build_octree(o.volume, lut, {}).nodes);
  }
  (void)stale_dropped;
}

TEST(BuildScheduler, PoolWithAnEditEveryFrameFor1000Frames) {
  many_objects_edited_every_frame<BuildScheduler::Backend::Pool>();
}

TEST(BuildScheduler, DedicatedThreadWithAnEditEveryFrameFor1000Frames) {
  many_objects_edited_every_frame<BuildScheduler::Backend::DedicatedThread>();
}

TEST(BuildScheduler, NewerSubmissionCancelsTheOlder) {
  const AlphaLut lut = ramp();
  const auto v = test::random_blobs({96, 96, 96}, 2);
  auto reader = std::make_shared<VolumeAlphaReader<std::uint8_t>>(v, lut);
  // On a loaded machine the first build may finish before the second is submitted (then there
  // is nothing to cancel and both are delivered, in order); try until the second submission
  // really meets the first in flight.
  bool met_in_flight = false;
  for (int attempt = 0; attempt < 20 && !met_in_flight; ++attempt) {
    BuildScheduler scheduler(BuildScheduler::Backend::DedicatedThread);
    auto first = std::make_shared<ProgressiveBuild>(reader, BuildSettings{}, ProgressiveSettings{256, 64, 8});
    auto second = std::make_shared<ProgressiveBuild>(reader, BuildSettings{});
    scheduler.submit(7, first, 1.0f, 0);
    scheduler.submit(7, second, 1.0f, 1);
    scheduler.wait_idle();
    const auto done = scheduler.collect();
    ASSERT_FALSE(done.empty());
    EXPECT_EQ(done.back().build, second);
    if (!first->cancelled()) {
      ASSERT_EQ(done.size(), 2u);
      EXPECT_EQ(done[0].build, first);
      continue;
    }
    met_in_flight = true;
    ASSERT_EQ(done.size(), 1u);
    EXPECT_EQ(scheduler.cancelled_count(), 1u);
  }
  EXPECT_TRUE(met_in_flight) << "the first build always finished before the second was submitted";
}

TEST(OctreeBudget, TheCommandLinesElseTheReplaysElseTheDefault) {
  EXPECT_EQ(octree_budget_or_default(5, 7), 5u);
  EXPECT_EQ(octree_budget_or_default(0, 7), 7u);
  EXPECT_EQ(octree_budget_or_default(0, 0), kDefaultOctreeBudget);
  EXPECT_EQ(octree_budget_or_default(5, 0), 5u);
}

// Under a budget each tick's units go to the builds in flight in equal shares, larger on
// screen first (ties by object), the remainder one each to the first: what each build has done
// after a tick is set by the budget alone, whatever the thread count.
TEST(BuildScheduler, ABudgetSharesEachTicksUnitsTheSameWayOnEveryThreadCount) {
  const AlphaLut lut = ramp();
  std::vector<voxel::Volume8> volumes;
  for (int i = 0; i < 4; ++i) volumes.push_back(test::random_blobs({40 + 8 * i, 36, 32}, static_cast<std::uint64_t>(i + 7)));
  const float screen_size[4] = {1.0f, 3.0f, 2.0f, 3.0f};  // objects 1 and 3 tie: object 1 goes first
  auto run = [&](int threads) {
    BuildScheduler scheduler(BuildScheduler::Backend::Pool, threads, 10);
    EXPECT_EQ(scheduler.octree_budget(), 10u);
    std::vector<std::shared_ptr<ProgressiveBuild>> builds;
    for (std::size_t i = 0; i < volumes.size(); ++i) {
      auto reader = std::make_shared<VolumeAlphaReader<std::uint8_t>>(volumes[i], lut);
      builds.push_back(std::make_shared<ProgressiveBuild>(reader, BuildSettings{}, ProgressiveSettings{512, 64, 16}));
      scheduler.submit(i, builds.back(), screen_size[i], 0);
    }
    std::vector<std::vector<std::uint64_t>> units;  // per tick, per build
    std::vector<std::uint64_t> finished_order;
    for (int tick = 0; tick < 100000 && finished_order.size() < builds.size(); ++tick) {
      for (const auto& f : scheduler.collect()) finished_order.push_back(f.object_id);
      scheduler.start_tick();
      scheduler.wait_tick();
      std::vector<std::uint64_t> done;
      for (const auto& b : builds) done.push_back(b->units_done());
      units.push_back(done);
    }
    std::uint64_t total = 0;
    for (const auto& b : builds) total += b->units_done();
    EXPECT_EQ(scheduler.units_run(), total);
    EXPECT_EQ(finished_order.size(), builds.size());
    for (std::size_t i = 0; i < builds.size(); ++i) {
      EXPECT_TRUE(builds[i]->done());
      EXPECT_TRUE(builds[i]->latest()->nodes == build_octree(volumes[i], lut, {}).nodes) << i;
    }
    return units;
  };
  const auto one = run(1);
  ASSERT_GT(one.size(), 3u) << "the builds must take several ticks";
  // First tick: 10 units over 4 builds, by priority 1, 3, 2, 0: 3, 3, 2, 2.
  EXPECT_EQ(one[0], (std::vector<std::uint64_t>{2, 3, 2, 3}));
  EXPECT_EQ(one[1], (std::vector<std::uint64_t>{4, 6, 4, 6}));
  EXPECT_EQ(one, run(2));
}

}  // namespace
}  // namespace rubble::octree
