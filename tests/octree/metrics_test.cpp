// Error per depth and the rotation adaptation's gaps and overlaps.

#include <gtest/gtest.h>

#include "octree_test_volumes.hpp"
#include "rubble/octree/full_build.hpp"
#include "rubble/octree/error_metrics.hpp"
#include "rubble/octree/rotation.hpp"

namespace rubble::octree {
namespace {

TEST(ErrorPerDepth, FallsToZeroAtFullDepth) {
  const AlphaLut lut = AlphaLut::from_transfer_function8(voxel::TransferFunction::ramp());
  const auto v = test::random_blobs({50, 45, 40}, 21);
  const Octree t = build_octree(v, lut, {});
  const auto err = error_per_depth(v, lut, t);
  ASSERT_EQ(err.size(), static_cast<std::size_t>(t.max_level) + 1);
  EXPECT_NEAR(err.back().alpha_mae, 0.0, 1e-12);
  EXPECT_EQ(err.back().misclassified_fraction, 0.0);
  EXPECT_GT(err.front().alpha_mae, 0.0);
  for (std::size_t d = 1; d < err.size(); ++d) {
    EXPECT_GE(err[d].alpha_mae, 0.0);
    EXPECT_LE(err[d].misclassified_fraction, 1.0);
  }
  EXPECT_LT(err[err.size() - 2].alpha_mae, err.front().alpha_mae);
}

TEST(ErrorPerDepth, UniformVolumeHasNoErrorAtAnyDepth) {
  const AlphaLut lut = AlphaLut::solid8();
  const auto v = test::filled({32, 32, 32}, 7);
  const auto err = error_per_depth(v, lut, build_octree(v, lut, {}));
  for (const DepthError& e : err) {
    EXPECT_NEAR(e.alpha_mae, 0.0, 1e-12) << e.depth;
    EXPECT_EQ(e.misclassified_fraction, 0.0);
  }
}

TEST(Rotation, ZeroAngleIsExactAndLargerAnglesLeaveGapsAndOverlaps) {
  const AlphaLut lut = AlphaLut::solid8();
  auto v = voxel::Volume8::create({40, 40, 40}).value();
  voxel::set_sphere(v, glm::vec3(20), 14.0f, std::uint8_t{1});
  voxel::set_box(v, voxel::DirtyBox{{5, 5, 5}, {35, 12, 35}}, std::uint8_t{2});
  const RotationError zero = measure_rotation(v, lut, {}, 0.0f);
  EXPECT_EQ(zero.gap_fraction, 0.0);
  EXPECT_EQ(zero.overlap_fraction, 0.0);
  const RotationError r30 = measure_rotation(v, lut, {}, 30.0f);
  EXPECT_GT(r30.gap_fraction + r30.overlap_fraction, 0.01);
  EXPECT_LT(r30.gap_fraction, 1.0);
  const RotationError r90 = measure_rotation(v, lut, {}, 90.0f);
  // A quarter turn maps the grid onto itself: the rotated cubes tile again.
  EXPECT_LT(r90.gap_fraction, r30.gap_fraction);
  EXPECT_GT(r30.leaves, 0u);
}

}  // namespace
}  // namespace rubble::octree
