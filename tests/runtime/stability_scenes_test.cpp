// The stability suite's named scenarios as the shipped scenes a person can play
// (assets/scenes/{crate_stack,heavy_on_light,blast,box_pyramid}.json), run through the game's
// own frame loop, judged by the suite's criteria (tests/physics). The pyramid is in the slow
// binary (stability_scenes_slow_test.cpp).

#include "stability_scenes.hpp"

namespace rubble::runtime {
namespace {

TEST(StabilityScenes, CrateStackStandsTenSecondsTopDriftUnder1cmSinkUnder2mm) {
  ScenePlay play = play_scene("crate_stack", 10.0);
  EXPECT_EQ(play.start.size(), 10u);
  const std::size_t top = play.highest_at_start();
  test_figure("scene.crate_stack.top_drift_m", play.horizontal_drift(top), "m");
  test_figure("scene.crate_stack.top_sink_m", play.sink(top), "m");
  EXPECT_LT(play.horizontal_drift(top), 0.01);
  EXPECT_LT(play.sink(top), 0.002);
}

TEST(StabilityScenes, HeavyOnLightFourSecondsLateralUnder1cm) {
  ScenePlay play = play_scene("heavy_on_light", 4.0);
  ASSERT_EQ(play.start.size(), 2u);
  const std::size_t heavy = play.highest_at_start();
  test_figure("scene.heavy_on_light.lateral_m", play.horizontal_drift(heavy), "m");
  EXPECT_LT(play.horizontal_drift(heavy), 0.01);
  // Resting on the light crate, not sunk into it (its top at 0.4 m, its centre 0.2 m above).
  EXPECT_GT(play.end[heavy].y, 0.6 - 0.005);
}

TEST(StabilityScenes, BlastThreeSecondsNoNanNothingBelowTheFloor) {
  ScenePlay play = play_scene("blast", 3.0);
  EXPECT_EQ(play.start.size(), 300u);
  const physics::StabilityCounters& c = play.game->world()->counters();
  EXPECT_EQ(c.frozen_non_finite, 0u);
  EXPECT_EQ(c.frozen_out_of_bounds, 0u);
  double lowest = 1e9;
  for (const glm::dvec3& p : play.end) lowest = std::min(lowest, p.y);
  test_figure("scene.blast.lowest_centre_m", lowest, "m");
  EXPECT_GT(lowest, 0.0);
}

}  // namespace
}  // namespace rubble::runtime
