// Saving and loading octrees: round trip, and clear errors for corrupt files or files made
// for another volume or transfer function.

#include <gtest/gtest.h>

#include "octree_test_volumes.hpp"
#include <cstring>

#include "rubble/core/file.hpp"
#include "rubble/core/hash.hpp"
#include "rubble/octree/full_build.hpp"
#include "rubble/octree/pyramid_builder.hpp"
#include "rubble/octree/octree_file.hpp"
#include "rubble/voxel/edits.hpp"
#include "test_support.hpp"

namespace rubble::octree {
namespace {

// A tree edited in place (groups moved, slack) is saved in the breadth-first layout: the file
// loads back as the full rebuild of the edited volume.
TEST(OctreeFile, AnEditedTreeIsSavedBreadthFirst) {
  const AlphaLut lut = AlphaLut::from_transfer_function8(voxel::TransferFunction::ramp());
  auto v = test::random_blobs({45, 30, 60}, 12);
  OctreeBuilder builder(v.dims(), {});
  const VolumeAlphaReader<std::uint8_t> reader(v, lut);
  builder.compute_all(reader);
  Octree t = builder.emit(reader);
  for (const glm::vec3 c : {glm::vec3(10, 10, 10), glm::vec3(30, 20, 40), glm::vec3(20, 15, 30)}) {
    const voxel::DirtyBox box = voxel::carve_sphere(v, c, 6.0f);
    builder.update(reader, box);
    builder.edit(t, reader, box);
  }
  ASSERT_FALSE(t.breadth_first);
  const Octree full = build_octree(v, lut, {});
  const OctreeSource source{volume_hash(v), lut.hash()};
  const auto dir = test::scratch_dir("octree-file-edited");
  ASSERT_TRUE(save_octree(dir / "e.rbo", t, source));
  auto back = load_octree(dir / "e.rbo", source);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_TRUE(back->nodes == full.nodes);
  EXPECT_TRUE(back->bricks == full.bricks);
  EXPECT_EQ(back->level_begin, full.level_begin);
  EXPECT_TRUE(back->breadth_first);
  std::filesystem::remove_all(dir);
}

TEST(OctreeFile, RoundTripKeepsEveryNodeAndChecksTheSource) {
  const AlphaLut lut = AlphaLut::from_transfer_function8(voxel::TransferFunction::ramp());
  const auto v = test::random_blobs({45, 30, 60}, 12);
  const Octree t = build_octree(v, lut, {-1, 0.1f});
  const OctreeSource source{volume_hash(v), lut.hash()};
  const auto dir = test::scratch_dir("octree-file");
  ASSERT_TRUE(save_octree(dir / "a.rbo", t, source));
  auto back = load_octree(dir / "a.rbo", source);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_TRUE(back->nodes == t.nodes);
  EXPECT_TRUE(back->bricks == t.bricks);
  EXPECT_EQ(back->level_begin, t.level_begin);
  EXPECT_EQ(back->threshold, 0.1f);
  EXPECT_EQ(back->dims, t.dims);

  auto other_volume = load_octree(dir / "a.rbo", OctreeSource{source.volume_hash ^ 1, source.alpha_hash});
  ASSERT_FALSE(other_volume);
  EXPECT_NE(other_volume.error().message.find("another volume"), std::string::npos);
  auto other_tf = load_octree(dir / "a.rbo", OctreeSource{source.volume_hash, AlphaLut::solid8().hash()});
  ASSERT_FALSE(other_tf);
  EXPECT_NE(other_tf.error().message.find("another transfer function"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(OctreeFile, CorruptFilesAreRefused) {
  const auto v = test::random_blobs({20, 20, 20}, 1);
  const auto bytes = serialize_octree(build_octree(v, AlphaLut::solid8(), {}), {});
  ASSERT_TRUE(parse_octree(bytes, "ok.rbo"));
  for (std::size_t n : {std::size_t{0}, std::size_t{10}, bytes.size() / 2, bytes.size() - 1}) {
    auto cut = parse_octree(std::span(bytes.data(), n), "cut.rbo");
    ASSERT_FALSE(cut);
    EXPECT_NE(cut.error().message.find("cut.rbo"), std::string::npos);
  }
  // Every single flipped byte is caught (by the checksum at least).
  for (std::size_t i = 0; i < bytes.size(); i += 7) {
    auto flipped = bytes;
    flipped[i] ^= 0x40;
    EXPECT_FALSE(parse_octree(flipped, "flip.rbo")) << "byte " << i;
  }
  auto magic = bytes;
  magic[0] = 'X';
  EXPECT_NE(parse_octree(magic, "m.rbo").error().message.find("bad magic"), std::string::npos);
  EXPECT_NE(load_octree("/nonexistent/x.rbo").error().message.find("no such file"), std::string::npos);
}

TEST(OctreeFile, RuleIsKeptAndVersionOneFilesAreRefused) {
  const auto v = test::random_blobs({20, 20, 20}, 4);
  for (SubdivisionRule rule : {SubdivisionRule::Exact, SubdivisionRule::Study}) {
    const Octree t = build_octree(v, AlphaLut::solid8(), {.rule = rule});
    auto back = parse_octree(serialize_octree(t, {}), "r.rbo");
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(back->rule, rule);
    EXPECT_TRUE(back->nodes == t.nodes);
  }
  // A version 1 file (the study's rule, before the rule was stored), checksum made valid.
  auto old = serialize_octree(build_octree(v, AlphaLut::solid8(), {.rule = SubdivisionRule::Study}), {});
  const std::uint32_t one = 1;
  std::memcpy(old.data() + 8, &one, 4);
  const std::uint64_t sum = hash_bytes(old.data(), old.size() - 8);
  std::memcpy(old.data() + old.size() - 8, &sum, 8);
  auto refused = parse_octree(old, "old.rbo");
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("old.rbo: octree format version 1"), std::string::npos) << refused.error().message;
  EXPECT_NE(refused.error().message.find("rebuild"), std::string::npos) << refused.error().message;
  // An unknown rule byte is refused.
  auto bad = serialize_octree(build_octree(v, AlphaLut::solid8(), {}), {});
  bad[8 + 4 + 12 + 4 + 4 + 4 + 1] = 7;
  const std::uint64_t sum2 = hash_bytes(bad.data(), bad.size() - 8);
  std::memcpy(bad.data() + bad.size() - 8, &sum2, 8);
  auto unknown = parse_octree(bad, "bad.rbo");
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("unknown subdivision rule 7"), std::string::npos) << unknown.error().message;
}

}  // namespace
}  // namespace rubble::octree
