#pragma once
// CostReport: what each frame of a run cost, phase by phase, against the 16.67 ms budget of
// a 60 Hz frame. It reads every completed frame of the FrameProfiler (so it sees the nested
// scopes too: connectivity, shape rebuilds, octree scheduling) and keeps one value per frame
// and name. "CPU frame" is the frame minus the time spent waiting for the GPU (render.gpu), so
// on a real GPU it is the main thread's own work; on a software rasteriser the GPU work runs on
// the same cores and the report says so.

#include <cstdint>
#include <map>
#include <unordered_map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "rubble/core/profile.hpp"

namespace rubble::runtime {

inline constexpr double kFrameBudgetMs = 1000.0 / 60.0;

struct SeriesSummary {
  double median = 0.0, p99 = 0.0, max = 0.0, mean = 0.0;
  std::size_t over_budget = 0;  // frames above kFrameBudgetMs
};
SeriesSummary summarise(const std::vector<double>& values);

class CostReport {
 public:
  // Adds the profiler's newest completed frame.
  void add_frame(const ProfileFrame& frame);
  std::size_t frames() const { return frame_ms_.size(); }
  // ms per frame of a scope name (0 where a frame did not run it), in frame order.
  const std::vector<double>* series(const std::string& name) const;
  const std::vector<double>& frame_ms() const { return frame_ms_; }
  const std::vector<double>& cpu_frame_ms() const { return cpu_frame_ms_; }
  // The frame without drawing (frame - render): on a software rasteriser the draw calls
  // themselves run the rasteriser, so this is the part the game's own code costs.
  const std::vector<double>& frame_without_render_ms() const { return no_render_ms_; }
  // Scope names seen, in first-seen order, with their nesting depth.
  const std::vector<std::pair<std::string, std::uint32_t>>& names() const { return names_; }
  std::uint64_t dropped_samples() const { return dropped_samples_; }

  // {"budget_ms", "frames", "frame", "cpu_frame", "frame_without_render", "phases": [{name,
  // depth, median_ms, p99_ms, max_ms, mean_ms, over_budget_frames}]}.
  nlohmann::json to_json() const;
  // A table for people: one row a phase, indented by depth.
  std::string table() const;

 private:
  void insert_name(const ProfileFrame& frame, std::size_t sample);
  std::vector<double> frame_ms_, cpu_frame_ms_, no_render_ms_;
  std::map<std::string, std::vector<double>> per_name_;     // node-based: pointers stay valid
  std::unordered_map<const char*, std::vector<double>*> by_address_;
  std::vector<std::pair<std::string, std::uint32_t>> names_;
  std::uint64_t dropped_samples_ = 0;
};

}  // namespace rubble::runtime
