#pragma once
// Plays a shipped scene with no renderer for a while and keeps where each body started and
// ended, for the stability scenes' tests.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "runtime/game.hpp"
#include "test_support.hpp"

namespace rubble::runtime {

struct ScenePlay {
  std::unique_ptr<Game> game;
  std::vector<physics::BodyHandle> bodies;  // the scene's bodies, as loaded
  std::vector<glm::dvec3> start, end;       // their centres of mass before the first frame and at the end

  std::size_t highest_at_start() const {
    std::size_t best = 0;
    for (std::size_t i = 1; i < start.size(); ++i)
      if (start[i].y > start[best].y) best = i;
    return best;
  }
  double horizontal_drift(std::size_t i) const { return std::hypot(end[i].x - start[i].x, end[i].z - start[i].z); }
  double sink(std::size_t i) const { return start[i].y - end[i].y; }
};

inline ScenePlay play_scene(const std::string& name, double seconds) {
  ScenePlay play;
  auto scene = scenes::make_scene(name, test::testdata_dir());
  EXPECT_TRUE(scene.ok()) << scene.error().message;
  if (!scene.ok()) return play;
  GameSettings settings;
  settings.render = false;
  settings.octree_threads = 1;
  auto game = Game::create(std::move(scene).value(), settings);
  EXPECT_TRUE(game.ok()) << game.error().message;
  if (!game.ok()) return play;
  play.game = std::move(game).value();
  physics::PhysicsWorld& w = *play.game->world();
  w.living_bodies(play.bodies);
  for (const physics::BodyHandle h : play.bodies) play.start.push_back(w.state(h).position);
  const int frames = static_cast<int>(std::lround(seconds * 60.0));
  for (int i = 0; i < frames; ++i) EXPECT_TRUE(play.game->frame(1.0 / 60.0).ok());
  for (const physics::BodyHandle h : play.bodies)
    play.end.push_back(w.alive(h) ? w.state(h).position : glm::dvec3(std::nan("")));
  return play;
}

// One line per measured figure, as the stability suite prints them.
inline void test_figure(const char* what, double value, const char* unit) {
  std::printf("[ figure   ] %s = %.6g %s\n", what, value, unit);
  ::testing::Test::RecordProperty(what, std::to_string(value));
}

}  // namespace rubble::runtime
