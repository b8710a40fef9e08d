#include "rubble/ui/widget_rects.hpp"

#include <imgui.h>

namespace rubble::ui {

void note_item(WidgetRects* rects, const std::string& name, float frame_width) {
  if (rects == nullptr) return;
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  (*rects)[name] = {lo.x, lo.y, frame_width > 0.0f ? frame_width : hi.x - lo.x, hi.y - lo.y};
}

void begin_fixed_panel(const char* title, float width, float y, bool right) {
  const float x = right ? ImGui::GetIO().DisplaySize.x - width - 8.0f : 8.0f;
  ImGui::SetNextWindowPos(ImVec2(x, y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(width, 0), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.8f);
  ImGui::Begin(title, nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
}

}  // namespace rubble::ui
