#include "rubble/ui/transfer_function_panel.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include <imgui.h>

namespace rubble::ui {
namespace {

constexpr float kGrab = 7.0f;  // pixels from a point that still take it

// The plot: histogram bars, the table's channel as a line, the control points as dots; a press
// on a dot selects it and a drag moves it (kept strictly between its neighbours).
bool channel_plot(TransferFunctionPanelState& s, float w, float h) {
  const ImVec2 lo = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##tf_plot", ImVec2(w, h));
  const bool active = ImGui::IsItemActive();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 hi(lo.x + w, lo.y + h);
  draw->AddRectFilled(lo, hi, IM_COL32(20, 24, 32, 255));
  float most = 0.0f;
  for (float v : s.histogram) most = std::max(most, v);
  const float bar = w / static_cast<float>(s.histogram.size());
  for (std::size_t i = 0; i < s.histogram.size() && most > 0.0f; ++i) {
    const float top = hi.y - h * s.histogram[i] / most;
    draw->AddRectFilled(ImVec2(lo.x + bar * static_cast<float>(i), top), ImVec2(lo.x + bar * static_cast<float>(i + 1), hi.y),
                        IM_COL32(70, 76, 90, 255));
  }
  static const ImU32 kColours[4] = {IM_COL32(235, 80, 70, 255), IM_COL32(90, 210, 90, 255), IM_COL32(90, 140, 250, 255),
                                    IM_COL32(240, 240, 240, 255)};
  const int c = std::clamp(s.channel, 0, 3);
  const auto at = [&](float x, float v) { return ImVec2(lo.x + w * x / 255.0f, hi.y - h * std::clamp(v, 0.0f, 1.0f)); };
  for (std::size_t i = 1; i < s.table.size(); ++i)
    draw->AddLine(at(static_cast<float>(i - 1), s.table[i - 1][c]), at(static_cast<float>(i), s.table[i][c]), kColours[c], 1.5f);
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  if (ImGui::IsItemActivated()) {
    s.dragging = -1;
    float best = kGrab * kGrab;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      const ImVec2 p = at(s.points[i].x, s.points[i].rgba[c]);
      const float d2 = (p.x - mouse.x) * (p.x - mouse.x) + (p.y - mouse.y) * (p.y - mouse.y);
      if (d2 <= best) {
        best = d2;
        s.dragging = static_cast<int>(i);
      }
    }
    if (s.dragging >= 0) s.selected = s.dragging;
  }
  bool changed = false;
  const int n = static_cast<int>(s.points.size());
  if (active && s.dragging >= 0 && s.dragging < n) {
    voxel::ControlPoint& p = s.points[static_cast<std::size_t>(s.dragging)];
    const float left = s.dragging > 0 ? s.points[static_cast<std::size_t>(s.dragging - 1)].x + 1.0f : 0.0f;
    const float right = s.dragging + 1 < n ? s.points[static_cast<std::size_t>(s.dragging + 1)].x - 1.0f : 255.0f;
    const float x = std::clamp(std::round(255.0f * (mouse.x - lo.x) / w), left, right);
    const float v = std::clamp((hi.y - mouse.y) / h, 0.0f, 1.0f);
    if (x != p.x || v != p.rgba[c]) {
      p.x = x;
      p.rgba[c] = v;
      changed = true;
    }
  } else if (!active) {
    s.dragging = -1;
  }
  for (int i = 0; i < n; ++i) {
    const ImVec2 p = at(s.points[static_cast<std::size_t>(i)].x, s.points[static_cast<std::size_t>(i)].rgba[c]);
    draw->AddCircleFilled(p, i == s.selected ? 5.0f : 4.0f, i == s.selected ? IM_COL32(255, 210, 60, 255) : kColours[c]);
  }
  return changed;
}

}  // namespace

TransferFunctionPanelRequest transfer_function_panel(TransferFunctionPanelState& s, WidgetRects* rects) {
  TransferFunctionPanelRequest out;
  // Under the Rendering panel at the right edge, fixed like the others.
  const float width = 260.0f;
  begin_fixed_panel("Transfer function", width, 222.0f, true);
  const float plot_w = width - 16.0f;
  static const char* const kChannels[4] = {"red", "green", "blue", "alpha"};
  for (int c = 0; c < 4; ++c) {
    if (c > 0) ImGui::SameLine();
    if (ImGui::RadioButton(kChannels[c], s.channel == c)) s.channel = c;
    note_item(rects, std::string("tf.channel.") + kChannels[c]);
  }
  out.changed |= channel_plot(s, plot_w, 72.0f);
  note_item(rects, "tf.plot");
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
    ImGui::SetNextItemWidth(plot_w - 50.0f);
    out.changed |= ImGui::ColorEdit4("rgba", &p.rgba[0], ImGuiColorEditFlags_Float);
    note_item(rects, "tf.colour");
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
