#include <gtest/gtest.h>

#include "rubble/voxel/dense_volume.hpp"
#include "rubble/voxel/material_volume.hpp"
#include "rubble/voxel/palette.hpp"
#include "rubble/voxel/volume_stats.hpp"
#include "test_support.hpp"

namespace rubble::voxel {
namespace {

TEST(DenseVolume, AnyDimensionsFromOneVoxelToTheAxisLimit) {
  for (glm::ivec3 d : {glm::ivec3(1), glm::ivec3(1, 1, 512), glm::ivec3(255, 3, 7),
                       glm::ivec3(41, 41, 41), glm::ivec3(1024, 1, 1), glm::ivec3(4096, 2, 1)}) {
    auto v = Volume8::create(d);
    ASSERT_TRUE(v) << v.error().message;
    EXPECT_EQ(v->dims(), d);
    EXPECT_EQ(v->voxel_count(), static_cast<std::size_t>(d.x) * d.y * d.z);
  }
  auto v16 = Volume16::create({3, 5, 7}, {0.5f, 1.0f, 2.0f});
  ASSERT_TRUE(v16);
  EXPECT_EQ(v16->spacing(), glm::vec3(0.5f, 1.0f, 2.0f));
}

TEST(DenseVolume, BadDimensionsAreErrorsNotAllocations) {
  auto zero = Volume8::create({0, 4, 4});
  ASSERT_FALSE(zero);
  EXPECT_NE(zero.error().message.find("at least 1"), std::string::npos);
  auto negative = Volume8::create({-1, 4, 4});
  EXPECT_FALSE(negative);
  auto too_long = Volume8::create({4097, 1, 1});
  ASSERT_FALSE(too_long);
  EXPECT_NE(too_long.error().message.find("4096"), std::string::npos);
  // 4096^3 16-bit = 128 GiB: over the memory limit, refused before allocating.
  auto huge = Volume16::create({4096, 4096, 4096});
  ASSERT_FALSE(huge);
  EXPECT_NE(huge.error().message.find("memory limit"), std::string::npos);
  // A product that overflows 32 bits (and, with a big axis limit, 64 bits) is caught too.
  VolumeLimits wide{1 << 30, 1ull << 40};
  auto overflow = Volume8::create({1 << 30, 1 << 30, 1 << 30}, glm::vec3(1.0f), wide);
  EXPECT_FALSE(overflow);
}

TEST(DenseVolume, WritesBumpTheVersionAndIndexingIsXFastest) {
  auto v = Volume8::create({4, 3, 2}).value();
  const auto v0 = v.version();
  v.set(1, 2, 1, 9);
  EXPECT_GT(v.version(), v0);
  EXPECT_EQ(v.data()[v.index(1, 2, 1)], 9);
  EXPECT_EQ(v.index(1, 2, 1), static_cast<std::size_t>(1 + 2 * 4 + 1 * 12));
  const auto v1 = v.version();
  (void)v.mutable_data();
  EXPECT_GT(v.version(), v1);
  EXPECT_THROW(v.set(4, 0, 0, 1), test::AssertionFailure);
  EXPECT_THROW((void)v.get(0, -1, 0), test::AssertionFailure);
}

TEST(VolumeStats, CountsRangeAndDistinctValues) {
  auto v = Volume16::create({10, 10, 10}).value();
  v.set(0, 0, 0, 65535);
  v.set(1, 0, 0, 7);
  v.set(2, 0, 0, 7);
  const VolumeStats s = compute_stats(v);
  EXPECT_EQ(s.voxels, 1000u);
  EXPECT_EQ(s.nonzero, 3u);
  EXPECT_EQ(s.min, 0u);
  EXPECT_EQ(s.max, 65535u);
  EXPECT_EQ(s.distinct_nonzero, 2u);
}

TEST(Palette, MagicaVoxelDefaultMatchesTheSpecification) {
  const Palette p = Palette::magicavoxel_default();
  // Spot checks against the format's published table (0xAABBGGRR there).
  EXPECT_EQ(p.colours[0], (Rgba8{0, 0, 0, 0}));
  EXPECT_EQ(p.colours[1], (Rgba8{0xff, 0xff, 0xff, 0xff}));  // 0xffffffff
  EXPECT_EQ(p.colours[2], (Rgba8{0xff, 0xff, 0xcc, 0xff}));  // 0xffccffff
  EXPECT_EQ(p.colours[7], (Rgba8{0xff, 0xcc, 0xff, 0xff}));  // 0xffffccff
  EXPECT_EQ(p.colours[215], (Rgba8{0x00, 0x00, 0x33, 0xff}));  // 0xff330000
  EXPECT_EQ(p.colours[216], (Rgba8{0x00, 0x00, 0xee, 0xff}));  // 0xffee0000
  EXPECT_EQ(p.colours[226], (Rgba8{0x00, 0xee, 0x00, 0xff}));  // 0xff00ee00
  EXPECT_EQ(p.colours[236], (Rgba8{0xee, 0x00, 0x00, 0xff}));  // 0xff0000ee
  EXPECT_EQ(p.colours[246], (Rgba8{0xee, 0xee, 0xee, 0xff}));  // 0xffeeeeee
  EXPECT_EQ(p.colours[255], (Rgba8{0x11, 0x11, 0x11, 0xff}));  // 0xff111111
}

TEST(MaterialVolume, IndexOutOfPaletteRangeIsNamed) {
  MaterialVolume m{Volume8::create({4, 4, 4}).value(), Palette::magicavoxel_default(), "crate"};
  m.palette.size = 16;
  m.indices.set(1, 2, 3, 15);
  EXPECT_TRUE(m.validate());
  m.indices.set(3, 2, 1, 16);
  auto bad = m.validate();
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("crate: voxel (3,2,1) uses palette index 16"), std::string::npos)
      << bad.error().message;
}

}  // namespace
}  // namespace rubble::voxel
