// Bad input, as a hostile or a careless user gives it, never crashes `rubble` or makes it lie
// (issue 14): every case runs the real binary and checks its exit status and its message.
// Index: [numbers] [file types and sizes] [writes] [signals and kills]

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "rubble/core/file.hpp"
#include "run_rubble.hpp"
#include "test_support.hpp"

extern char** environ;

namespace rubble {
namespace {


std::string q(const std::filesystem::path& p) { return test::shell_quoted(p); }

const std::filesystem::path& teapot() {
  static const std::filesystem::path p = test::testdata_dir() / "vox" / "teapot.vox";
  return p;
}

std::filesystem::path brain() { return test::testdata_dir() / "raw" / "mni152_gm_197x233x189_u8.raw.gz"; }

// ---- [numbers] -------------------------------------------------------------------------------

TEST(HostileInput, NanAndInfinityAreRefusedNamingTheRange) {
  const CommandRun camera = run_rubble("render " + q(teapot()) + " --camera 35,nan,2.2 --out /dev/null");
  EXPECT_NE(camera.exit_code, 0) << camera.output;
  EXPECT_TRUE(has(camera, "--camera: elevation must be a finite number in [-90, 90], got nan")) << camera.output;
  const CommandRun inf = run_rubble("render " + q(teapot()) + " --camera 35,20,inf --out /dev/null");
  EXPECT_NE(inf.exit_code, 0);
  EXPECT_TRUE(has(inf, "--camera: distance must be a finite number in (0, 1000], got inf")) << inf.output;
  // Positive, but 0 once stored as the float the camera keeps (found by fuzz_cli_values).
  const CommandRun tiny = run_rubble("render " + q(teapot()) + " --camera 35,20,1e-50 --out /dev/null");
  EXPECT_NE(tiny.exit_code, 0);
  EXPECT_TRUE(has(tiny, "--camera: distance must be a finite number in (0, 1000], got 1e-50 (which is 0 in single "
                        "precision)"))
      << tiny.output;
  const CommandRun few = run_rubble("render " + q(teapot()) + " --camera 35,20 --out /dev/null");
  EXPECT_NE(few.exit_code, 0);
  EXPECT_TRUE(has(few, "is not 3 comma-separated numbers (azimuth,elevation,distance)")) << few.output;
  const CommandRun step = run_rubble("render " + q(brain()) + " --mode volume --step nan --out /dev/null");
  EXPECT_NE(step.exit_code, 0);
  EXPECT_TRUE(has(step, "--step: must be a finite number in [0.05, 8], got nan")) << step.output;
  const CommandRun seconds = run_rubble("bench physics --seconds nan");
  EXPECT_NE(seconds.exit_code, 0);
  EXPECT_TRUE(has(seconds, "--seconds: must be a finite number in [0.1, 60], got nan")) << seconds.output;
  const CommandRun iso = run_rubble("render " + q(brain()) + " --mode iso --iso -inf --out /dev/null");
  EXPECT_NE(iso.exit_code, 0);
  EXPECT_TRUE(has(iso, "--iso: must be a finite number in [0, 65535], got -inf")) << iso.output;
}

TEST(HostileInput, CountsHaveUpperBoundsAndParseWhole) {
  const CommandRun threads = run_rubble("play --no-render --frames 1 --threads 3000");
  EXPECT_NE(threads.exit_code, 0);
  EXPECT_TRUE(has(threads, "--threads: must be an integer in [0, 256], got 3000")) << threads.output;
  const CommandRun replay = run_rubble("record --scene demo --out /dev/null --threads 100000");
  EXPECT_NE(replay.exit_code, 0);
  EXPECT_TRUE(has(replay, "--threads: must be an integer in [0, 256]")) << replay.output;
  const CommandRun size = run_rubble("render " + q(teapot()) + " --size 64x48abc --out /dev/null");
  EXPECT_EQ(size.exit_code, 1);
  EXPECT_TRUE(has(size, "--size: '64x48abc' is not WIDTHxHEIGHT")) << size.output;
  const CommandRun play_size = run_rubble("play --no-render --frames 1 --size 64x");
  EXPECT_EQ(play_size.exit_code, 1);
  EXPECT_TRUE(has(play_size, "--size: '64x' is not WIDTHxHEIGHT")) << play_size.output;
  const CommandRun seed = run_rubble("bench physics --seed 99999999999999999999999 --table-only");
  EXPECT_NE(seed.exit_code, 0);
  EXPECT_TRUE(has(seed, "--seed: must be an integer in [0, 18446744073709551615], got 99999999999999999999999"))
      << seed.output;
  const CommandRun negative = run_rubble("bench physics --seed -1 --table-only");
  EXPECT_NE(negative.exit_code, 0);
  EXPECT_TRUE(has(negative, "--seed: must be an integer in")) << negative.output;
  const CommandRun only = run_rubble("bench octree --only bogus --quick");
  EXPECT_NE(only.exit_code, 0);
  EXPECT_TRUE(has(only, "--only: bogus not in")) << only.output;
  const CommandRun frames = run_rubble("play --no-render --frames 10x");
  EXPECT_NE(frames.exit_code, 0);
  EXPECT_TRUE(has(frames, "--frames")) << frames.output;
}

TEST(HostileInput, CommandLineSpacingGetsTheSidecarsChecks) {
  for (const char* spacing : {"0 0 0", "1 -1 1", "1 nan 1", "1 1 1e9", "1 1e-50 1"}) {
    SCOPED_TRACE(spacing);
    const CommandRun r = run_rubble("info " + q(brain()) + " --spacing " + spacing);
    EXPECT_NE(r.exit_code, 0) << r.output;
    EXPECT_TRUE(has(r, "--spacing: must be a finite number in (0, 1e+06], got")) << r.output;
  }
  const CommandRun dims = run_rubble("info " + q(brain()) + " --dims 0 10 10");
  EXPECT_NE(dims.exit_code, 0);
  EXPECT_TRUE(has(dims, "--dims: must be an integer in [1, 1073741824], got 0")) << dims.output;
  const CommandRun ok = run_rubble("info " + q(brain()) + " --spacing 1 1 2");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_TRUE(has(ok, "spacing 1 x 1 x 2")) << ok.output;
}

TEST(HostileInput, AnIsoValueOutsideTheDataIsAnErrorNotABlankImage) {
  const auto dir = test::scratch_dir("hostile-iso");
  // 8^3 voxels of values 0..100: an iso of 200 can draw nothing.
  std::vector<std::uint8_t> bytes(512);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>(i % 101);
  ASSERT_TRUE(write_file_bytes(dir / "low.raw", bytes));
  const std::string file = q(dir / "low.raw") + " --dims 8 8 8 --mode iso --size 32x24";
  const CommandRun above = run_headless("render " + file + " --iso 200 --out " + q(dir / "a.png"));
  EXPECT_EQ(above.exit_code, 1) << above.output;
  EXPECT_TRUE(has(above, "--iso 200 is above every value in")) << above.output;
  EXPECT_TRUE(has(above, "(0..100)")) << above.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "a.png"));
  const CommandRun over = run_headless("render " + file + " --iso 300 --out " + q(dir / "a.png"));
  EXPECT_EQ(over.exit_code, 1) << over.output;
  EXPECT_TRUE(has(over, "--iso 300 is above the largest 8-bit value 255")) << over.output;
  const CommandRun inside = run_headless("render " + file + " --iso 50 --out " + q(dir / "b.png"));
  EXPECT_EQ(inside.exit_code, 0) << inside.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "b.png"));
  std::filesystem::remove_all(dir);
}

