#pragma once
// The frame-costs overlay: the last frame's phases as bars against the frame budget, and a
// history of frame times with the budget line, so a player sees at a glance which phase ate
// the frame. Call between ImGuiLayer::begin_frame() and end_frame().

#include <cstddef>
#include <span>

namespace rubble::ui {

struct PhaseTime {
  const char* name;
  int depth;   // nesting: 0 = a phase, 1 = part of the phase above it
  double ms;
};

// The run so far, for the panel's one-line summary.
struct FrameTotals {
  std::size_t frames = 0;
  std::size_t over_budget = 0;  // frames longer than the budget
  double dropped_ms = 0.0;      // real time the fixed-step loop threw away (stalls)
  double last_stall_ms = 0.0;   // the longest recent frame over 100 ms, 0 if none
};

// Placed and sized for the window: in a small window (under 600 px high) it starts collapsed
// to its summary line and its plots are shorter; the plots' scale follows the data (at least
// twice the budget, so the budget line stays visible).
void frame_costs_panel(std::span<const PhaseTime> phases, double budget_ms, std::span<const float> frame_history_ms,
                       std::span<const float> cpu_history_ms, const FrameTotals& totals);

}  // namespace rubble::ui

namespace rubble::ui {

// The debug-view controls (the 2011 study's octree view, plus collision shapes): edits the
// values in place; `max_level` bounds the level slider.
struct ViewControls {
  bool collision_shapes = false;
  bool show_octree_level = false;
  int octree_level = 2;
  int max_level = 8;
  bool paused = false;
};
void view_panel(ViewControls& controls);

}  // namespace rubble::ui
