#pragma once
// The report of `rubble replay --report DIR`: what one replay run measured (ReplayRun, filled by
// the replay command), the statistics computed from it (ReplaySummary, one to_json) and the files
// written from both: summary.json, frames.csv, PNG plots and report.md. The statistics and the
// files are described in docs/replay.md.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "rubble/core/result.hpp"

namespace rubble::runtime {
class CostReport;
}

namespace rubble::replay {

// One point of an error curve: the errors `frames` frames (`ms` milliseconds) after a deformation.
struct ErrorPoint {
  int frames = 0;
  double ms = 0.0;
  double image_rmse = 0.0;
  double psnr_db = 0.0;
  double octree_error = 0.0;
  double alpha_mae = 0.0;
};
// One strategy's error against run time after a deformation: the mean over the run's deformations
// at each frame since the deformation, until both errors reach zero.
struct ErrorCurve {
  std::string strategy;
  std::vector<ErrorPoint> points;
  std::size_t deformations = 0;
};

// What one replay run measured. Per-frame data covers every frame, warm-up included; the
// statistics leave the first warmup_frames out.
struct ReplayRun {
  std::string replay, scene, pacing /* "paced"|"timedemo" */, strategy;
  int threads = 0;
  std::string timing_method;
  std::size_t warmup_frames = 0;     // left out of every statistic
  const runtime::CostReport* costs = nullptr;  // every frame, warm-up included
  std::uint64_t octree_jobs_started = 0, octree_jobs_finished = 0, octree_jobs_cancelled = 0;
  std::vector<int> frames_to_first_level, frames_to_full;  // per deformation
  std::vector<std::uint64_t> nodes_built_per_frame;        // per frame, warm-up included
  int checkpoints_ok = 0, checkpoints_total = 0;
  std::string final_hash;
  std::vector<ErrorCurve> error_vs_time;  // one per strategy measured (may be empty)
  bool interrupted = false;               // stopped (Ctrl-C, SIGTERM) before the replay's end
};

// The definitions the statistics use, so the report and the tests name the same numbers.
inline constexpr double kStutterFactor = 2.5;      // a stutter: a frame over 2.5x the moving average
inline constexpr std::size_t kStutterWindow = 30;  // the moving average: the previous 30 frames

struct FrameTimeStats {
  double mean = 0.0, p50 = 0.0, p95 = 0.0, p99 = 0.0, p999 = 0.0, max = 0.0;
};
struct PhaseStats {
  std::string name;
  std::uint32_t depth = 0;  // nesting depth of the profile scope
  double mean = 0.0, p99 = 0.0, max = 0.0;
};
struct LatencyStats {  // frames from a deformation to an octree milestone
  std::size_t count = 0;
  double median = 0.0, p95 = 0.0;
  int max = 0;
};
struct OctreeStats {
  std::uint64_t jobs_started = 0, jobs_finished = 0, jobs_cancelled = 0;
  LatencyStats frames_to_first_level, frames_to_full;
  double nodes_built_mean = 0.0;
  std::uint64_t nodes_built_max = 0;
};
struct ErrorCurveStats {
  std::string strategy;
  std::size_t deformations = 0;
  std::vector<ErrorPoint> points;
  double auc_ms = 0.0;      // area under image RMSE over ms since the deformation (trapezoids)
  double auc_frames = 0.0;  // the same over frames since the deformation
  double peak_image_rmse = 0.0;
  // The first point where image RMSE and octree error are both zero; empty if never reached.
  std::optional<double> time_to_zero_ms;
  std::optional<int> time_to_zero_frames;
};

// The statistics of one run, computed from the frames after the warm-up.
struct ReplaySummary {
  std::string replay, scene, pacing, strategy, timing_method;
  bool interrupted = false;
  int threads = 0;
  std::size_t frames = 0;         // measured frames (after the warm-up)
  std::size_t warmup_frames = 0;  // left out (at most the frames the run had)
  FrameTimeStats frame_ms;
  double average_fps = 0.0;  // frames / total measured time
  double low_fps_1pct = 0.0, low_fps_01pct = 0.0;
  std::size_t over_budget_frames = 0, over_budget_longest_streak = 0;
  double over_budget_percent = 0.0;
  std::size_t stutters = 0;
  std::vector<PhaseStats> phases;  // in the cost report's tree order
  OctreeStats octree;
  std::vector<ErrorCurveStats> error_vs_time;
  int checkpoints_ok = 0, checkpoints_total = 0;
  std::string final_hash;
};

// CapFrameX's "x% low average" exactly as CapFrameX computes it (fraction 0.01 for the 1 % low,
// 0.001 for the 0.1 % low): 1000 / the mean of the frame times at or above their (1 - fraction)
// quantile, that quantile by rubble::quantile_r8 (Math.NET's, which CapFrameX calls), not by the
// project's percentile. 0 for no frames.
double capframex_low_average_fps(const std::vector<double>& frame_ms, double fraction);
// Frames over kStutterFactor times the mean of up to kStutterWindow frames before them (the first
// frame, with none before it, is never one).
std::size_t count_stutters(const std::vector<double>& frame_ms);
// The longest run of consecutive frames over `limit_ms`.
std::size_t longest_streak_over(const std::vector<double>& frame_ms, double limit_ms);
// The area under y(x) by the trapezoid rule over consecutive points.
double trapezoid_area(const std::vector<double>& x, const std::vector<double>& y);

ReplaySummary summarise_replay(const ReplayRun& run);
nlohmann::json to_json(const ReplaySummary& s);

// The files a replay report is (and only those: a user's other files in DIR are never touched).
// summary.json is the set's completion marker: removed first by clear_replay_report, written
// last by write_replay_report, so a report folder holding summary.json holds that run's whole
// set, and a killed run never looks complete nor keeps an earlier run's plots beside its own.
const std::vector<std::string>& replay_report_files();
Result<void> clear_replay_report(const std::filesystem::path& dir);

// Clears DIR's report set, then writes DIR/frames.csv, DIR/frame_time.png, DIR/error_vs_ms.png
// and DIR/error_vs_frames.png (when error curves were measured), DIR/report.md (saying
// "Interrupted" when the run was) and last DIR/summary.json, making DIR if missing.
Result<void> write_replay_report(const ReplayRun& run, const std::filesystem::path& dir);

}  // namespace rubble::replay