TEST(HostileInput, WindowWithoutADisplayFailsAsItsHelpSays) {
  // No display visible to the child, whatever the test's own environment holds.
  const std::string cmd = "env -u DISPLAY -u WAYLAND_DISPLAY '" RUBBLE_BINARY "' play --window --frames 1 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  const int status = pclose(pipe);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << out;
  EXPECT_NE(out.find("--window: no display"), std::string::npos) << out;
}

// ---- [file types and sizes] -------------------------------------------------------------------

TEST(HostileInput, FileTypeIsDecidedOneWayEverywhere) {
  const auto dir = test::scratch_dir("hostile-type");
  std::filesystem::copy_file(teapot(), dir / "TEAPOT.VOX");
  const CommandRun info = run_rubble("info " + q(dir / "TEAPOT.VOX"));
  EXPECT_EQ(info.exit_code, 0) << info.output;
  EXPECT_TRUE(has(info, "MagicaVoxel .vox")) << info.output;
  const CommandRun render = run_headless("render " + q(dir / "TEAPOT.VOX") + " --size 32x24 --out " + q(dir / "t.png"));
  EXPECT_EQ(render.exit_code, 0) << render.output;
  EXPECT_TRUE(has(render, "rendered")) << render.output;
  std::filesystem::remove_all(dir);
}

