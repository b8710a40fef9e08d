// The replay report from a hand-built run whose numbers are worked out by hand below: the
// statistics (interpolated percentiles, CapFrameX low FPS, stutters, over-budget streaks,
// trapezoid areas, warm-up left out) and the files written from them.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "cost_report.hpp"
#include "line_plot.hpp"
#include "replay_report.hpp"
#include "rubble/core/file.hpp"
#include "rubble/render/image.hpp"
#include "test_support.hpp"

namespace rubble::game {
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
  CostReport costs;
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
  // Only the 40 ms frame is at or above the p99 of 36.1 (and of 39.61).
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

TEST(ReplayReport, LowFpsIsTheMeanOfTheSlowFrames) {
  // 1..300 ms shuffled: p99 = 297.01 (rank 296.01), so the frames at or above it are 298, 299
  // and 300 (mean 299); 1000 / p99 would give 3.367 instead of 3.344.
  std::vector<double> v;
  for (int i = 300; i >= 1; i -= 2) v.push_back(i);
  for (int i = 1; i <= 300; i += 2) v.push_back(i);
  EXPECT_NEAR(low_fps_average(v, 1.0), 1000.0 / 299.0, 1e-9);
  EXPECT_NEAR(low_fps_average(v, 0.1), 1000.0 / 300.0, 1e-9);  // p99.9 = 299.701
  EXPECT_EQ(low_fps_average({}, 1.0), 0.0);
}

TEST(ReplayReport, StreaksAndTrapezoids) {
  EXPECT_EQ(longest_streak_over({17, 17, 10, 17, 17, 17, 16.66, 17}, kFrameBudgetMs), 3u);
  EXPECT_EQ(longest_streak_over({}, kFrameBudgetMs), 0u);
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
}  // namespace rubble::game
