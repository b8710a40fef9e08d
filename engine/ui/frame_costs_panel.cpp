#include "rubble/ui/frame_costs_panel.hpp"

#include <algorithm>
#include <cstdio>

#include <imgui.h>

namespace rubble::ui {

void frame_costs_panel(std::span<const PhaseTime> phases, double budget_ms, std::span<const float> frame_history_ms,
                       std::span<const float> cpu_history_ms) {
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSizeConstraints(ImVec2(300, 0), ImVec2(420, 1000));
  ImGui::SetNextWindowBgAlpha(0.8f);
  ImGui::Begin("Frame costs", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  char label[96];
  for (const PhaseTime& p : phases) {
    const float fraction = static_cast<float>(std::clamp(p.ms / budget_ms, 0.0, 1.0));
    std::snprintf(label, sizeof label, "%*s%s %.2f ms", 2 * p.depth, "", p.name, p.ms);
    // Red once a single phase takes more than half the budget.
    const ImVec4 colour = p.ms > 0.5 * budget_ms ? ImVec4(0.85f, 0.3f, 0.25f, 1.0f) : ImVec4(0.3f, 0.65f, 0.4f, 1.0f);
    ImGui::PushStyleColor(ImGuiCol_PlotHistogram, colour);
    ImGui::ProgressBar(fraction, ImVec2(300.0f, ImGui::GetTextLineHeight() + 2.0f), label);
    ImGui::PopStyleColor();
  }
  const float scale = static_cast<float>(budget_ms * 2.0);
  std::snprintf(label, sizeof label, "frame (budget %.2f ms = half height)", budget_ms);
  if (!frame_history_ms.empty())
    ImGui::PlotLines("##frame", frame_history_ms.data(), static_cast<int>(frame_history_ms.size()), 0, label, 0.0f,
                     scale, ImVec2(300.0f, 50.0f));
  if (!cpu_history_ms.empty())
    ImGui::PlotLines("##cpu", cpu_history_ms.data(), static_cast<int>(cpu_history_ms.size()), 0, "CPU frame", 0.0f,
                     scale, ImVec2(300.0f, 50.0f));
  ImGui::End();
}

}  // namespace rubble::ui

namespace rubble::ui {

void view_panel(ViewControls& c) {
  ImGui::SetNextWindowPos(ImVec2(8, 420), ImGuiCond_FirstUseEver);
  ImGui::Begin("View", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::Checkbox("collision shapes", &c.collision_shapes);
  ImGui::Checkbox("octree level", &c.show_octree_level);
  ImGui::SameLine();
  ImGui::SliderInt("##level", &c.octree_level, 0, c.max_level);
  ImGui::Checkbox("pause simulation", &c.paused);
  ImGui::TextUnformatted("left click: fire  right drag: orbit\nwheel: zoom  B: blast  Esc: quit");
  ImGui::End();
}

}  // namespace rubble::ui
