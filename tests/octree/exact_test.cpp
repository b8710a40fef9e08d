// The exact octree reproduces its volume voxel for voxel: every leaf is uniform and a voxel no
// leaf holds is at most the threshold, after full builds and after incremental edits, on random
// volumes of which half are made symmetric (the case the study's rule collapses).

#include <gtest/gtest.h>

#include "decode_check.hpp"
#include "octree_test_volumes.hpp"
#include "rubble/octree/full_build.hpp"
#include "rubble/octree/error_metrics.hpp"
#include "rubble/octree/inspect.hpp"
#include "rubble/octree/pyramid_builder.hpp"
#include "rubble/octree/alpha_reader.hpp"
#include "rubble/octree/progressive_build.hpp"
#include "symmetric_shapes.hpp"

namespace rubble::octree {
namespace {

// Decodes the tree and compares it with the volume; returns the voxels that differ (and reports
// the first few).
std::size_t expect_reproduces(const voxel::Volume8& v, const AlphaLut& lut, const Octree& tree) {
  const glm::ivec3 d = v.dims();
  std::size_t wrong = test::count_misdecoded(v, lut, tree);
  // Every filled leaf is uniform, the brick levels too (their averages are not stored); and
  // no node is subdivided without need: a subdivided node is not uniform and holds a voxel
  // above the threshold (so the tree is the smallest exact one, not just an exact one).
  for_each_node(tree, [&](const NodeRecord& r) {
    const bool leaf = !r.subdivided;
    if (leaf && r.level == 0 && !tree.root_filled) return;
    const int size = tree.side() >> r.level;
    const glm::ivec3 lo = r.cell * size, hi = glm::min(lo + size, d);
    bool uniform = glm::all(glm::equal(hi - lo, glm::ivec3(size)));  // no padding in it
    bool above = false;
    const std::uint8_t first = lut(v.get(lo.x, lo.y, lo.z));
    for (int z = lo.z; z < hi.z; ++z)
      for (int y = lo.y; y < hi.y; ++y)
        for (int x = lo.x; x < hi.x; ++x) {
          const std::uint8_t a = lut(v.get(x, y, z));
          uniform = uniform && a == first;
          above = above || exists_at(a, 1, tree.threshold);
        }
    const bool ok = leaf ? uniform : (!uniform && above);
    if (!ok && ++wrong <= 3)
      ADD_FAILURE() << (leaf ? "leaf" : "subdivided node") << " at level " << r.level << " cell (" << r.cell.x << ","
                    << r.cell.y << "," << r.cell.z << ") is " << (uniform ? "uniform" : "not uniform")
                    << (above ? "" : ", nothing above the threshold");
  });
  return wrong;
}

using test::ramp_lut;

TEST(ExactOctree, RandomAndSymmetricVolumesFullBuildsAndEdits) {
  const AlphaLut ramp = ramp_lut();
  const AlphaLut solid = AlphaLut::solid8();
  int cases = 0, symmetric_cases = 0;
  // Power-of-two cubes (where mirrored content is symmetric about every node's centre), odd
  // and flat shapes, and the small cases: 1^3 (L = 0), 2^3 (L = 1, no bricks), 3x4x2 (L = 2,
  // the root is the brick level).
  for (glm::ivec3 dims : {glm::ivec3(32), glm::ivec3(16), glm::ivec3(40, 40, 40), glm::ivec3(33, 12, 20),
                          glm::ivec3(16, 64, 8), glm::ivec3(1), glm::ivec3(2), glm::ivec3(3, 4, 2), glm::ivec3(3, 1, 5)}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const bool symmetric = seed % 2 == 0;
      for (float threshold : {0.0f, 0.3f}) {
        const AlphaLut& lut = seed == 3 ? solid : ramp;
        SCOPED_TRACE(testing::Message() << voxel::dims_string(dims) << " seed " << seed << " symmetric " << symmetric
                                        << " threshold " << threshold);
        auto v = test::random_blobs(dims, seed, 10);
        if (symmetric) test::mirror_first_octant(v);
        const BuildSettings s{-1, threshold};
        OctreeBuilder builder(dims, s);
        const VolumeAlphaReader<std::uint8_t> reader(v, lut);
        builder.compute_all(reader);
        auto previous = std::make_shared<const Octree>(builder.emit(reader));
        ASSERT_EQ(expect_reproduces(v, lut, *previous), 0u) << "full build";
        Rng rng(seed * 7919 + static_cast<std::uint64_t>(dims.x));
        for (int step = 0; step < 12; ++step) {
          SCOPED_TRACE(testing::Message() << "edit " << step);
          voxel::DirtyBox box = test::random_edit(v, rng);
          if (symmetric) {
            // Keep it symmetric: the mirrored edit reaches the mirrored box.
            test::mirror_first_octant(v);
            box = voxel::DirtyBox{glm::ivec3(0), dims};
          }
          builder.update(reader, box);
          auto next = std::make_shared<const Octree>(builder.emit(reader, previous, box));
          ASSERT_EQ(expect_reproduces(v, lut, *next), 0u);
          previous = next;
        }
        ++cases;
        symmetric_cases += symmetric ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(cases, 9 * 4 * 2);
  EXPECT_EQ(symmetric_cases, cases / 2);
}

TEST(ExactOctree, CentredSymmetricShapes) {
  const AlphaLut lut = AlphaLut::solid8();
  for (const auto& shape : test::symmetric_shapes()) {
    for (int n : {32, 48}) {
      SCOPED_TRACE(testing::Message() << shape.name << " " << n);
      const auto v = test::shape_volume(shape, n);
      const Octree exact = build_octree(v, lut, {});
      EXPECT_TRUE(exact.root_subdivided);
      EXPECT_EQ(expect_reproduces(v, lut, exact), 0u);
      const auto errors = error_per_depth(v, lut, exact);
      EXPECT_EQ(errors.back().misclassified_fraction, 0.0);
      EXPECT_EQ(errors.back().alpha_mae, 0.0);
      // The study's rule collapses a shape centred in a power-of-two cube into its root.
      const Octree study = build_octree(v, lut, {.rule = SubdivisionRule::Study});
      if (n == 32) {
        EXPECT_EQ(study.nodes.size(), 1u) << "the study's rule no longer collapses it: is the shape symmetric?";
        EXPECT_GT(error_per_depth(v, lut, study).back().misclassified_fraction, 0.0);
      }
    }
  }
}

TEST(ExactOctree, CheckerboardIsTheWorstCase) {
  // Under the exact rule no cell above one voxel of a checkerboard is uniform: the tree is full.
  const auto v = test::checkerboard({32, 32, 32});
  const Octree tree = build_octree(v, ramp_lut(), {});
  std::size_t full_levels = 0;
  for (int d = 0; d <= 3; ++d) full_levels += std::size_t{1} << (3 * d);
  EXPECT_EQ(tree.nodes.size(), full_levels);
  EXPECT_EQ(tree.bricks.size(), std::size_t{1} << 9);
  EXPECT_EQ(expect_reproduces(v, ramp_lut(), tree), 0u);
}

TEST(ExactOctree, UniformAndThresholdedCellsAreLeaves) {
  // A uniform full brick is a leaf; a cell whose voxels are all at or below the threshold holds
  // nothing, however varied.
  auto v = test::filled({16, 16, 16}, 200);
  voxel::set_box(v, voxel::DirtyBox{glm::ivec3(0), glm::ivec3(8)}, std::uint8_t{10});
  v.set(1, 2, 3, 20);
  const AlphaLut lut = ramp_lut();
  const Octree tree = build_octree(v, lut, {-1, 0.2f});
  EXPECT_TRUE(tree.root_subdivided);
  EXPECT_EQ(tree.nodes[0].child_mask, 0xfe) << "octant 0 holds only alphas at or below 0.2";
  EXPECT_EQ(tree.nodes[0].leaf_mask, 0xfe) << "the other seven octants are uniform";
  EXPECT_EQ(expect_reproduces(v, lut, tree), 0u);
}

TEST(ExactOctree, DepthCapIsLossyAndMeasured) {
  // A tree cut at a depth keeps its nodes there as blocks: conservative (a block exists where
  // any of its voxels is above the threshold, even if its average is not) and its error is
  // what error_per_depth measures.
  auto v = test::shape_volume(test::symmetric_shapes()[1], 32, 100);
  v.set(0, 0, 0, 255);  // alone in its corner: every block holding it averages far below 0.3
  const AlphaLut lut = ramp_lut();
  const float threshold = 0.3f;
  const Octree full = build_octree(v, lut, {-1, threshold});
  for (int depth : {0, 1, 3}) {
    SCOPED_TRACE(testing::Message() << "depth " << depth);
    const Octree capped = build_octree(v, lut, {depth, threshold});
    EXPECT_TRUE(capped.root_filled);
    const auto decoded = decode_leaves(capped);
    ASSERT_NE(decoded[0], kEmptyVoxel) << "the lone voxel is lost";
    const Octree study = build_octree(v, lut, {depth, threshold, SubdivisionRule::Study});
    EXPECT_EQ(decode_leaves(study)[0], kEmptyVoxel) << "the study's rule keeps blocks by their average";
  }
  const auto errors = error_per_depth(v, lut, full);
  EXPECT_GT(errors[3].misclassified_voxels, 0u);
  EXPECT_EQ(errors.back().misclassified_voxels, 0u);
}

// What a tree draws: a complete tree exactly the volume's solid voxels; each published level of
// a progressive build the blocks of that level's cells that hold content (so coarser levels
// cover more, and every level covers the solid voxels).
TEST(ExactOctree, DrawnVoxelsOfCompleteAndPartialTrees) {
  const AlphaLut lut = AlphaLut::solid8();
  const auto v = test::shape_volume(test::symmetric_shapes().front(), 40);  // the ball, 40^3 in a 64^3 tree
  const auto solid = [&](std::size_t i) { return v.data()[i] != 0; };
  const Octree full = build_octree(v, lut, {});
  const auto drawn = drawn_voxels(full);
  ASSERT_EQ(drawn.size(), v.data().size());
  for (std::size_t i = 0; i < drawn.size(); ++i) ASSERT_EQ(drawn[i] != 0, solid(i)) << i;

  auto reader = std::make_shared<SnapshotAlphaReader<std::uint8_t>>(std::make_shared<const voxel::Volume8>(v),
                                                                   std::make_shared<const AlphaLut>(lut));
  ProgressiveBuild build(reader, BuildSettings{}, ProgressiveSettings{.voxels_per_unit = 512, .cells_per_unit = 64, .nodes_per_unit = 8});
  int last_level = -1;
  std::size_t last_count = drawn.size() + 1;
  while (build.step()) {
    const auto t = build.latest();
    if (!t || t->complete || t->ready_level == last_level) continue;
    last_level = t->ready_level;
    const auto partial = drawn_voxels(*t);
    const int size = t->side() >> t->ready_level;
    std::size_t count = 0;
    for (int z = 0; z < v.dims().z; ++z)
      for (int y = 0; y < v.dims().y; ++y)
        for (int x = 0; x < v.dims().x; ++x) {
          // Expected: the voxel's level-k cell holds a solid voxel.
          const glm::ivec3 lo = glm::ivec3(x, y, z) / size * size, hi = glm::min(lo + size, v.dims());
          bool any = false;
          for (int cz = lo.z; cz < hi.z && !any; ++cz)
            for (int cy = lo.y; cy < hi.y && !any; ++cy)
              for (int cx = lo.x; cx < hi.x && !any; ++cx) any = v.get(cx, cy, cz) != 0;
          const std::size_t i = (static_cast<std::size_t>(z) * v.dims().y + y) * v.dims().x + x;
          ASSERT_EQ(partial[i] != 0, any) << "level " << t->ready_level << " voxel " << x << "," << y << "," << z;
          count += partial[i];
        }
    EXPECT_LE(count, last_count) << "a finer level never draws more";
    last_count = count;
  }
  EXPECT_GT(last_level, 1);
}

}  // namespace
}  // namespace rubble::octree
