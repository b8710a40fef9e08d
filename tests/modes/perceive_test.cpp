// `rubble perceive` end to end: a simulated observer's threshold recovered by
// tools/fit_psychometric.py over several seeds, a session killed with SIGKILL and resumed, and
// a scripted session in a window under Xvfb.

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_rubble.hpp"
#include "xvfb_run.hpp"

namespace rubble {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("rubble_perceive_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// One condition of the shipped experiment (the same scene, event and staircases), so a
// session is about a hundred trials.
fs::path one_condition_experiment(const fs::path& dir) {
  std::ifstream in(fs::path(RUBBLE_SOURCE_DIR) / "assets/experiments/refinement.json");
  nlohmann::json e = nlohmann::json::parse(in);
  e["scene"] = (fs::path(RUBBLE_SOURCE_DIR) / "assets/scenes/teapot.json").string();
  e["conditions"] = nlohmann::json::array({e["conditions"][0]});
  const fs::path p = dir / "one.json";
  std::ofstream(p) << e.dump(2);
  return p;
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// The columns that say what a trial was and how it was answered (not when, nor how fast).
std::vector<std::string> completed_trials(const fs::path& csv) {
  std::vector<std::string> out;
  const auto lines = lines_of(csv);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::vector<std::string> c;
    std::stringstream ss(lines[i]);
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    if (c.size() < 16 || !c[15].empty()) continue;  // excluded trials are shown again
    out.push_back(c[3] + "," + c[4] + "," + c[5] + "," + c[6] + "," + c[8] + "," + c[9] + "," + c[10] + "," + c[12]);
  }
  return out;
}

std::string staircase_summary(const std::string& output) {
  std::string out;
  std::stringstream ss(output);
  for (std::string l; std::getline(ss, l);)
    if (l.find(" high: ") != std::string::npos) out += l + "\n";
  return out;
}

// Starts `shell_command` and returns its pid once `csv` holds `rows` trials (or after 120 s).
pid_t start_until_rows(const std::string& shell_command, const fs::path& csv, std::size_t rows) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", shell_command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (pid > 0 && lines_of(csv).size() < rows + 1 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  return pid;
}

TEST(Perceive, SimulatedObserverThresholdIsRecovered) {
  const fs::path dir = scratch("fit");
  const fs::path experiment = one_condition_experiment(dir);
  std::vector<double> thresholds;
  for (int seed = 1; seed <= 5; ++seed) {
    const fs::path out = dir / ("seed" + std::to_string(seed));
    const CommandRun r = run_rubble("perceive --experiment '" + experiment.string() + "' --participant S" +
                                    std::to_string(seed) + " --seed " + std::to_string(seed) + " --out '" + out.string() +
                                    "' --headless --simulate-observer threshold=7,slope=3,lapse=0,seed=" + std::to_string(seed));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const fs::path json = out / "fit.json";
    const std::string fit = "/usr/bin/python3 '" RUBBLE_SOURCE_DIR "/tools/fit_psychometric.py' '" + out.string() +
                            "' --bootstrap 0 --json '" + json.string() + "' 2>&1";
    ASSERT_EQ(std::system(fit.c_str()), 0) << fit;
    std::ifstream in(json);
    const nlohmann::json j = nlohmann::json::parse(in);
    const auto& c = j["conditions"]["large-still-3-pop"];
    thresholds.push_back(c["threshold_frames"].get<double>());
    EXPECT_GE(c["trials"].get<int>(), 80);
    std::printf("seed %d: fitted 75 %% threshold %.2f frames (set 7), %d trials, catch accuracy %.2f\n", seed,
                thresholds.back(), c["trials"].get<int>(), c["catch_accuracy"].get<double>());
  }
  for (const double t : thresholds) EXPECT_NEAR(t, 7.0, 0.3 * 7.0);
  std::vector<double> sorted = thresholds;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_NEAR(sorted[2], 7.0, 0.1 * 7.0) << "the median of five seeds";
  fs::remove_all(dir);
}

TEST(Perceive, SessionKilledMidwayResumesWithEveryTrialOnce) {
  const fs::path dir = scratch("kill");
  const fs::path experiment = one_condition_experiment(dir);
  const std::string common = "perceive --experiment '" + experiment.string() +
                             "' --participant P05 --seed 11 --headless --simulate-observer threshold=6,slope=2.5,lapse=0.02 --out ";
  const CommandRun whole = run_rubble(common + "'" + (dir / "whole").string() + "'");
  ASSERT_EQ(whole.exit_code, 0) << whole.output;

  const fs::path killed = dir / "killed";
  fs::create_directories(killed);
  int kills = 0;
  for (std::size_t at_rows : {15u, 45u}) {
    const std::string cmd = "exec '" RUBBLE_BINARY "' " + common + "'" + killed.string() + "'" +
                            (kills > 0 ? " --resume" : "") + " > /dev/null 2>&1";
    const pid_t pid = start_until_rows(cmd, killed / "trials.csv", at_rows);
    ASSERT_GE(pid, 0);
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the session ended before it could be killed";
    ++kills;
  }
  const CommandRun resumed = run_rubble(common + "'" + killed.string() + "' --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resumed after"), std::string::npos) << resumed.output;

