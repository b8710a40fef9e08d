#pragma once
// The 2011 study's animation playback as one ImGui panel, along the window's bottom edge: play
// / pause, step a frame back or on, scrub to a frame, the rate, how many frames have their
// octree ready, and saving or loading the frames' octrees as files. Edits the values in place
// and says what the user asked for; the caller changes frames and builds.

#include <string>

#include "rubble/ui/widget_rects.hpp"

namespace rubble::ui {

struct AnimationPanelState {
  int frames = 1;
  int current = 0;
  bool playing = false;
  float fps = 8.0f;            // frames of the animation a second
  // Readout, filled by the caller.
  int octrees_ready = 0;       // frames whose octree is built or loaded
  std::string octrees_from;    // "built on the pool", "loaded from DIR"
  std::string note;            // the last save's or load's outcome
};

struct AnimationPanelRequest {
  bool frame_changed = false;  // a step or the scrub slider moved `current`
  bool save = false, load = false;
};

AnimationPanelRequest animation_panel(AnimationPanelState& state, WidgetRects* rects = nullptr);

}  // namespace rubble::ui
