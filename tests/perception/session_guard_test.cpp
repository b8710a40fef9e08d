// The trial log against files it did not write (issue 30): a trials.csv that is not Rubble's is
// refused and never cut, values that do not fit their column (a trial_index past 2^31, a seed of
// -1, a flag of 2) are refused naming the line, and a header cut off by a kill is still ours.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "rubble/core/file.hpp"
#include "perception/trial_log.hpp"

namespace rubble::perception {
namespace {

namespace fs = std::filesystem;

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / ("rubble_session_guard_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string good_line() {
  TrialRow row;  // a valid row; the cells under test are replaced
  row.participant_id.push_back('P');
  std::string line = to_csv_line(row);
  line.pop_back();  // the newline
  return line;
}

// The line with cell `column` (0-based) replaced.
std::string with_cell(int column, const std::string& value) {
  std::string line = good_line();
  std::size_t start = 0;
  for (int c = 0; c < column; ++c) start = line.find(',', start) + 1;
  line.replace(start, line.find(',', start) - start, value);
  return line;
}

TEST(SessionGuard, ValuesThatDoNotFitTheirColumnAreRefusedNamingIt) {
  auto good = parse_csv_line(good_line(), 2);
  ASSERT_TRUE(good) << good.error().message;
  const struct {
    int column;
    const char* value;
    const char* message;
  } cases[] = {
      {2, "2147483648", "trial_index must lie in [0, 2147483647], got 2147483648"},  // was wrapped to -2^31
      {2, "4294967296", "trial_index must lie in"},                                   // was wrapped to 0
      {2, "99999999999999999999", "trial_index must lie in"},
      {2, "-1", "trial_index must lie in"},
      {2, " 3", "trial_index must be a whole number"},
      {1, "0", "session_id must lie in"},
      {1, "2147483649", "session_id must lie in"},
      {6, "-1", "seed must be a whole number"},  // was read as 2^64 - 1
      {6, "+5", "seed must be a whole number"},
      {6, "18446744073709551616", "seed must lie in"},
      {5, "2", "is_catch must be 0 or 1"},
      {12, "yes", "correct must be 0 or 1"},
      {16, "", "reversal must be 0 or 1"},
      {10, "3", "target_interval must lie in [1, 2]"},
      {11, "-2", "response must lie in [0, 2]"},
      {8, "3000000000", "delay_frames_requested must lie in"},
      {19, "-4", "block must lie in"},
  };
  for (const auto& c : cases) {
    auto r = parse_csv_line(with_cell(c.column, c.value), 7);
    ASSERT_FALSE(r) << c.value;
    std::string want = "trials.csv line 7: ";
    want += c.message;
    EXPECT_NE(r.error().message.find(want), std::string::npos)
        << r.error().message;
  }
}

TEST(SessionGuard, AFileThatIsNotRubblesIsRefusedAndLeftAlone) {
  const fs::path dir = scratch();
  const fs::path csv = dir / "trials.csv";
  // No newline at all: the old reader took the whole file for a cut-off row and cut it to 0.
  for (const std::string& text : {std::string("my own notes, no newline"), std::string("a,b,c\n1,2,3\n"),
                                  std::string("participant_id,session_id\n"), std::string("\x89PNG\r\n\x1a", 7)}) {
    ASSERT_TRUE(write_file_text(csv, text));
    auto r = read_trial_file(csv);
    ASSERT_FALSE(r) << text;
    EXPECT_NE(r.error().message.find("not a Rubble trials.csv"), std::string::npos) << r.error().message;
    EXPECT_EQ(read_file_text(csv, 1000).value(), text);
  }
  fs::remove_all(dir);
}

TEST(SessionGuard, AHeaderCutOffByAKillIsStillOurs) {
  const fs::path dir = scratch();
  const fs::path csv = dir / "trials.csv";
  ASSERT_TRUE(write_file_text(csv, trial_csv_header().substr(0, 20)));
  auto r = read_trial_file(csv);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_TRUE(r.value().dropped_partial);
  EXPECT_EQ(r.value().complete_bytes, 0u);
  EXPECT_TRUE(r.value().rows.empty());
  fs::remove_all(dir);
}

TEST(SessionGuard, TheLogNeverFollowsAPlantedLink) {
  const fs::path dir = scratch();
  ASSERT_TRUE(write_file_text(dir / "thesis.csv", trial_csv_header() + "\n"));
  fs::create_symlink(dir / "thesis.csv", dir / "trials.csv");
  auto log = TrialLog::open(dir / "trials.csv");
  EXPECT_FALSE(log);
  EXPECT_EQ(read_file_text(dir / "thesis.csv", 10000).value(), trial_csv_header() + "\n");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rubble::perception
