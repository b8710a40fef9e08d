// `rubble replay` and `rubble record` as users run them: every shipped replay verifies its
// checks whatever the thread count, an edited event is caught at the right tick and subsystem,
// a hand-written replay of every event kind plays and records, and runs repeat exactly.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_rubble.hpp"
#include "test_support.hpp"

namespace rubble {
namespace {

const std::filesystem::path kReplays = std::filesystem::path(RUBBLE_SOURCE_DIR) / "assets" / "replays";

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

TEST(Replay, EveryShippedReplayVerifiesWithOneAndTwoThreads) {
  int replays = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kReplays)) {
    if (entry.path().extension() != ".jsonl") continue;
    ++replays;
    for (int threads : {1, 2}) {
      SCOPED_TRACE(entry.path().filename().string() + " threads " + std::to_string(threads));
      const CommandRun r = run_rubble("replay '" + entry.path().string() + "' --no-render --quiet --verify --threads " +
                                      std::to_string(threads));
      EXPECT_EQ(r.exit_code, 0) << r.output;
      EXPECT_NE(r.output.find("verify: every check matched"), std::string::npos) << r.output;
    }
  }
  EXPECT_GE(replays, 10) << "a replay for each shipped scene";
}

TEST(Replay, AnEditedEventIsCaughtAtTheNextCheckInTheSubsystemItTouched) {
  const auto dir = test::scratch_dir("replay-edit");
  // The demo's blast (tick 304) made stronger: the bodies move otherwise from then on, and the
  // first check after it (tick 360) says physics.
  std::string demo = read_text(kReplays / "demo.jsonl");
  const auto blast = demo.find("\"blast\"");
  ASSERT_NE(blast, std::string::npos);
  const auto impulse = demo.find("\"impulse\":", blast);
  demo.replace(impulse, demo.find('}', impulse) - impulse, "\"impulse\":900.0");
  write_text(dir / "demo.jsonl", demo);
  const CommandRun physics = run_rubble("replay '" + (dir / "demo.jsonl").string() + "' --no-render --quiet --verify");
  EXPECT_EQ(physics.exit_code, 3) << physics.output;
  EXPECT_NE(physics.output.find("the physics state diverged at tick 360"), std::string::npos) << physics.output;
  EXPECT_NE(physics.output.find("checks: 5 of 8 matched"), std::string::npos) << physics.output;
  // The viewer has no physics: a clip changed at tick 100 shows in the volumes at tick 120.
  std::string viewer = read_text(kReplays / "viewer.jsonl");
  const auto clip = viewer.find("\"percent\":25");
  ASSERT_NE(clip, std::string::npos) << "the viewer's clip at tick 100 clips 25 %";
  viewer.replace(clip, 12, "\"percent\":26");
  write_text(dir / "viewer.jsonl", viewer);
  const CommandRun volumes = run_rubble("replay '" + (dir / "viewer.jsonl").string() + "' --no-render --quiet --verify");
  EXPECT_EQ(volumes.exit_code, 3) << volumes.output;
  EXPECT_NE(volumes.output.find("the volumes state diverged at tick 120"), std::string::npos) << volumes.output;
  std::filesystem::remove_all(dir);
}

