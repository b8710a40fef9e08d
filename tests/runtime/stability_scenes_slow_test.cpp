// The stability suite's pyramid as the shipped scene (assets/scenes/box_pyramid.json), through
// the game's frame loop at the scene's 120 Hz. Labelled `slow` too: 7 s in release here, far
// longer under the sanitizers.

#include "stability_scenes.hpp"

namespace rubble::runtime {
namespace {

TEST(StabilityScenes, BoxPyramidStandsTenSecondsTopDropUnder1cmNoBoxMovesOver5cm) {
  ScenePlay play = play_scene("box_pyramid", 10.0);
  ASSERT_EQ(play.start.size(), 1240u);
  const std::size_t top = play.highest_at_start();
  double worst = 0.0;
  for (std::size_t i = 0; i < play.start.size(); ++i) worst = std::max(worst, glm::length(play.end[i] - play.start[i]));
  test_figure("scene.box_pyramid.top_drop_m", play.sink(top), "m");
  test_figure("scene.box_pyramid.max_box_move_m", worst, "m");
  EXPECT_LT(play.sink(top), 0.01);
  EXPECT_LT(worst, 0.05);
}

}  // namespace
}  // namespace rubble::runtime
