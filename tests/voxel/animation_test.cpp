#include <gtest/gtest.h>

#include "rubble/voxel/animation.hpp"
#include "rubble/voxel/edits.hpp"
#include "rubble/voxel/volume_stats.hpp"
#include "test_support.hpp"

namespace rubble::voxel {
namespace {

TEST(Animation, NumberedRawSequenceLoadsInOrderUntilAGap) {
  const auto dir = test::scratch_dir("anim");
  RawFormat f;
  for (int k = 0; k < 5; ++k) {
    auto v = Volume8::create({6, 6, 6}).value();
    set_box(v, DirtyBox{{0, 0, 0}, {k + 1, 1, 1}}, std::uint8_t{1});
    ASSERT_TRUE(save_raw(dir / str("frame_00", k, ".raw"), ScalarVolume(v), f, false));
  }
  ASSERT_TRUE(save_raw(dir / "frame_007.raw", ScalarVolume(Volume8::create({6, 6, 6}).value()), f, false));
  f.dims = {6, 6, 6};
  auto anim = load_raw_sequence(dir / "frame_000.raw", f);
  ASSERT_TRUE(anim) << anim.error().message;
  ASSERT_EQ(anim->frames.size(), 5u);  // stops at the missing frame_005
  for (std::size_t k = 0; k < 5; ++k) EXPECT_EQ(compute_stats(anim->frames[k]).nonzero, k + 1);
  EXPECT_EQ(anim->files[4].filename(), "frame_004.raw");

  auto from_two = load_raw_sequence(dir / "frame_002.raw", f);
  ASSERT_TRUE(from_two);
  EXPECT_EQ(from_two->frames.size(), 3u);

  EXPECT_FALSE(load_raw_sequence(dir / "frame_100.raw", f));
  EXPECT_FALSE(load_raw_sequence(dir / "frames.raw", f));
  VolumeLimits tight{4096, 6 * 6 * 6 * 3};
  auto too_big = load_raw_sequence(dir / "frame_000.raw", f, tight);
  ASSERT_FALSE(too_big);
  EXPECT_NE(too_big.error().message.find("memory limit"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Animation, VoxPackFramesKeepThePalette) {
  auto file = load_vox(test::testdata_dir() / "vox" / "deer.vox");
  ASSERT_TRUE(file) << file.error().message;
  const auto frames = vox_frames(file.value(), "deer");
  ASSERT_EQ(frames.size(), 4u);
  for (const auto& f : frames) {
    EXPECT_EQ(f.palette.colours, file->palette.colours);
    EXPECT_GT(compute_stats(f.indices).nonzero, 0u);
  }
  EXPECT_EQ(frames[2].name, "deer#2");
}

}  // namespace
}  // namespace rubble::voxel
