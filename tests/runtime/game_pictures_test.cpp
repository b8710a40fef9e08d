// Every shipped scene, played to the end of its scripted session (its shots, blasts, carves and
// camera moves), drawn by each of the game's casters (play --renderer): the octree caster and
// the CPU caster must draw what brute force draws. A slow suite (about a minute of play).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>

#include "runtime/game.hpp"
#include "runtime/renderer.hpp"
#include "rubble/render/image.hpp"
#include "test_support.hpp"

namespace rubble::runtime {
namespace {

// The game's state at the end of `scene`'s session, its octrees complete, drawn by `caster`.
render::Image draw_by(Game& game, Caster caster) {
  game.set_caster(caster);
  EXPECT_TRUE(game.redraw().ok()) << caster_name(caster);
  auto image = game.screenshot();
  EXPECT_TRUE(image.ok());
  return image.ok() ? std::move(image).value() : render::Image{};
}

TEST(GamePictures, EveryShippedSceneEndsAsBruteForceDrawsIt) {
  const auto scenes = scenes::scene_list();
  ASSERT_GE(scenes.size(), 10u);
  for (const scenes::SceneInfo& info : scenes) {
    auto scene = scenes::make_scene(info.name, test::testdata_dir());
    ASSERT_TRUE(scene.ok()) << info.name << ": " << scene.error().message;
    const int frames = static_cast<int>(std::lround(scene.value().duration_s * 60.0));
    GameSettings settings;
    settings.width = 160;
    settings.height = 120;
    settings.debug_lines = false;  // the CPU caster writes no depth: lines would cover it
    auto created = Game::create(std::move(scene).value(), settings);
    ASSERT_TRUE(created.ok()) << info.name << ": " << created.error().message;
    Game& game = *created.value();
    for (int i = 0; i < frames; ++i) ASSERT_TRUE(game.frame(1.0 / 60.0).ok()) << info.name << " frame " << i;
    game.finish_octrees();
    const render::Image brute = draw_by(game, Caster::BruteForce);
    const render::Image octree = draw_by(game, Caster::Octree);
    const render::Image cpu = draw_by(game, Caster::Cpu);
    const double octree_rmse = render::compare_images(octree, brute).rmse;
    const render::ImageDifference cpu_diff = render::compare_images(cpu, brute);
    const double cpu_rmse = cpu_diff.rmse;
    std::printf("%-16s %4d frames, %3zu objects drawn: octree vs brute force RMSE %.3f, cpu vs brute force %.3f\n",
                info.name.c_str(), frames, game.drawn_objects(), octree_rmse, cpu_rmse);
    if (octree_rmse > 0.5 || cpu_rmse > 1.0 || cpu_diff.differing_fraction > 0.0005) {
      // The pictures, to look at.
      const auto dir = std::filesystem::temp_directory_path() / ("rubble_game_pictures_" + info.name);
      std::filesystem::create_directories(dir);
      for (const auto& [name, image] : {std::pair{"bruteforce", &brute}, {"octree", &octree}, {"cpu", &cpu}})
        EXPECT_TRUE(render::write_png(dir / (std::string(name) + ".png"), *image).ok());
      std::printf("  the three pictures are in %s\n", dir.string().c_str());
    }
    EXPECT_GT(game.drawn_objects(), 0u) << info.name;
    EXPECT_LE(octree_rmse, 0.5) << info.name << ": the octree caster against brute force";
    // The CPU caster is another implementation of the walk in other floating-point operations:
    // a ray that grazes a voxel's edge may fall on the other side of it. Seen on the demo: 3 of
    // 19,200 pixels (RMSE 0.53); a caster that draws anything else differs in far more.
    EXPECT_LE(cpu_diff.differing_fraction, 0.0005) << info.name << ": the CPU caster against brute force";
    EXPECT_LE(cpu_rmse, 1.0) << info.name << ": the CPU caster against brute force";
  }
}

}  // namespace
}  // namespace rubble::runtime
