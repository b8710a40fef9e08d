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
