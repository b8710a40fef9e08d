#include "rubble/ui/animation_panel.hpp"

#include <algorithm>

#include <imgui.h>

namespace rubble::ui {

AnimationPanelRequest animation_panel(AnimationPanelState& s, WidgetRects* rects) {
  AnimationPanelRequest out;
  // Between the octree panel (left) and the rendering panels (right), at the bottom, where it
  // covers the least of the volume.
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float width = std::max(200.0f, display.x - 2.0f * 286.0f);
  ImGui::SetNextWindowPos(ImVec2(0.5f * (display.x - width), display.y - 8.0f), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
  ImGui::SetNextWindowSize(ImVec2(width, 0), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.8f);
  ImGui::Begin("Animation", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  const int last = std::max(0, s.frames - 1);
  if (ImGui::Button(" < ")) {
    s.current = s.current == 0 ? last : s.current - 1;
    s.playing = false;
    out.frame_changed = true;
  }
  note_item(rects, "anim.back");
  ImGui::SameLine();
  if (ImGui::Button(s.playing ? "pause" : "play ")) s.playing = !s.playing;
  note_item(rects, "anim.play");
  ImGui::SameLine();
  if (ImGui::Button(" > ")) {
    s.current = s.current == last ? 0 : s.current + 1;
    s.playing = false;
    out.frame_changed = true;
  }
  note_item(rects, "anim.step");
  ImGui::SameLine();
  ImGui::PushItemWidth(std::max(40.0f, width - 170.0f));
  if (ImGui::SliderInt("##frame", &s.current, 0, last, "frame %d")) {
    s.current = std::clamp(s.current, 0, last);
    out.frame_changed = true;
  }
  note_item(rects, "anim.frame", std::max(40.0f, width - 170.0f));
  ImGui::PopItemWidth();
  ImGui::PushItemWidth(70);
  ImGui::SliderFloat("fps", &s.fps, 1.0f, 30.0f, "%.0f");
  note_item(rects, "anim.fps", 70);
  ImGui::PopItemWidth();
  ImGui::SameLine();
  ImGui::Text("%d/%d octrees", s.octrees_ready, s.frames);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", s.octrees_from.c_str());
  if (ImGui::Button("save octrees")) out.save = true;
  note_item(rects, "anim.save");
  ImGui::SameLine();
  if (ImGui::Button("load octrees")) out.load = true;
  note_item(rects, "anim.load");
  if (!s.note.empty()) ImGui::TextWrapped("%s", s.note.c_str());
  ImGui::End();
  return out;
}

}  // namespace rubble::ui
