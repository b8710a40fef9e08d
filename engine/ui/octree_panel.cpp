#include "rubble/ui/octree_panel.hpp"

#include <algorithm>

#include <imgui.h>

namespace rubble::ui {

OctreePanelRequest octree_panel(OctreePanelState& s, std::span<const char* const> builders, WidgetRects* rects) {
  OctreePanelRequest out;
  // A fixed place and width, so that the layout (and a scripted test's clicks) never move.
  begin_fixed_panel("Octree", 270.0f, 8.0f, false);
  bool changed = false;
  if (ImGui::Button("Generate now")) out.build = true;
  note_item(rects, "generate");
  ImGui::SameLine();
  ImGui::Checkbox("on change", &s.rebuild_on_change);
  note_item(rects, "rebuild_on_change");
  // Depth as - / + buttons: one click is one level, as the study's spinner was.
  if (ImGui::Button(" - ") && s.depth > 0) {
    --s.depth;
    changed = true;
  }
  note_item(rects, "depth.minus");
  ImGui::SameLine();
  if (ImGui::Button(" + ") && s.depth < s.max_depth) {
    ++s.depth;
    changed = true;
  }
  note_item(rects, "depth.plus");
  ImGui::SameLine();
  ImGui::Text("max depth %d of %d", s.depth, s.max_depth);
  ImGui::PushItemWidth(120);
  if (ImGui::SliderFloat("threshold", &s.threshold, 0.0f, 1.0f, "%.3f")) changed = true;
  note_item(rects, "threshold", 120);
  ImGui::PopItemWidth();
  ImGui::TextUnformatted("builder");
  for (std::size_t i = 0; i < builders.size(); ++i) {
    if (ImGui::RadioButton(builders[i], s.builder == static_cast<int>(i))) {
      s.builder = static_cast<int>(i);
      changed = true;
    }
    note_item(rects, std::string("builder.") + builders[i]);
  }
  if (changed && s.rebuild_on_change) out.build = true;
  ImGui::Separator();
  if (ImGui::Checkbox("wire-frame level", &s.show_level)) out.view_changed = true;
  note_item(rects, "show_level");
  ImGui::PushItemWidth(120);
  if (ImGui::SliderInt("level", &s.level, 0, std::max(0, s.depth))) out.view_changed = true;
  note_item(rects, "level", 120);
  ImGui::PopItemWidth();
  // Where the build runs; the builders' own threads (pool, per octant) are the builder's choice.
  static const char* const kModes[3] = {"now", "thread", "in frames"};
  for (int i = 0; i < 3; ++i) {
    if (i > 0) ImGui::SameLine();
    if (ImGui::RadioButton(kModes[i], s.build_mode == i) && s.build_mode != i) {
      s.build_mode = i;
      if (s.rebuild_on_change) out.build = true;
    }
    note_item(rects, std::string("build_mode.") + std::to_string(i));
  }
  ImGui::Separator();
  if (s.building) ImGui::TextUnformatted("building ...");
  if (s.built_with.empty()) {
    ImGui::TextUnformatted("not built yet");
  } else {
    ImGui::Text("%s, depth %d", s.built_with.c_str(), s.built_depth);
    ImGui::Text("%.2f ms, %zu nodes, %.1f KiB", s.build_ms, s.nodes, static_cast<double>(s.bytes) / 1024.0);
    if (s.build_frames > 0) ImGui::Text("of work over %d frames", s.build_frames);
    if (s.show_level) ImGui::Text("level %d: %zu boxes", s.level, s.wire_boxes);
  }
  // Last in the panel, so that adding it moved no widget a script clicks.
  if (ImGui::Button("Save .rbo")) out.save = true;
  note_item(rects, "save");
  ImGui::SameLine();
  if (ImGui::Button("Load .rbo")) out.load = true;
  note_item(rects, "load");
  ImGui::PushItemWidth(-1);
  ImGui::InputText("##file", s.file, sizeof s.file);
  note_item(rects, "file");
  ImGui::PopItemWidth();
  if (!s.note.empty()) ImGui::TextWrapped("%s", s.note.c_str());
  ImGui::End();
  return out;
}

}  // namespace rubble::ui
