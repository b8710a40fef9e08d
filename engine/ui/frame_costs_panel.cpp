#include "rubble/ui/frame_costs_panel.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

#include <imgui.h>

#include "rubble/core/stats.hpp"

namespace rubble::ui {

void frame_costs_panel(std::span<const PhaseTime> phases, double budget_ms, std::span<const float> frame_history_ms,
                       std::span<const float> cpu_history_ms, const FrameTotals& totals) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const bool small = display.y < 600.0f;
  const float width = std::clamp(display.x * 0.38f, 220.0f, 300.0f);
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowCollapsed(small, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0), ImVec2(width + 120.0f, display.y - 16.0f));
  ImGui::SetNextWindowBgAlpha(0.8f);
  char label[128];
  // The title carries the summary, so a collapsed panel still shows it.
  std::snprintf(label, sizeof label, "%zu over budget of %zu, dropped %.0f ms###Frame costs", totals.over_budget,
                totals.frames, totals.dropped_ms);
  if (!ImGui::Begin(label, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::End();
    return;
  }
  if (totals.last_stall_ms > 0.0)
    ImGui::TextColored(ImVec4(1.0f, 0.5f, 0.3f, 1.0f), "stall: a %.0f ms frame (its time beyond the cap dropped)",
                       totals.last_stall_ms);
  for (const PhaseTime& p : phases) {
    const float fraction = static_cast<float>(std::clamp(p.ms / budget_ms, 0.0, 1.0));
    std::snprintf(label, sizeof label, "%*s%s %.2f ms", 2 * p.depth, "", p.name, p.ms);
    // Red once a single phase takes more than half the budget.
    const ImVec4 colour = p.ms > 0.5 * budget_ms ? ImVec4(0.85f, 0.3f, 0.25f, 1.0f) : ImVec4(0.3f, 0.65f, 0.4f, 1.0f);
    ImGui::PushStyleColor(ImGuiCol_PlotHistogram, colour);
    ImGui::ProgressBar(fraction, ImVec2(width, ImGui::GetTextLineHeight() + 2.0f), label);
    ImGui::PopStyleColor();
  }
  // The scale follows the data, at least twice the budget, from the 95th percentile of the
  // history: one stall (drawn off the top) must not flatten every other frame to a line.
  float top = static_cast<float>(budget_ms * 2.0);
  if (!frame_history_ms.empty())
    top = std::max(top, 1.25f * static_cast<float>(percentile(
                                    std::vector<double>(frame_history_ms.begin(), frame_history_ms.end()), 95.0)));
  const float plot_h = small ? 32.0f : 50.0f;
  std::snprintf(label, sizeof label, "frame, 0..%.0f ms (budget %.1f)", top, budget_ms);
  if (!frame_history_ms.empty())
    ImGui::PlotLines("##frame", frame_history_ms.data(), static_cast<int>(frame_history_ms.size()), 0, label, 0.0f,
                     top, ImVec2(width, plot_h));
  if (!cpu_history_ms.empty())
    ImGui::PlotLines("##cpu", cpu_history_ms.data(), static_cast<int>(cpu_history_ms.size()), 0, "CPU frame", 0.0f,
                     top, ImVec2(width, plot_h));
  ImGui::End();
}

void view_panel(ViewControls& c) {
  // Bottom right, clear of the frame costs (top left) and the HUD (bottom left).
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x - 8.0f, display.y - 8.0f), ImGuiCond_FirstUseEver, ImVec2(1.0f, 1.0f));
  ImGui::SetNextWindowCollapsed(display.y < 600.0f, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.8f);
  ImGui::Begin("View", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::Checkbox("collision shapes", &c.collision_shapes);
  ImGui::Checkbox("octree level", &c.show_octree_level);
  ImGui::SameLine();
  ImGui::SliderInt("##level", &c.octree_level, 0, c.max_level);
  ImGui::Checkbox("pause simulation", &c.paused);
  ImGui::End();
}

}  // namespace rubble::ui
