#pragma once
// `rubble play`: runs a scene. With a display (and not --headless) it opens a window and the
// player shoots; without one it runs the scene's scripted replay headless at a fixed 1/60 s per
// frame and writes a screenshot and a cost report. `rubble` with no mode runs `play` with its
// defaults (the demo scene), so `tools/play` is the demo on a desktop and a measured headless
// run on a server.

#include <cstdint>
#include <string>

namespace rubble::modes {

struct PlayOptions {
  std::string scene = "demo";
  std::string data_dir;       // empty: default_data_dir()
  std::string out = "out/play";
  std::string size;            // empty: 320x240 headless, 800x500 in a window
  int frames = -1;            // -1: the scene's duration (headless), until closed (window)
  int threads = 0;
  bool headless = false;      // force headless even with a display
  bool window = false;        // force a window (fails without a display)
  bool no_render = false;     // no GL at all: simulation and octrees only
  bool list_scenes = false;
  bool quiet = false;         // no progress lines
  bool shapes = false;        // draw the collision shapes
  int octree_level = -1;      // draw this octree level's nodes (-1: none)
  std::string renderer = "octree";  // the caster that draws: octree, bruteforce or cpu (Caster)
  std::string record;         // write the session as a replay (with checks) here
  bool replay = false;        // window: run the scene's scripted replay too (headless always does)
  std::string input_script;   // window: play this scripted input sequence (input_script.hpp)
};

int run_play(const PlayOptions& options);
// A display to open a window on ($DISPLAY or $WAYLAND_DISPLAY, and not the offscreen driver).
bool display_available();

}  // namespace rubble::modes
