#include "perception/trial_log.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cctype>
#include <cstring>
#include <limits>
#include <sstream>

#include "rubble/core/file.hpp"

namespace rubble::perception {
namespace {

const char* const kColumns[] = {
    "participant_id", "session_id", "trial_index", "condition_id", "staircase_id", "is_catch", "seed",
    "scene", "delay_frames_requested", "delay_frames_shown", "target_interval", "response", "correct",
    "rt_ms", "max_frame_ms_in_stimulus", "excluded_reason", "reversal", "step_frames", "staircase_value",
    "block", "presentation", "levels", "observer", "time_utc"};
constexpr std::size_t kColumnCount = sizeof(kColumns) / sizeof(kColumns[0]);

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// A whole number in [lo, hi] (every column is an int in memory: a value past 2^31 would wrap).
Result<int> whole(const std::string& s, const char* column, int line, long long lo = std::numeric_limits<int>::min(),
                  long long hi = std::numeric_limits<int>::max()) {
  try {
    std::size_t used = 0;
    const long long v = std::stoll(s, &used);
    if (used == s.size() && !s.empty() && !std::isspace(static_cast<unsigned char>(s[0]))) {
      if (v < lo || v > hi)
        return make_error("trials.csv line ", line, ": ", column, " must lie in [", lo, ", ", hi, "], got ", s);
      return static_cast<int>(v);
    }
  } catch (const std::out_of_range&) {
    return make_error("trials.csv line ", line, ": ", column, " must lie in [", lo, ", ", hi, "], got ", s);
  } catch (const std::exception&) {
  }
  return make_error("trials.csv line ", line, ": ", column, " must be a whole number, got '", s, "'");
}

Result<bool> flag(const std::string& s, const char* column, int line) {
  if (s == "0" || s == "1") return s == "1";
  return make_error("trials.csv line ", line, ": ", column, " must be 0 or 1, got '", s, "'");
}

Result<double> real(const std::string& s, const char* column, int line) {
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used == s.size()) return v;
  } catch (const std::exception&) {
  }
  return make_error("trials.csv line ", line, ": ", column, " must be a number, got '", s, "'");
}

Error os_error(const char* what, const std::filesystem::path& path) {
  return make_error("cannot ", what, " ", path.string(), ": ", std::strerror(errno));
}

}  // namespace

const std::string& trial_csv_header() {
  static const std::string header = [] {
    std::string h;
    for (const char* c : kColumns) h += std::string(h.empty() ? "" : ",") + c;
    return h;
  }();
  return header;
}

std::string to_csv_line(const TrialRow& r) {
  const std::vector<std::string> v{r.participant_id,
                                   std::to_string(r.session_id),
                                   std::to_string(r.trial_index),
                                   r.condition_id,
                                   r.staircase_id,
                                   r.is_catch ? "1" : "0",
                                   std::to_string(r.seed),
                                   r.scene,
                                   std::to_string(r.delay_frames_requested),
                                   std::to_string(r.delay_frames_shown),
                                   std::to_string(r.target_interval),
                                   std::to_string(r.response),
                                   r.correct ? "1" : "0",
                                   fixed(r.rt_ms, 1),
                                   fixed(r.max_frame_ms_in_stimulus, 3),
                                   r.excluded_reason,
                                   r.reversal ? "1" : "0",
                                   fixed(r.step_frames, 6),
                                   fixed(r.staircase_value, 6),
                                   std::to_string(r.block),
                                   r.presentation,
                                   std::to_string(r.levels),
                                   r.observer,
                                   r.time_utc};
  std::string line;
  for (const std::string& cell : v) line += (line.empty() ? "" : ",") + cell;
  return line + "\n";
}

