// A replay report is a set (issue 30): the earlier run's files (only the report's names) go
// before a new report is written, summary.json, the completion marker, comes last, and an
// interrupted run's report.md says so.

#include <gtest/gtest.h>

// GCC 12 at -O3 reports a false -Wrestrict inside std::string's assignment of a literal (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include <filesystem>
#include <string>

#include "replay/replay_report.hpp"
#include "rubble/core/file.hpp"
#include "test_support.hpp"

namespace rubble::replay {
namespace {

namespace fs = std::filesystem;

ReplayRun run_with_error_curve() {
  ReplayRun run;
  run.replay = "r.jsonl", run.scene = "s", run.pacing = "timedemo", run.strategy = "keep-complete";
  ErrorCurve c;
  c.strategy = "keep-complete";
  c.deformations = 1;
  ErrorPoint a, b;
  a.image_rmse = 5.0, a.octree_error = 1.0;
  b.frames = 1, b.ms = 16.0;
  c.points = {a, b};
  run.error_vs_time.push_back(c);
  return run;
}

std::string text_of(const fs::path& p) {
  auto t = read_file_text(p, 1u << 24);
  return t ? t.value() : std::string("(missing)");
}

TEST(ReportSet, AnEarlierRunsPlotsGoAndAUsersFilesStay) {
  const auto dir = test::scratch_dir("report-set");
  ReplayRun run = run_with_error_curve();
  ASSERT_TRUE(write_replay_report(run, dir));
  ASSERT_TRUE(fs::exists(dir / "error_vs_ms.png"));
  ASSERT_TRUE(write_file_text(dir / "notes.md", "mine"));
  run.error_vs_time.clear();  // this run measured no error: the old curves must not stay
  ASSERT_TRUE(write_replay_report(run, dir));
  EXPECT_FALSE(fs::exists(dir / "error_vs_ms.png"));
  EXPECT_FALSE(fs::exists(dir / "error_vs_frames.png"));
  EXPECT_TRUE(fs::exists(dir / "frame_time.png"));
  EXPECT_EQ(text_of(dir / "notes.md"), "mine");
  const auto marker = fs::last_write_time(dir / "summary.json");
  for (const char* name : {"report.md", "frames.csv", "frame_time.png"})
    EXPECT_LE(fs::last_write_time(dir / name), marker) << name << " was written after the marker";
  ASSERT_TRUE(clear_replay_report(dir));
  for (const std::string& name : replay_report_files()) EXPECT_FALSE(fs::exists(dir / name)) << name;
  EXPECT_EQ(text_of(dir / "notes.md"), "mine");
  fs::remove_all(dir);
}

TEST(ReportSet, AnInterruptedRunSaysSoInReportMdAndSummaryJson) {
  const auto dir = test::scratch_dir("report-interrupted");
  ReplayRun run = run_with_error_curve();
  run.interrupted = true;
  ASSERT_TRUE(write_replay_report(run, dir));
  EXPECT_NE(text_of(dir / "report.md").find("**Interrupted**"), std::string::npos) << text_of(dir / "report.md");
  EXPECT_NE(text_of(dir / "summary.json").find("\"interrupted\": true"), std::string::npos);
  run.interrupted = false;
  ASSERT_TRUE(write_replay_report(run, dir));
  EXPECT_EQ(text_of(dir / "report.md").find("Interrupted"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rubble::replay
