#include "rubble/ui/background_drag.hpp"

#include <cmath>

#include <imgui.h>

namespace rubble::ui {

void BackgroundDrag::update(float& dx, float& dy) {
  const ImGuiIO& io = ImGui::GetIO();
  dx = dy = 0.0f;
  clicked = false;
  // The motion of a drag that was already going on (the press frame's jump to the pointer is
  // not part of it); a release in the same frame as the last motion still counts that motion.
  if (active) {
    dx = io.MouseDelta.x;
    dy = io.MouseDelta.y;
  }
  if (active) travel += std::abs(dx) + std::abs(dy);
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !io.WantCaptureMouse) {
    active = true;
    travel = 0.0f;
  }
  if (!io.MouseDown[ImGuiMouseButton_Left]) {
    // A few pixels of jitter still make a click, as for a person's hand.
    if (active) clicked = travel < 4.0f;
    active = false;
  }
}

}  // namespace rubble::ui
