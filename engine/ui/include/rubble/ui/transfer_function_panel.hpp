#pragma once
// The transfer-function editor as one ImGui panel: the 256-entry table's alpha and colour over
// the histogram of the volume's values, the control points one at a time (position and each
// channel as sliders, add and remove), and save / load under a folder by name. Edits the
// points in place; the caller makes the TransferFunction and applies it.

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
  char name[64] = "edited";                // saved as DIR/NAME.json
  std::array<float, 256> table_alpha{};     // the current table's alpha (the caller fills it)
  std::array<float, 64> histogram{};        // the volume's values in 64 bins over the window
  std::string note;                         // the last save or load's outcome
};

struct TransferFunctionPanelRequest {
  bool changed = false;  // a point moved, was added or removed
  bool save = false, load = false;
};

TransferFunctionPanelRequest transfer_function_panel(TransferFunctionPanelState& state, WidgetRects* rects = nullptr);

}  // namespace rubble::ui
