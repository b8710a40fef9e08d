// `rubble perceive` against session folders it cannot trust (issue 30): --resume with nothing
// to resume, another participant's log, a trials.csv that is not Rubble's, a trial_index past
// 2^31, a broken session.json and a second process are all refused before any file is made or
// touched; three runs of one session in a row keep three entries with three run ids.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "rubble/core/file.hpp"
#include "run_rubble.hpp"
#include "test_support.hpp"

namespace rubble {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return test::scratch_dir("session-guard-" + name); }

std::string text_of(const fs::path& p) { return test::text_or_missing(p); }

std::string session(const std::string& participant, const fs::path& out, const std::string& more = "") {
  return "perceive --participant " + participant + " --out '" + out.string() +
         "' --headless --simulate-observer threshold=7,slope=3,lapse=0 " + more;
}

TEST(PerceiveSessionGuard, ResumeWithNothingToResumeIsRefused) {
  const fs::path dir = scratch("nothing");
  CommandRun r = run_rubble(session("P01", dir / "missing", "--resume"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("there is no session to resume"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "missing")) << "nothing is made";

  fs::create_directories(dir / "empty");
  r = run_rubble(session("P01", dir / "empty", "--resume"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("holds no trials.csv, so there is nothing to resume"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(dir / "empty"));

  // Another participant's log: refused, and both files stay byte for byte.
  const fs::path other = dir / "other";
  r = run_rubble(session("P01", other, "--max-trials 3"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string csv = text_of(other / "trials.csv"), json = text_of(other / "session.json");
  r = run_rubble(session("P02", other, "--resume"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("holds no trials of participant P02 session 1 (only 3 of other participants or sessions)"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(text_of(other / "trials.csv"), csv);
  EXPECT_EQ(text_of(other / "session.json"), json);
  // The same for another session of the same participant.
  r = run_rubble(session("P01", other, "--resume --session 2"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_EQ(text_of(other / "trials.csv"), csv);
  fs::remove_all(dir);
}

TEST(PerceiveSessionGuard, AForeignTrialsCsvIsRefusedAndNeverTouched) {
  const fs::path dir = scratch("foreign");
  for (const std::string& text : {std::string("my thesis data, one line, no newline"), std::string("a,b\n1,2\n")}) {
    ASSERT_TRUE(write_file_text(dir / "trials.csv", text));
    for (const char* more : {"", "--resume"}) {
      const CommandRun r = run_rubble(session("P01", dir, more));
      EXPECT_EQ(r.exit_code, 1) << r.output;
      EXPECT_NE(r.output.find("not a Rubble trials.csv"), std::string::npos) << r.output;
      EXPECT_EQ(text_of(dir / "trials.csv"), text);
      EXPECT_FALSE(fs::exists(dir / "session.json"));
    }
  }
  fs::remove_all(dir);
}

TEST(PerceiveSessionGuard, ATrialIndexPast2To31IsRefusedNotWrapped) {
  const fs::path dir = scratch("index");
  CommandRun r = run_rubble(session("P01", dir, "--max-trials 2"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::string csv = text_of(dir / "trials.csv");
  // The last row's trial_index (third column) 1 -> 2^32 + 1, which an int read as 1.
  const std::size_t row = csv.rfind('\n', csv.size() - 2) + 1;
  const std::size_t c2 = csv.find(',', csv.find(',', row) + 1) + 1;
  csv.replace(c2, csv.find(',', c2) - c2, "4294967297");
  ASSERT_TRUE(write_file_text(dir / "trials.csv", csv));
  const std::string json = text_of(dir / "session.json");
  r = run_rubble(session("P01", dir, "--resume"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("trial_index must lie in [0, 2147483647], got 4294967297"), std::string::npos) << r.output;
  EXPECT_EQ(text_of(dir / "trials.csv"), csv);
  EXPECT_EQ(text_of(dir / "session.json"), json);
  fs::remove_all(dir);
}

TEST(PerceiveSessionGuard, ABrokenSessionJsonIsRefusedBeforeAnyFileIsMade) {
  const fs::path dir = scratch("broken");
  for (const std::string& text : {std::string("{\"runs\": [1, 2"), std::string("{\"runs\": [17]}"), std::string("[]")}) {
    ASSERT_TRUE(write_file_text(dir / "session.json", text));
    const CommandRun r = run_rubble(session("P01", dir));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("is not a Rubble session file"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "trials.csv")) << "refused only after trials.csv was made";
    EXPECT_EQ(text_of(dir / "session.json"), text);
  }
  fs::remove_all(dir);
}

TEST(PerceiveSessionGuard, ASecondProcessOnOneSessionFolderIsRefused) {
  const fs::path dir = scratch("lock");
  auto lock = FolderLock::acquire(dir, "a test");  // stands for a session in progress
  ASSERT_TRUE(lock);
  const CommandRun r = run_rubble(session("P01", dir));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("another rubble process is using this folder for a perception session"), std::string::npos)
      << r.output;
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(PerceiveSessionGuard, RunsInQuickSuccessionKeepAnEntryAndARunIdEach) {
  const fs::path dir = scratch("runs");
  CommandRun r = run_rubble(session("P01", dir, "--max-trials 1"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (int i = 0; i < 2; ++i) {
    r = run_rubble(session("P01", dir, "--max-trials 1 --resume"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const nlohmann::json s = nlohmann::json::parse(text_of(dir / "session.json"));
  ASSERT_EQ(s["runs"].size(), 3u) << s.dump(2);
  std::set<std::string> ids;
  for (const auto& run : s["runs"]) ids.insert(run["run_id"].get<std::string>());
  EXPECT_EQ(ids.size(), 3u) << s.dump(2);
  EXPECT_EQ(s["runs"][2]["resumed_after_trials"].get<int>(), 2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rubble
