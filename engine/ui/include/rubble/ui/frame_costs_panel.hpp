#pragma once
// The frame-costs overlay: the last frame's phases as bars against the frame budget, and a
// history of frame times with the budget line, so a player sees at a glance which phase ate
// the frame. Call between ImGuiLayer::begin_frame() and end_frame().

#include <span>

namespace rubble::ui {

struct PhaseTime {
  const char* name;
  int depth;   // nesting: 0 = a phase, 1 = part of the phase above it
  double ms;
};

void frame_costs_panel(std::span<const PhaseTime> phases, double budget_ms, std::span<const float> frame_history_ms,
                       std::span<const float> cpu_history_ms);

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
