// Under the study's rule (SubdivisionRule::Study) the production octree has the same nodes,
// subdivided flags and averages as the 2011 study's builders (the seed baseline), on many
// volumes, depths, thresholds and transfer functions. The exact rule, the default, is tested
// against the volume itself in exact_test.cpp.

#include <gtest/gtest.h>

#include "octree_test_volumes.hpp"
#include "rubble/octree/full_build.hpp"
#include "rubble/octree/inspect.hpp"
#include "rubble/octree/seed_octree.hpp"

namespace rubble::octree {
namespace {

using test::ramp_lut;

template <class T>
void expect_same_as_seed(const voxel::DenseVolume<T>& v, const AlphaLut& lut, BuildSettings s,
                         SeedBuilder seed_builder = SeedBuilder::Dfs) {
  s.rule = SubdivisionRule::Study;
  const Octree tree = build_octree(v, lut, s);
  const SeedOctree seed = build_seed_octree(v, lut, s, seed_builder);
  ASSERT_TRUE(tree.complete);
  const int blank = tree.uses_bricks() ? tree.max_level - 1 : 1000;
  const auto a = node_records(tree);
  const auto b = node_records(seed, blank);
  ASSERT_EQ(a.size(), b.size()) << "dims " << voxel::dims_string(v.dims()) << " depth " << s.depth
                                << " threshold " << s.threshold << " seed nodes " << seed.node_count;
  EXPECT_EQ(b.size(), seed.node_count);
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i], b[i]) << "record " << i << ": level " << a[i].level << " vs " << b[i].level << ", cell ("
                          << a[i].cell.x << "," << a[i].cell.y << "," << a[i].cell.z << ") vs (" << b[i].cell.x
                          << "," << b[i].cell.y << "," << b[i].cell.z << "), subdivided " << a[i].subdivided
                          << " vs " << b[i].subdivided << ", average " << a[i].average << " vs " << b[i].average;
  }
}

TEST(OctreeEquivalence, RandomVolumesEveryDepthAndThreshold) {
  const AlphaLut lut = ramp_lut();
  int cases = 0;
  for (glm::ivec3 dims : {glm::ivec3(16), glm::ivec3(41, 41, 41), glm::ivec3(33, 7, 20), glm::ivec3(64, 8, 5)}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const auto v = test::random_blobs(dims, seed);
      for (int depth : {-1, 0, 1, 2, 3, 4, 5})
        for (float thr : {0.0f, 0.1f, 0.5f}) {
          SCOPED_TRACE(testing::Message() << "dims " << voxel::dims_string(dims) << " seed " << seed);
          expect_same_as_seed(v, lut, {depth, thr});
          ++cases;
        }
    }
  }
  EXPECT_EQ(cases, 4 * 3 * 7 * 3);
}

TEST(OctreeEquivalence, AllSeedBuildersAgree) {
  const auto v = test::random_blobs({37, 29, 50}, 99);
  for (SeedBuilder b : {SeedBuilder::BfsRecursive, SeedBuilder::BfsQueue, SeedBuilder::Dfs, SeedBuilder::Octants})
    expect_same_as_seed(v, ramp_lut(), {-1, 0.05f}, b);
}

TEST(OctreeEquivalence, ExtremeShapes) {
  const AlphaLut lut = ramp_lut();
  for (glm::ivec3 dims : {glm::ivec3(1), glm::ivec3(2), glm::ivec3(1, 2, 1), glm::ivec3(3), glm::ivec3(4),
                          glm::ivec3(1, 1, 512), glm::ivec3(255, 3, 7), glm::ivec3(5, 4, 3)}) {
    SCOPED_TRACE(voxel::dims_string(dims));
    expect_same_as_seed(test::random_blobs(dims, 5, 3), lut, {});
    expect_same_as_seed(test::filled(dims, 0), lut, {});
    expect_same_as_seed(test::filled(dims, 255), lut, {});
    expect_same_as_seed(test::checkerboard(dims), lut, {});
    expect_same_as_seed(test::checkerboard(dims), lut, {-1, 1.0f});
  }
}

TEST(OctreeEquivalence, CheckerboardCollapsesUnderTheStudysRule) {
  // Every cell of a 3D checkerboard larger than one voxel has the same average (1/2), so the
  // study's second rule makes the root a leaf: the worst case for occupancy is the best case
  // for averages.
  const auto v = test::checkerboard({32, 32, 32});
  const Octree tree = build_octree(v, ramp_lut(), {.rule = SubdivisionRule::Study});
  EXPECT_EQ(tree.nodes.size(), 1u);
  EXPECT_FALSE(tree.root_subdivided);
  EXPECT_EQ(tree.nodes[0].average, average_unorm16(255ull * 32 * 32 * 16, 32ull * 32 * 32));
  expect_same_as_seed(v, ramp_lut(), {});
}

