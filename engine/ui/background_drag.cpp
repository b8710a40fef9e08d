#include "rubble/ui/background_drag.hpp"

#include <imgui.h>

namespace rubble::ui {

void BackgroundDrag::update(float& dx, float& dy) {
  const ImGuiIO& io = ImGui::GetIO();
  dx = dy = 0.0f;
  // The motion of a drag that was already going on (the press frame's jump to the pointer is
  // not part of it); a release in the same frame as the last motion still counts that motion.
  if (active) {
    dx = io.MouseDelta.x;
    dy = io.MouseDelta.y;
  }
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !io.WantCaptureMouse) active = true;
  if (!io.MouseDown[ImGuiMouseButton_Left]) active = false;
}

}  // namespace rubble::ui
