#pragma once
// Where a panel's widgets were laid out in the last frame, by name, in window pixels: a
// scripted UI test reads them from the mode's state file to click where the widgets really
// are, and fails clearly when the layout moves instead of clicking empty space.

#include <map>
#include <string>

namespace rubble::ui {

struct WidgetRect {
  float x = 0, y = 0, w = 0, h = 0;
};
using WidgetRects = std::map<std::string, WidgetRect>;

// Records the last ImGui item under `name` (no-op when `rects` is null). `frame_width` > 0
// keeps only that much of the item from its left edge: a slider's frame without its label.
void note_item(WidgetRects* rects, const std::string& name, float frame_width = 0.0f);

// Begins a fixed panel (no move, resize or collapse, height fitted to its contents) of `width`
// at `y`, docked to the window's right edge (right = true) or at x = 8: a layout that never
// moves, for people and for scripts alike. End it with ImGui::End().
void begin_fixed_panel(const char* title, float width, float y, bool right);

}  // namespace rubble::ui
