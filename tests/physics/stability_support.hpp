#pragma once
// Helpers of the stability suite: run a world for a while, worst cases over seeds, printing
// the figures each case measured (ctest shows them with --output-on-failure or -V).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "rubble/physics/physics_world.hpp"
#include "rubble/physics/scenarios.hpp"

namespace rubble::test {

inline int steps_for(const physics::PhysicsWorld& world, double seconds) {
  return static_cast<int>(std::lround(seconds / world.settings().step_seconds));
}

inline void run_for(physics::PhysicsWorld& world, double seconds) {
  for (int i = steps_for(world, seconds); i > 0; --i) world.step();
}

inline double max_of(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

// One line per measured figure, so the report can quote what the suite saw.
inline void report(const char* what, double value, const char* unit) {
  std::printf("[ figure   ] %s = %.6g %s\n", what, value, unit);
  ::testing::Test::RecordProperty(what, std::to_string(value));
}

inline physics::WorldSettings no_sleep() {
  physics::WorldSettings s;
  s.sleeping = false;
  return s;
}

inline const std::vector<std::uint64_t>& seeds() {
  static const std::vector<std::uint64_t> s{1, 2, 3, 4, 5};
  return s;
}

}  // namespace rubble::test