TEST(HostileInput, NonUtf8FileNamesNeverCrashJson) {
  const auto dir = test::scratch_dir("hostile-utf8");
  const std::filesystem::path odd = dir / "\xff\xfe.vox";
  std::filesystem::copy_file(teapot(), odd);
  const CommandRun r = run_rubble("info --json " + q(odd));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);  // valid JSON, the bad bytes replaced
  EXPECT_NE(j["file"].get<std::string>().find("\xef\xbf\xbd"), std::string::npos);
  // A benchmark's JSON with such a name in it: written whole, never a 0-byte file.
  const CommandRun bench = run_rubble("bench octree --quick --only nucleon --repeats 1 --input " + q(odd) + " --json " +
                                      q(dir / "octree.json"));
  ASSERT_EQ(bench.exit_code, 0) << bench.output;
  auto text = read_file_text(dir / "octree.json", 1 << 26);
  ASSERT_TRUE(text.ok()) << text.error().message;
  const auto b = nlohmann::json::parse(text.value());
  ASSERT_EQ(b["volumes"].size(), 2u);
  EXPECT_NE(b["volumes"][1]["name"].get<std::string>().find("\xef\xbf\xbd"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(HostileInput, ARawFilesSizeIsCheckedBeforeAnyBuffer) {
  const auto readme = test::testdata_dir() / "raw" / "README.md";
  ASSERT_TRUE(std::filesystem::exists(readme));
  const auto start = std::chrono::steady_clock::now();
  const CommandRun r = run_rubble("info " + q(readme) + " --dims 4096 4096 256");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(has(r, "file is truncated")) << r.output;
  EXPECT_TRUE(has(r, "4294967296 expected for 4096x4096x256 at 8 bits")) << r.output;
  EXPECT_TRUE(has(r, "nothing was allocated")) << r.output;
  EXPECT_LT(seconds, 5.0) << "it took " << seconds << " s (it allocated 4 GB before)";
  // A gzip file far too small for its dims is refused the same way.
  const CommandRun gz = run_rubble("info " + q(brain()) + " --dims 4096 4096 256");
  EXPECT_EQ(gz.exit_code, 1) << gz.output;
  EXPECT_TRUE(has(gz, "gzip bytes cannot hold the 4294967296 bytes")) << gz.output;
}

// A .vox of `models` 1x1x1 models of one voxel each: 44 bytes a model.
std::vector<std::uint8_t> many_tiny_models(std::uint32_t models) {
  std::vector<std::uint8_t> b;
  b.reserve(20 + std::size_t{models} * 44u);
  auto u32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  };
  // Byte by byte: GCC 12 at -O2 (the tsan preset) mistakes a 4-byte insert into this vector
  // for an overflow (-Wstringop-overflow).
  auto id = [&](const char* s) {
    for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(s[i]));
  };
  id("VOX ");
  u32(150);
  id("MAIN");
  u32(0);
  u32(models * 44u);
  for (std::uint32_t m = 0; m < models; ++m) {
    id("SIZE");
    u32(12);
    u32(0);
    u32(1), u32(1), u32(1);
    id("XYZI");
    u32(8);
    u32(0);
    u32(1);
    for (const int v : {0, 0, 0, 1}) b.push_back(static_cast<std::uint8_t>(v));
  }
  return b;
}

