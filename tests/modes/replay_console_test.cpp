// `rubble replay`'s console summary says what the report says: the frames after the warm-up,
// one line per strategy played, each named (`--strategy all` plays three).

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_rubble.hpp"
#include "test_support.hpp"

namespace rubble {
namespace {

const std::filesystem::path kReplays = std::filesystem::path(RUBBLE_SOURCE_DIR) / "assets" / "replays";

// A path in single quotes for the shell (by append: see image_checks.hpp on GCC 12's -Wrestrict).
std::string q(const std::filesystem::path& p) { return test::shell_quoted(p); }

std::string two_decimals(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

TEST(ReplayConsole, TheSummaryIsTheReportsFiguresForEachStrategyNamed) {
  const auto dir = test::scratch_dir("replay-console");
  const CommandRun r = run_rubble("replay " + q(kReplays / "crate_stack.jsonl") +
                                  " --no-render --quiet --strategy all --warmup 25 --report " +
                                  q(dir / "report"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("strategies keep-complete, incremental, study"), std::string::npos) << r.output;
  // The replay has 600 ticks: every strategy's line counts the 575 the report measures.
  for (const char* strategy : {"keep-complete", "incremental", "study"})
    EXPECT_NE(r.output.find(std::string(strategy) + ": 575 frames measured (after 25 warm-up)"), std::string::npos)
        << strategy << "\n" << r.output;
  EXPECT_EQ(r.output.find("frames 600"), std::string::npos) << r.output;

  // The report's figures come from the first strategy's play: the console prints the same ones.
  std::ifstream in(dir / "report" / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["strategy"], "keep-complete");
  EXPECT_EQ(j["frames"], 575);
  const std::string line = "keep-complete: 575 frames measured (after 25 warm-up): frame median " +
                           two_decimals(j["frame_ms"]["p50"].get<double>()) + " ms, p99 " +
                           two_decimals(j["frame_ms"]["p99"].get<double>()) + " ms, max " +
                           two_decimals(j["frame_ms"]["max"].get<double>()) + " ms, " +
                           std::to_string(j["over_budget_frames"].get<int>()) + " over 16.67 ms";
  EXPECT_NE(r.output.find(line), std::string::npos) << line << "\n" << r.output;
  EXPECT_NE(r.output.find("matched (keep-complete); final state hash"), std::string::npos) << r.output;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rubble
