// The whole frame headless: the demo's objects reach the GPU through their octrees and are
// drawn, edits upload only their dirty boxes, and the picture shows the scene.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <nlohmann/json.hpp>

#include "runtime/game.hpp"
#include "runtime/gpu_objects.hpp"
#include "scenes/scene_file.hpp"
#include "test_support.hpp"

namespace rubble::runtime {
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
  auto scene = scenes::make_scene("demo", test::testdata_dir());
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

// A building of 12.8 m around the camera's target, under a camera whose planes fit the scene's
// 3 m radius: its far corner lies beyond that far plane. The casters draw the boxes' back
// faces, so a clipped face left a triangle of sky in the building (issue 30). Every caster
// must draw it whole: brute force and the octree caster as the CPU caster (which has no far
// plane) draws it, and the roof's middle is never sky.
TEST(GameRender, AHollowBuildingAroundTheTargetIsDrawnWhole) {
  constexpr const char* kHollow = R"({"name": "hollow", "description": "a hollow building around the target",
    "duration_s": 3, "camera": {"target": [0, 1, 0], "azimuth_deg": 30, "elevation_deg": 30, "distance_m": 25},
    "objects": [{"name": "b", "kind": "wall",
      "source": {"generator": "building", "dims": [256, 128, 256], "wall": 3, "storey": 24},
      "voxel_size_m": 0.05, "position_m": [-12.8, 0, -12.8], "yaw_deg": 0}]})";
  auto scene = scenes::parse_scene(kHollow, "hollow", {test::testdata_dir(), test::testdata_dir()});
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  GameSettings settings;
  settings.width = 160;
  settings.height = 120;
  settings.debug_lines = false;
  auto created = Game::create(std::move(scene).value(), settings);
  ASSERT_TRUE(created.ok()) << created.error().message;
  Game& game = *created.value();
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(game.frame(1.0 / 60.0).ok());
  game.finish_octrees();
  render::Image images[3];
  const Caster casters[3] = {Caster::Cpu, Caster::BruteForce, Caster::Octree};
  for (int i = 0; i < 3; ++i) {
    game.set_caster(casters[i]);
    ASSERT_TRUE(game.redraw().ok());
    auto shot = game.screenshot();
    ASSERT_TRUE(shot.ok());
    images[i] = std::move(shot).value();
  }
  EXPECT_LE(render::compare_images(images[1], images[0]).differing_fraction, 0.0005) << "brute force vs CPU";
  EXPECT_LE(render::compare_images(images[2], images[1]).rmse, 0.5) << "octree vs brute force";
  // The roof's middle, where the sky showed: the centre of the box's top face on screen.
  glm::vec4 roof(0.0f);
  game.gpu_objects()->for_each([&](ObjectId id, const GpuObject& o) {
    const glm::vec3 d(o.volume.dims());
    roof = *game.objects().model(id) * glm::vec4(0.5f * d.x, d.y, 0.5f * d.z, 1.0f);
  });
  const render::Camera& c = game.camera;
  const glm::vec4 clip = c.projection(160.0f / 120.0f) * c.view() * roof;
  const int px = static_cast<int>((clip.x / clip.w * 0.5f + 0.5f) * 160.0f);
  const int py = static_cast<int>((0.5f - clip.y / clip.w * 0.5f) * 120.0f);
  ASSERT_TRUE(px >= 0 && px < 160 && py >= 0 && py < 120);
  for (int i = 0; i < 3; ++i) {
    const std::uint8_t* p = images[i].pixel(px, py);
    EXPECT_GT(std::abs(p[0] - 140) + std::abs(p[1] - 168) + std::abs(p[2] - 199), 40)
        << caster_name(casters[i]) << ": sky at the roof's middle (" << px << ", " << py << ")";
  }
}

}  // namespace
}  // namespace rubble::runtime