TEST(HostileInput, AVoxOfVeryManyTinyModelsIsRefusedByTheMemoryBudget) {
  const auto dir = test::scratch_dir("hostile-models");
  ASSERT_TRUE(write_file_bytes(dir / "many.vox", many_tiny_models(300000)));
  const CommandRun r = run_rubble("info " + q(dir / "many.vox"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(has(r, "300000 models")) << r.output;
  EXPECT_TRUE(has(r, "over the import budget of 256 MiB")) << r.output;
  ASSERT_TRUE(write_file_bytes(dir / "few.vox", many_tiny_models(20)));
  const CommandRun few = run_rubble("info " + q(dir / "few.vox"));
  EXPECT_EQ(few.exit_code, 0) << few.output;
  EXPECT_TRUE(has(few, "models:     20")) << few.output;
  std::filesystem::remove_all(dir);
}

TEST(HostileInput, DuplicateKeysAreErrorsNotTheLastValue) {
  const auto dir = test::scratch_dir("hostile-dup");
  ASSERT_TRUE(write_file_text(dir / "dup.json", R"({"name": "a", "name": "b", "objects": []})"));
  const CommandRun scene = run_rubble("play --no-render --frames 1 --scene " + q(dir / "dup.json"));
  EXPECT_EQ(scene.exit_code, 1) << scene.output;
  EXPECT_TRUE(has(scene, "key \"name\" appears twice")) << scene.output;
  ASSERT_TRUE(write_file_text(dir / "dup.jsonl", R"({"rubble_replay": 1, "scene": "demo", "scene": "stack", "tick_hz": 60})"
                                                 "\n"));
  const CommandRun replay = run_rubble("replay --no-render " + q(dir / "dup.jsonl"));
  EXPECT_EQ(replay.exit_code, 1) << replay.output;
  EXPECT_TRUE(has(replay, "key \"scene\" appears twice")) << replay.output;
  ASSERT_TRUE(write_file_text(dir / "tf.json", R"({"points": [{"x": 0, "rgba": [0,0,0,0], "a": 1}]})"));
  const CommandRun tf = run_rubble("render " + q(brain()) + " --mode volume --tf " + q(dir / "tf.json") + " --out /dev/null");
  EXPECT_EQ(tf.exit_code, 1) << tf.output;
  EXPECT_TRUE(has(tf, "point 0: unknown key \"a\"")) << tf.output;
  std::filesystem::remove_all(dir);
}

// ---- [writes] ---------------------------------------------------------------------------------

TEST(HostileInput, AFailedWriteIsExitOneWithTheReason) {
  const CommandRun png = run_headless("render " + q(teapot()) + " --size 32x24 --out /dev/full");
  EXPECT_EQ(png.exit_code, 1) << png.output;
  EXPECT_TRUE(has(png, "/dev/full: write failed")) << png.output;
  EXPECT_TRUE(has(png, "No space left on device")) << png.output;
  EXPECT_FALSE(has(png, "rendered ")) << png.output;
  const CommandRun json = run_rubble("bench physics --quick --table-only --seconds 0.1 --scenarios crate_stack "
                                     "--json /dev/full");
  EXPECT_EQ(json.exit_code, 1) << json.output;
  EXPECT_TRUE(has(json, "/dev/full: write failed")) << json.output;
  const CommandRun folder = run_headless("render " + q(teapot()) + " --size 32x24 --out /tmp");
  EXPECT_EQ(folder.exit_code, 1) << folder.output;
  EXPECT_TRUE(has(folder, "is a folder")) << folder.output;
  const CommandRun images = run_headless("bench render --width 32 --height 24 --frames 1 --no-cpu --images /dev/full/x");
  EXPECT_EQ(images.exit_code, 1) << images.output;
  EXPECT_TRUE(has(images, "/dev/full/x/solid_64_32x24_octree.png")) << images.output;
}

// ---- [signals and kills] ----------------------------------------------------------------------

// Starts rubble with `args` (stdout and stderr to `log`), headless.
pid_t spawn_rubble(const std::vector<std::string>& args, const std::filesystem::path& log) {
  ::setenv("SDL_VIDEODRIVER", "offscreen", 1);
  ::setenv("ASAN_OPTIONS", "detect_leaks=0", 1);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<std::string> all{RUBBLE_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, RUBBLE_BINARY, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Waits until `log` holds `text` (or `seconds` pass).
bool wait_for(const std::filesystem::path& log, const std::string& text, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (slurp(log).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

// Sends SIGINT to `pid` and waits for it: it must exit on its own (not die of the signal) with
// 128 + SIGINT, saying so in its log; returns the log.
std::string sigint_and_wait(pid_t pid, const std::filesystem::path& log_file) {
  EXPECT_EQ(::kill(pid, SIGINT), 0);
  int status = 0;
  EXPECT_EQ(::waitpid(pid, &status, 0), pid);
  const std::string log = slurp(log_file);
  EXPECT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status) << "\n" << log;
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT) << log;
  EXPECT_NE(log.find("interrupted by signal 2"), std::string::npos) << log;
  return log;
}

TEST(HostileInput, SigintEndsAHeadlessRunWithAnInterruptedReport) {
  const auto dir = test::scratch_dir("hostile-sigint");
  const auto out = dir / "out";
  const pid_t pid = spawn_rubble({"play", "--headless", "--frames", "4000", "--size", "32x24", "--out", out.string()},
                                 dir / "log.txt");
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for(dir / "log.txt", "CPU frame", 60.0)) << slurp(dir / "log.txt");
  const std::string log = sigint_and_wait(pid, dir / "log.txt");
  auto text = read_file_text(out / "cost.json", 1 << 26);
  ASSERT_TRUE(text.ok()) << text.error().message;
  const auto j = nlohmann::json::parse(text.value());
  EXPECT_TRUE(j["interrupted"].get<bool>());
  EXPECT_EQ(j["frames_requested"], 4000);
  EXPECT_GT(j["frames_run"].get<int>(), 0);
  EXPECT_LT(j["frames_run"].get<int>(), 4000);
  EXPECT_TRUE(j.contains("seed"));
  EXPECT_GT(std::filesystem::file_size(out / "screenshot.png"), 0u);
  EXPECT_EQ(j["files"]["screenshot.png"], std::filesystem::file_size(out / "screenshot.png"));

  // SIGTERM the same, with its own status.
  const pid_t term = spawn_rubble({"play", "--no-render", "--frames", "40000", "--out", out.string()}, dir / "log2.txt");
  ASSERT_GT(term, 0);
  ASSERT_TRUE(wait_for(dir / "log2.txt", "CPU frame", 60.0)) << slurp(dir / "log2.txt");
  ASSERT_EQ(::kill(term, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(term, &status, 0), term);
  ASSERT_TRUE(WIFEXITED(status)) << slurp(dir / "log2.txt");
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  auto term_text = read_file_text(out / "cost.json", 1 << 26);
  ASSERT_TRUE(term_text.ok());
  EXPECT_TRUE(nlohmann::json::parse(term_text.value())["interrupted"].get<bool>());
  EXPECT_FALSE(std::filesystem::exists(out / "screenshot.png")) << "the earlier run's screenshot was left in the set";
  std::filesystem::remove_all(dir);
}

TEST(HostileInput, SigintEndsAReplayWithAnInterruptedReport) {
  const auto dir = test::scratch_dir("hostile-replay-sigint");
  const std::string replay = std::string(RUBBLE_SOURCE_DIR) + "/assets/replays/demo.jsonl";
  const pid_t pid = spawn_rubble({"replay", replay, "--no-render", "--paced", "--report", (dir / "report").string()},
                                 dir / "log.txt");
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for(dir / "log.txt", "tick 60/", 60.0)) << slurp(dir / "log.txt");
  const std::string log = sigint_and_wait(pid, dir / "log.txt");
  auto text = read_file_text(dir / "report" / "summary.json", 1 << 26);
  ASSERT_TRUE(text.ok()) << text.error().message << "\n" << log;
  const auto j = nlohmann::json::parse(text.value());
  EXPECT_TRUE(j["interrupted"].get<bool>());
  std::filesystem::remove_all(dir);
}

TEST(HostileInput, SigintEndsBenchPhysicsWithTheRowsSoFar) {
  const auto dir = test::scratch_dir("hostile-bench-sigint");
  const auto json = dir / "physics.json";
  // 3 rates x 1 iteration count x 3 scenarios; the table is flushed after each rate.
  const pid_t pid = spawn_rubble({"bench", "physics", "--table-only", "--seconds", "1", "--rates", "60", "240", "960",
                                  "--iterations", "10", "--scenarios", "crate_stack", "blast", "box_pyramid",
                                  "--json", json.string()},
                                 dir / "log.txt");
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for(dir / "log.txt", "energy_gain", 120.0)) << slurp(dir / "log.txt");
  const std::string log = sigint_and_wait(pid, dir / "log.txt");
  auto text = read_file_text(json, 1 << 26);
  ASSERT_TRUE(text.ok()) << text.error().message << "\n" << log;
  const auto j = nlohmann::json::parse(text.value());
  EXPECT_TRUE(j["interrupted"].get<bool>());
  EXPECT_GE(j["settings"].size(), 3u) << "the first rate's rows were printed, so they must be kept";
  EXPECT_LT(j["settings"].size(), 9u);
  std::filesystem::remove_all(dir);
}

// bench octree stops after the volume it is measuring, bench render after the case it draws;
// each keeps what it measured in its JSON, marked interrupted.
TEST(HostileInput, SigintEndsBenchOctreeAndBenchRenderWithWhatTheyMeasured) {
  const auto dir = test::scratch_dir("hostile-bench-octree-render-sigint");
  struct Bench {
    std::vector<std::string> args;
    const char* list;  // the JSON array of what was measured
    std::size_t all;   // its length when the run is not interrupted
  };
  for (const Bench& b : {Bench{{"bench", "octree", "--repeats", "3"}, "volumes", 7},
                         Bench{{"bench", "render", "--frames", "4"}, "cases", 16}}) {
    const auto json = dir / (b.args[1] + ".json");
    std::vector<std::string> args = b.args;
    args.insert(args.end(), {"--json", json.string()});
    const pid_t pid = spawn_rubble(args, dir / "log.txt");
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::seconds(3));
    const std::string log = sigint_and_wait(pid, dir / "log.txt");
    auto text = read_file_text(json, 1 << 26);
    ASSERT_TRUE(text.ok()) << text.error().message << "\n" << log;
    const auto j = nlohmann::json::parse(text.value());
    EXPECT_TRUE(j["interrupted"].get<bool>()) << b.args[1];
    EXPECT_LT(j[b.list].size(), b.all) << b.args[1];
  }
  std::filesystem::remove_all(dir);
}

TEST(HostileInput, SigintEndsBenchSuiteWithAReportThatSaysSo) {
  const auto dir = test::scratch_dir("hostile-suite-sigint");
  const pid_t pid = spawn_rubble({"bench", "suite", "--quick", "--report", (dir / "report").string()}, dir / "log.txt");
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for(dir / "log.txt", "[2/", 120.0)) << slurp(dir / "log.txt");
  const std::string log = sigint_and_wait(pid, dir / "log.txt");
  EXPECT_EQ(log.find("bench octree"), std::string::npos) << "the benchmarks after the interrupt must not run\n" << log;
  auto report = read_file_text(dir / "report" / "report.md", 1 << 26);
  ASSERT_TRUE(report.ok()) << report.error().message << "\n" << log;
  EXPECT_NE(report.value().find("**Interrupted**"), std::string::npos) << report.value();
  std::filesystem::remove_all(dir);
}

