#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "rubble/core/rng.hpp"
#include "rubble/voxel/edits.hpp"
#include "rubble/voxel/volume_stats.hpp"
#include "test_support.hpp"

namespace rubble::voxel {
namespace {

// The box of voxels that differ between two volumes of the same dims.
template <class T>
DirtyBox diff_box(const DenseVolume<T>& a, const DenseVolume<T>& b) {
  DirtyBox box;
  const glm::ivec3 d = a.dims();
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x)
        if (a.get(x, y, z) != b.get(x, y, z))
          box = box.merged(DirtyBox{{x, y, z}, {x + 1, y + 1, z + 1}});
  return box;
}

TEST(Edits, SetBoxIsClampedAndReportsWhatChanged) {
  auto v = Volume8::create({8, 8, 8}).value();
  const auto before = v.version();
  DirtyBox box = set_box(v, DirtyBox{{-2, 6, 3}, {3, 12, 5}}, std::uint8_t{5});
  EXPECT_EQ(box, (DirtyBox{{0, 6, 3}, {3, 8, 5}}));
  EXPECT_GT(v.version(), before);
  EXPECT_EQ(compute_stats(v).nonzero, 3u * 2 * 2);
  // Setting the same value again changes nothing: empty dirty box, version still bumped.
  const auto again_version = v.version();
  EXPECT_TRUE(set_box(v, DirtyBox{{0, 6, 3}, {3, 8, 5}}, std::uint8_t{5}).empty());
  EXPECT_GT(v.version(), again_version);
  // A box wholly outside touches nothing.
  EXPECT_TRUE(set_box(v, DirtyBox{{9, 9, 9}, {12, 12, 12}}, std::uint8_t{1}).empty());
}

TEST(Edits, CarveSphereDirtyBoxIsExactlyTheChangedVoxels) {
  Rng rng(1234);
  for (int trial = 0; trial < 50; ++trial) {
    auto v = Volume8::create({17, 9, 23}).value();
    set_box(v, DirtyBox{{0, 0, 0}, v.dims()}, std::uint8_t{3});
    const Volume8 before = v;
    const glm::vec3 c(rng.uniform(-4, 21), rng.uniform(-4, 13), rng.uniform(-4, 27));
    const float r = rng.uniform(0.2f, 8.0f);
    const DirtyBox box = carve_sphere(v, c, r);
    EXPECT_EQ(box, diff_box(before, v)) << "trial " << trial;
    // Every voxel inside the sphere is empty, every one outside untouched.
    for (int z = 0; z < 23; ++z)
      for (int y = 0; y < 9; ++y)
        for (int x = 0; x < 17; ++x) {
          const glm::vec3 p = glm::vec3(x, y, z) + 0.5f - c;
          const bool inside = glm::dot(p, p) <= r * r;
          ASSERT_EQ(v.get(x, y, z), inside ? 0 : 3);
        }
  }
}

TEST(Edits, SpheresOnBordersCornersAndOutside) {
  auto v = Volume16::create({5, 5, 5}).value();
  DirtyBox corner = set_sphere(v, glm::vec3(0.0f), 1.0f, std::uint16_t{65535});
  EXPECT_EQ(corner, (DirtyBox{{0, 0, 0}, {1, 1, 1}}));  // only voxel 0's centre is within 1
  EXPECT_EQ(v.get(0, 0, 0), 65535);
  EXPECT_TRUE(set_sphere(v, glm::vec3(50.0f), 3.0f, std::uint16_t{1}).empty());
  EXPECT_TRUE(set_sphere(v, glm::vec3(2.5f), 0.0f, std::uint16_t{1}).empty());
  EXPECT_THROW(set_sphere(v, glm::vec3(NAN), 1.0f, std::uint16_t{1}), test::AssertionFailure);
}

TEST(Edits, ClipAlongAxisEmptiesTheLeadingPercentage) {
  for (Axis axis : {Axis::X, Axis::Y, Axis::Z}) {
    auto v = Volume8::create({12, 20, 40}).value();
    set_box(v, DirtyBox{{0, 0, 0}, v.dims()}, std::uint8_t{1});
    const DirtyBox box = clip_along_axis(v, axis, 25.0f);
    const int a = static_cast<int>(axis);
    EXPECT_EQ(box.min, glm::ivec3(0));
    EXPECT_EQ(box.max[a], v.dims()[a] / 4);
    EXPECT_EQ(compute_stats(v).nonzero, v.voxel_count() * 3 / 4);
    EXPECT_TRUE(clip_along_axis(v, axis, 0.0f).empty());
    clip_along_axis(v, axis, 250.0f);  // clamped to 100 %
    EXPECT_EQ(compute_stats(v).nonzero, 0u);
  }
}

}  // namespace
}  // namespace rubble::voxel
