#include "replay/replay_report.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numeric>

#include <nlohmann/json.hpp>

#include "runtime/cost_report.hpp"
#include "runtime/json_file.hpp"
#include "replay/line_plot.hpp"
#include "replay/optional_json.hpp"
#include "rubble/core/file.hpp"
#include "rubble/core/stats.hpp"

namespace rubble::replay {

// ---- Statistics -------------------------------------------------------------------------------

double capframex_low_average_fps(const std::vector<double>& frame_ms, double fraction) {
  RUBBLE_ASSERT(fraction > 0.0 && fraction < 1.0, "capframex_low_average_fps: fraction must be in (0, 1)");
  if (frame_ms.empty()) return 0.0;
  // CapFrameX (FrametimeStatisticProvider.GetFpsMetricValue, OnePercentLowAverage):
  // 1000 / GetPercentageHighAverageSequence(frametimes, 1 - 0.01), which is the LINQ Average of
  // the frame times >= Quantile(frametimes, 1 - 0.01), Math.NET's R-8 quantile. The same
  // operations in the same order: the threshold, the sum in frame order, sum / count, 1000 / mean.
  const double threshold = quantile_r8(frame_ms, 1.0 - fraction);
  double sum = 0.0;
  std::size_t n = 0;
  for (const double v : frame_ms)
    if (v >= threshold) sum += v, ++n;
  const double mean = sum / static_cast<double>(n);  // n >= 1: the largest frame is >= the threshold
  return mean > 0.0 ? 1000.0 / mean : 0.0;
}

std::size_t count_stutters(const std::vector<double>& frame_ms) {
  std::size_t stutters = 0;
  double window_sum = 0.0;  // sum of the up to kStutterWindow frames before frame i
  for (std::size_t i = 0; i < frame_ms.size(); ++i) {
    const std::size_t window = std::min(i, kStutterWindow);
    if (window > 0 && frame_ms[i] > kStutterFactor * window_sum / static_cast<double>(window)) ++stutters;
    window_sum += frame_ms[i];
    if (i >= kStutterWindow) window_sum -= frame_ms[i - kStutterWindow];
  }
  return stutters;
}

std::size_t longest_streak_over(const std::vector<double>& frame_ms, double limit_ms) {
  std::size_t longest = 0, current = 0;
  for (const double v : frame_ms) {
    current = v > limit_ms ? current + 1 : 0;
    longest = std::max(longest, current);
  }
  return longest;
}

double trapezoid_area(const std::vector<double>& x, const std::vector<double>& y) {
  double area = 0.0;
  for (std::size_t i = 1; i < std::min(x.size(), y.size()); ++i) area += (x[i] - x[i - 1]) * (y[i] + y[i - 1]) / 2.0;
  return area;
}

namespace {

template <class T>
std::vector<T> after_warmup(const std::vector<T>& v, std::size_t warmup) {
  return {v.begin() + static_cast<std::ptrdiff_t>(std::min(warmup, v.size())), v.end()};
}

LatencyStats latency(const std::vector<int>& frames) {
  LatencyStats s;
  if (frames.empty()) return s;
  const std::vector<double> v(frames.begin(), frames.end());
  s.count = frames.size();
  s.median = median(v);
  s.p95 = percentile(v, 95.0);
  s.max = *std::max_element(frames.begin(), frames.end());
  return s;
}

ErrorCurveStats curve_stats(const ErrorCurve& curve) {
  ErrorCurveStats s;
  s.strategy = curve.strategy;
  s.deformations = curve.deformations;
  s.points = curve.points;
  std::vector<double> ms, frames, rmse;
  for (const ErrorPoint& p : curve.points) {
    ms.push_back(p.ms);
    frames.push_back(p.frames);
    rmse.push_back(p.image_rmse);
    s.peak_image_rmse = std::max(s.peak_image_rmse, p.image_rmse);
    if (!s.time_to_zero_ms && p.image_rmse == 0.0 && p.octree_error == 0.0) {
      s.time_to_zero_ms = p.ms;
      s.time_to_zero_frames = p.frames;
    }
  }
  s.auc_ms = trapezoid_area(ms, rmse);
  s.auc_frames = trapezoid_area(frames, rmse);
  return s;
}

}  // namespace

ReplaySummary summarise_replay(const ReplayRun& run) {
  ReplaySummary s;
  s.replay = run.replay, s.scene = run.scene, s.pacing = run.pacing, s.strategy = run.strategy;
  s.timing_method = run.timing_method;
  s.threads = run.threads;
  s.checkpoints_ok = run.checkpoints_ok, s.checkpoints_total = run.checkpoints_total;
  s.final_hash = run.final_hash;
  s.interrupted = run.interrupted;

  const std::size_t total = run.costs ? run.costs->frames() : 0;
  s.warmup_frames = std::min(run.warmup_frames, total);
  const std::vector<double> ms = run.costs ? after_warmup(run.costs->frame_ms(), s.warmup_frames) : std::vector<double>{};
  s.frames = ms.size();
  if (!ms.empty()) {
    const runtime::SeriesSummary f = runtime::summarise(ms);
    s.frame_ms = {f.mean, f.median, percentile(ms, 95.0), f.p99, percentile(ms, 99.9), f.max};
    s.average_fps = 1000.0 * static_cast<double>(ms.size()) / std::accumulate(ms.begin(), ms.end(), 0.0);
    s.low_fps_1pct = capframex_low_average_fps(ms, 0.01);
    s.low_fps_01pct = capframex_low_average_fps(ms, 0.001);
    s.over_budget_frames = f.over_budget;
    s.over_budget_percent = 100.0 * static_cast<double>(f.over_budget) / static_cast<double>(ms.size());
    s.over_budget_longest_streak = longest_streak_over(ms, runtime::kFrameBudgetMs);
    s.stutters = count_stutters(ms);
  }
  if (run.costs)
    for (const auto& [name, depth] : run.costs->names()) {
      const runtime::SeriesSummary p = runtime::summarise(after_warmup(*run.costs->series(name), s.warmup_frames));
      s.phases.push_back({name, depth, p.mean, p.p99, p.max});
    }

  s.octree.jobs_started = run.octree_jobs_started;
  s.octree.jobs_finished = run.octree_jobs_finished;
  s.octree.jobs_cancelled = run.octree_jobs_cancelled;
  s.octree.frames_to_first_level = latency(run.frames_to_first_level);
  s.octree.frames_to_full = latency(run.frames_to_full);
  const std::vector<std::uint64_t> nodes = after_warmup(run.nodes_built_per_frame, s.warmup_frames);
  if (!nodes.empty()) {
    s.octree.nodes_built_mean =
        static_cast<double>(std::accumulate(nodes.begin(), nodes.end(), std::uint64_t{0})) / static_cast<double>(nodes.size());
    s.octree.nodes_built_max = *std::max_element(nodes.begin(), nodes.end());
  }
  for (const ErrorCurve& c : run.error_vs_time) s.error_vs_time.push_back(curve_stats(c));
  return s;
}

// ---- summary.json -----------------------------------------------------------------------------

namespace {

const char* const kLowFpsDefinition =
    "CapFrameX's '1% / 0.1% low average' (FrametimeStatisticProvider): 1000 / the mean of the frame times at or "
    "above the 0.99 / 0.999 quantile of the frame times, that quantile by Hyndman-Fan definition 8 (R-8, Math.NET "
    "Numerics' Quantile, as CapFrameX takes it), not the report's other percentiles' definition";

nlohmann::json latency_json(const LatencyStats& l) {
  return {{"count", l.count}, {"median", l.median}, {"p95", l.p95}, {"max", l.max}};
}

}  // namespace

nlohmann::json to_json(const ReplaySummary& s) {
  nlohmann::json phases = nlohmann::json::object();
  for (const PhaseStats& p : s.phases) phases[p.name] = {{"mean", p.mean}, {"p99", p.p99}, {"max", p.max}, {"depth", p.depth}};
  nlohmann::json curves = nlohmann::json::object();
  for (const ErrorCurveStats& c : s.error_vs_time) {
    nlohmann::json points = nlohmann::json::array(), frames = nlohmann::json::array();
    for (const ErrorPoint& p : c.points) {
      points.push_back({p.ms, p.image_rmse, p.octree_error});
      frames.push_back(p.frames);
    }
    curves[c.strategy] = {{"points", std::move(points)},
                          {"frames", std::move(frames)},
                          {"deformations", c.deformations},
                          {"auc", c.auc_ms},
                          {"auc_frames", c.auc_frames},
                          {"peak_image_rmse", c.peak_image_rmse},
                          {"time_to_zero_ms", optional_json(c.time_to_zero_ms)},
                          {"time_to_zero_frames", optional_json(c.time_to_zero_frames)}};
  }
  const FrameTimeStats& f = s.frame_ms;
  const OctreeStats& o = s.octree;
  return {{"replay", s.replay},
          {"scene", s.scene},
          {"pacing", s.pacing},
          {"strategy", s.strategy},
          {"threads", s.threads},
          {"timing_method", s.timing_method},
          {"frames", s.frames},
          {"interrupted", s.interrupted},
          {"warmup_frames", s.warmup_frames},
          {"budget_ms", runtime::kFrameBudgetMs},
          {"frame_ms", {{"mean", f.mean}, {"p50", f.p50}, {"p95", f.p95}, {"p99", f.p99}, {"p999", f.p999}, {"max", f.max}}},
          {"average_fps", s.average_fps},
          {"low_fps", {{"1pct", s.low_fps_1pct}, {"0.1pct", s.low_fps_01pct}, {"quantile", "R-8"}, {"definition", kLowFpsDefinition}}},
          {"over_budget_frames", s.over_budget_frames},
          {"over_budget_percent", s.over_budget_percent},
          {"over_budget_longest_streak", s.over_budget_longest_streak},
          {"stutters", s.stutters},
          {"stutter_definition", {{"factor", kStutterFactor}, {"window_frames", kStutterWindow}}},
          {"phases", std::move(phases)},
          {"octree",
           {{"jobs_started", o.jobs_started},
            {"jobs_finished", o.jobs_finished},
            {"cancelled", o.jobs_cancelled},
            {"frames_to_first_level", latency_json(o.frames_to_first_level)},
            {"frames_to_first_level_p95", o.frames_to_first_level.p95},
            {"frames_to_full", latency_json(o.frames_to_full)},
            {"frames_to_full_p95", o.frames_to_full.p95},
            {"nodes_built_per_frame", {{"mean", o.nodes_built_mean}, {"max", o.nodes_built_max}}}}},
          {"error_vs_time", std::move(curves)},
          {"checkpoints_ok", s.checkpoints_ok},
          {"checkpoints_total", s.checkpoints_total},
          {"final_hash", s.final_hash}};
}

// ---- frames.csv, plots, report.md -------------------------------------------------------------

namespace {

std::string fixed(double v, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// The shortest text that reads back as the same double, for the CSV.
void append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

Result<void> write_frames_csv(const ReplayRun& run, const std::filesystem::path& path) {
  const std::size_t total = run.costs ? run.costs->frames() : 0;
  std::vector<const std::vector<double>*> phases;
  std::string out = "frame,warmup,frame_ms,cpu_frame_ms";
  if (run.costs)
    for (const auto& [name, depth] : run.costs->names()) {
      out += ',';
      out += csv_field(name);
      phases.push_back(run.costs->series(name));
    }
  out += ",nodes_built\n";
  for (std::size_t i = 0; i < total; ++i) {
    out += std::to_string(i);
    out += i < run.warmup_frames ? ",1," : ",0,";
    append_number(out, run.costs->frame_ms()[i]);
    out += ',';
    append_number(out, run.costs->cpu_frame_ms()[i]);
    for (const std::vector<double>* p : phases) {
      out += ',';
      append_number(out, (*p)[i]);
    }
    out += ',';
    if (i < run.nodes_built_per_frame.size()) out += std::to_string(run.nodes_built_per_frame[i]);
    out += '\n';
  }
  return write_file_text(path, out);
}

LinePlot plot(const char* title, const char* x_label, const char* y_label) {
  LinePlot p;
  p.title = title, p.x_label = x_label, p.y_label = y_label;
  return p;
}

Result<void> write_plots(const ReplayRun& run, const ReplaySummary& s, const std::filesystem::path& dir) {
  LinePlot frames = plot("Frame time", "frame", "ms");
  PlotSeries ft;
  ft.name = "frame time";
  if (run.costs)
    for (std::size_t i = 0; i < run.costs->frames(); ++i) {
      ft.x.push_back(static_cast<double>(i));
      ft.y.push_back(run.costs->frame_ms()[i]);
    }
  frames.series.push_back(std::move(ft));
  PlotLine budget;
  budget.name = "16.67 ms budget", budget.y = runtime::kFrameBudgetMs;
  frames.lines.push_back(budget);
  if (s.warmup_frames > 0) {
    PlotBand warmup;
    warmup.name = "warm-up (" + std::to_string(s.warmup_frames) + " frames, left out)";
    warmup.x1 = static_cast<double>(s.warmup_frames);
    frames.bands.push_back(warmup);
  }
  RUBBLE_TRY_VOID(write_line_plot(frames, dir / "frame_time.png"));
  if (run.error_vs_time.empty()) return success();

  LinePlot by_ms = plot("Image error after a deformation", "ms since the deformation", "image RMSE");
  LinePlot by_frames = plot("Image error after a deformation", "frames since the deformation", "image RMSE");
  for (std::size_t i = 0; i < run.error_vs_time.size(); ++i) {
    const ErrorCurve& c = run.error_vs_time[i];
    PlotSeries a;
    a.name = c.strategy, a.color = plot_palette(i);
    PlotSeries b = a;
    for (const ErrorPoint& p : c.points) {
      a.x.push_back(p.ms), a.y.push_back(p.image_rmse);
      b.x.push_back(p.frames), b.y.push_back(p.image_rmse);
    }
    by_ms.series.push_back(std::move(a));
    by_frames.series.push_back(std::move(b));
  }
  RUBBLE_TRY_VOID(write_line_plot(by_ms, dir / "error_vs_ms.png"));
  return write_line_plot(by_frames, dir / "error_vs_frames.png");
}

std::string report_markdown(const ReplaySummary& s) {
  const FrameTimeStats& f = s.frame_ms;
  std::string md = "# Replay report: " + s.replay + "\n\n";
  if (s.interrupted)
    md += "**Interrupted** (Ctrl-C or SIGTERM) after " + std::to_string(s.warmup_frames + s.frames) +
          " frames: every figure below covers only the frames that ran.\n\n";
  md += "Scene **" + s.scene + "**, strategy **" + s.strategy + "**, " + s.pacing + ", " + std::to_string(s.threads) +
        " pool threads. GPU timing: " + (s.timing_method.empty() ? "not given" : s.timing_method) + ".\n";
  md += std::to_string(s.frames) + " frames measured, after " + std::to_string(s.warmup_frames) +
        " warm-up frames that every statistic leaves out.\n\n";

  md += "## Frame time (ms)\n\n| mean | p50 | p95 | p99 | p99.9 | max |\n|---:|---:|---:|---:|---:|---:|\n";
  md += "| " + fixed(f.mean, 2) + " | " + fixed(f.p50, 2) + " | " + fixed(f.p95, 2) + " | " + fixed(f.p99, 2) + " | " +
        fixed(f.p999, 2) + " | " + fixed(f.max, 2) + " |\n\n";
  md += "- Average " + fixed(s.average_fps, 1) + " FPS; 1% low " + fixed(s.low_fps_1pct, 1) + " FPS; 0.1% low " +
        fixed(s.low_fps_01pct, 1) + " FPS.\n";
  md += "- Over the 16.67 ms budget: " + std::to_string(s.over_budget_frames) + " frames (" +
        fixed(s.over_budget_percent, 1) + " %), longest streak " + std::to_string(s.over_budget_longest_streak) +
        " frames.\n";
  md += "- Stutters: " + std::to_string(s.stutters) + ".\n\n![Frame time](frame_time.png)\n\n";

  md += "## Phases (ms per frame)\n\n| phase | mean | p99 | max |\n|---|---:|---:|---:|\n";
  for (const PhaseStats& p : s.phases) {
    std::string indent;
    for (std::uint32_t d = 0; d < p.depth; ++d) indent += "&nbsp;&nbsp;";
    md += "| " + indent + p.name + " | " + fixed(p.mean, 3) + " | " + fixed(p.p99, 3) + " | " + fixed(p.max, 3) + " |\n";
  }

  const OctreeStats& o = s.octree;
  md += "\n## Octree\n\nJobs started " + std::to_string(o.jobs_started) + ", finished " + std::to_string(o.jobs_finished) +
        ", cancelled " + std::to_string(o.jobs_cancelled) + ". Nodes built per frame: mean " +
        fixed(o.nodes_built_mean, 1) + ", max " + std::to_string(o.nodes_built_max) + ".\n\n";
  md += "| frames from a deformation to | median | p95 | max | deformations |\n|---|---:|---:|---:|---:|\n";
  auto latency_row = [&](const char* what, const LatencyStats& l) {
    md += std::string("| ") + what + " | " + fixed(l.median, 1) + " | " + fixed(l.p95, 1) + " | " + std::to_string(l.max) +
          " | " + std::to_string(l.count) + " |\n";
  };
  latency_row("first level", o.frames_to_first_level);
  latency_row("full detail", o.frames_to_full);

  md += "\n## Error against run time\n\n";
  if (s.error_vs_time.empty()) {
    md += "Not measured in this run.\n";
  } else {
    md += "| strategy | deformations | peak image RMSE | AUC (RMSE x ms) | AUC (RMSE x frames) | time to zero (ms) | "
          "(frames) |\n|---|---:|---:|---:|---:|---:|---:|\n";
    for (const ErrorCurveStats& c : s.error_vs_time)
      md += "| " + c.strategy + " | " + std::to_string(c.deformations) + " | " + fixed(c.peak_image_rmse, 2) + " | " +
            fixed(c.auc_ms, 1) + " | " + fixed(c.auc_frames, 2) + " | " +
            (c.time_to_zero_ms ? fixed(*c.time_to_zero_ms, 1) : std::string("not reached")) + " | " +
            (c.time_to_zero_frames ? std::to_string(*c.time_to_zero_frames) : std::string("-")) + " |\n";
    md += "\n![Error against ms](error_vs_ms.png)\n![Error against frames](error_vs_frames.png)\n";
  }

  md += "\n## Determinism\n\nCheckpoints passed: " + std::to_string(s.checkpoints_ok) + " of " +
        std::to_string(s.checkpoints_total) + "; final state hash `" + s.final_hash + "`.\n";

  md += "\n## Definitions\n\n"
        "- Percentiles interpolate linearly between the closest ranks (rank p/100 x (n - 1) of the sorted values, "
        "NumPy's default).\n"
        "- 1% / 0.1% low: CapFrameX's \"1% / 0.1% low average\", computed as CapFrameX computes it: 1000 / the mean "
        "of the frame times at or above the 0.99 / 0.999 quantile of the frame times, that quantile (only that one) by "
        "Hyndman and Fan's definition 8 (R-8, Math.NET Numerics' Quantile, which CapFrameX uses): rank "
        "(n + 1/3) q + 1/3 of the sorted values, interpolated, clamped to the smallest and largest.\n"
        "- Over budget: a frame longer than 16.67 ms (60 Hz); the streak is the longest run of such frames in a row.\n"
        "- Stutter: a frame longer than " + fixed(kStutterFactor, 1) + "x the mean of the previous " +
        std::to_string(kStutterWindow) + " measured frames (fewer at the start; the first frame never counts).\n"
        "- Error curves: per strategy, the mean over the run's deformations at each frame since the deformation. AUC "
        "is the trapezoid area under image RMSE (0..255 units) over ms (or frames) since the deformation; time to "
        "zero is the first point where image RMSE and octree error are both zero.\n"
        "- Raw data: summary.json, frames.csv (one row per frame, warm-up included and marked).\n";
  return md;
}

}  // namespace

const std::vector<std::string>& replay_report_files() {
  static const std::vector<std::string> files{"summary.json", "report.md", "frames.csv", "frame_time.png",
                                              "error_vs_ms.png", "error_vs_frames.png"};
  return files;
}

Result<void> clear_replay_report(const std::filesystem::path& dir) {
  for (const std::string& name : replay_report_files()) {  // summary.json, the marker, first
    std::error_code ec;
    std::filesystem::remove(dir / name, ec);
    if (ec) return make_error((dir / name).string(), ": cannot remove the earlier report's file (", ec.message(), ")");
  }
  return success();
}

Result<void> write_replay_report(const ReplayRun& run, const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    return make_error(dir.string(), ": cannot make the report folder (", ec ? ec.message() : "not a folder", ")");
  RUBBLE_TRY_VOID(clear_replay_report(dir));
  const ReplaySummary s = summarise_replay(run);
  RUBBLE_TRY_VOID(write_frames_csv(run, dir / "frames.csv"));
  RUBBLE_TRY_VOID(write_plots(run, s, dir));
  RUBBLE_TRY_VOID(write_file_text(dir / "report.md", report_markdown(s)));
  return runtime::write_json_file(dir / "summary.json", to_json(s));  // the marker: last
}

}  // namespace rubble::replay
