// Stiff and extreme cases: a huge declared volume with tiny content, the study's octant
// threading, and 1000 edits while builds run.

#include <gtest/gtest.h>

#include "octree_test_volumes.hpp"
#include "rubble/core/clock.hpp"
#include "rubble/octree/full_build.hpp"
#include "rubble/octree/inspect.hpp"
#include "rubble/octree/pyramid_builder.hpp"
#include "rubble/octree/progressive_build.hpp"

namespace rubble::octree {
namespace {

TEST(OctreeStiff, StudysOctantThreadingBuildsTheSameTree) {
  const AlphaLut lut = AlphaLut::from_transfer_function8(voxel::TransferFunction::ramp());
  for (glm::ivec3 dims : {glm::ivec3(64), glm::ivec3(33, 70, 9), glm::ivec3(2), glm::ivec3(5, 1, 1)}) {
    const auto v = test::random_blobs(dims, 31);
    const Octree a = build_octree(v, lut, {});
    const Octree b = build_octree_octants(v, lut, {});
    EXPECT_TRUE(a.nodes == b.nodes) << voxel::dims_string(dims);
    EXPECT_TRUE(a.bricks == b.bricks);
  }
}

TEST(OctreeStiff, AnEditEveryFrameFor1000FramesOnTheMainThread) {
  // The main-thread mode: a budget per frame, an edit every frame that restarts the build
  // incrementally; the last build matches a full rebuild.
  const AlphaLut lut = AlphaLut::solid8();
  auto v = test::filled({48, 40, 48}, 1);
  auto reader = std::make_shared<VolumeAlphaReader<std::uint8_t>>(v, lut);
  ProgressiveBuild first(reader, BuildSettings{});
  first.run_to_completion();
  std::shared_ptr<OctreeBuilder> pyramid = first.builder();
  Rng rng(8);
  std::unique_ptr<ProgressiveBuild> build;
  std::shared_ptr<const Octree> last = first.latest();
  voxel::DirtyBox pending;
  int published = 0;
  for (int frame = 0; frame < 1000; ++frame) {
    const voxel::DirtyBox box = voxel::carve_sphere(v, glm::vec3(rng.uniform(0, 48), rng.uniform(0, 40), rng.uniform(0, 48)), rng.uniform(1, 3));
    // A new edit interrupts the running build; its pyramid is brought up to date with every
    // box since the last finished build.
    pending = pending.merged(box);
    build = std::make_unique<ProgressiveBuild>(reader, pyramid, pending, ProgressiveSettings{2048, 512, 64}, last);
    // A fixed number of work units per frame (as replays do), so the test means the same on a
    // slow sanitizer build as on a release build.
    for (int unit = 0; unit < 40 && build->step(); ++unit) {
    }
    if (build->done()) {
      EXPECT_EQ(build->latest()->volume_version, v.version());
      last = build->latest();
      pending = {};
      ++published;
    }
  }
  build->run_to_completion();
  // The incremental builds edit `last` in place: compare in the breadth-first layout.
  EXPECT_TRUE(breadth_first_copy(*build->latest()).nodes == build_octree(v, lut, {}).nodes);
  EXPECT_GT(published, 0);
}

}  // namespace
}  // namespace rubble::octree
