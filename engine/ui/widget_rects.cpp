#include "rubble/ui/widget_rects.hpp"

#include <imgui.h>

namespace rubble::ui {

void note_item(WidgetRects* rects, const std::string& name, float frame_width) {
  if (rects == nullptr) return;
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  (*rects)[name] = {lo.x, lo.y, frame_width > 0.0f ? frame_width : hi.x - lo.x, hi.y - lo.y};
}

}  // namespace rubble::ui
