// `rubble view` in a window under Xvfb, driven by an input script as a person would drive it:
// a first short run reports where the panels' widgets are (view_state.json), then a script
// clicks and drags them there: depth +1, the seed depth-first builder, iso mode, the clip
// slider to about half, a drag on the volume to rotate it. The final state must say so and
// the screenshots must show the volume.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "ball_volume.hpp"
#include "image_checks.hpp"
#include "rubble/core/file.hpp"
#include "test_support.hpp"
#include "xvfb_run.hpp"

namespace rubble {
namespace {

namespace fs = std::filesystem;
std::string q(const std::filesystem::path& p) { return test::shell_quoted(p); }

using ViewRun = CommandRun;

// `rubble view ARGS` under xvfb-run with an 800x500 window.
ViewRun run_view(const std::string& args) { return test::run_under_xvfb("'" RUBBLE_BINARY "' view " + args); }

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}


// The centre of a widget the viewer reported, as "X Y".
std::string centre(const nlohmann::json& widgets, const std::string& name) {
  const auto& r = widgets.at(name);
  return std::to_string(static_cast<int>(r[0].get<double>() + r[2].get<double>() / 2)) + " " +
         std::to_string(static_cast<int>(r[1].get<double>() + r[3].get<double>() / 2));
}
// A point at `fraction` of a slider's frame, on its middle line.
std::string along(const nlohmann::json& widgets, const std::string& name, double fraction) {
  const auto& r = widgets.at(name);
  return std::to_string(static_cast<int>(r[0].get<double>() + fraction * r[2].get<double>())) + " " +
         std::to_string(static_cast<int>(r[1].get<double>() + r[3].get<double>() / 2));
}

// The window's middle, between the two panels (where the volume is).
render::Image middle_of(const render::Image& full) {
  render::Image mid;
  mid.width = 200;
  mid.height = 300;
  for (int y = 150; y < 450; ++y)
    for (int x = 300; x < 500; ++x) mid.rgba.insert(mid.rgba.end(), full.pixel(x, y), full.pixel(x, y) + 4);
  return mid;
}

// The share of drawn pixels in the window's middle.
double middle_drawn(const fs::path& png) {
  auto image = render::read_png(png);
  if (!image) return -1.0;
  render::Image mid = middle_of(image.value());
  // The window's bottom edge is the background; compare against it, not the crop's corner.
  std::copy(image->pixel(400, 495), image->pixel(400, 495) + 4, mid.rgba.begin());
  return test::drawn_fraction(mid);
}

TEST(View, AScriptedSessionDrivesEveryControlUnderXvfb) {
  if (!test::xvfb_available()) GTEST_SKIP() << "xvfb-run is not installed";
  const fs::path dir = test::scratch_dir("view");
  const std::string file = q(test::write_ball16(dir)) + " --dims 32 32 32 --bits 16 --depth 3 --size 800x500";

  // Where the widgets are.
  const ViewRun probe = run_view(file + " --frames 4 --out " + q(dir / "probe"));
  ASSERT_EQ(probe.exit_code, 0) << probe.output;
  const nlohmann::json before = read_json(dir / "probe" / "view_state.json");
  EXPECT_EQ(before["render"]["mode"], "volume");
  EXPECT_EQ(before["octree"]["builder"], "rubble");
  EXPECT_EQ(before["octree"]["depth"], 3);
  EXPECT_EQ(before["values"], nlohmann::json({0, 4000}));
  EXPECT_EQ(before["render"]["iso"].get<double>(), 2000.0);
  const nlohmann::json& w = before["widgets"];

  std::ostringstream script;
  script << "5 screenshot start.png\n"
         << "10 click left " << centre(w, "depth.plus") << "\n"
         << "16 click left " << centre(w, "builder.seed-dfs") << "\n"
         << "22 click left " << centre(w, "mode.iso") << "\n"
         << "30 drag left " << along(w, "clip", 0.03) << " " << along(w, "clip", 0.5) << "\n"
         << "40 drag left 400 460 480 460\n"
         << "47 click left " << centre(w, "measure_rotation") << "\n"
         << "50 screenshot end.png\n"
         << "52 quit\n";
  ASSERT_TRUE(write_file_text(dir / "script.txt", script.str()));
  const ViewRun run = run_view(file + " --input-script " + q(dir / "script.txt") + " --out " + q(dir / "out"));
  ASSERT_EQ(run.exit_code, 0) << run.output << "\n" << script.str();
  const nlohmann::json after = read_json(dir / "out" / "view_state.json");
  EXPECT_EQ(after["octree"]["depth"], 4) << script.str();
  EXPECT_EQ(after["octree"]["builder"], "seed-dfs");
  EXPECT_EQ(after["octree"]["built_with"], "seed-dfs");
  EXPECT_GT(after["octree"]["builds"].get<int>(), before["octree"]["builds"].get<int>());
  EXPECT_GT(after["octree"]["nodes"].get<int>(), 0);
  EXPECT_EQ(after["render"]["mode"], "iso");
  const double clip = after["render"]["clip_percent"].get<double>();
  EXPECT_GT(clip, 40.0);
  EXPECT_LT(clip, 60.0);
  // 80 pixels to the right at half a degree a pixel.
  EXPECT_NEAR(after["render"]["rotation"][1].get<double>(), 40.0, 5.0);
  // The study's rotation adaptation measured there: rotated leaves leave gaps and overlaps.
  const auto& adapt = after["render"]["rotation_adaptation"];
  EXPECT_TRUE(adapt["measured"].get<bool>());
  EXPECT_EQ(adapt["angle"], after["render"]["rotation"][1]);
  EXPECT_GT(adapt["gap_fraction"].get<double>() + adapt["overlap_fraction"].get<double>(), 0.0);
  EXPECT_GT(after["render"]["builds"].get<int>(), 2);  // the mode and each clip step rebuild
  EXPECT_EQ(after["render"]["ready_level"], after["render"]["levels"].get<int>() - 1);
  EXPECT_EQ(after["screenshots"], nlohmann::json({"start.png", "end.png"}));
  EXPECT_EQ(after["octree"]["note"], "");
  EXPECT_GT(middle_drawn(dir / "out" / "start.png"), 0.05) << run.output;
  EXPECT_GT(middle_drawn(dir / "out" / "end.png"), 0.02) << run.output;
  fs::remove_all(dir);
}

// `rubble octree build` writes what `rubble view --octree` opens; the panel's Save writes the
// same tree back byte for byte; a file made from other data is refused.
TEST(View, OctreeFilesFromTheCommandLineOpenAndSaveInTheViewer) {
  if (!test::xvfb_available()) GTEST_SKIP() << "xvfb-run is not installed";
  const fs::path dir = test::scratch_dir("view-octree");
  const std::string ball = q(test::write_ball16(dir)) + " --dims 32 32 32 --bits 16";
  const std::string build_cmd = "cd '" RUBBLE_SOURCE_DIR "' && '" RUBBLE_BINARY "' octree build " + ball + " --out " +
                                q(dir / "ball.rbo") + " 2>&1";
  ASSERT_EQ(std::system(build_cmd.c_str()), 0) << build_cmd;
  ASSERT_TRUE(fs::is_regular_file(dir / "ball.rbo"));
  const std::string file = ball + " --octree " + q(dir / "ball.rbo") + " --size 800x500";
  const ViewRun probe = run_view(file + " --frames 3 --out " + q(dir / "probe"));
  ASSERT_EQ(probe.exit_code, 0) << probe.output;
  const nlohmann::json state = read_json(dir / "probe" / "view_state.json");
  EXPECT_EQ(state["octree"]["built_with"], "ball.rbo");
  EXPECT_GT(state["octree"]["nodes"].get<int>(), 0);
  EXPECT_EQ(state["octree"]["builds"], 0);  // loaded, not built
  ASSERT_TRUE(write_file_text(dir / "save.txt", "5 click left " + centre(state["widgets"], "save") + "\n10 quit\n"));
  const ViewRun save = run_view(file + " --input-script " + q(dir / "save.txt") + " --out " + q(dir / "out"));
  ASSERT_EQ(save.exit_code, 0) << save.output;
  auto read_bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(read_bytes(dir / "out" / "octree.rbo"), read_bytes(dir / "ball.rbo")) << save.output;
  // The saved octree on its own, without the volume: its voxels in one colour.
  ASSERT_TRUE(write_file_text(dir / "only.txt", "4 screenshot only.png\n6 quit\n"));
  const ViewRun only = run_view("--octree " + q(dir / "ball.rbo") + " --input-script " + q(dir / "only.txt") + " --out " + q(dir / "only"));
  ASSERT_EQ(only.exit_code, 0) << only.output;
  const nlohmann::json alone = read_json(dir / "only" / "view_state.json");
  EXPECT_EQ(alone["octree"]["built_with"], "ball.rbo");
  EXPECT_EQ(alone["octree"]["nodes"], state["octree"]["nodes"]);
  EXPECT_EQ(alone["render"]["mode"], "solid");
  EXPECT_EQ(alone["dims"], nlohmann::json({32, 32, 32}));
  EXPECT_GT(middle_drawn(dir / "only" / "only.png"), 0.05) << only.output;
  // An octree of another volume is refused, not drawn over this one.
  const std::string teapot_cmd = "cd '" RUBBLE_SOURCE_DIR "' && '" RUBBLE_BINARY "' octree build " +
                                 q(test::testdata_dir() / "vox" / "teapot.vox") + " --out " + q(dir / "teapot.rbo") + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(teapot_cmd.c_str()), 0);
  const ViewRun other = run_view(ball + " --octree " + q(dir / "teapot.rbo") + " --frames 1 --out " + q(dir / "x"));
  EXPECT_EQ(other.exit_code, 1) << other.output;
  EXPECT_NE(other.output.find("rubble view: "), std::string::npos) << other.output;
  fs::remove_all(dir);
}

