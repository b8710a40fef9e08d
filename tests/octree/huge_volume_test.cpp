// A 1024^3 volume (1 GiB) with three voxels of content: label `slow`, so the sanitizer
// presets, where it takes tens of seconds and gigabytes of shadow memory, leave it out.

#include <gtest/gtest.h>

#include "rubble/octree/full_build.hpp"
#include "rubble/octree/inspect.hpp"

namespace rubble::octree {
namespace {

TEST(OctreeHuge, DeclaredVolumeWithTinyContent) {
  // 1024^3 voxels declared (1 GiB), three voxels of content: the tree stays tiny and the
  // builder's scratch stays small (2 bytes per 4^3 brick).
  auto v = voxel::Volume8::create(glm::ivec3(1024)).value();
  v.set(0, 0, 0, 255);
  v.set(1023, 1023, 1023, 255);
  v.set(511, 600, 17, 128);
  const AlphaLut lut = AlphaLut::from_transfer_function8(voxel::TransferFunction::ramp());
  const Octree t = build_octree(v, lut, {});
  EXPECT_EQ(t.max_level, 10);
  EXPECT_LT(t.nodes.size(), 40u);
  EXPECT_EQ(t.bricks.size(), 3u);
  std::size_t voxels = 0;
  for_each_node(t, [&](const NodeRecord& r) { voxels += r.level == 10 ? 1 : 0; });
  EXPECT_EQ(voxels, 3u);
  EXPECT_LT(t.bytes(), 1024u);
}

}  // namespace
}  // namespace rubble::octree
