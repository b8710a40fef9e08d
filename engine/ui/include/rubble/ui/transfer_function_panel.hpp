#pragma once
// The transfer-function editor as one ImGui panel: a plot of one channel of the 256-entry table
// (red, green, blue or alpha, picked above it) over the histogram of the volume's values, with
// the control points on it to drag (sideways: the point's position, up and down: that channel);
// the selected point's position and colour as sliders too, add and remove, and save / load
// under a folder by name. Edits the points in place; the caller makes the TransferFunction and
// applies it.

#include <array>
#include <span>
#include <string>
#include <vector>

#include "rubble/ui/widget_rects.hpp"
#include "rubble/voxel/transfer_function.hpp"

namespace rubble::ui {

struct TransferFunctionPanelState {
  std::vector<voxel::ControlPoint> points;  // strictly increasing x in 0..255
  int selected = 0;
  int channel = 3;                          // the plotted and dragged channel: 0 red .. 3 alpha
  int dragging = -1;                        // the point held by the mouse, -1: none
  char name[64] = "edited";                // saved as DIR/NAME.json
  std::array<glm::vec4, 256> table{};       // the current table (the caller fills it)
  std::array<float, 64> histogram{};        // the volume's values in 64 bins over the window
  std::string note;                         // the last save or load's outcome
};

struct TransferFunctionPanelRequest {
  bool changed = false;  // a point moved, was added or removed
  bool save = false, load = false;
};

TransferFunctionPanelRequest transfer_function_panel(TransferFunctionPanelState& state, WidgetRects* rects = nullptr);

}  // namespace rubble::ui