// What a killed run leaves in its folder: nothing, or files of that one run, each complete;
// a cost.json means the whole set, with the sizes it names.
void expect_nothing_or_a_consistent_set(const std::filesystem::path& out, const std::string& context) {
  SCOPED_TRACE(context);
  const bool json = std::filesystem::exists(out / "cost.json");
  for (const char* name : {"screenshot.png", "cost.txt", "cost.json"})
    if (std::filesystem::exists(out / name)) {
      EXPECT_GT(std::filesystem::file_size(out / name), 0u) << name;
    }
  if (std::filesystem::exists(out / "screenshot.png")) {
    const std::string png = slurp(out / "screenshot.png");
    EXPECT_EQ(png.substr(1, 3), "PNG");
    EXPECT_NE(png.find("IEND"), std::string::npos) << "truncated PNG";
  }
  if (!json) return;
  const auto j = nlohmann::json::parse(slurp(out / "cost.json"));  // throws (fails) if truncated
  EXPECT_FALSE(j["interrupted"].get<bool>());
  for (const auto& [name, size] : j["files"].items()) {
    ASSERT_TRUE(std::filesystem::exists(out / name)) << name << " missing from the set";
    EXPECT_EQ(size.get<std::uint64_t>(), std::filesystem::file_size(out / name)) << name << " is from another run";
  }
  EXPECT_TRUE(j["files"].contains("screenshot.png"));
}