TEST(Replay, AHandWrittenReplayOfEveryEventKindPlaysAndRecords) {
  const auto dir = test::scratch_dir("replay-hand");
  write_text(dir / "yard.json", R"({"name": "yard", "duration_s": 2,
    "camera": {"target": [0, 0.5, 0], "azimuth_deg": 20, "elevation_deg": 15, "distance_m": 4},
    "objects": [
      {"name": "wall", "kind": "wall", "source": {"generator": "brick_wall", "dims": [40, 20, 4]},
       "voxel_size_m": 0.05, "position_m": [-1, 0, 0]},
      {"name": "crate", "kind": "prop", "source": {"generator": "crate", "size": 6}, "voxel_size_m": 0.06,
       "position_m": [0.8, 0.01, 0.6]},
      {"name": "plinth", "kind": "static", "source": {"generator": "box", "dims": [8, 8, 8]}, "voxel_size_m": 0.05,
       "position_m": [-1.5, 0, 1]}]})");
  write_text(dir / "yard.jsonl", R"({"rubble_replay": 1, "scene": "yard.json", "seed": 7, "tick_hz": 60, "ticks": 120}
{"tick": 5, "camera": {"target": [0, 0.4, 0], "azimuth_deg": 40, "elevation_deg": 10, "distance_m": 3}}
{"tick": 10, "fire": {"from": [0, 0.5, 5], "to": [0, 0.5, 0], "speed": 300}}
{"tick": 20, "blast": {"at": [0.8, 0.2, 0.6], "radius": 0.3, "impulse": 50}}
{"tick": 30, "carve": {"at": [-0.5, 0.3, 0.1], "radius": 0.25}}
{"tick": 40, "clip": {"object": "plinth", "axis": "y", "percent": 50}}
)");
  const std::string report = (dir / "report").string();
  const CommandRun r = run_rubble("replay '" + (dir / "yard.jsonl").string() + "' --no-render --quiet --report '" + report + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto summary = nlohmann::json::parse(read_text(dir / "report" / "summary.json"));
  EXPECT_EQ(summary["checkpoints_total"], 0) << "a hand-written replay has no checks";
  EXPECT_FALSE(summary["final_hash"].get<std::string>().empty());
  // Recorded, every kind comes back with checks, and verifies.
  const CommandRun rec = run_rubble("record --from '" + (dir / "yard.jsonl").string() + "' --out '" +
                                    (dir / "again.jsonl").string() + "'");
  ASSERT_EQ(rec.exit_code, 0) << rec.output;
  const std::string again = read_text(dir / "again.jsonl");
  for (const char* kind : {"\"camera\"", "\"fire\"", "\"blast\"", "\"carve\"", "\"clip\"", "\"check\""})
    EXPECT_NE(again.find(kind), std::string::npos) << kind << " missing from\n" << again;
  const CommandRun verify = run_rubble("replay '" + (dir / "again.jsonl").string() + "' --no-render --quiet --verify");
  EXPECT_EQ(verify.exit_code, 0) << verify.output;
  // A clip naming a prop is refused with the line's reason.
  std::string bad = read_text(dir / "yard.jsonl");
  bad.replace(bad.find("\"plinth\""), 8, "\"crate\"");
  write_text(dir / "bad.jsonl", bad);
  const CommandRun refused = run_rubble("replay '" + (dir / "bad.jsonl").string() + "' --no-render --quiet");
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.output.find("\"crate\" is a physics object"), std::string::npos) << refused.output;
  std::filesystem::remove_all(dir);
}

TEST(Replay, APlayedSessionIsRecordedWithChecksThatVerify) {
  const auto dir = test::scratch_dir("replay-play");
  const std::string out = (dir / "stack.jsonl").string();
  const CommandRun play = run_rubble("play --scene stack --no-render --quiet --frames 120 --out '" + dir.string() +
                                     "' --record '" + out + "'");
  ASSERT_EQ(play.exit_code, 0) << play.output;
  EXPECT_NE(play.output.find("checks over 120 ticks"), std::string::npos) << play.output;
  const std::string text = read_text(out);
  EXPECT_EQ(text.rfind("{\"rubble_replay\":1,\"scene\":\"stack\"", 0), 0u) << text;
  const CommandRun verify = run_rubble("replay '" + out + "' --no-render --quiet --verify --threads 2");
  EXPECT_EQ(verify.exit_code, 0) << verify.output;
  std::filesystem::remove_all(dir);
}

TEST(Replay, TwoRunsWithoutARendererGiveTheSameLatenciesAndHashes) {
  const auto dir = test::scratch_dir("replay-twice");
  nlohmann::json runs[2];
  for (int i = 0; i < 2; ++i) {
    const std::string report = (dir / std::to_string(i)).string();
    const CommandRun r = run_rubble("replay '" + (kReplays / "courtyard.jsonl").string() + "' --no-render --quiet --threads " +
                                    std::to_string(i + 1) + " --report '" + report + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    runs[i] = nlohmann::json::parse(read_text(dir / std::to_string(i) / "summary.json"));
  }
  EXPECT_EQ(runs[0]["final_hash"], runs[1]["final_hash"]);
  EXPECT_EQ(runs[0]["octree"], runs[1]["octree"]) << runs[0]["octree"].dump() << "\n" << runs[1]["octree"].dump();
  EXPECT_GT(runs[0]["octree"]["jobs_started"].get<int>(), 100);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rubble

namespace rubble {
namespace {

TEST(BenchSuite, QuickRunWritesOneReport) {
  // As the README runs it (bench render draws headless).
  const auto dir = test::scratch_dir("suite");
  const CommandRun r = run_headless("bench suite --quick --report '" + (dir / "suite").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("[1/9] replay demo, timedemo, keep-complete"), std::string::npos) << r.output;
  const std::string md = read_text(dir / "suite" / "report.md");
  for (const char* part : {"| [demo](replays/demo-timedemo-keep-complete/report.md) | timedemo | keep-complete |",
                           "| [viewer](replays/viewer-timedemo-study/report.md) | timedemo | study |",
                           "seed-dfs", "## Render and physics"})
    EXPECT_NE(md.find(part), std::string::npos) << part << " not in\n" << md;
  EXPECT_TRUE(std::filesystem::exists(dir / "suite" / "replays" / "viewer-timedemo-study" / "summary.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "suite" / "octree.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "suite" / "physics.json"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rubble
