// The whole frame headless: the demo's objects reach the GPU through their octrees and are
// drawn, edits upload only their dirty boxes, and the picture shows the scene.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <nlohmann/json.hpp>

#include "game.hpp"
#include "gpu_objects.hpp"
#include "test_support.hpp"

namespace rubble::game {
namespace {

// Pixels that differ clearly from the sky colour the game clears to.
double covered_fraction(const render::Image& image) {
  std::size_t covered = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      const int d = std::abs(p[0] - 140) + std::abs(p[1] - 168) + std::abs(p[2] - 199);
      covered += d > 40;
    }
  return static_cast<double>(covered) / (image.width * image.height);
}

TEST(GameRender, TheDemoIsDrawnFromItsOctreesAndEditsUploadDirtyBoxes) {
  auto scene = make_scene("demo", test::testdata_dir());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  GameSettings settings;
  settings.width = 96;
  settings.height = 72;
  auto created = Game::create(std::move(scene).value(), settings);
  ASSERT_TRUE(created.ok()) << created.error().message;
  Game& game = *created.value();
  ASSERT_TRUE(game.has_renderer());
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(game.frame(1.0 / 60.0).ok());
  game.finish_octrees();
  ASSERT_TRUE(game.frame(1.0 / 60.0).ok());
  // Wall, pillar, 3 crates, knight, teapot.
  EXPECT_EQ(game.drawn_objects(), 7u);
  auto before = game.screenshot();
  ASSERT_TRUE(before.ok()) << before.error().message;
  EXPECT_GT(covered_fraction(before.value()), 0.15);

  const nlohmann::json start = game.report_json();
  const auto texture_start = start["gpu_upload"]["texture_bytes"].get<std::uint64_t>();
  for (int i = 0; i < 90; ++i) ASSERT_TRUE(game.frame(1.0 / 60.0).ok());
  game.finish_octrees();
  const nlohmann::json later = game.report_json();
  const auto texture_later = later["gpu_upload"]["texture_bytes"].get<std::uint64_t>();
  ASSERT_GT(later["game"]["damage_events"].get<int>(), 3);
  // Each crater uploads its box, far less than the wall (96 x 48 x 6 bytes) every time.
  const auto edits = later["octrees"]["complete_publications"].get<std::uint64_t>() -
                     start["octrees"]["complete_publications"].get<std::uint64_t>();
  ASSERT_GT(edits, 0u);
  EXPECT_LT(texture_later - texture_start, edits * 96u * 48u * 6u / 4u);
  EXPECT_EQ(later["gpu_timing_method"], "glFinish-fenced CPU time");
  // Edits went up as node ranges, and the GPU holds exactly the published octrees.
  EXPECT_GT(later["gpu_upload"]["octree_range_updates"].get<int>(), 0);
  ASSERT_NE(game.gpu_objects(), nullptr);
  int compared = 0;
  game.gpu_objects()->for_each([&](ObjectId, const GpuObject& o) {
    ASSERT_NE(o.uploaded, nullptr);
    const auto nodes = o.octree.download_nodes(o.uploaded->nodes.size());
    ASSERT_EQ(nodes.size(), o.uploaded->nodes.size());
    EXPECT_EQ(std::memcmp(nodes.data(), o.uploaded->nodes.data(), nodes.size() * sizeof(octree::Node)), 0);
    EXPECT_EQ(o.octree.download_bricks(o.uploaded->bricks.size()), o.uploaded->bricks);
    ++compared;
  });
  EXPECT_GE(compared, 7);
  // And every texture holds its object's voxels as they are now (all builds were finished and
  // published above, so the dirty boxes must have covered every change).
  int textures = 0;
  game.gpu_objects()->for_each([&](ObjectId id, const GpuObject& o) {
    const voxel::MaterialVolume* v = game.objects().volume(id);
    if (v == nullptr) return;
    const auto voxels = v->indices.data();
    const auto gpu = o.volume.download8();
    ASSERT_EQ(gpu.size(), voxels.size());
    EXPECT_TRUE(std::equal(gpu.begin(), gpu.end(), voxels.begin())) << v->name;
    ++textures;
  });
  EXPECT_GE(textures, 7);

  // The collision-shape view draws the merged boxes (green) over the objects.
  auto green_pixels = [](const render::Image& im) {
    int n = 0;
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x) n += im.pixel(x, y)[1] > 200 && im.pixel(x, y)[0] < 90;
    return n;
  };
  const int green_before = green_pixels(game.screenshot().value());
  game.debug_view.collision_shapes = true;
  ASSERT_TRUE(game.frame(1.0 / 60.0).ok());
  EXPECT_GT(green_pixels(game.screenshot().value()), green_before + 50);
  ASSERT_NE(game.costs().series("render.gpu"), nullptr);
}

}  // namespace
}  // namespace rubble::game
