// Incremental updates give exactly the octree a full rebuild gives, over random edit sequences.

#include <gtest/gtest.h>

#include "octree_test_volumes.hpp"
#include "rubble/octree/full_build.hpp"
#include "rubble/octree/inspect.hpp"
#include "rubble/octree/pyramid_builder.hpp"
#include "rubble/octree/progressive_build.hpp"
#include "rubble/voxel/edits.hpp"

#include <algorithm>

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

// `edited` (an in-place edit of a tree whose arrays `mirror_*` held) matches `full` once laid
// out breadth-first, and the edit's ranges alone bring the mirror up to date (what the GPU
// copy gets).
void expect_edit_matches(const Octree& edited, const Octree& full, std::vector<Node>& mirror_nodes,
                         std::vector<std::uint64_t>& mirror_bricks) {
  expect_identical(breadth_first_copy(edited), full);
  mirror_nodes.resize(edited.nodes.size());
  mirror_bricks.resize(edited.bricks.size());
  for (const IndexRange& r : edited.last_edit.node_ranges)
    std::copy_n(edited.nodes.begin() + r.first, r.count, mirror_nodes.begin() + r.first);
  for (const IndexRange& r : edited.last_edit.brick_ranges)
    std::copy_n(edited.bricks.begin() + r.first, r.count, mirror_bricks.begin() + r.first);
  // Free slots may hold anything: compare what the tree reaches, by decoding both.
  Octree mirrored = edited;
  mirrored.nodes = mirror_nodes;
  mirrored.bricks = mirror_bricks;
  expect_identical(breadth_first_copy(mirrored), full);
  for (std::size_t i = 1; i < edited.last_edit.node_ranges.size(); ++i)
    EXPECT_GT(edited.last_edit.node_ranges[i].first,
              edited.last_edit.node_ranges[i - 1].first + edited.last_edit.node_ranges[i - 1].count);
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
      Octree in_place = *previous;
      std::vector<Node> mirror_nodes = in_place.nodes;
      std::vector<std::uint64_t> mirror_bricks = in_place.bricks;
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
        // In place: only the nodes the edit touches are rewritten.
        builder.edit(in_place, reader, box);
        expect_edit_matches(in_place, full, mirror_nodes, mirror_bricks);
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

// A volume's builder and a tree of it edited in place, with the arrays the GPU copy holds.
struct EditedTree {
  EditedTree(const voxel::Volume8& v, const AlphaLut& lut) : volume(v), alpha(lut), builder(v.dims(), {}), reader(v, lut) {
    builder.compute_all(reader);
    tree = builder.emit(reader);
    mirror_nodes = tree.nodes;
    mirror_bricks = tree.bricks;
  }
  // Updates the pyramid, edits the tree and checks it against a full rebuild.
  void apply(const voxel::DirtyBox& box) {
    builder.update(reader, box);
    builder.edit(tree, reader, box);
    full = build_octree(volume, alpha, {});
    expect_edit_matches(tree, full, mirror_nodes, mirror_bricks);
  }
  const voxel::Volume8& volume;
  const AlphaLut& alpha;
  OctreeBuilder builder;
  VolumeAlphaReader<std::uint8_t> reader;
  Octree tree, full;
  std::vector<Node> mirror_nodes;
  std::vector<std::uint64_t> mirror_bricks;
};

// A crater in a solid block subdivides nodes that were leaves: their sibling groups move to
// free slots or the end of the array; filling it again empties them (their slots go to the
// slack), and the next crater reuses those slots instead of growing the array.
// A re-emitted tree sent as one range (GpuObjects' fallback): everything from the first node
// and the first brick that differ; copying that range onto the old arrays gives the new ones.
TEST(OctreeUploadRange, SendsEverythingFromTheFirstDifference) {
  const AlphaLut lut = AlphaLut::from_transfer_function8(voxel::TransferFunction::ramp());
  auto v = test::random_blobs({48, 40, 36}, 11);
  const Octree before = build_octree(v, lut, {});
  const UploadRange same = upload_range(before, before);
  EXPECT_EQ(same.first_node, before.nodes.size());
  EXPECT_EQ(same.first_brick, before.bricks.size());
  EXPECT_EQ(same.bytes, 0u);

  voxel::carve_sphere(v, glm::vec3(30, 20, 18), 5.0f);
  const Octree after = build_octree(v, lut, {});
  const UploadRange r = upload_range(before, after);
  ASSERT_LT(r.first_node, after.nodes.size());
  EXPECT_TRUE(std::equal(after.nodes.begin(), after.nodes.begin() + static_cast<std::ptrdiff_t>(r.first_node),
                         before.nodes.begin()));
  if (r.first_node < before.nodes.size()) {
    EXPECT_FALSE(after.nodes[r.first_node] == before.nodes[r.first_node]);
  }
  EXPECT_TRUE(std::equal(after.bricks.begin(), after.bricks.begin() + static_cast<std::ptrdiff_t>(r.first_brick),
                         before.bricks.begin()));
  EXPECT_EQ(r.bytes, (after.nodes.size() - r.first_node) * sizeof(Node) +
                         (after.bricks.size() - r.first_brick) * sizeof(std::uint64_t));
}

TEST(OctreeEdit, GroupsMoveAndFreedSlotsAreReused) {
  const AlphaLut lut = AlphaLut::from_transfer_function8(voxel::TransferFunction::ramp());
  auto v = test::random_blobs({64, 64, 64}, 21, 8);
  voxel::set_box(v, voxel::DirtyBox{glm::ivec3(16), glm::ivec3(48)}, std::uint8_t{200});
  EditedTree e(v, lut);
  Octree& tree = e.tree;
  const glm::vec3 centre(32.5f, 30.5f, 33.5f);
  auto apply = [&](const voxel::DirtyBox& box) {
    e.apply(box);
    EXPECT_FALSE(tree.last_edit.compacted);
  };
  const std::size_t solid_nodes = tree.nodes.size(), solid_bricks = tree.bricks.size();
  apply(voxel::carve_sphere(v, centre, 5.0f));
  EXPECT_FALSE(tree.breadth_first);
  const std::size_t carved_nodes = tree.nodes.size(), carved_bricks = tree.bricks.size();
  const std::size_t carved_free = tree.slack.free_nodes, carved_free_bricks = tree.slack.free_bricks.size();
  EXPECT_GT(carved_nodes, solid_nodes);  // groups grew past their slots: moved to the end
  EXPECT_GT(carved_bricks, solid_bricks);

  apply(voxel::set_sphere(v, centre, 5.0f, std::uint8_t{200}));
  EXPECT_GT(tree.slack.free_nodes, carved_free);  // the crater's groups are free again
  EXPECT_EQ(tree.slack.free_nodes + solid_nodes, carved_nodes);
  EXPECT_EQ(tree.slack.free_bricks.size() + solid_bricks, carved_bricks);

  apply(voxel::carve_sphere(v, centre, 5.0f));
  EXPECT_EQ(tree.nodes.size(), carved_nodes);  // the same crater again, in the freed slots
  EXPECT_EQ(tree.bricks.size(), carved_bricks);
  EXPECT_EQ(tree.slack.free_nodes, carved_free);
  EXPECT_EQ(tree.slack.free_bricks.size(), carved_free_bricks);
}

// Many edits in a row, each checked against a full rebuild; the arrays stay bounded, as freed
// slots are reused and the tree is laid out again when a quarter of it is free.
TEST(OctreeEdit, ManySequentialEditsStayBounded) {
  const AlphaLut lut = AlphaLut::from_transfer_function8(voxel::TransferFunction::ramp());
  auto v = test::random_blobs({64, 48, 56}, 3, 10);
  EditedTree e(v, lut);
  Octree& tree = e.tree;
  Rng rng(11);
  std::size_t largest_full = 0;
  int compactions = 0;
  for (int step = 0; step < 150; ++step) {
    SCOPED_TRACE(testing::Message() << "step " << step);
    const glm::vec3 centre(rng.uniform(0.0f, 64.0f), rng.uniform(0.0f, 48.0f), rng.uniform(0.0f, 56.0f));
    const float radius = rng.uniform(1.0f, 9.0f);
    const voxel::DirtyBox box = step % 3 == 2 ? voxel::set_sphere(v, centre, radius, static_cast<std::uint8_t>(rng.uniform(1.0f, 255.0f)))
                                              : voxel::carve_sphere(v, centre, radius);
    e.apply(box);
    const Octree& full = e.full;
    largest_full = std::max(largest_full, full.nodes.size());
    if (tree.last_edit.compacted) {
      ++compactions;
      EXPECT_TRUE(tree.breadth_first);
    }
    ASSERT_LE(tree.nodes.size(), largest_full + largest_full / 2 + 512);
    // Edits of a few hundred voxels never write the whole tree (unless it is laid out again).
    if (!tree.last_edit.compacted) {
      EXPECT_LT(tree.last_edit.nodes_written, full.nodes.size() / 2);
    }
  }
  RecordProperty("compactions", compactions);
}

}  // namespace
}  // namespace rubble::octree
