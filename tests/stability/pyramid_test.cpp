// Case 2: Bullet's 1240-box pyramid, sleeping off, 10 s. Slow (label `slow` too).

#include "stability_support.hpp"

namespace rubble::test {
namespace {

using namespace rubble::physics;

TEST(StabilityPyramid, Pyramid1240BoxesTenSecondsTopDropUnder1cmNoBoxMovesOver5cm) {
  std::vector<double> top_drop, worst_move;
  for (std::uint64_t seed : {1u, 2u}) {
    PhysicsWorld world(no_sleep());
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
