#pragma once
// The 2011 study's octree controls as one ImGui panel: generate now, maximum depth, threshold,
// builder, rebuild on change, the wire-frame level, a readout of the last build, and saving
// the octree to a file and loading it back. The panel
// edits the values in place and says what the user asked for; the caller builds.

#include <span>
#include <string>

#include "rubble/ui/widget_rects.hpp"

namespace rubble::ui {

struct OctreePanelState {
  int depth = 6;
  int max_depth = 8;              // L of the volume: the depth slider's end
  float threshold = 0.0f;         // 0..1 average alpha
  int builder = 0;                // index into the builder names
  bool rebuild_on_change = true;  // each edit rebuilds (off: only Generate does)
  bool show_level = false;        // wire-frames of one level
  int level = 2;
  int build_mode = 0;             // 0 at once, 1 one thread, 2 in frame time (the study's modes)
  // Readout of the last build, filled by the caller.
  std::string built_with;         // builder name, "" before the first build
  double build_ms = 0.0;
  std::size_t nodes = 0;
  std::size_t bytes = 0;
  int built_depth = 0;
  std::size_t wire_boxes = 0;     // boxes of the shown level
  bool building = false;          // a build is under way (thread or frame-time modes)
  int build_frames = 0;           // frame-time builds: frames taken
  char file[256] = "out/octree.rbo";  // what Save writes and Load reads
  std::string note;               // the last save's or load's outcome
};

struct OctreePanelRequest {
  bool build = false;      // Generate pressed, or a build setting changed with rebuild on
  bool view_changed = false;  // the wire-frame level or its toggle changed
  bool save = false;          // "Save .rbo" pressed
  bool load = false;          // "Load .rbo" pressed
};

// `builders`: the names shown as radio buttons; `rects` (optional) records widget positions.
OctreePanelRequest octree_panel(OctreePanelState& state, std::span<const char* const> builders,
                                WidgetRects* rects = nullptr);

}  // namespace rubble::ui
