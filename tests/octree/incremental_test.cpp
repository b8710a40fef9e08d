// Incremental updates give exactly the octree a full rebuild gives, over random edit sequences.

#include <gtest/gtest.h>

#include "octree_test_volumes.hpp"
#include "rubble/octree/build.hpp"
#include "rubble/octree/octree_builder.hpp"
#include "rubble/octree/progressive_build.hpp"

namespace rubble::octree {
namespace {

void expect_identical(const Octree& a, const Octree& b) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  EXPECT_TRUE(a.nodes == b.nodes);
  EXPECT_TRUE(a.bricks == b.bricks);
  EXPECT_EQ(a.level_begin, b.level_begin);
  EXPECT_EQ(a.root_subdivided, b.root_subdivided);
  EXPECT_EQ(a.volume_version, b.volume_version);
}

TEST(OctreeIncremental, RandomEditSequencesMatchFullRebuilds) {
  const AlphaLut lut = AlphaLut::from_transfer_function8(voxel::TransferFunction::ramp());
  for (glm::ivec3 dims : {glm::ivec3(40, 33, 50), glm::ivec3(64), glm::ivec3(1, 1, 70), glm::ivec3(2), glm::ivec3(9, 3, 5)}) {
    for (float threshold : {0.0f, 0.3f})
    for (SubdivisionRule rule : {SubdivisionRule::Exact, SubdivisionRule::Study}) {
      Rng rng(static_cast<std::uint64_t>(dims.x * 1000 + dims.y + static_cast<int>(threshold * 10)));
      auto v = test::random_blobs(dims, 42, 8);
      const BuildSettings s{-1, threshold, rule};
      OctreeBuilder builder(dims, s);
      const VolumeAlphaReader<std::uint8_t> reader(v, lut);
      builder.compute_all(reader);
      auto previous = std::make_shared<const Octree>(builder.emit(reader));
      for (int step = 0; step < 40; ++step) {
        SCOPED_TRACE(testing::Message() << voxel::dims_string(dims) << " " << subdivision_rule_name(rule) << " step " << step);
        const voxel::DirtyBox box = test::random_edit(v, rng);
        builder.update(reader, box);
        const Octree full = build_octree(v, lut, s);
        expect_identical(builder.emit(reader), full);
        // Re-emission that copies every node whose cell the edit missed.
        auto reused = std::make_shared<const Octree>(builder.emit(reader, previous, box));
        expect_identical(*reused, full);
        previous = reused;
      }
    }
  }
}

TEST(OctreeIncremental, EditsOnBordersAndCorners) {
  const AlphaLut lut = AlphaLut::solid8();
  auto v = test::filled({37, 37, 37}, 3);
  OctreeBuilder builder(v.dims(), {});
  const VolumeAlphaReader<std::uint8_t> reader(v, lut);
  builder.compute_all(reader);
  for (glm::vec3 corner : {glm::vec3(0), glm::vec3(37), glm::vec3(0, 37, 0), glm::vec3(37, 0, 18.5f)}) {
    builder.update(reader, voxel::carve_sphere(v, corner, 5.0f));
    expect_identical(builder.emit(reader), build_octree(v, lut, {}));
  }
}

TEST(OctreeIncremental, ProgressiveIncrementalBuildMatches) {
  const AlphaLut lut = AlphaLut::from_transfer_function8(voxel::TransferFunction::ramp());
  auto v = test::random_blobs({48, 48, 48}, 9);
  auto reader = std::make_shared<VolumeAlphaReader<std::uint8_t>>(v, lut);
  ProgressiveBuild first(reader, BuildSettings{});
  first.run_to_completion();
  auto builder = first.builder();
  Rng rng(5);
  for (int step = 0; step < 10; ++step) {
    const voxel::DirtyBox box = test::random_edit(v, rng);
    ProgressiveBuild next(reader, builder, box, ProgressiveSettings{512, 64, 16});
    next.run_to_completion();
    ASSERT_TRUE(next.done());
    expect_identical(*next.latest(), build_octree(v, lut, {}));
  }
}

}  // namespace
}  // namespace rubble::octree