  const auto a = completed_trials(dir / "whole" / "trials.csv");
  const auto b = completed_trials(killed / "trials.csv");
  EXPECT_EQ(a.size(), b.size());
  EXPECT_EQ(a, b) << "every completed trial exactly once, in the same order, with the same answers";
  EXPECT_EQ(staircase_summary(whole.output), staircase_summary(resumed.output));
  EXPECT_FALSE(staircase_summary(resumed.output).empty()) << resumed.output;
  // Trial indices never repeat.
  std::vector<std::string> indices;
  const auto rows = lines_of(killed / "trials.csv");
  for (std::size_t i = 1; i < rows.size(); ++i) indices.push_back(rows[i].substr(0, rows[i].find(',', rows[i].find(',', 4) + 1)));
  std::sort(indices.begin(), indices.end());
  EXPECT_EQ(std::adjacent_find(indices.begin(), indices.end()), indices.end());
  // The same session without --resume is refused: nothing is overwritten.
  const CommandRun again = run_rubble(common + "'" + killed.string() + "'");
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(again.output.find("pass --resume"), std::string::npos) << again.output;
  fs::remove_all(dir);
}

TEST(Perceive, SigintStopsAHeadlessSessionAtTheNextTrialAndSaysSo) {
  const fs::path dir = scratch("sigint");
  const fs::path experiment = one_condition_experiment(dir);
  const std::string cmd = "exec '" RUBBLE_BINARY "' perceive --experiment '" + experiment.string() +
                          "' --participant P06 --headless --simulate-observer threshold=7,slope=3,lapse=0 --out '" +
                          dir.string() + "' > /dev/null 2>&1";
  const pid_t pid = start_until_rows(cmd, dir / "trials.csv", 10);
  ASSERT_GE(pid, 0);
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "SIGINT must end the session cleanly, not kill it";
  EXPECT_EQ(WEXITSTATUS(status), 130);
  std::ifstream in(dir / "session.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  const auto& run = s["runs"].back();
  EXPECT_TRUE(run["interrupted"].get<bool>());
  EXPECT_EQ(run["end"].get<std::string>(), "interrupted by signal 2");
  EXPECT_EQ(run["trials_shown"].get<int>() + 1, static_cast<int>(lines_of(dir / "trials.csv").size()))
      << "every trial shown is in trials.csv";
  fs::remove_all(dir);
}

TEST(Perceive, RefusesNamesAsParticipantIdsAndHeadlessWithoutAnObserver) {
  const fs::path dir = scratch("refuse");
  CommandRun r = run_rubble("perceive --participant 'jane.doe@example.org' --out '" + dir.string() + "' --headless "
                            "--simulate-observer threshold=7,slope=3,lapse=0");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("pseudonymous"), std::string::npos) << r.output;
  r = run_rubble("perceive --participant P01 --out '" + dir.string() + "' --headless");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--headless needs --simulate-observer"), std::string::npos) << r.output;
  r = run_rubble("perceive --participant P01 --out '" + dir.string() + "' --headless --simulate-observer threshold=nan,slope=3,lapse=0");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("threshold must be a finite number"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

TEST(Perceive, ScriptedSessionInAWindowUnderXvfb) {
  if (!test::xvfb_available()) GTEST_SKIP() << "xvfb-run is not installed";
  const fs::path dir = scratch("window");
  const fs::path experiment = one_condition_experiment(dir);
  // Space leaves the instructions; then two trials answered 1 and 2.
  const CommandRun window = test::run_under_xvfb(
      "'" RUBBLE_BINARY "' perceive --experiment '" + experiment.string() + "' --participant W01 --out '" +
          (dir / "out").string() + "' --size 320x240 --keys space,1,2 --max-trials 2 --screenshots '" +
          (dir / "shots").string() + "' --viewing-distance-cm 60",
      "640x480x24");
  const std::string& output = window.output;
  ASSERT_EQ(window.exit_code, 0) << output;
  const auto rows = lines_of(dir / "out" / "trials.csv");
  ASSERT_EQ(rows.size(), 3u) << output;
  EXPECT_NE(rows[1].find(",person,"), std::string::npos) << rows[1];
  for (const char* png : {"instructions.png", "fixation.png", "interval.png", "response.png"})
    EXPECT_TRUE(fs::is_regular_file(dir / "shots" / png)) << png << "\n" << output;
  std::ifstream in(dir / "out" / "session.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  const auto& run = s["runs"].back();
  EXPECT_EQ(run["viewing_distance_cm"].get<double>(), 60.0);
  EXPECT_TRUE(run["display"]["window"].get<bool>());
  EXPECT_FALSE(run["display"]["gl_renderer"].get<std::string>().empty());
  EXPECT_EQ(run["end"].get<std::string>(), "paused after --max-trials");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rubble
