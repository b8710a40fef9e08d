#include "rubble/ui/transfer_function_panel.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include <imgui.h>

namespace rubble::ui {

TransferFunctionPanelRequest transfer_function_panel(TransferFunctionPanelState& s, WidgetRects* rects) {
  TransferFunctionPanelRequest out;
  // Under the Rendering panel at the right edge, fixed like the others.
  const float width = 260.0f;
  begin_fixed_panel("Transfer function", width, 222.0f, true);
  const float plot_w = width - 16.0f;
  ImGui::PlotHistogram("##histogram", s.histogram.data(), static_cast<int>(s.histogram.size()), 0, "values", 0.0f,
                       FLT_MAX, ImVec2(plot_w, 20));
  ImGui::PlotLines("##alpha", s.table_alpha.data(), static_cast<int>(s.table_alpha.size()), 0, "alpha", 0.0f, 1.0f,
                   ImVec2(plot_w, 24));
  const int n = static_cast<int>(s.points.size());
  s.selected = std::clamp(s.selected, 0, std::max(0, n - 1));
  ImGui::PushItemWidth(120);
  ImGui::SliderInt("point", &s.selected, 0, std::max(0, n - 1));
  note_item(rects, "tf.point", 120);
  if (n > 0) {
    voxel::ControlPoint& p = s.points[static_cast<std::size_t>(s.selected)];
    // A point stays strictly between its neighbours, so the points always make a table.
    const float lo = s.selected > 0 ? s.points[static_cast<std::size_t>(s.selected - 1)].x + 1.0f : 0.0f;
    const float hi = s.selected + 1 < n ? s.points[static_cast<std::size_t>(s.selected + 1)].x - 1.0f : 255.0f;
    if (ImGui::SliderFloat("x", &p.x, lo, hi, "%.0f")) {
      p.x = std::clamp(p.x, lo, hi);
      out.changed = true;
    }
    note_item(rects, "tf.x", 120);
    static const char* const kChannels[4] = {"red", "green", "blue", "alpha"};
    for (int c = 0; c < 4; ++c) {
      out.changed |= ImGui::SliderFloat(kChannels[c], &p.rgba[c], 0.0f, 1.0f, "%.2f");
      note_item(rects, std::string("tf.") + kChannels[c], 120);
    }
  }
  ImGui::PopItemWidth();
  if (ImGui::Button("add") && n < 32) {
    // Halfway to the next point (or to 255), with the selected point's colour.
    const voxel::ControlPoint p = s.points[static_cast<std::size_t>(s.selected)];
    const float next = s.selected + 1 < n ? s.points[static_cast<std::size_t>(s.selected + 1)].x : 256.0f;
    if (next - p.x >= 2.0f) {
      s.points.insert(s.points.begin() + s.selected + 1, {std::floor(0.5f * (p.x + next)), p.rgba});
      ++s.selected;
      out.changed = true;
    }
  }
  note_item(rects, "tf.add");
  ImGui::SameLine();
  if (ImGui::Button("remove") && n > 1) {
    s.points.erase(s.points.begin() + s.selected);
    s.selected = std::max(0, s.selected - 1);
    out.changed = true;
  }
  note_item(rects, "tf.remove");
  ImGui::PushItemWidth(100);
  ImGui::InputText("##name", s.name, sizeof s.name);
  note_item(rects, "tf.name");
  ImGui::PopItemWidth();
  ImGui::SameLine();
  out.save = ImGui::Button("save");
  note_item(rects, "tf.save");
  ImGui::SameLine();
  out.load = ImGui::Button("load");
  note_item(rects, "tf.load");
  if (!s.note.empty()) ImGui::TextWrapped("%s", s.note.c_str());
  ImGui::End();
  return out;
}

}  // namespace rubble::ui
