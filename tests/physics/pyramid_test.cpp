// Case 2: a 1240-box pyramid (Bullet's 15-layer 3D pyramid of 2 m boxes, laid flush), sleeping
// off, 10 s. Slow (label `slow` too): judged at 120 Hz x 10 iterations, not the world's default
// 240 Hz, because this one 1240-body island costs ~40-80 ms per fixed step on the 2-core test
// machine at 120 Hz (and passes there with margin: top drop 1.4 mm, worst box 2.5 mm, seed 1).

#include "stability_support.hpp"

namespace rubble::test {
namespace {

using namespace rubble::physics;

TEST(StabilityPyramid, Pyramid1240BoxesTenSecondsTopDropUnder1cmNoBoxMovesOver5cm) {
  std::vector<double> top_drop, worst_move;
  // One seed: each costs ~45-90 s here, and the margins are wide (see above).
  for (std::uint64_t seed : {1u}) {
    WorldSettings settings = no_sleep();
    settings.substeps = 2;  // 120 Hz
    PhysicsWorld world(settings);
    world.add_ground_plane(0.0);
    Rng rng(seed);
    const SceneBodies pyramid = build_box_pyramid(world, 15, rng);
    ASSERT_EQ(pyramid.bodies.size(), 1240u);
    run_for(world, 10.0);
    top_drop.push_back(pyramid.start.back().y - world.state(pyramid.bodies.back()).position.y);
    worst_move.push_back(measure_drift(world, pyramid).max_move);
  }
  report("case2.top_drop_max_m", max_of(top_drop), "m");
  report("case2.max_box_move_m", max_of(worst_move), "m");
  EXPECT_LT(max_of(top_drop), 0.01);
  EXPECT_LT(max_of(worst_move), 0.05);
}

}  // namespace
}  // namespace rubble::test
