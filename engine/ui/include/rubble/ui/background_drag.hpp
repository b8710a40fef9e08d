#pragma once
// A drag with the left button that starts outside every ImGui window (on the scene behind the
// UI): rotates or orbits what the mode shows. Decided from ImGui's own pointer state after
// begin_frame(), so that a press on a panel never counts, whether the pointer comes from SDL
// or from a script (the window's SDL events arrive before ImGui knows where the pointer is).

namespace rubble::ui {

struct BackgroundDrag {
  bool active = false;
  bool clicked = false;  // this frame: a press and release on the background that barely moved
  float travel = 0.0f;   // pixels moved since the press
  // Call between begin_frame() and end_frame(); returns the pointer's motion (pixels) this
  // frame while a drag that began on the background goes on, else 0, and sets `clicked`.
  void update(float& dx, float& dy);
};

}  // namespace rubble::ui
