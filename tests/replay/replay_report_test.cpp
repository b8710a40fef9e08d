// The replay report from a hand-built run whose numbers are worked out by hand below: the
// statistics (interpolated percentiles, CapFrameX's low averages with its own quantile, stutters, over-budget streaks,
// trapezoid areas, warm-up left out) and the files written from them.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "runtime/cost_report.hpp"
#include "replay/line_plot.hpp"
#include "replay/replay_report.hpp"
#include "rubble/core/file.hpp"
#include "rubble/core/stats.hpp"
#include "rubble/render/image.hpp"
#include "test_support.hpp"

namespace rubble::replay {
namespace {

std::int64_t ns(double ms) { return static_cast<std::int64_t>(ms * 1e6 + 0.5); }

// One profiled frame: "update" (with "update.octree" nested when octree_ms > 0) and "render".
ProfileFrame frame(double total_ms, double update_ms, double octree_ms, double render_ms,
                   std::vector<ProfileSample>& storage) {
  storage.clear();
  storage.push_back({"update", 0, 0, ns(update_ms)});
  if (octree_ms > 0.0) storage.push_back({"update.octree", 1, 0, ns(octree_ms)});
  storage.push_back({"render", 0, ns(update_ms), ns(render_ms)});
  ProfileFrame f;
  f.duration_ns = ns(total_ms);
  f.sample_count = storage.size();
  f.samples = storage.data();
  return f;
}

// 3 warm-up frames of 100 ms, then 40 measured frames of 10 ms but for
//   [10] 24 (over budget, under 2.5x the mean 10 before it), [20] 30 (over budget, a stutter:
//   the 20 frames before average 10.7), [21] 20, [22] 18 (over budget: a streak of 3), [35] 17,
//   [38] 40 (a stutter: the 30 frames before average 11.97).
// Sorted: 34 x 10, 17, 18, 20, 24, 30, 40.
std::vector<double> measured_frames() {
  std::vector<double> ms(40, 10.0);
  ms[10] = 24.0, ms[20] = 30.0, ms[21] = 20.0, ms[22] = 18.0, ms[35] = 17.0, ms[38] = 40.0;
  return ms;
}
constexpr std::size_t kWarmup = 3;

struct Fixture {
  runtime::CostReport costs;
  ReplayRun run;
  Fixture() {
    std::vector<ProfileSample> storage;
    for (std::size_t i = 0; i < kWarmup; ++i) {
      costs.add_frame(frame(100.0, 90.0, 50.0, 5.0, storage));
      run.nodes_built_per_frame.push_back(1000);
    }
    const std::vector<double> ms = measured_frames();
    for (std::size_t i = 0; i < ms.size(); ++i) {
      // update: 4 ms but 20 in frame 20; update.octree: 2 ms in even frames only; render: 5 ms.
      costs.add_frame(frame(ms[i], i == 20 ? 20.0 : 4.0, i % 2 == 0 ? 2.0 : 0.0, 5.0, storage));
      run.nodes_built_per_frame.push_back(2 * i);
    }
    run.replay = "courtyard_heavy.jsonl", run.scene = "courtyard", run.pacing = "paced", run.strategy = "incremental";
    run.threads = 2, run.timing_method = "GL timer queries";
    run.warmup_frames = kWarmup;
    run.costs = &costs;
    run.octree_jobs_started = 12, run.octree_jobs_finished = 9, run.octree_jobs_cancelled = 3;
    run.frames_to_first_level = {4, 1, 10, 3, 2};
    run.frames_to_full = {30, 5, 9, 7};
    run.checkpoints_ok = 5, run.checkpoints_total = 6, run.final_hash = "0123abcd";
    // {frames, ms, image_rmse, psnr, octree_error, alpha_mae}
    run.error_vs_time = {
        {"scratch", {{0, 0, 10, 20, 0.5, 0.1}, {1, 16, 6, 25, 0.2, 0.1}, {2, 33, 2, 30, 0.1, 0.1}, {3, 50, 0, 0, 0, 0}}, 7},
        // The image is right at 33 ms but the octree only at 50: time to zero waits for both.
        {"keep_previous", {{0, 0, 8, 20, 0.4, 0.1}, {1, 16, 8, 20, 0.4, 0.1}, {2, 33, 0, 0, 0.1, 0.1}, {3, 50, 0, 0, 0, 0}}, 7},
        {"incremental", {{0, 0, 4, 30, 0.1, 0.1}, {1, 16, 2, 35, 0.05, 0.1}}, 7},
    };
  }
};

TEST(ReplayReport, FrameStatisticsLeaveTheWarmupOut) {
  Fixture fx;
  const ReplaySummary s = summarise_replay(fx.run);
  EXPECT_EQ(s.frames, 40u);
  EXPECT_EQ(s.warmup_frames, 3u);
  EXPECT_NEAR(s.frame_ms.mean, 489.0 / 40.0, 1e-9);
  EXPECT_NEAR(s.frame_ms.p50, 10.0, 1e-9);
  EXPECT_NEAR(s.frame_ms.p95, 24.3, 1e-9);   // rank 0.95 x 39 = 37.05: 24 + 0.05 x (30 - 24)
  EXPECT_NEAR(s.frame_ms.p99, 36.1, 1e-9);   // rank 38.61: 30 + 0.61 x (40 - 30)
  EXPECT_NEAR(s.frame_ms.p999, 39.61, 1e-9); // rank 38.961
  EXPECT_NEAR(s.frame_ms.max, 40.0, 1e-9);   // not the warm-up's 100
  EXPECT_NEAR(s.average_fps, 1000.0 * 40.0 / 489.0, 1e-9);
  // Only the 40 ms frame is at or above CapFrameX's 0.99 (and 0.999) quantile: with 40 frames,
  // Math.NET's h = (40 + 1/3) 0.99 + 1/3 = 40.26 >= n, so the threshold is the slowest frame.
  EXPECT_NEAR(s.low_fps_1pct, 25.0, 1e-9);
  EXPECT_NEAR(s.low_fps_01pct, 25.0, 1e-9);
  EXPECT_EQ(s.over_budget_frames, 6u);
  EXPECT_NEAR(s.over_budget_percent, 15.0, 1e-9);
  EXPECT_EQ(s.over_budget_longest_streak, 3u);
  EXPECT_EQ(s.stutters, 2u);
  EXPECT_EQ(s.checkpoints_ok, 5);
  EXPECT_EQ(s.final_hash, "0123abcd");
}

TEST(ReplayReport, PhasesInTreeOrderWithoutTheWarmup) {
  Fixture fx;
  const ReplaySummary s = summarise_replay(fx.run);
  ASSERT_EQ(s.phases.size(), 3u);
  EXPECT_EQ(s.phases[0].name, "update");
  EXPECT_EQ(s.phases[1].name, "update.octree");
  EXPECT_EQ(s.phases[1].depth, 1u);
  EXPECT_EQ(s.phases[2].name, "render");
  EXPECT_NEAR(s.phases[0].mean, (39 * 4.0 + 20.0) / 40.0, 1e-9);
  EXPECT_NEAR(s.phases[0].p99, 4.0 + 0.61 * 16.0, 1e-9);
  EXPECT_NEAR(s.phases[0].max, 20.0, 1e-9);
  EXPECT_NEAR(s.phases[1].mean, 1.0, 1e-9);  // 2 ms in half the frames, 0 where it did not run
  EXPECT_NEAR(s.phases[1].max, 2.0, 1e-9);   // not the warm-up's 50
  EXPECT_NEAR(s.phases[2].p99, 5.0, 1e-9);
}

TEST(ReplayReport, OctreeLatenciesAndNodes) {
  Fixture fx;
  const OctreeStats o = summarise_replay(fx.run).octree;
  EXPECT_EQ(o.jobs_cancelled, 3u);
  EXPECT_EQ(o.frames_to_first_level.count, 5u);
  EXPECT_NEAR(o.frames_to_first_level.median, 3.0, 1e-9);
  EXPECT_NEAR(o.frames_to_first_level.p95, 8.8, 1e-9);  // sorted 1 2 3 4 10, rank 3.8
  EXPECT_EQ(o.frames_to_first_level.max, 10);
  EXPECT_NEAR(o.frames_to_full.median, 8.0, 1e-9);      // sorted 5 7 9 30, rank 1.5
  EXPECT_NEAR(o.frames_to_full.p95, 26.85, 1e-9);       // rank 2.85: 9 + 0.85 x 21
  EXPECT_EQ(o.frames_to_full.max, 30);
  EXPECT_NEAR(o.nodes_built_mean, 39.0, 1e-9);  // 2 x (0..39)
  EXPECT_EQ(o.nodes_built_max, 78u);            // not the warm-up's 1000
}

TEST(ReplayReport, ErrorCurvesAreaAndTimeToZero) {
  Fixture fx;
  const ReplaySummary s = summarise_replay(fx.run);
  ASSERT_EQ(s.error_vs_time.size(), 3u);
  const ErrorCurveStats& scratch = s.error_vs_time[0];
  EXPECT_NEAR(scratch.auc_ms, 16 * 8.0 + 17 * 4.0 + 17 * 1.0, 1e-9);  // 213
  EXPECT_NEAR(scratch.auc_frames, 8.0 + 4.0 + 1.0, 1e-9);
  EXPECT_NEAR(scratch.peak_image_rmse, 10.0, 1e-9);
  ASSERT_TRUE(scratch.time_to_zero_ms.has_value());
  EXPECT_NEAR(*scratch.time_to_zero_ms, 50.0, 1e-9);
  EXPECT_EQ(scratch.time_to_zero_frames, 3);
  const ErrorCurveStats& keep = s.error_vs_time[1];
  EXPECT_NEAR(keep.auc_ms, 16 * 8.0 + 17 * 4.0, 1e-9);
  EXPECT_NEAR(*keep.time_to_zero_ms, 50.0, 1e-9);  // not 33: the octree error is still 0.1 there
  const ErrorCurveStats& incremental = s.error_vs_time[2];
  EXPECT_NEAR(incremental.auc_ms, 48.0, 1e-9);
  EXPECT_FALSE(incremental.time_to_zero_ms.has_value());
  EXPECT_EQ(incremental.deformations, 7u);
}

TEST(ReplayReport, StuttersUseThePrevious30FramesOnly) {
  // A 100 ms frame, 30 of 10 ms, then 26 ms: over 2.5 x 10 when the mean covers just the 30
  // frames before it (with the 100 ms frame, or with itself, it would not be).
  std::vector<double> v(1, 100.0);
  v.insert(v.end(), 30, 10.0);
  v.push_back(26.0);
  EXPECT_EQ(count_stutters(v), 1u);
  v.back() = 25.0;  // 2.5 x exactly is not over
  EXPECT_EQ(count_stutters(v), 0u);
  EXPECT_EQ(count_stutters({}), 0u);
  EXPECT_EQ(count_stutters({50.0}), 0u);  // the first frame has nothing before it
}

// Math.NET's Quantile, worked by hand from h = (n + 1/3) tau + 1/3 (1-based rank into
// the sorted values, interpolated; the smallest below rank 1, the largest from rank n on).
TEST(ReplayReport, QuantileR8IsMathNetsQuantile) {
  const std::vector<double> ten = {7, 3, 10, 1, 5, 9, 2, 8, 4, 6};  // 1..10 shuffled
  EXPECT_DOUBLE_EQ(quantile_r8(ten, 0.5), 5.5);            // h = 5.5
  EXPECT_DOUBLE_EQ(quantile_r8(ten, 0.25), 35.0 / 12.0);   // h = 31/12 + 1/3 = 35/12: 2 + 11/12
  EXPECT_DOUBLE_EQ(quantile_r8(ten, 0.9), 289.0 / 30.0);   // h = 9.3 + 1/3 = 9.6333
  EXPECT_DOUBLE_EQ(quantile_r8(ten, 0.95), 10.0);          // h = 10.15 >= n: the largest
  EXPECT_DOUBLE_EQ(quantile_r8(ten, 0.05), 1.0);           // h = 0.85 < 1: the smallest
  EXPECT_DOUBLE_EQ(quantile_r8(ten, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile_r8(ten, 1.0), 10.0);
  EXPECT_DOUBLE_EQ(quantile_r8({1, 2, 2, 2, 3}, 0.5), 2.0);  // h = 3 exactly: x_3
  EXPECT_DOUBLE_EQ(quantile_r8({7}, 0.99), 7.0);
  EXPECT_EQ(quantile_r8({}, 0.5), 0.0);
  // Not the project's percentile (R-7: rank p (n - 1), 0-based): 5.5, 3.25 and 9.1 here.
  EXPECT_DOUBLE_EQ(percentile(ten, 25.0), 3.25);
}

// CapFrameX's 1 % / 0.1 % low average, 1000 / mean(frame times >= Quantile(frame times, 1 - x)),
// worked by hand for each case (h as above).
TEST(ReplayReport, LowFpsIsCapFrameXsFormula) {
  EXPECT_EQ(capframex_low_average_fps({}, 0.01), 0.0);
  EXPECT_DOUBLE_EQ(capframex_low_average_fps({25.0}, 0.01), 40.0);  // one frame: h = 1.65 >= n

  // 1..151 ms shuffled. 1 %: h = (151 + 1/3) 0.99 + 1/3 = 150.1533, threshold 150.1533: only
  // 151. (R-7's threshold, 149.5, would take in 150 too: 1000 / 150.5.) 0.1 %: h = 151.515 >= n.
  std::vector<double> v;
  for (int i = 151; i >= 1; i -= 2) v.push_back(i);
  for (int i = 2; i <= 151; i += 2) v.push_back(i);
  EXPECT_DOUBLE_EQ(capframex_low_average_fps(v, 0.01), 1000.0 / 151.0);
  EXPECT_DOUBLE_EQ(capframex_low_average_fps(v, 0.001), 1000.0 / 151.0);

  // A long tail, as in a rendered replay: 149 x 20 ms, then 40 and 200. h = 150.1533, threshold
  // 40 + 0.1533 x 160 = 64.53: only the 200 ms frame, 5 FPS (R-7's threshold 30 gives 8.33).
  std::vector<double> tail(149, 20.0);
  tail.insert(tail.begin() + 70, 200.0);
  tail.insert(tail.begin() + 30, 40.0);
  EXPECT_DOUBLE_EQ(capframex_low_average_fps(tail, 0.01), 5.0);

  // 1..300: h = 297.6633, threshold 297.6633: 298, 299, 300 (mean 299). 0.1 %: h = 300.37 >= n.
  std::vector<double> w;
  for (int i = 300; i >= 1; i -= 2) w.push_back(i);
  for (int i = 1; i <= 300; i += 2) w.push_back(i);
  EXPECT_DOUBLE_EQ(capframex_low_average_fps(w, 0.01), 1000.0 / 299.0);
  EXPECT_DOUBLE_EQ(capframex_low_average_fps(w, 0.001), 1000.0 / 300.0);

  // 1..2000: 1 %: h = 1980.6633, frames 1981..2000 (mean 1990.5); 0.1 %: h = 1998.6663, frames
  // 1999 and 2000.
  std::vector<double> big;
  for (int i = 1; i <= 2000; ++i) big.push_back(i);
  EXPECT_DOUBLE_EQ(capframex_low_average_fps(big, 0.01), 1000.0 / 1990.5);
  EXPECT_DOUBLE_EQ(capframex_low_average_fps(big, 0.001), 1000.0 / 1999.5);

  // Ties. 197 x 10, 20, 50, 50 ms: 1 %: h = 198.6633, threshold 20 + 0.6633 x 30 = 39.9: both
  // 50s. 0.1 %: h = 200.47 >= n, threshold 50: both 50s again (at or above, so ties count; a
  // strict "above" would leave no frame).
  std::vector<double> ties(197, 10.0);
  ties.insert(ties.begin() + 5, 50.0);
  ties.insert(ties.begin() + 100, 20.0);
  ties.push_back(50.0);
  EXPECT_DOUBLE_EQ(capframex_low_average_fps(ties, 0.01), 20.0);
  EXPECT_DOUBLE_EQ(capframex_low_average_fps(ties, 0.001), 20.0);

  // Fewer than 67 frames: h >= n at 0.99, so the 1 % low is the slowest frame alone. 48 x 10 ms,
  // 30, 50: 20 FPS.
  std::vector<double> few(48, 10.0);
  few.push_back(50.0);
  few.insert(few.begin() + 10, 30.0);
  EXPECT_DOUBLE_EQ(capframex_low_average_fps(few, 0.01), 20.0);
  // 80 frames, 76 x 10 ms then 30, 40, 40, 40: h = 79.8633 between two 40s: the three 40s.
  std::vector<double> eighty(76, 10.0);
  for (double x : {40.0, 30.0, 40.0, 40.0}) eighty.insert(eighty.begin() + 20, x);
  EXPECT_DOUBLE_EQ(capframex_low_average_fps(eighty, 0.01), 25.0);
}

TEST(ReplayReport, StreaksAndTrapezoids) {
  EXPECT_EQ(longest_streak_over({17, 17, 10, 17, 17, 17, 16.66, 17}, runtime::kFrameBudgetMs), 3u);
  EXPECT_EQ(longest_streak_over({}, runtime::kFrameBudgetMs), 0u);
  EXPECT_NEAR(trapezoid_area({0, 1, 3}, {2, 4, 0}), 3.0 + 4.0, 1e-12);
  EXPECT_EQ(trapezoid_area({5}, {5}), 0.0);
}

TEST(ReplayReport, AllWarmupGivesEmptyStatistics) {
  Fixture fx;
  fx.run.warmup_frames = 1000;  // longer than the run
  const ReplaySummary s = summarise_replay(fx.run);
  EXPECT_EQ(s.frames, 0u);
  EXPECT_EQ(s.warmup_frames, 43u);
  EXPECT_EQ(s.frame_ms.max, 0.0);
  EXPECT_EQ(s.octree.nodes_built_max, 0u);
}

std::string slurp(const std::filesystem::path& p) {
  auto text = read_file_text(p, 1 << 24);
  EXPECT_TRUE(text.ok()) << p;
  return text.ok() ? text.value() : std::string();
}

// Pixels that are not the white background.
std::size_t inked(const render::Image& img) {
  std::size_t n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += img.pixel(x, y)[0] != 255 || img.pixel(x, y)[1] != 255;
  return n;
}
bool has_colour(const render::Image& img, PlotColor c) {
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.pixel(x, y)[0] == c[0] && img.pixel(x, y)[1] == c[1] && img.pixel(x, y)[2] == c[2]) return true;
  return false;
}

TEST(ReplayReport, WritesEveryFile) {
  Fixture fx;
  const auto dir = test::scratch_dir("replay-report") / "out";  // made by the writer
  ASSERT_TRUE(write_replay_report(fx.run, dir).ok());

  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "summary.json"));
  for (const char* key : {"frames", "warmup_frames", "final_hash", "checkpoints_ok", "checkpoints_total", "frame_ms",
                          "low_fps", "over_budget_frames", "stutters", "phases", "octree", "error_vs_time",
                          "timing_method"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"mean", "p50", "p95", "p99", "p999", "max"}) EXPECT_TRUE(j["frame_ms"].contains(key)) << key;
  EXPECT_EQ(j["frames"], 40);
  EXPECT_EQ(j["warmup_frames"], 3);
  EXPECT_NEAR(j["frame_ms"]["p99"].get<double>(), 36.1, 1e-9);
  EXPECT_NEAR(j["low_fps"]["1pct"].get<double>(), 25.0, 1e-9);
  EXPECT_TRUE(j["low_fps"].contains("0.1pct"));
  EXPECT_EQ(j["over_budget_frames"], 6);
  EXPECT_EQ(j["stutters"], 2);
  EXPECT_NEAR(j["phases"]["update"]["p99"].get<double>(), 13.76, 1e-9);
  EXPECT_NEAR(j["octree"]["frames_to_first_level_p95"].get<double>(), 8.8, 1e-9);
  EXPECT_NEAR(j["octree"]["frames_to_full_p95"].get<double>(), 26.85, 1e-9);
  EXPECT_EQ(j["octree"]["cancelled"], 3);
  ASSERT_EQ(j["error_vs_time"]["scratch"]["points"].size(), 4u);
  EXPECT_EQ(j["error_vs_time"]["scratch"]["points"][1], nlohmann::json({16.0, 6.0, 0.2}));
  EXPECT_NEAR(j["error_vs_time"]["scratch"]["auc"].get<double>(), 213.0, 1e-9);
  EXPECT_TRUE(j["error_vs_time"]["incremental"]["time_to_zero_ms"].is_null());
  EXPECT_EQ(j["timing_method"], "GL timer queries");
  EXPECT_EQ(j["checkpoints_total"], 6);

