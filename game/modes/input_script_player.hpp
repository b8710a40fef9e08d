#pragma once
// Plays an InputScript into a window: each frame, that frame's events go into SDL's event
// queue (where the mode's own poll finds them as a person's) and the scripted pointer into
// the UI layer (ImGui reads the pointer from SDL's state, which pushed events never change).

#include <optional>
#include <string>
#include <vector>

#include "cli/input_script.hpp"
#include "rubble/ui/imgui_layer.hpp"

namespace rubble::modes {

class InputScriptPlayer {
 public:
  // Fails naming the line of a key name SDL does not know.
  static Result<InputScriptPlayer> create(cli::InputScript script, void* sdl_window);

  // Pushes the events of `frame` (call once per frame, before the frame polls its events);
  // `screenshots` gets the file names of that frame's screenshot events.
  void push(std::uint64_t frame, ui::ImGuiLayer* imgui, std::vector<std::string>& screenshots);
  // Whether every event has been pushed.
  bool done() const { return next_ >= script_.events.size(); }
  std::uint64_t last_frame() const { return script_.last_frame(); }

 private:
  cli::InputScript script_;
  std::vector<int> keys_;  // SDL_Keycode of each key event (0 for others)
  void* window_ = nullptr;
  std::uint32_t window_id_ = 0;
  std::size_t next_ = 0;
  int x_ = 0, y_ = 0;
  bool buttons_[3] = {false, false, false};
};

}  // namespace rubble::modes