// The transfer-function editor: drag a control point up the alpha plot, save it by name; the
// saved file holds the edit and loads back.
TEST(View, TheTransferFunctionEditorEditsAPointAndSavesIt) {
  if (!test::xvfb_available()) GTEST_SKIP() << "xvfb-run is not installed";
  const fs::path dir = test::scratch_dir("view-tf");
  const std::string file = q(test::write_ball16(dir)) + " --dims 32 32 32 --bits 16 --size 800x500 --tf-dir " + q(dir / "tf");
  const ViewRun probe = run_view(file + " --frames 3 --out " + q(dir / "probe"));
  ASSERT_EQ(probe.exit_code, 0) << probe.output;
  const nlohmann::json before = read_json(dir / "probe" / "view_state.json");
  const nlohmann::json& w = before["widgets"];
  ASSERT_EQ(before["transfer_function"]["points"].size(), 4u);
  const double alpha_before = before["transfer_function"]["points"][2]["rgba"][3].get<double>();
  // Where point 2 is drawn on the plot (x over 0..255, alpha up the plot's height).
  const auto& plot = w.at("tf.plot");
  const auto& p2 = before["transfer_function"]["points"][2];
  const int px = static_cast<int>(plot[0].get<double>() + plot[2].get<double>() * p2["x"].get<double>() / 255.0);
  const int py = static_cast<int>(plot[1].get<double>() + plot[3].get<double>() * (1.0 - alpha_before));
  const int top = static_cast<int>(plot[1].get<double>() + 0.05 * plot[3].get<double>());
  ASSERT_EQ(before["transfer_function"]["channel"], 3);  // alpha
  std::ostringstream script;
  script << "5 drag left " << px << " " << py << " " << px << " " << top << "\n"
         << "15 click left " << centre(w, "tf.save") << "\n"
         << "20 click left " << centre(w, "tf.load") << "\n"
         << "24 screenshot tf.png\n"
         << "26 quit\n";
  ASSERT_TRUE(write_file_text(dir / "script.txt", script.str()));
  const ViewRun run = run_view(file + " --input-script " + q(dir / "script.txt") + " --out " + q(dir / "out"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json after = read_json(dir / "out" / "view_state.json");
  const auto& tf = after["transfer_function"];
  EXPECT_EQ(tf["selected"], 2) << script.str();
  const double alpha = tf["points"][2]["rgba"][3].get<double>();
  EXPECT_GT(alpha, 0.8) << script.str();
  EXPECT_NE(alpha, alpha_before);
  EXPECT_NE(tf["note"].get<std::string>().find("loaded"), std::string::npos) << tf["note"];
  const nlohmann::json saved = read_json(dir / "tf" / "edited.json");
  EXPECT_NEAR(saved["points"][2]["rgba"][3].get<double>(), alpha, 1e-4);
  EXPECT_EQ(saved["window"], nlohmann::json({0.0, 4000.0}));  // the data's range, kept
  EXPECT_GT(after["octree"]["builds"].get<int>(), 1);  // the new alpha rebuilt the octree
  EXPECT_GT(middle_drawn(dir / "out" / "tf.png"), 0.05) << run.output;
  fs::remove_all(dir);
}

// The study's build modes for the panel's octree: on one thread (the window goes on), then in
// the time left in each frame (a progressive build over several frames).
TEST(View, ThePanelsOctreeBuildsOnAThreadAndInFrameTime) {
  if (!test::xvfb_available()) GTEST_SKIP() << "xvfb-run is not installed";
  const fs::path dir = test::scratch_dir("view-modes");
  const std::string file = q(test::write_ball16(dir)) + " --dims 32 32 32 --bits 16 --size 800x500";
  const ViewRun probe = run_view(file + " --frames 3 --out " + q(dir / "probe"));
  ASSERT_EQ(probe.exit_code, 0) << probe.output;
  const nlohmann::json probed = read_json(dir / "probe" / "view_state.json");
  const nlohmann::json& w = probed["widgets"];
  const std::string script = "5 click left " + centre(w, "build_mode.1") + "\n30 click left " + centre(w, "build_mode.2") +
                             "\n70 quit\n";
  ASSERT_TRUE(write_file_text(dir / "script.txt", script));
  const ViewRun run = run_view(file + " --input-script " + q(dir / "script.txt") + " --out " + q(dir / "out"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("octree: rubble (one-thread)"), std::string::npos) << run.output;
  const nlohmann::json after = read_json(dir / "out" / "view_state.json");
  EXPECT_EQ(after["octree"]["build_mode"], "frame-time") << script;
  EXPECT_EQ(after["octree"]["built_with"], "rubble (progressive)");
  EXPECT_GE(after["octree"]["build_frames"].get<int>(), 1);
  EXPECT_FALSE(after["octree"]["building"].get<bool>());
  EXPECT_EQ(after["octree"]["builds"], 3);  // the first at once, the thread's, the frames'
  EXPECT_GT(after["octree"]["nodes"].get<int>(), 0);
  fs::remove_all(dir);
}

// The study's CPU ray caster as the viewer's renderer: the same volume in the same place.
TEST(View, TheCpuCasterDrawsTheVolumeInTheWindow) {
  if (!test::xvfb_available()) GTEST_SKIP() << "xvfb-run is not installed";
  const fs::path dir = test::scratch_dir("view-cpu");
  const std::string file = q(test::write_ball16(dir)) + " --dims 32 32 32 --bits 16 --size 800x500";
  const ViewRun probe = run_view(file + " --frames 3 --out " + q(dir / "probe"));
  ASSERT_EQ(probe.exit_code, 0) << probe.output;
  const nlohmann::json probed = read_json(dir / "probe" / "view_state.json");
  const std::string script = "4 screenshot gpu.png\n6 click left " + centre(probed["widgets"], "cpu") +
                             "\n10 screenshot cpu.png\n12 quit\n";
  ASSERT_TRUE(write_file_text(dir / "script.txt", script));
  const ViewRun run = run_view(file + " --input-script " + q(dir / "script.txt") + " --out " + q(dir / "out"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(read_json(dir / "out" / "view_state.json")["render"]["cpu"].get<bool>()) << script;
  EXPECT_GT(middle_drawn(dir / "out" / "cpu.png"), 0.05) << run.output;
  auto gpu = render::read_png(dir / "out" / "gpu.png");
  auto cpu = render::read_png(dir / "out" / "cpu.png");
  ASSERT_TRUE(gpu && cpu);
  // The volume between the panels, drawn by each caster, must be nearly the same.
  const render::ImageDifference d = render::compare_images(middle_of(gpu.value()), middle_of(cpu.value()));
  EXPECT_LT(d.rmse, 6.0);
  EXPECT_LT(d.differing_fraction, 0.02);
  fs::remove_all(dir);
}

// The study's animation playback on an animated .vox (deer.vox, 4 models): play for a while,
// pause, step, save the frames' octrees; a second run starts with them loaded instead of built.
TEST(View, TheAnimationPlaysStepsAndReloadsItsSavedOctrees) {
  if (!test::xvfb_available()) GTEST_SKIP() << "xvfb-run is not installed";
  const fs::path dir = test::scratch_dir("view-anim");
  const std::string file = q(test::testdata_dir() / "vox" / "deer.vox") + " --animate --fps 20 --size 800x500";
  const ViewRun probe = run_view(file + " --frames 3 --out " + q(dir / "probe"));
  ASSERT_EQ(probe.exit_code, 0) << probe.output;
  const nlohmann::json probed = read_json(dir / "probe" / "view_state.json");
  ASSERT_EQ(probed["animation"]["frames"], 4);
  EXPECT_EQ(probed["animation"]["current"], 0);
  const nlohmann::json& w = probed["widgets"];
  std::ostringstream script;
  script << "4 screenshot first.png\n"
         << "5 click left " << centre(w, "anim.play") << "\n"
         << "45 screenshot playing.png\n"
         << "46 click left " << centre(w, "anim.play") << "\n"
         << "50 click left " << centre(w, "anim.step") << "\n"
         << "54 click left " << centre(w, "anim.save") << "\n"
         << "58 quit\n";
  ASSERT_TRUE(write_file_text(dir / "script.txt", script.str()));
  const fs::path out = dir / "out";
  const ViewRun run = run_view(file + " --input-script " + q(dir / "script.txt") + " --out " + q(out));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json after = read_json(out / "view_state.json");
  const auto& anim = after["animation"];
  EXPECT_FALSE(anim["playing"].get<bool>()) << script.str();
  // 40 frames of play at 20 a second (at least 2 s under Xvfb at 60 Hz at most), and the step.
  EXPECT_GE(anim["frames_shown"].get<int>(), 3) << run.output;
  EXPECT_EQ(anim["octrees_ready"], 4);
  EXPECT_EQ(anim["octrees_built"], 4);
  EXPECT_NE(anim["note"].get<std::string>().find("saved 4"), std::string::npos) << anim["note"];
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(fs::is_regular_file(out / "animation" / ("frame_00" + std::to_string(i) + ".rbo")));
  EXPECT_GT(middle_drawn(out / "first.png"), 0.05) << run.output;
  EXPECT_GT(middle_drawn(out / "playing.png"), 0.05) << run.output;

  // Started from the saved octrees: none built.
  const ViewRun loaded = run_view(file + " --frame-octrees " + q(out / "animation") + " --frames 3 --out " + q(dir / "loaded"));
  ASSERT_EQ(loaded.exit_code, 0) << loaded.output;
  const nlohmann::json reloaded = read_json(dir / "loaded" / "view_state.json");
  EXPECT_EQ(reloaded["animation"]["octrees_ready"], 4) << loaded.output;
  EXPECT_EQ(reloaded["animation"]["octrees_built"], 0);
  EXPECT_NE(reloaded["animation"]["octrees_from"].get<std::string>().find("loaded from"), std::string::npos);
  fs::remove_all(dir);
}

// A numbered .raw sequence (a ball growing over 3 frames) plays the same way; octrees saved
// for other frames are refused and built instead; one frame is not an animation.
TEST(View, ARawSequenceAnimatesAndRefusesOctreesOfOtherFrames) {
  if (!test::xvfb_available()) GTEST_SKIP() << "xvfb-run is not installed";
  const fs::path dir = test::scratch_dir("view-seq");
  for (int i = 0; i < 3; ++i) test::write_ball16(dir, 8.0 + 3.0 * i, "frame_00" + std::to_string(i) + ".raw");
  const std::string raw = " --dims 32 32 32 --bits 16 --size 800x500";
  // Octrees of the deer's frames, then the sequence started with them: each is refused.
  const ViewRun deer = run_view(q(test::testdata_dir() / "vox" / "deer.vox") + " --animate --frames 3 --out " + q(dir / "deer"));
  ASSERT_EQ(deer.exit_code, 0) << deer.output;
  ASSERT_TRUE(write_file_text(dir / "save.txt", "3 click left " +
                                                    centre(read_json(dir / "deer" / "view_state.json")["widgets"], "anim.save") +
                                                    "\n30 quit\n"));
  const ViewRun saved = run_view(q(test::testdata_dir() / "vox" / "deer.vox") + " --animate --input-script " +
                                 q(dir / "save.txt") + " --out " + q(dir / "deer"));
  ASSERT_EQ(saved.exit_code, 0) << saved.output;
  const std::string seq = q(dir / "frame_000.raw") + raw + " --animate";
  const ViewRun run = run_view(seq + " --frame-octrees " + q(dir / "deer" / "animation") + " --frames 20 --out " + q(dir / "out"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json state = read_json(dir / "out" / "view_state.json");
  EXPECT_EQ(state["animation"]["frames"], 3);
  EXPECT_EQ(state["animation"]["octrees_from"], "built on the pool") << run.output;
  EXPECT_NE(state["animation"]["note"].get<std::string>(), "");
  EXPECT_NE(run.output.find("building them instead"), std::string::npos) << run.output;
  EXPECT_EQ(state["render"]["mode"], "volume");
  const ViewRun one = run_view(q(test::write_ball16(dir, 14.0, "single_007.raw")) + raw + " --animate --frames 1");
  EXPECT_EQ(one.exit_code, 1) << one.output;
  EXPECT_NE(one.output.find("has one frame"), std::string::npos) << one.output;
  fs::remove_all(dir);
}

// The object inspector: a click on the volume opens it with the volume's figures, I closes it
// and opens it again, a click beside the volume closes it.
TEST(View, AClickOnTheVolumeOpensTheInspector) {
  if (!test::xvfb_available()) GTEST_SKIP() << "xvfb-run is not installed";
  const fs::path dir = test::scratch_dir("view-inspect");
  const std::string file = q(test::write_ball16(dir)) + " --dims 32 32 32 --bits 16 --size 800x500";
  const auto state_after = [&](const std::string& name, const std::string& script) {
    EXPECT_TRUE(write_file_text(dir / (name + ".txt"), script));
    const ViewRun run = run_view(file + " --input-script " + q(dir / (name + ".txt")) + " --out " + q(dir / name));
    EXPECT_EQ(run.exit_code, 0) << run.output;
    return read_json(dir / name / "view_state.json");
  };
  const nlohmann::json opened = state_after("open", "5 click left 400 250\n12 screenshot inspect.png\n14 quit\n");
  ASSERT_TRUE(opened["inspector"]["open"].get<bool>()) << opened["inspector"];
  const auto& o = opened["inspector"]["object"];
  EXPECT_EQ(o["dims"], nlohmann::json({32, 32, 32}));
  EXPECT_EQ(o["kind"], "volume");
  EXPECT_GT(o["voxels"].get<int>(), 0);
  EXPECT_LT(o["voxels"].get<int>(), 32 * 32 * 32);  // the ball, not its box
  EXPECT_GT(o["nodes"].get<int>(), 0);
  EXPECT_GT(o["bytes"].get<int>(), 0);
  EXPECT_TRUE(o["complete"].get<bool>());
  EXPECT_GT(middle_drawn(dir / "open" / "inspect.png"), 0.05);
  // I toggles it; a click on the background off the volume's box (the bottom left corner between
  // the panels: the box fills most of the window), closes it.
  const nlohmann::json keyed = state_after("key", "5 press I\n10 press I\n14 press I\n18 quit\n");
  EXPECT_TRUE(keyed["inspector"]["open"].get<bool>());
  const nlohmann::json closed = state_after("close", "5 click left 400 250\n10 click left 300 490\n14 quit\n");
  EXPECT_FALSE(closed["inspector"]["open"].get<bool>()) << closed["inspector"];
  fs::remove_all(dir);
}

TEST(View, BadInputIsRefusedWithAMessage) {
  if (!test::xvfb_available()) GTEST_SKIP() << "xvfb-run is not installed";
  const fs::path dir = test::scratch_dir("view-bad");
  const std::string file = q(test::write_ball16(dir)) + " --dims 32 32 32 --bits 16";
  const ViewRun solid = run_view(file + " --mode solid --frames 1");
  EXPECT_EQ(solid.exit_code, 1) << solid.output;
  EXPECT_NE(solid.output.find("use --mode volume or iso"), std::string::npos) << solid.output;
  const ViewRun nothing = run_view("--frames 1");
  EXPECT_EQ(nothing.exit_code, 1) << nothing.output;
  EXPECT_NE(nothing.output.find("give a volume FILE, or --octree"), std::string::npos) << nothing.output;
  const ViewRun iso = run_view(file + " --iso 5000 --frames 1");
  EXPECT_EQ(iso.exit_code, 1) << iso.output;
  EXPECT_NE(iso.output.find("outside the values in"), std::string::npos) << iso.output;
  ASSERT_TRUE(write_file_text(dir / "bad.txt", "3 key NoSuchKey down\n"));
  const ViewRun script = run_view(file + " --frames 5 --input-script " + q(dir / "bad.txt"));
  EXPECT_EQ(script.exit_code, 1) << script.output;
  EXPECT_NE(script.output.find("SDL knows no key 'NoSuchKey'"), std::string::npos) << script.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rubble
