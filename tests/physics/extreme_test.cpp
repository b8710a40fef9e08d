// Cases 3 (heavy on light), 7 (blast of 300 debris), 8 (216 crates fall asleep), 11 (one
// 250 ms frame) and 12 (a NaN injected into one body).

#include "rubble/physics/simulation.hpp"
#include "stability_support.hpp"

namespace rubble::test {
namespace {

using namespace rubble::physics;

struct RatioResult {
  double penetration = 0.0;  // deepest contact over the last 4 s
  double lateral = 0.0;      // heavy crate's horizontal drift
  double light_min_y = 1e9;  // lowest centre of the light crate
  std::uint64_t non_finite = 0;
};

RatioResult heavy_on_light(double ratio, std::uint64_t seed) {
  PhysicsWorld world(no_sleep());
  world.add_ground_plane(0.0);
  Rng rng(seed);
  const SceneBodies scene = build_heavy_on_light(world, ratio, rng);
  run_for(world, 1.0);
  world.reset_max_penetration();
  RatioResult r;
  for (int i = steps_for(world, 4.0); i > 0; --i) {
    world.step();
    r.light_min_y = std::min(r.light_min_y, world.state(scene.bodies[0]).position.y);
  }
  r.penetration = world.counters().max_penetration_ever_m;
  const glm::dvec3 d = world.state(scene.bodies[1]).position - scene.start[1];
  r.lateral = std::hypot(d.x, d.z);
  r.non_finite = world.counters().frozen_non_finite;
  return r;
}

TEST(StabilityMassRatio, HundredToOneOverlapUnder5mmLateralUnder1cm) {
  std::vector<double> pen, lat;
  for (auto seed : seeds()) {
    const RatioResult r = heavy_on_light(100.0, seed);
    pen.push_back(r.penetration);
    lat.push_back(r.lateral);
  }
  report("case3.100to1.penetration_max_m", max_of(pen), "m");
  report("case3.100to1.lateral_max_m", max_of(lat), "m");
  EXPECT_LT(max_of(pen), 0.005);
  EXPECT_LT(max_of(lat), 0.01);
}

TEST(StabilityMassRatio, ThousandToOneNoNanNothingThroughFloorPenetrationUnder2cm) {
  std::vector<double> pen, low;
  std::uint64_t non_finite = 0;
  for (auto seed : seeds()) {
    const RatioResult r = heavy_on_light(1000.0, seed);
    pen.push_back(r.penetration);
    low.push_back(r.light_min_y);
    non_finite += r.non_finite;
  }
  report("case3.1000to1.penetration_max_m", max_of(pen), "m");
  report("case3.1000to1.light_lowest_centre_m", *std::min_element(low.begin(), low.end()), "m");
  EXPECT_EQ(non_finite, 0u);
  EXPECT_GT(*std::min_element(low.begin(), low.end()), 0.0);  // its centre stays above the floor
  EXPECT_LT(max_of(pen), 0.02);
}

TEST(StabilityMassRatio, ContentAboveTheSupportedRatioIsRefusedWithAMessage) {
  PhysicsWorld world;
  Rng rng(1);
  (void)build_heavy_on_light(world, 1000.0, rng);
  VoxelBodyDesc d;
  d.volume = solid_volume(glm::ivec3(4));
  d.volume.name = "feather";
  d.density = 1.0f;  // 1/100 of the light crate: 100000:1 against the heavy one
  auto h = world.add_voxel_body(std::move(d));
  ASSERT_FALSE(h.ok());
  EXPECT_NE(h.error().message.find("mass ratio"), std::string::npos) << h.error().message;
}

TEST(StabilityBlast, ThreeHundredDebrisNoNanNothingBelowFloorEnergyNeverUpMoreThan1Percent) {
  std::vector<double> gains;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    PhysicsWorld world;
    world.add_ground_plane(0.0);
    Rng rng(seed);
    const SceneBodies scene = build_blast(world, 300, rng);
    const double e0 = world.total_energy();
    double e_max = e0, lowest = 1e9;
    for (int i = steps_for(world, 3.0); i > 0; --i) {
      world.step();
      e_max = std::max(e_max, world.total_energy());
      for (BodyHandle h : scene.bodies) lowest = std::min(lowest, world.state(h).position.y);
    }
    gains.push_back((e_max - e0) / e0);
    EXPECT_EQ(world.counters().frozen_non_finite, 0u);
    EXPECT_EQ(world.counters().frozen_out_of_bounds, 0u);
    EXPECT_GT(lowest, 0.0);
    report("case7.lowest_centre_m", lowest, "m");
    report("case7.tunnel_events", static_cast<double>(world.counters().tunnelling_events), "");
  }
  report("case7.energy_gain_max", max_of(gains), "(fraction of start)");
  EXPECT_LE(max_of(gains), 0.01);
}

TEST(StabilitySleep, TwoHundredSixteenCratesAllAsleepWithin5sNoDriftOnceAsleep) {
  std::vector<double> asleep_at;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    PhysicsWorld world;
    world.add_ground_plane(0.0);
    Rng rng(seed);
    const SceneBodies scene = build_crate_field(world, 216, rng);
    double when = -1.0;
    std::vector<glm::dvec3> at_sleep;
    const int limit = steps_for(world, 5.0);
    for (int i = 1; i <= limit; ++i) {
      world.step();
      if (world.counters().bodies_asleep == 216) {
        when = i * world.settings().step_seconds;
        break;
      }
    }
    asleep_at.push_back(when < 0 ? 1e9 : when);
    ASSERT_GE(when, 0.0) << "seed " << seed << ": " << world.counters().bodies_asleep << " asleep after 5 s";
    for (BodyHandle h : scene.bodies) at_sleep.push_back(world.state(h).position);
    run_for(world, 2.0);
    double drift = 0.0;
    for (std::size_t i = 0; i < scene.bodies.size(); ++i)
      drift = std::max(drift, glm::length(world.state(scene.bodies[i]).position - at_sleep[i]));
    report("case8.drift_after_sleep_m", drift, "m");
    EXPECT_EQ(drift, 0.0);
  }
  report("case8.all_asleep_after_s_max", max_of(asleep_at), "s");
}