TEST(OctreeEquivalence, RandomNoiseIsTheWorstCase) {
  // Independent random voxels: no two sibling averages are equal, nothing is pruned.
  auto v = voxel::Volume8::create({32, 32, 32}).value();
  Rng rng(17);
  for (auto& x : v.mutable_data()) x = static_cast<std::uint8_t>(rng.uniform_int(1, 255));
  const Octree tree = build_octree(v, ramp_lut(), {.rule = SubdivisionRule::Study});
  std::size_t full_levels = 0;
  for (int d = 0; d <= 3; ++d) full_levels += std::size_t{1} << (3 * d);
  EXPECT_EQ(tree.nodes.size(), full_levels);
  EXPECT_EQ(tree.bricks.size(), std::size_t{1} << 9);
  expect_same_as_seed(v, ramp_lut(), {});
}

TEST(OctreeEquivalence, ZeroAndOneTransferFunctionsAndThresholds) {
  const auto v = test::random_blobs({24, 24, 24}, 7);
  auto zero = voxel::TransferFunction::from_points({{0, {0, 0, 0, 0}}}).value();
  auto one = voxel::TransferFunction::from_points({{0, {1, 1, 1, 1}}}).value();
  const Octree z = build_octree(v, AlphaLut::from_transfer_function8(zero), {});
  EXPECT_EQ(z.nodes.size(), 1u);
  EXPECT_FALSE(z.root_subdivided);
  EXPECT_EQ(z.nodes[0].average, 0);
  const Octree o = build_octree(v, AlphaLut::from_transfer_function8(one), {});
  // 24^3 inside a 32^3 cube: the padding makes the root non-uniform.
  EXPECT_TRUE(o.root_subdivided);
  expect_same_as_seed(v, AlphaLut::from_transfer_function8(one), {});
  expect_same_as_seed(test::filled({32, 32, 32}, 9), AlphaLut::from_transfer_function8(one), {});
  const Octree full = build_octree(test::filled({32, 32, 32}, 9), AlphaLut::from_transfer_function8(one), {});
  EXPECT_EQ(full.nodes.size(), 1u);
  EXPECT_EQ(full.nodes[0].average, 65535);
  // Threshold 1: no child can be above it.
  const Octree none = build_octree(v, ramp_lut(), {-1, 1.0f});
  EXPECT_EQ(none.nodes.size(), 1u);
}

TEST(OctreeEquivalence, SixteenBitExtremes) {
  auto tf = voxel::TransferFunction::from_points({{0, {0, 0, 0, 0}}, {255, {1, 1, 1, 1}}}, {0, 65535}).value();
  const AlphaLut lut = AlphaLut::from_transfer_function16(tf);
  auto v = voxel::Volume16::create({20, 17, 9}).value();
  voxel::set_sphere(v, glm::vec3(5), 4.0f, std::uint16_t{65535});
  voxel::set_sphere(v, glm::vec3(14, 10, 4), 3.0f, std::uint16_t{30000});
  expect_same_as_seed(v, lut, {});
  expect_same_as_seed(v, lut, {3, 0.2f});
}

TEST(OctreeEquivalence, MaterialVolumesAreSolid) {
  const auto v = test::random_blobs({30, 30, 30}, 11);
  const Octree tree = build_octree(v, AlphaLut::solid8(), {});
  expect_same_as_seed(v, AlphaLut::solid8(), {});
  EXPECT_GT(tree.nodes.size(), 1u);
}

TEST(OctreeLayout, LevelsAreContiguousAndChildrenInRange) {
  const auto v = test::random_blobs({50, 40, 60}, 3);
  const Octree t = build_octree(v, ramp_lut(), {});
  ASSERT_EQ(t.level_begin.size(), static_cast<std::size_t>(t.node_levels) + 1);
  EXPECT_EQ(t.level_begin.back(), t.nodes.size());
  for (int d = 0; d + 1 < t.node_levels; ++d)
    for (std::uint32_t j = t.level_begin[d]; j < t.level_begin[d + 1]; ++j) {
      const Node& n = t.nodes[j];
      EXPECT_EQ(n.leaf_mask & ~n.child_mask, 0);
      if (n.child_mask == 0) continue;
      EXPECT_GE(n.first_child, t.level_begin[d + 1]);
      EXPECT_LE(n.first_child + static_cast<std::uint32_t>(__builtin_popcount(n.child_mask)), t.level_begin[d + 2]);
    }
  EXPECT_GT(t.bricks.size(), 0u);
}

}  // namespace
}  // namespace rubble::octree