TEST(HostileInput, SigkillAtRandomMomentsLeavesNothingOrAConsistentSet) {
  const auto dir = test::scratch_dir("hostile-sigkill");
  const auto out = dir / "out";
  const std::vector<std::string> args{"play", "--headless", "--frames", "20", "--size", "32x24", "--quiet",
                                      "--out", out.string()};
  // One whole run first: its length sets the range of the kill moments, and it leaves a set
  // that the killed runs must never mix with theirs.
  const auto start = std::chrono::steady_clock::now();
  const pid_t first = spawn_rubble(args, dir / "log.txt");
  ASSERT_GT(first, 0);
  int status = 0;
  ASSERT_EQ(::waitpid(first, &status, 0), first);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(dir / "log.txt");
  const double whole = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  expect_nothing_or_a_consistent_set(out, "complete run");
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> when(0.0, whole * 1.1);
  for (int k = 0; k < 5; ++k) {
    const double delay = when(rng);
    const pid_t pid = spawn_rubble(args, dir / "log.txt");
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    ::kill(pid, SIGKILL);
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    expect_nothing_or_a_consistent_set(out, "killed after " + std::to_string(delay) + " s of a " +
                                                std::to_string(whole) + " s run");
    std::string left;
    for (const char* name : {"screenshot.png", "cost.txt", "cost.json"})
      if (std::filesystem::exists(out / name)) left += std::string(" ") + name;
    std::printf("killed after %.3f s of a %.3f s run: left%s\n", delay, whole, left.empty() ? " nothing" : left.c_str());
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rubble
