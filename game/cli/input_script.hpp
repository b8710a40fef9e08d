#pragma once
// A scripted input sequence for the window modes (`rubble play --window --input-script F`,
// `rubble view ... --input-script F`): what a person would do, as SDL events pushed into the
// window's event queue at given frames, so UI tests drive the real input path with no human.
// The file is text, one event per line, `FRAME EVENT ARGS...` ('#' starts a comment):
//   12 key W down | 40 key W up     a key by its SDL name; '_' stands for a space (Left_Ctrl)
//   50 press 1                      down this frame, up the next
//   60 look 40 -10                  relative mouse motion (mouse look), pixels
//   60 move 400 300                 the pointer to a window position (UI)
//   70 button left down 400 300     a mouse button (left, right, middle) at a position
//   75 click left 400 300           down this frame, up the next (no position: where the
//                                   pointer is, as with a captured mouse in first person)
//   80 drag left 100 200 180 200    down at the first point, moved over 4 frames, up at the second
//   90 wheel 1                      the wheel, clicks (negative: towards the user)
//   95 text hello                   typed text (an ImGui text field)
//  100 screenshot walk.png          the window as it is presented that frame, under --out
//  110 resize 640 400               the window resized (as a person dragging its corner)
//  120 quit                         close the window
// Frames count from 0, the first frame the window runs; events of one frame keep file order.
// The parser knows no SDL (fuzzed without a display); key names are resolved when pushed.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "rubble/core/result.hpp"

namespace rubble::cli {

struct ScriptedInput {
  enum class Kind : std::uint8_t { KeyDown, KeyUp, Look, Move, ButtonDown, ButtonUp, Wheel, Text, Screenshot, Resize, Quit };
  std::uint64_t frame = 0;
  Kind kind = Kind::Quit;
  std::string name;  // key name (spaces restored), button (left, right, middle), text, screenshot file
  int x = 0, y = 0;  // Look: dx dy; Move, buttons: position (-1: where it is); Wheel: y; Resize: w h
  int line = 0;      // where it came from, for messages
};

struct InputScript {
  std::vector<ScriptedInput> events;  // sorted by frame, file order within a frame
  std::uint64_t last_frame() const { return events.empty() ? 0 : events.back().frame; }
};

// Parses the text; `source` names it in errors ("walk.txt:12: unknown event 'jmp'").
Result<InputScript> parse_input_script(std::string_view text, const std::string& source);
// Reads and parses a file (at most 4 MiB).
Result<InputScript> load_input_script(const std::string& path);

}  // namespace rubble::cli
