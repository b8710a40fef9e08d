// What `rubble` writes, against hostile output folders (issue 30): --record onto the run's own
// cost.json or screenshot or onto its scene is refused; a second run into a folder in use is
// refused; a report folder loses the earlier run's set (only those names) before the play, and
// its marker (summary.json) comes last, so a killed run never looks complete; an interrupted
// run says so in report.md, summary.json, cost.json and cost.txt.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "rubble/core/file.hpp"
#include "run_rubble.hpp"
#include "test_support.hpp"

namespace rubble {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return test::scratch_dir("outputs-" + name); }

std::string text_of(const fs::path& p) { return test::text_or_missing(p); }

// Starts `args` for the binary in the background (output to `log`, else /dev/null).
pid_t start(const std::string& args, const fs::path& log = "/dev/null") {
  ::setenv("SDL_VIDEODRIVER", "offscreen", 1);
  ::setenv("ASAN_OPTIONS", "detect_leaks=0", 1);
  const std::string cmd =
      "cd '" RUBBLE_SOURCE_DIR "' && exec '" RUBBLE_BINARY "' " + args + " > '" + log.string() + "' 2>&1";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

template <class Condition>
bool wait_for(Condition done, int seconds = 120) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

int wait_exit(pid_t pid, bool* signalled = nullptr) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (signalled) *signalled = WIFSIGNALED(status);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// An earlier run's complete report, with error plots this run will not make, and a user's file.
void plant_earlier_report(const fs::path& dir) {
  for (const char* name : {"summary.json", "report.md", "frames.csv", "frame_time.png", "error_vs_ms.png",
                           "error_vs_frames.png"})
    ASSERT_TRUE(write_file_text(dir / name, std::string("earlier run's ") + name));
  ASSERT_TRUE(write_file_text(dir / "notes.txt", "the user's own notes"));
}

TEST(HostileOutputs, RecordOntoTheRunsOwnFilesOrItsSceneIsRefused) {
  const fs::path dir = scratch("record");
  const fs::path out = dir / "out";
  for (const std::string& record : {(out / "cost.json").string(), (out / ".." / "out" / "screenshot.png").string(),
                                    (out / "cost.txt").string()}) {
    const CommandRun r = run_headless("play --headless --frames 3 --size 32x24 --out '" + out.string() + "' --record '" +
                                      record + "'");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("is the same file as the run's"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out)) << "refused before anything was written";
  }
  ASSERT_TRUE(write_file_text(dir / "scene.json", "{\"the user's\": \"scene\"}"));
  const CommandRun r = run_headless("play --no-render --frames 3 --scene '" + (dir / "scene.json").string() +
                                    "' --out '" + out.string() + "' --record '" + (dir / "scene.json").string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("which this run reads"), std::string::npos) << r.output;
  EXPECT_EQ(text_of(dir / "scene.json"), "{\"the user's\": \"scene\"}");
  fs::remove_all(dir);
}

TEST(HostileOutputs, ASecondRunIntoAFolderInUseIsRefusedAndTouchesNothing) {
  const fs::path dir = scratch("busy");
  ASSERT_TRUE(write_file_text(dir / "cost.json", "the running run's"));
  auto lock = FolderLock::acquire(dir, "a test");  // stands for the first run
  ASSERT_TRUE(lock);
  CommandRun r = run_headless("play --no-render --frames 3 --out '" + dir.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("another rubble process is using this folder"), std::string::npos) << r.output;
  EXPECT_EQ(text_of(dir / "cost.json"), "the running run's");
  r = run_headless("replay assets/replays/demo.jsonl --no-render --quiet --report '" + dir.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("another rubble process is using this folder for a replay report"), std::string::npos)
      << r.output;
  EXPECT_EQ(text_of(dir / "cost.json"), "the running run's");
  fs::remove_all(dir);
}

