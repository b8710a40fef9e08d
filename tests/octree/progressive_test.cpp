// Progressive builds: bounded units, levels published in order, the same final octree as a
// full build, cancellation, stale versions never published, and the schedulers.

#include <gtest/gtest.h>

#include <thread>

#include "octree_test_volumes.hpp"
#include "rubble/core/clock.hpp"
#include "rubble/octree/build.hpp"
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

}  // namespace
}  // namespace rubble::octree
