// The pyramid (OctreeBuilder's sums and alpha ranges per cell, levels 0..L-2) held to a
// per-voxel reference on every cell, on shapes where reduce_level's 4-cells-at-a-time path
// (SSE2, from the bricks) runs beside its per-cell loop: cells whose 8 x children are inside
// the grid, cells at the x edge with one child, rows of cells at the y and z edges.

#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "octree_test_volumes.hpp"
#include "rubble/octree/alpha_reader.hpp"
#include "rubble/octree/full_build.hpp"
#include "rubble/octree/pyramid_builder.hpp"

namespace rubble::octree {
namespace {

// Random values, a third of them 0: ranges that differ from brick to brick.
voxel::Volume8 noise(glm::ivec3 dims, std::uint64_t seed) {
  auto v = voxel::Volume8::create(dims).value();
  Rng rng(seed);
  for (auto& x : v.mutable_data()) x = rng.uniform_int(0, 2) == 0 ? 0 : static_cast<std::uint8_t>(rng.uniform_int(0, 255));
  return v;
}

void expect_pyramid_matches_voxels(const voxel::Volume8& v, const AlphaLut& lut) {
  OctreeBuilder b(v.dims(), BuildSettings{});
  ASSERT_TRUE(b.bricked());
  const VolumeAlphaReader<std::uint8_t> reader(v, lut);
  b.compute_all(reader);
  const glm::ivec3 d = v.dims();
  for (int k = 0; k <= b.max_level() - 2; ++k) {
    const glm::ivec3 n = b.cells_at(k);
    const int size = 1 << (b.max_level() - k);
    const std::size_t cells = static_cast<std::size_t>(n.x) * n.y * n.z;
    std::vector<std::uint64_t> sum(cells, 0);
    std::vector<unsigned> lo(cells, 255), hi(cells, 0);
    for (int z = 0; z < d.z; ++z)
      for (int y = 0; y < d.y; ++y)
        for (int x = 0; x < d.x; ++x) {
          const std::size_t c = (static_cast<std::size_t>(z / size) * n.y + y / size) * n.x + x / size;
          const unsigned a = lut(v.get(x, y, z));
          sum[c] += a;
          lo[c] = std::min(lo[c], a);
          hi[c] = std::max(hi[c], a);
        }
    for (int z = 0; z < n.z; ++z)
      for (int y = 0; y < n.y; ++y)
        for (int x = 0; x < n.x; ++x) {
          const std::size_t c = (static_cast<std::size_t>(z) * n.y + y) * n.x + x;
          const glm::ivec3 end = (glm::ivec3(x, y, z) + 1) * size;
          const bool padded = end.x > d.x || end.y > d.y || end.z > d.z;  // padding: alpha 0
          const unsigned want_lo = padded ? 0u : lo[c];
          ASSERT_EQ(b.cell_sum(k, {x, y, z}), sum[c]) << "level " << k << " cell " << x << "," << y << "," << z;
          ASSERT_EQ(b.cell_range(k, {x, y, z}), want_lo | (hi[c] << 8))
              << "level " << k << " cell " << x << "," << y << "," << z;
        }
  }
}

// Shapes with y and z edges whose rows are: groups of 16 bricks and nothing else (128, 64),
// groups and a tail of 7 or 17 values (one or two SSE2 loads a row: 71, 81), or of 33 (the
// element-wise loop: 97, and 33 with no group at all).
const glm::ivec3 kShapes[] = {glm::ivec3(97, 40, 36), glm::ivec3(128, 12, 9), glm::ivec3(64, 64, 64), glm::ivec3(33, 70, 17),
                              glm::ivec3(81, 21, 19), glm::ivec3(71, 13, 10)};

// The voxel pass's SIMD level for one test, put back after it.
struct SimdLevel {
  explicit SimdLevel(VoxelPassSimd simd) { set_voxel_pass_simd(simd); }
  ~SimdLevel() { set_voxel_pass_simd(VoxelPassSimd::Best); }
};

TEST(OctreePyramid, EveryCellMatchesItsVoxels) {
  const AlphaLut ramp = test::ramp_lut();
  for (const VoxelPassSimd simd : {VoxelPassSimd::Best, VoxelPassSimd::Sse2}) {
    const SimdLevel level(simd);
    for (const glm::ivec3 dims : kShapes) {
      SCOPED_TRACE(testing::Message() << dims.x << "x" << dims.y << "x" << dims.z << (simd == VoxelPassSimd::Sse2 ? " sse2" : ""));
      expect_pyramid_matches_voxels(noise(dims, 7), ramp);
      expect_pyramid_matches_voxels(test::random_blobs(dims, 11), ramp);
      expect_pyramid_matches_voxels(test::random_blobs(dims, 12), AlphaLut::solid8());
    }
  }
}

// A two-valued table whose value 0 is the more opaque (alpha 255 at 0, 51 elsewhere).
AlphaLut inverted_two_valued() {
  auto tf = voxel::TransferFunction::from_points({{0.0f, glm::vec4(1.0f)}, {1.0f, glm::vec4(0.2f)}, {255.0f, glm::vec4(0.2f)}});
  return AlphaLut::from_transfer_function8(tf.value());
}

// The kept voxel bits and sub-cell uniformity, not only sums and ranges: the whole tree is the
// same whichever vector code read the voxels.
TEST(OctreePyramid, TreesDoNotDependOnTheSimdLevel) {
  const AlphaLut ramp = test::ramp_lut();
  for (const glm::ivec3 dims : kShapes) {
    SCOPED_TRACE(testing::Message() << dims.x << "x" << dims.y << "x" << dims.z);
    for (const auto& [v, lut] : {std::pair{noise(dims, 5), ramp}, std::pair{test::random_blobs(dims, 6), ramp},
                                 std::pair{test::random_blobs(dims, 8), AlphaLut::solid8()},
                                 std::pair{test::random_blobs(dims, 9), inverted_two_valued()}}) {
      for (const float threshold : {0.0f, 0.5f}) {
        const BuildSettings settings{-1, threshold, SubdivisionRule::Exact};
        Octree best, sse2;
        {
          const SimdLevel level(VoxelPassSimd::Best);
          best = build_octree(v, lut, settings);
        }
        {
          const SimdLevel level(VoxelPassSimd::Sse2);
          sse2 = build_octree(v, lut, settings);
        }
        EXPECT_EQ(best.nodes, sse2.nodes);
        EXPECT_EQ(best.bricks, sse2.bricks);
        EXPECT_EQ(best.level_begin, sse2.level_begin);
      }
    }
  }
}

}  // namespace
}  // namespace rubble::octree