Result<TrialRow> parse_csv_line(const std::string& line, int n) {
  const std::vector<std::string> c = split(line);
  if (c.size() != kColumnCount)
    return make_error("trials.csv line ", n, ": expected ", kColumnCount, " columns, got ", c.size());
  TrialRow r;
  r.participant_id = c[0];
  RUBBLE_TRY(r.session_id, whole(c[1], "session_id", n, 1));
  RUBBLE_TRY(r.trial_index, whole(c[2], "trial_index", n, 0));
  r.condition_id = c[3];
  r.staircase_id = c[4];
  RUBBLE_TRY(r.is_catch, flag(c[5], "is_catch", n));
  if (c[6].empty() || c[6].find_first_not_of("0123456789") != std::string::npos)  // stoull takes "-1" as 2^64 - 1
    return make_error("trials.csv line ", n, ": seed must be a whole number, got '", c[6], "'");
  try {
    r.seed = std::stoull(c[6]);
  } catch (const std::exception&) {
    return make_error("trials.csv line ", n, ": seed must lie in [0, 2^64 - 1], got ", c[6]);
  }
  r.scene = c[7];
  RUBBLE_TRY(r.delay_frames_requested, whole(c[8], "delay_frames_requested", n, 0));
  RUBBLE_TRY(r.delay_frames_shown, whole(c[9], "delay_frames_shown", n, 0));
  RUBBLE_TRY(r.target_interval, whole(c[10], "target_interval", n, 1, 2));
  RUBBLE_TRY(r.response, whole(c[11], "response", n, 0, 2));
  RUBBLE_TRY(r.correct, flag(c[12], "correct", n));
  RUBBLE_TRY(r.rt_ms, real(c[13], "rt_ms", n));
  RUBBLE_TRY(r.max_frame_ms_in_stimulus, real(c[14], "max_frame_ms_in_stimulus", n));
  r.excluded_reason = c[15];
  RUBBLE_TRY(r.reversal, flag(c[16], "reversal", n));
  RUBBLE_TRY(r.step_frames, real(c[17], "step_frames", n));
  RUBBLE_TRY(r.staircase_value, real(c[18], "staircase_value", n));
  RUBBLE_TRY(r.block, whole(c[19], "block", n, 0));
  r.presentation = c[20];
  RUBBLE_TRY(r.levels, whole(c[21], "levels", n, 0));
  r.observer = c[22];
  r.time_utc = c[23];
  return r;
}

Result<TrialFile> read_trial_file(const std::filesystem::path& path) {
  RUBBLE_TRY(const std::string text, read_file_text(path, 256u << 20));
  TrialFile f;
  std::size_t at = 0;
  int n = 0;
  while (at < text.size()) {
    const std::size_t nl = text.find('\n', at);
    if (nl == std::string::npos) {
      // Cut off by a kill mid-write: a row after the header, or the header itself (a prefix of
      // it). Anything else has no Rubble header and is not ours to cut.
      if (n == 0 && trial_csv_header().compare(0, text.size() - at, text, at, std::string::npos) != 0)
        return make_error(path.string(), ": not a Rubble trials.csv (its first line is not the expected header); "
                          "it is left as it is: move it away or use another --out");
      f.dropped_partial = true;
      break;
    }
    const std::string line = text.substr(at, nl - at);
    ++n;
    at = nl + 1;
    f.complete_bytes = at;
    if (n == 1) {
      if (line != trial_csv_header())
        return make_error(path.string(), ": not a Rubble trials.csv (its first line is not the expected header); "
                          "it is left as it is: move it away or use another --out");
      continue;
    }
    RUBBLE_TRY(TrialRow row, parse_csv_line(line, n));
    f.rows.push_back(std::move(row));
  }
  return f;
}

Result<TrialLog> TrialLog::open(const std::filesystem::path& path, std::optional<std::uint64_t> truncate_to) {
  TrialLog log;
  log.path_ = path;
  // O_NOFOLLOW: a symbolic link planted as trials.csv is never appended to nor cut.
  log.fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (log.fd_ < 0) return os_error("open", path);
  if (truncate_to && ::ftruncate(log.fd_, static_cast<off_t>(*truncate_to)) != 0) return os_error("truncate", path);
  const off_t size = ::lseek(log.fd_, 0, SEEK_END);
  if (size < 0) return os_error("seek in", path);
  if (size == 0) RUBBLE_TRY_VOID(log.write_all(trial_csv_header() + "\n"));
  return log;
}

TrialLog::TrialLog(TrialLog&& o) noexcept : fd_(o.fd_), path_(std::move(o.path_)) { o.fd_ = -1; }
TrialLog& TrialLog::operator=(TrialLog&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    path_ = std::move(o.path_);
    o.fd_ = -1;
  }
  return *this;
}
TrialLog::~TrialLog() {
  if (fd_ >= 0) ::close(fd_);
}

Result<void> TrialLog::write_all(const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return os_error("write to", path_);
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd_) != 0) return os_error("sync", path_);
  return success();
}

Result<void> TrialLog::append(const TrialRow& row) { return write_all(to_csv_line(row)); }

}  // namespace rubble::perception
