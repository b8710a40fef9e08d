// The pieces of `rubble play` a person drives: the input script a UI test plays, the
// first-person camera, the debris particles and the player's tools on the demo scene (no
// renderer: the tools act on the physics world and the damage path, which is what they change).
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "runtime/debris_particles.hpp"
#include "runtime/first_person.hpp"
#include "runtime/game.hpp"
#include "cli/input_script.hpp"
#include "runtime/object_inspection.hpp"
#include "runtime/player_tools.hpp"
#include "test_support.hpp"

namespace rubble::runtime {
namespace {

using Kind = cli::ScriptedInput::Kind;

TEST(InputScript, ParsesEveryEventIntoFrameOrder) {
  auto s = cli::parse_input_script(
      "# a comment\n"
      "30 key Left_Ctrl down\n"
      "10 press W\n"
      "12 look 40 -10   # mouse look\n"
      "20 click left 400 300\n"
      "25 click right\n"
      "40 drag left 0 0 40 80\n"
      "50 wheel -2\n"
      "55 text hello\n"
      "60 screenshot a.png\n"
      "65 resize 640 400\n"
      "70 quit\n",
      "t.txt");
  ASSERT_TRUE(s.ok()) << s.error().message;
  const auto& e = s.value().events;
  ASSERT_FALSE(e.empty());
  for (std::size_t i = 1; i < e.size(); ++i) EXPECT_LE(e[i - 1].frame, e[i].frame);
  EXPECT_EQ(e[0].kind, Kind::KeyDown);  // press W at 10: down at 10, up at 11
  EXPECT_EQ(e[0].name, "W");
  EXPECT_EQ(e[1].kind, Kind::KeyUp);
  EXPECT_EQ(e[1].frame, 11u);
  EXPECT_EQ(e[2].kind, Kind::Look);
  EXPECT_EQ(e[2].y, -10);
  auto find = [&](Kind k, std::uint64_t frame) {
    for (const cli::ScriptedInput& in : e)
      if (in.kind == k && in.frame == frame) return &in;
    return static_cast<const cli::ScriptedInput*>(nullptr);
  };
  ASSERT_NE(find(Kind::KeyDown, 30), nullptr);
  EXPECT_EQ(find(Kind::KeyDown, 30)->name, "Left Ctrl");  // '_' is a space
  ASSERT_NE(find(Kind::Move, 20), nullptr);               // a click with a position moves there first
  EXPECT_EQ(find(Kind::ButtonDown, 25)->x, -1);           // without one: where the pointer is
  EXPECT_EQ(find(Kind::Move, 20)->x, 400);
  EXPECT_NE(find(Kind::Move, 44), nullptr);  // the drag ends at its second point, then releases
  EXPECT_EQ(find(Kind::Move, 44)->y, 80);
  EXPECT_NE(find(Kind::ButtonUp, 45), nullptr);
  EXPECT_EQ(find(Kind::Wheel, 50)->y, -2);
  EXPECT_EQ(find(Kind::Screenshot, 60)->name, "a.png");
  EXPECT_EQ(find(Kind::Resize, 65)->y, 400);
  EXPECT_EQ(s.value().last_frame(), 70u);
}

TEST(InputScript, RefusesBadLinesNamingTheLine) {
  struct Bad {
    const char* text;
    const char* says;
  };
  for (const Bad& b : {Bad{"x key W down", "t.txt:1: a line starts with its frame"},
                       Bad{"\n5 jump", "t.txt:2: unknown event 'jump'"},
                       Bad{"5 key W sideways", "down or up"},
                       Bad{"5 look 1", "takes 2 values"},
                       Bad{"5 move -3 4", "not a whole number in [0, 16384]"},
                       Bad{"5 click thumb 1 2", "left, right or middle"},
                       Bad{"5 wheel 1000", "[-100, 100]"},
                       Bad{"5 screenshot ../x.png", "without a folder"},
                       Bad{"5 screenshot shot.jpg", "ending in .png"},
                       Bad{"99999999999 quit", "a whole number in [0, 10000000]"},
                       Bad{"5 quit now", "takes no values"},
                       Bad{"5 resize 10 10", "[64, 8192]"},
                       Bad{"5", "names no event"}}) {
    auto s = cli::parse_input_script(b.text, "t.txt");
    ASSERT_FALSE(s.ok()) << b.text;
    EXPECT_NE(s.error().message.find(b.says), std::string::npos) << b.text << " -> " << s.error().message;
  }
}

TEST(FirstPersonCamera, WalksWhereItLooksJumpsAndLands) {
  render::Camera orbit = render::Camera::orbit({0.0f, 1.0f, 0.0f}, 3.0f, 0.0f, 20.0f, 6.0f);
  FirstPersonCamera fp = FirstPersonCamera::from(orbit);
  EXPECT_FLOAT_EQ(fp.feet.y, 0.0f);
  EXPECT_NEAR(fp.yaw_degrees, 0.0f, 1e-3f);  // the orbit looked along -z from +z
  const glm::vec3 to_target = glm::normalize(glm::vec3(0.0f, 1.0f, 0.0f) - fp.eye());
  EXPECT_GT(glm::dot(fp.forward(), to_target), 0.9999f);
  MoveKeys keys;
  keys.forward = true;
  const float z0 = fp.feet.z;
  for (int i = 0; i < 60; ++i) fp.step(1.0 / 60.0, keys);
  EXPECT_NEAR(fp.feet.z, z0 - FirstPersonCamera::kWalkSpeed, 0.01f);  // one second forward
  keys = {};
  keys.jump = true;
  fp.step(1.0 / 60.0, keys);
  keys.jump = false;
  float top = 0.0f;
  int airborne = 0;
  for (int i = 0; i < 120; ++i, ++airborne) {
    fp.step(1.0 / 60.0, keys);
    top = std::max(top, fp.feet.y);
    if (fp.on_ground()) break;
  }
  EXPECT_NEAR(top, 4.5f * 4.5f / (2.0f * 9.81f), 0.05f);  // v^2 / 2g
  EXPECT_TRUE(fp.on_ground());
  EXPECT_GT(airborne, 40);
  fp.look(0.0f, -10000.0f);  // far past straight up: held at 89
  EXPECT_FLOAT_EQ(fp.pitch_degrees, 89.0f);
  keys.crouch = true;
  fp.step(1.0 / 60.0, keys);
  EXPECT_FLOAT_EQ(fp.eye().y, FirstPersonCamera::kCrouchHeight);
}

TEST(DebrisParticles, FlyFallSettleExpireAndStayUnderTheCap) {
  DebrisParticles d;
  physics::DebrisPiece p;
  p.position = {0.0, 1.0, 0.0};
  p.voxels = 4;
  p.colour = 0xff0000ffu;
  d.spawn({&p, 1}, 0.0);
  EXPECT_EQ(d.stats().live, 4u);
  for (int i = 1; i <= 60; ++i) d.step(1.0 / 60.0, i / 60.0);
  EXPECT_EQ(d.stats().live, 4u);  // still there after a second
  for (int i = 61; i <= 180; ++i) d.step(1.0 / 60.0, i / 60.0);
  EXPECT_EQ(d.stats().live, 0u);  // gone after their 2.5 s
  std::vector<physics::DebrisPiece> many(1000, p);
  d.spawn(many, 3.0);
  EXPECT_EQ(d.stats().live, DebrisParticles::kCap);
  EXPECT_EQ(d.stats().spawned, 4u + 4000u);
  EXPECT_EQ(d.stats().capped, 4000u - DebrisParticles::kCap);
}

// The demo scene without a renderer, its script off as when a person plays.
std::unique_ptr<Game> demo_game() {
  auto scene = scenes::make_scene("demo", test::testdata_dir());
  EXPECT_TRUE(scene.ok()) << scene.error().message;
  GameSettings s;
  s.render = false;
  s.octree_threads = 1;
  s.scripted_events = false;
  auto game = Game::create(std::move(scene).value(), s);
  EXPECT_TRUE(game.ok()) << game.error().message;
  return std::move(game).value();
}

render::Ray ray_to(glm::vec3 from, glm::vec3 to) { return {from, glm::normalize(to - from)}; }

void run_frames(Game& g, PlayerTools& tools, const render::Ray& view, int n) {
  for (int i = 0; i < n; ++i) {
    tools.update(g, view);
    ASSERT_TRUE(g.frame(1.0 / 60.0).ok());
  }
}

TEST(PlayerTools, EachToolChangesTheSceneThroughTheDamagePath) {
  auto game = demo_game();
  Game& g = *game;
  PlayerTools tools;
  const glm::vec3 eye(0.0f, 1.2f, 4.0f);
  const render::Ray at_wall = ray_to(eye, {0.0f, 1.2f, 0.0f});  // the brick wall across x -2.4..2.4

  run_frames(g, tools, at_wall, 5);
  EXPECT_EQ(g.counters().shots, 0u) << "the scene's scripted shots must stay off";

  // Gun: the wheel sets the crater, a click fires.
  const float r0 = g.shot_radius();
  tools.adjust(g, 2);
  EXPECT_NEAR(g.shot_radius(), r0 * 1.15f * 1.15f, 1e-4f);
  tools.primary(g, at_wall, true);
  run_frames(g, tools, at_wall, 20);
  EXPECT_EQ(g.counters().shots, 1u);
  EXPECT_GE(g.counters().damage_events, 1u);

  // Carve brush: held for 30 frames it digs every kBrushEveryFrames.
  tools.tool = PlayerTool::Brush;
  const render::Ray lower = ray_to(eye, {1.0f, 0.6f, 0.0f});
  tools.primary(g, lower, true);
  for (int i = 1; i < 30; ++i) {
    tools.primary(g, lower, false);
    run_frames(g, tools, lower, 1);
  }
  EXPECT_EQ(tools.counters().brush_carves, 5u);
  EXPECT_EQ(g.counters().carves, 5u);

  // Grenade: thrown, then a blast once its fuse has run.
  tools.tool = PlayerTool::Grenade;
  tools.primary(g, ray_to(eye, {-1.0f, 1.5f, 0.0f}), true);
  EXPECT_EQ(tools.grenades_live(), 1u);
  run_frames(g, tools, at_wall, static_cast<int>(PlayerTools::kFuseS * 60.0) - 5);
  EXPECT_EQ(g.counters().blasts, 0u) << "exploded before its fuse ran out";
  run_frames(g, tools, at_wall, 10);
  EXPECT_EQ(g.counters().blasts, 1u);
  EXPECT_EQ(tools.grenades_live(), 0u);

  // Grab: the top crate of the stack (crates at x -3.6..-2.8, z 0.9..1.7) is picked up, carried
  // in front of the eye and thrown along the view.
  tools.tool = PlayerTool::Grab;
  const glm::vec3 side_eye(-3.2f, 2.0f, 4.5f);
  const render::Ray at_crate = ray_to(side_eye, {-3.2f, 2.0f, 1.3f});
  tools.primary(g, at_crate, true);
  ASSERT_TRUE(tools.holding()) << "the ray to the top crate found nothing to grab";
  const render::Ray carry{side_eye, glm::vec3(0.0f, 0.0f, -1.0f)};
  run_frames(g, tools, carry, 60);
  EXPECT_TRUE(tools.holding());
  tools.primary(g, carry, true);  // the second click throws
  EXPECT_FALSE(tools.holding());
  EXPECT_EQ(tools.counters().grabs, 1u);
  EXPECT_EQ(tools.counters().throws, 1u);
  const nlohmann::json j = tools.to_json(g);
  EXPECT_EQ(j["tool"], "grab");
  EXPECT_EQ(j["grenades_exploded"], 1);

  // A wall cannot be grabbed.
  PlayerTools other;
  other.tool = PlayerTool::Grab;
  other.primary(g, ray_to(eye, {2.0f, 1.8f, 0.0f}), true);
  EXPECT_FALSE(other.holding());
}

// The inspector on the wall the eye looks at: its voxels counted once and kept while the wall
// does not change, counted again after a shot changes it.
TEST(ObjectInspection, CountsAnObjectsVoxelsAgainOnlyAfterItChanged) {
  auto game = demo_game();
  Game& g = *game;
  PlayerTools tools;
  const glm::vec3 eye(0.0f, 1.2f, 4.0f);
  const render::Ray at_wall = ray_to(eye, {0.0f, 1.2f, 0.0f});
  // Inspected beside the shot's crater, so that the ray meets the wall after the shot too.
  const render::Ray beside = ray_to(eye, {1.0f, 1.2f, 0.0f});
  run_frames(g, tools, at_wall, 30);
  InspectionCache cache;
  const auto first = inspect_at(g, beside.origin, beside.direction, 100.0f, &cache);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->kind, "wall");
  EXPECT_GT(first->voxels, 0u);
  EXPECT_LT(first->voxels, static_cast<std::uint64_t>(first->dims.x) * first->dims.y * first->dims.z + 1);
  EXPECT_GT(first->collision_boxes, 0u);
  EXPECT_TRUE(first->has_octree);
  EXPECT_EQ(cache.voxels, first->voxels);
  // The cache is what answers while the version stands (a stale count would show here).
  cache.voxels = 7;
  EXPECT_EQ(inspect_at(g, beside.origin, beside.direction, 100.0f, &cache)->voxels, 7u);
  tools.primary(g, at_wall, true);
  run_frames(g, tools, at_wall, 30);
  const auto after = inspect_at(g, beside.origin, beside.direction, 100.0f, &cache);
  ASSERT_TRUE(after.has_value());
  EXPECT_GT(after->volume_version, first->volume_version);
  EXPECT_LT(after->voxels, first->voxels);  // the crater
  EXPECT_EQ(after->voxels, inspect_at(g, beside.origin, beside.direction, 100.0f)->voxels);
}

}  // namespace
}  // namespace rubble::runtime
