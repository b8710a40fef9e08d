#include "rubble/ui/render_panel.hpp"

#include <imgui.h>

namespace rubble::ui {

RenderPanelChanges render_panel(RenderPanelState& s, WidgetRects* rects) {
  RenderPanelChanges out;
  // Docked at the window's right edge, fixed, like the octree panel at the left.
  begin_fixed_panel("Rendering", 260.0f, 8.0f, true);
  static const char* const kModes[3] = {"solid", "volume", "iso"};
  for (int i = 0; i < 3; ++i) {
    if (i > 0) ImGui::SameLine();
    if (!s.mode_available[i]) ImGui::BeginDisabled();
    if (ImGui::RadioButton(kModes[i], s.mode == i) && s.mode != i) {
      s.mode = i;
      out.mode = true;
    }
    if (!s.mode_available[i]) ImGui::EndDisabled();
    note_item(rects, std::string("mode.") + kModes[i]);
  }
  ImGui::PushItemWidth(150);
  // Always there (greyed out outside iso mode), so that the widgets below never move.
  if (s.mode != 2) ImGui::BeginDisabled();
  out.iso = ImGui::SliderFloat("iso value", &s.iso, s.iso_lo, s.iso_hi, "%.0f");
  if (s.mode != 2) ImGui::EndDisabled();
  note_item(rects, "iso", 150);
  out.clip = ImGui::SliderFloat("clip x %", &s.clip_percent, 0.0f, 100.0f, "%.0f");
  note_item(rects, "clip", 150);
  out.rotation |= ImGui::SliderFloat("rotate x", &s.rotation_x, -180.0f, 180.0f, "%.0f");
  note_item(rects, "rotation_x", 150);
  out.rotation |= ImGui::SliderFloat("rotate y", &s.rotation_y, -180.0f, 180.0f, "%.0f");
  note_item(rects, "rotation_y", 150);
  ImGui::PopItemWidth();
  ImGui::Separator();
  if (s.ready_level + 1 < s.levels)
    ImGui::Text("levels 0..%d of %d drawn, %.0f ms", s.ready_level, s.levels - 1, s.frame_ms);
  else
    ImGui::Text("all %d levels drawn, %.0f ms", s.levels, s.frame_ms);
  out.measure_rotation = ImGui::Button("adapt rotation?");
  note_item(rects, "measure_rotation");
  ImGui::SameLine();
  ImGui::Checkbox("CPU caster", &s.cpu);
  note_item(rects, "cpu");
  if (s.rotation_measured)
    ImGui::Text("%.0f deg: gap %.1f%%, overlap %.1f%%", static_cast<double>(s.measured_angle), 100.0 * s.gap_fraction,
                100.0 * s.overlap_fraction);
  ImGui::End();
  return out;
}

}  // namespace rubble::ui
