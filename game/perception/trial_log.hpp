#pragma once
// TrialLog: DIR/trials.csv, one row per trial, appended, flushed and synced (fsync) as each
// trial ends, so a crash or a kill loses at most the trial being shown. Read back on --resume;
// a last line cut off mid-write (no newline) is dropped: that trial was never completed.
// An append cannot go through the program's write-a-temporary-and-rename writer (that would
// rewrite the whole file per trial), so this one checks every write and the sync itself.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rubble/core/result.hpp"

namespace rubble::perception {

struct TrialRow {
  std::string participant_id;
  int session_id = 1;
  int trial_index = 0;
  std::string condition_id;
  std::string staircase_id;     // "high" / "low"
  bool is_catch = false;
  std::uint64_t seed = 0;
  std::string scene;
  int delay_frames_requested = 0;
  int delay_frames_shown = 0;
  int target_interval = 1;
  int response = 0;             // 1 / 2; 0 when excluded before an answer
  bool correct = false;
  double rt_ms = 0.0;
  double max_frame_ms_in_stimulus = 0.0;
  std::string excluded_reason;  // empty: the trial counts
  bool reversal = false;
  double step_frames = 0.0;     // the change this answer made to its staircase's value
  double staircase_value = 0.0; // the staircase's value before this trial (frames, exact)
  int block = 0;
  std::string presentation;     // "pop" / "blend"
  int levels = 0;
  std::string observer;         // "person" or the simulated observer's parameters
  std::string time_utc;         // when the trial ended
};

// The header line (no newline), the columns in order.
const std::string& trial_csv_header();
std::string to_csv_line(const TrialRow& row);  // with its newline
Result<TrialRow> parse_csv_line(const std::string& line, int line_number);

// Every row of a trials.csv; fails on a bad header or row. `dropped_partial` says whether a last
// line without its newline was left out.
struct TrialFile {
  std::vector<TrialRow> rows;
  bool dropped_partial = false;
  std::uint64_t complete_bytes = 0;  // the length up to the end of the last complete line
};
Result<TrialFile> read_trial_file(const std::filesystem::path& path);

class TrialLog {
 public:
  // Opens `path` for appending (made with its header when missing or empty). With
  // `truncate_to`, first cuts the file to that length (a partial last line from a kill).
  static Result<TrialLog> open(const std::filesystem::path& path, std::optional<std::uint64_t> truncate_to = {});
  TrialLog(TrialLog&& other) noexcept;
  TrialLog& operator=(TrialLog&& other) noexcept;
  TrialLog(const TrialLog&) = delete;
  TrialLog& operator=(const TrialLog&) = delete;
  ~TrialLog();

  // Writes the row and syncs it to the disk before returning.
  Result<void> append(const TrialRow& row);
  const std::filesystem::path& path() const { return path_; }

 private:
  TrialLog() = default;
  Result<void> write_all(const std::string& text);
  int fd_ = -1;
  std::filesystem::path path_;
};

}  // namespace rubble::perception
