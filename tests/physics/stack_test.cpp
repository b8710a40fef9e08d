// Cases 1, 10 (stack of crates, at the origin and far from it) and 9 (a single resting voxel).

#include <glm/gtc/quaternion.hpp>

#include "stability_support.hpp"

namespace rubble::test {
namespace {

using namespace rubble::physics;

struct StackResult {
  double top_drift = 0.0;
  double top_sink = 0.0;
};

// The top crate's drift and sink after 10 s, sleeping off, with the stack built at `base`.
StackResult run_stack(std::uint64_t seed, glm::dvec3 base, bool rebase) {
  WorldSettings s = no_sleep();
  if (!rebase) s.rebase_distance = 0.0;
  PhysicsWorld world(s);
  world.set_focus(base);  // the game sets this to the camera; here the stack is the action
  world.add_ground_plane(base.y);
  Rng rng(seed);
  const SceneBodies stack = build_crate_stack(world, 10, base, rng);
  run_for(world, 10.0);
  const glm::dvec3 d = world.state(stack.bodies.back()).position - stack.start.back();
  return {std::hypot(d.x, d.z), -d.y};
}

TEST(StabilityStack, TenCratesTenSecondsDriftUnder1cmSinkUnder2mm) {
  std::vector<double> drift, sink;
  for (auto seed : seeds()) {
    const StackResult r = run_stack(seed, glm::dvec3(0.0), true);
    drift.push_back(r.top_drift);
    sink.push_back(r.top_sink);
  }
  report("case1.top_drift_max_m", max_of(drift), "m");
  report("case1.top_sink_max_m", max_of(sink), "m");
  EXPECT_LT(max_of(drift), 0.01);
  EXPECT_LT(max_of(sink), 0.002);
}

TEST(StabilityStack, FarFromOriginWithin2xOfOriginResult) {
  std::vector<double> origin_drift, origin_sink;
  for (auto seed : seeds()) {
    const StackResult r = run_stack(seed, glm::dvec3(0.0), true);
    origin_drift.push_back(r.top_drift);
    origin_sink.push_back(r.top_sink);
  }
  for (double distance : {2000.0, 100000.0}) {
    std::vector<double> drift, sink;
    for (auto seed : seeds()) {
      const StackResult r = run_stack(seed, glm::dvec3(distance, 0.0, distance * 0.5), true);
      drift.push_back(r.top_drift);
      sink.push_back(r.top_sink);
    }
    const std::string tag = "case10." + std::to_string(static_cast<int>(distance)) + "m";
    report((tag + ".top_drift_max_m").c_str(), max_of(drift), "m");
    report((tag + ".top_sink_max_m").c_str(), max_of(sink), "m");
    // Within 2x of the origin's figure (a floor of 0.1 mm keeps the ratio meaningful when the
    // origin result is close to zero).
    EXPECT_LE(max_of(drift), 2.0 * std::max(max_of(origin_drift), 1e-4));
    EXPECT_LE(max_of(sink), 2.0 * std::max(max_of(origin_sink), 1e-4));
  }
  // Without rebasing, for the record (single-precision Bullet: ~8 mm spacing at 100 km).
  const StackResult raw = run_stack(1, glm::dvec3(100000.0, 0.0, 50000.0), false);
  report("case10.100000m_no_rebase.top_drift_m", raw.top_drift, "m");
  report("case10.100000m_no_rebase.top_sink_m", raw.top_sink, "m");
}

// Largest distance from the mean position over `seconds` after a 1 s settle.
double voxel_jitter(double slope_degrees, std::uint64_t seed) {
  PhysicsWorld world(no_sleep());
  const double a = slope_degrees * 3.14159265358979 / 180.0;
  const glm::dquat tilt = glm::angleAxis(a, glm::dvec3(0, 0, 1));
  BoxDesc ground;
  ground.half_extents = glm::vec3(5.0f, 0.5f, 5.0f);
  ground.mass = 0.0f;
  ground.orientation = tilt;
  ground.position = tilt * glm::dvec3(0, -0.5, 0);
  world.add_box(ground);
  Rng rng(seed);
  VoxelBodyDesc d;
  d.volume = solid_volume(glm::ivec3(1));
  d.voxel_size = 0.1f;
  d.density = 1000.0f;
  const glm::dvec3 offset(rng.uniform(-0.5f, 0.5f), 0.0, rng.uniform(-0.5f, 0.5f));
  d.orientation = tilt;
  d.position = tilt * (offset + glm::dvec3(-0.05, 0.0, -0.05));
  auto h = world.add_voxel_body(std::move(d));
  EXPECT_TRUE(h.ok());
  run_for(world, 1.0);
  std::vector<glm::dvec3> track;
  for (int i = steps_for(world, 5.0); i > 0; --i) {
    world.step();
    track.push_back(world.state(h.value()).position);
  }
  glm::dvec3 mean(0.0);
  for (const auto& p : track) mean += p;
  mean /= static_cast<double>(track.size());
  double worst = 0.0;
  for (const auto& p : track) worst = std::max(worst, glm::length(p - mean));
  return worst;
}

TEST(StabilityResting, SingleVoxelOnFlatAndSlopeJitterUnder1mm) {
  for (double slope : {0.0, 10.0}) {
    std::vector<double> jitter;
    for (auto seed : seeds()) jitter.push_back(voxel_jitter(slope, seed));
    report(slope == 0.0 ? "case9.flat_jitter_max_m" : "case9.slope10_jitter_max_m", max_of(jitter), "m");
    EXPECT_LT(max_of(jitter), 0.001);
  }
}

}  // namespace
}  // namespace rubble::test