  // frames.csv: a header and a row per frame, warm-up included and marked.
  std::istringstream csv(slurp(dir / "frames.csv"));
  std::vector<std::string> rows;
  for (std::string line; std::getline(csv, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 1u + 43u);
  EXPECT_EQ(rows[0], "frame,warmup,frame_ms,cpu_frame_ms,update,update.octree,render,nodes_built");
  EXPECT_EQ(rows[1], "0,1,100,100,90,50,5,1000");
  EXPECT_EQ(rows[1 + 23], "23,0,30,30,20,2,5,40");  // measured frame 20 is run frame 23
  EXPECT_EQ(rows[1 + 4], "4,0,10,10,4,0,5,2");

  for (const char* png : {"frame_time.png", "error_vs_ms.png", "error_vs_frames.png"}) {
    auto img = render::read_png(dir / png);
    ASSERT_TRUE(img.ok()) << png;
    EXPECT_EQ(img->width, 900) << png;
    EXPECT_EQ(img->height, 480) << png;
    EXPECT_GT(inked(img.value()), 2000u) << png;  // axes, labels and curves drawn
  }
  auto errors = render::read_png(dir / "error_vs_ms.png");
  for (std::size_t i = 0; i < 3; ++i) EXPECT_TRUE(has_colour(errors.value(), plot_palette(i))) << i;

  const std::string md = slurp(dir / "report.md");
  for (const char* word : {"scratch", "keep_previous", "incremental", "CapFrameX", "frame_time.png",
                           "error_vs_ms.png", "36.10", "5 of 6", "0123abcd", "GL timer queries", "after 3 warm-up frames"})
    EXPECT_NE(md.find(word), std::string::npos) << word;
}

TEST(ReplayReport, NoErrorCurvesNoErrorPlots) {
  Fixture fx;
  fx.run.error_vs_time.clear();
  const auto dir = test::scratch_dir("replay-report-plain");
  ASSERT_TRUE(write_replay_report(fx.run, dir).ok());
  EXPECT_TRUE(std::filesystem::exists(dir / "frame_time.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "error_vs_ms.png"));
  EXPECT_NE(slurp(dir / "report.md").find("Not measured"), std::string::npos);
}

TEST(ReplayReport, AFolderThatCannotBeMadeIsAnError) {
  Fixture fx;
  const auto dir = test::scratch_dir("replay-report-bad");
  std::ofstream(dir / "file") << "x";
  const Result<void> r = write_replay_report(fx.run, dir / "file" / "report");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("cannot make the report folder"), std::string::npos) << r.error().message;
}

TEST(LinePlot, DrawsSeriesLinesAndBands) {
  LinePlot plot;
  plot.title = "t", plot.x_label = "x", plot.y_label = "y", plot.width = 300, plot.height = 200;
  plot.series.push_back({"a", {0, 10}, {0, 5}, {1, 2, 3}});
  plot.lines.push_back({"limit", 4.0, {200, 0, 0}});
  plot.bands.push_back({"warm", 0.0, 2.0, {0, 200, 0}});
  const render::Image img = draw_line_plot(plot);
  EXPECT_EQ(img.width, 300);
  EXPECT_EQ(img.height, 200);
  EXPECT_TRUE(has_colour(img, {1, 2, 3}));
  EXPECT_TRUE(has_colour(img, {200, 0, 0}));
  EXPECT_TRUE(has_colour(img, {0, 200, 0}));
  LinePlot empty;
  empty.title = "nothing", empty.width = 200, empty.height = 150;
  EXPECT_GT(inked(draw_line_plot(empty)), 100u);  // frame and title even with no data
}

}  // namespace
}  // namespace rubble::replay