TEST(HostileOutputs, AReportClearsTheEarlierSetAndWritesItsMarkerLast) {
  const fs::path dir = scratch("report");
  plant_earlier_report(dir);
  const CommandRun r = run_headless("replay assets/replays/demo.jsonl --no-render --quiet --report '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir / "error_vs_ms.png")) << "an earlier run's plot must not stand beside this run's report";
  EXPECT_FALSE(fs::exists(dir / "error_vs_frames.png"));
  EXPECT_EQ(text_of(dir / "notes.txt"), "the user's own notes");
  const nlohmann::json s = nlohmann::json::parse(text_of(dir / "summary.json"));
  EXPECT_GT(s["frames"].get<int>(), 0);
  EXPECT_FALSE(s["interrupted"].get<bool>());
  EXPECT_EQ(text_of(dir / "report.md").find("Interrupted"), std::string::npos);
  const auto marker = fs::last_write_time(dir / "summary.json");
  for (const char* name : {"report.md", "frames.csv", "frame_time.png"}) {
    EXPECT_NE(text_of(dir / name).rfind("earlier run's", 0), 0u) << name;
    EXPECT_LE(fs::last_write_time(dir / name), marker) << name << " after the marker";
  }
  fs::remove_all(dir);
}

TEST(HostileOutputs, AKilledReportRunNeverLooksComplete) {
  const fs::path dir = scratch("killed");
  plant_earlier_report(dir);
  // Paced: 480 ticks at 60 Hz, 8 s, so the kill lands mid-play.
  const pid_t pid = start("replay assets/replays/demo.jsonl --paced --no-render --quiet --report '" + dir.string() + "'");
  // The earlier marker goes first, then the rest of the set; the kill comes once it is all gone.
  ASSERT_TRUE(wait_for([&] { return !fs::exists(dir / "error_vs_frames.png"); }));
  EXPECT_FALSE(fs::exists(dir / "summary.json")) << "the marker goes first";
  ::kill(pid, SIGKILL);
  bool signalled = false;
  wait_exit(pid, &signalled);
  ASSERT_TRUE(signalled) << "the run ended before it could be killed";
  for (const char* name : {"summary.json", "report.md", "frames.csv", "frame_time.png", "error_vs_ms.png"})
    EXPECT_FALSE(fs::exists(dir / name)) << name << " of the earlier run is still there";
  EXPECT_EQ(text_of(dir / "notes.txt"), "the user's own notes");
  fs::remove_all(dir);
}

TEST(HostileOutputs, ASuiteClearsTheEarlierSuitesSetBeforeItRuns) {
  const fs::path dir = scratch("suite");
  const fs::path run = dir / "replays" / "demo-timedemo-keep-complete";
  fs::create_directories(run);
  plant_earlier_report(run);
  for (const char* name : {"report.md", "octree.txt", "octree.json", "render.txt", "physics.json"})
    ASSERT_TRUE(write_file_text(dir / name, std::string("earlier suite's ") + name));
  ASSERT_TRUE(write_file_text(dir / "my_notes.md", "the user's"));
  const pid_t pid = start("bench suite --quick --report '" + dir.string() + "'");
  ASSERT_TRUE(wait_for([&] { return !fs::exists(run / "error_vs_frames.png"); }));
  ::kill(pid, SIGKILL);
  wait_exit(pid);
  for (const char* name : {"report.md", "octree.txt", "octree.json", "render.txt", "physics.json"})
    EXPECT_FALSE(fs::exists(dir / name)) << name << " of the earlier suite is still there";
  EXPECT_FALSE(fs::exists(run / "summary.json"));
  EXPECT_FALSE(fs::exists(run / "error_vs_ms.png"));
  EXPECT_EQ(text_of(dir / "my_notes.md"), "the user's");
  EXPECT_EQ(text_of(run / "notes.txt"), "the user's own notes");
  fs::remove_all(dir);
}

TEST(HostileOutputs, AnInterruptedRunSaysSoInEveryFileItWrites) {
  const fs::path dir = scratch("interrupted");
  const fs::path report = dir / "report", out = dir / "play";
  fs::create_directories(report);
  // SIGINT once the run is past installing its handlers (its progress line: ticks played),
  // however long it took to start (a sanitizer build on a loaded machine).
  pid_t pid = start("replay assets/replays/demo.jsonl --paced --no-render --report '" + report.string() + "'",
                    dir / "replay.log");
  ASSERT_TRUE(wait_for([&] { return text_of(dir / "replay.log").find("tick 60/") != std::string::npos; }))
      << text_of(dir / "replay.log");
  ::kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid), 130);
  const nlohmann::json s = nlohmann::json::parse(text_of(report / "summary.json"));
  EXPECT_TRUE(s["interrupted"].get<bool>());
  EXPECT_NE(text_of(report / "report.md").find("**Interrupted**"), std::string::npos) << text_of(report / "report.md");

  pid = start("play --headless --no-render --frames 1000000 --out '" + out.string() + "'", dir / "play.log");
  ASSERT_TRUE(wait_for([&] { return text_of(dir / "play.log").find("CPU frame") != std::string::npos; }))
      << text_of(dir / "play.log");
  ::kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid), 130);
  const nlohmann::json cost = nlohmann::json::parse(text_of(out / "cost.json"));
  EXPECT_TRUE(cost["interrupted"].get<bool>());
  EXPECT_EQ(text_of(out / "cost.txt").rfind("interrupted by signal 2 after ", 0), 0u) << text_of(out / "cost.txt");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rubble