TEST(StabilityFrame, One250msFrameIsCappedAndItsTimeDroppedExplicitly) {
  for (OverrunPolicy policy : {OverrunPolicy::DropTime, OverrunPolicy::CatchUp}) {
    SimulationSettings settings;
    settings.world.sleeping = false;
    settings.loop.max_steps_per_frame = 4;
    settings.loop.policy = policy;
    Simulation sim(settings);
    EXPECT_FALSE(sim.has_world());
    sim.world().add_ground_plane(0.0);
    Rng rng(7);
    const SceneBodies stack = build_crate_stack(sim.world(), 10, glm::dvec3(0.0), rng);
    for (int i = 0; i < 60; ++i) EXPECT_EQ(sim.frame(1.0 / 60.0).steps.steps, 1);
    const SimulationFrame long_frame = sim.frame(0.25);
    EXPECT_EQ(long_frame.steps.steps, 4);
    EXPECT_TRUE(long_frame.steps.capped);
    int later_steps = 0;
    for (int i = 0; i < 120; ++i) later_steps += sim.frame(1.0 / 60.0).steps.steps;
    if (policy == OverrunPolicy::DropTime) {
      // 15 steps were due; 4 ran, the other 11 steps' worth of time is dropped and counted.
      EXPECT_NEAR(long_frame.steps.dropped_seconds, 0.25 - 4.0 / 60.0, 1.0 / 60.0);
      EXPECT_EQ(later_steps, 120);
      report("case11.drop.dropped_s", long_frame.steps.dropped_seconds, "s");
    } else {
      // The debt is paid over the next frames, at most 4 steps a frame.
      EXPECT_EQ(long_frame.steps.dropped_seconds, 0.0);
      EXPECT_EQ(later_steps, 120 + 11);
      report("case11.catchup.extra_steps", later_steps - 120, "");
    }
    const Drift d = measure_drift(sim.world(), stack);
    report("case11.stack_max_move_m", d.max_move, "m");
    EXPECT_LT(d.max_move, 0.01);
    EXPECT_EQ(sim.world().counters().frozen_non_finite, 0u);
  }
}

TEST(StabilityMonitors, NanInjectedIntoOneBodyIsCaughtWithinOneStepOthersCarryOn) {
  PhysicsWorld world(no_sleep());
  world.add_ground_plane(0.0);
  Rng rng(3);
  const SceneBodies stack = build_crate_stack(world, 5, glm::dvec3(0.0), rng);
  const SceneBodies field = build_crate_stack(world, 5, glm::dvec3(3.0, 0.0, 0.0), rng);
  run_for(world, 1.0);
  const BodyHandle victim = stack.bodies[2];
  const float nan = std::numeric_limits<float>::quiet_NaN();
  world.set_velocity(victim, glm::vec3(nan, 0.0f, 0.0f), glm::vec3(0.0f));
  const std::uint64_t step_before = world.counters().steps;
  world.step();
  ASSERT_EQ(world.incidents().size(), 1u);
  EXPECT_EQ(world.incidents()[0].body, victim);
  EXPECT_EQ(world.incidents()[0].kind, IncidentKind::NonFinite);
  EXPECT_EQ(world.incidents()[0].step, step_before);
  EXPECT_TRUE(world.state(victim).frozen);
  run_for(world, 2.0);
  for (BodyHandle h : field.bodies) {
    const BodyState s = world.state(h);
    EXPECT_FALSE(s.frozen);
    EXPECT_TRUE(std::isfinite(s.position.x) && std::isfinite(s.position.y));
  }
  // The other stack keeps standing; the crates above the frozen one rest on it.
  EXPECT_LT(measure_drift(world, field).max_move, 0.01);
  EXPECT_EQ(world.counters().frozen_non_finite, 1u);
}

TEST(StabilityMonitors, BodyLeavingTheWorldBoundsIsFrozenAndReported) {
  WorldSettings s;
  s.bounds_half_extent = 50.0;
  PhysicsWorld world(s);
  BoxDesc b;
  b.position = glm::dvec3(0, 10, 0);
  const BodyHandle h = world.add_box(b);
  run_for(world, 5.0);  // falls 120 m with no ground
  EXPECT_TRUE(world.state(h).frozen);
  EXPECT_EQ(world.counters().frozen_out_of_bounds, 1u);
}

}  // namespace
}  // namespace rubble::test
