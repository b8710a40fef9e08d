// `rubble play --window` under Xvfb, driven by a scripted input sequence (no human): every
// tool, walking and jumping, slow motion, pause, the orbit camera and a restart; the state
// each changed is checked in cost.json's "window" and the screenshots must show a scene.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "rubble/render/image.hpp"
#include "test_support.hpp"
#include "xvfb_run.hpp"

namespace rubble {
namespace {

namespace fs = std::filesystem;

// A picture of a scene, not a blank: in the middle of the image (clear of the HUD and the
// panels), at least three colours that each cover 0.5 % of it.
void expect_a_scene(const fs::path& png) {
  auto im = render::read_png(png);
  ASSERT_TRUE(im.ok()) << png << ": " << im.error().message;
  const render::Image& i = im.value();
  std::map<std::uint32_t, int> counts;
  int pixels = 0;
  for (int y = i.height * 3 / 10; y < i.height * 8 / 10; ++y)
    for (int x = i.width / 10; x < i.width * 9 / 10; ++x, ++pixels) {
      const std::uint8_t* p = &i.rgba[(static_cast<std::size_t>(y) * i.width + x) * 4];
      ++counts[std::uint32_t(p[0] >> 4) | std::uint32_t(p[1] >> 4) << 4 | std::uint32_t(p[2] >> 4) << 8];
    }
  int common = 0;
  for (const auto& [colour, n] : counts) common += n * 200 >= pixels;
  EXPECT_GE(common, 3) << png << " looks blank (" << counts.size() << " colours in the middle)";
}

TEST(PlayWindow, EveryToolWalkingPauseAndRestartUnderXvfb) {
  if (!test::xvfb_available()) GTEST_SKIP() << "xvfb-run is not installed";
  const fs::path dir = test::scratch_dir("play-window");
  const fs::path out = dir / "out";
  const CommandRun run = test::run_under_xvfb("'" RUBBLE_BINARY "' play --window --scene demo --threads 1 "
                                                 "--input-script tests/modes/scripts/play_every_tool.txt --out '" +
                                                 out.string() + "'");
  const std::string& output = run.output;
  ASSERT_EQ(run.exit_code, 0) << output;
  std::ifstream in(out / "cost.json");
  ASSERT_TRUE(in) << output;
  const nlohmann::json j = nlohmann::json::parse(in);
  const nlohmann::json& w = j["window"];
  const nlohmann::json& tools = w["tools"];
  EXPECT_EQ(tools["grabs"], 1) << w.dump(1);
  EXPECT_EQ(tools["throws"], 1) << w.dump(1);
  EXPECT_EQ(tools["shots"], 2) << w.dump(1);
  EXPECT_EQ(tools["grenades_thrown"], 1) << w.dump(1);
  EXPECT_EQ(tools["grenades_exploded"], 1) << w.dump(1);
  EXPECT_GE(tools["brush_carves"].get<int>(), 1) << w.dump(1);
  EXPECT_EQ(tools["tool"], "carve brush");
  EXPECT_TRUE(w["paused"].get<bool>());
  EXPECT_TRUE(w["slow_motion"].get<bool>());
  EXPECT_EQ(w["camera"], "orbit");
  EXPECT_EQ(w["restarts"], 1);
  EXPECT_EQ(w["scene"], "demo");
  EXPECT_FALSE(w["scripted_replay"].get<bool>());
  EXPECT_GT(w["player"]["walked_m"].get<double>(), 1.0) << w.dump(1);
  // The inspector was opened on the brick wall (96 x 48 x 6 voxels) and closed again.
  EXPECT_FALSE(w["inspector_open"].get<bool>());
  const nlohmann::json& seen = w["last_inspected"];
  ASSERT_TRUE(seen.is_object()) << w.dump(1);
  EXPECT_EQ(seen["name"], "wall");
  EXPECT_EQ(seen["dims"], nlohmann::json::array({96, 48, 6}));
  EXPECT_EQ(seen["kind"], "wall");
  EXPECT_GT(seen["nodes"].get<int>(), 0);
  EXPECT_GT(seen["collision_boxes"].get<int>(), 0);
  // The window was resized before the orbit screenshot: the image fills the new size.
  if (auto orbit = render::read_png(out / "play_orbit.png"); orbit.ok()) {
    EXPECT_EQ(orbit.value().width, 640);
    EXPECT_EQ(orbit.value().height, 400);
  }
  for (const char* png : {"play_grab.png", "play_inspect.png", "play_gun.png", "play_after.png", "play_orbit.png"})
    expect_a_scene(out / png);
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace rubble
