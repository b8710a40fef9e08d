#include "modes/input_script_player.hpp"

#include <SDL.h>

#include <cstring>

namespace rubble::modes {
namespace {

int button_index(const std::string& name) { return name == "left" ? 0 : name == "right" ? 1 : 2; }
Uint8 sdl_button(int index) {
  return index == 0 ? SDL_BUTTON_LEFT : index == 1 ? SDL_BUTTON_RIGHT : SDL_BUTTON_MIDDLE;
}

}  // namespace

Result<InputScriptPlayer> InputScriptPlayer::create(cli::InputScript script, void* sdl_window) {
  InputScriptPlayer p;
  for (const cli::ScriptedInput& e : script.events) {
    int key = 0;
    if (e.kind == cli::ScriptedInput::Kind::KeyDown || e.kind == cli::ScriptedInput::Kind::KeyUp) {
      key = SDL_GetKeyFromName(e.name.c_str());
      if (key == SDLK_UNKNOWN)
        return make_error("input script line ", e.line, ": SDL knows no key '", e.name,
                          "' (names as SDL_GetKeyName gives them: W, Space, Left_Ctrl, 1, Escape, F1)");
    }
    p.keys_.push_back(key);
  }
  p.script_ = std::move(script);
  p.window_ = sdl_window;
  p.window_id_ = sdl_window != nullptr ? SDL_GetWindowID(static_cast<SDL_Window*>(sdl_window)) : 0;
  return p;
}

void InputScriptPlayer::push(std::uint64_t frame, ui::ImGuiLayer* imgui, std::vector<std::string>& screenshots) {
  using Kind = cli::ScriptedInput::Kind;
  while (next_ < script_.events.size() && script_.events[next_].frame <= frame) {
    const cli::ScriptedInput& in = script_.events[next_];
    const int key = keys_[next_];
    ++next_;
    SDL_Event e;
    std::memset(&e, 0, sizeof e);
    switch (in.kind) {
      case Kind::KeyDown:
      case Kind::KeyUp:
        e.type = in.kind == Kind::KeyDown ? SDL_KEYDOWN : SDL_KEYUP;
        e.key.windowID = window_id_;
        e.key.state = in.kind == Kind::KeyDown ? SDL_PRESSED : SDL_RELEASED;
        e.key.keysym.sym = key;
        e.key.keysym.scancode = SDL_GetScancodeFromKey(key);
        break;
      case Kind::Look:
      case Kind::Move:
        e.type = SDL_MOUSEMOTION;
        e.motion.windowID = window_id_;
        if (in.kind == Kind::Move) {
          e.motion.xrel = in.x - x_;
          e.motion.yrel = in.y - y_;
          x_ = in.x;
          y_ = in.y;
        } else {
          e.motion.xrel = in.x;
          e.motion.yrel = in.y;
        }
        e.motion.x = x_;
        e.motion.y = y_;
        e.motion.state = (buttons_[0] ? SDL_BUTTON_LMASK : 0u) | (buttons_[1] ? SDL_BUTTON_RMASK : 0u) |
                         (buttons_[2] ? SDL_BUTTON_MMASK : 0u);
        break;
      case Kind::ButtonDown:
      case Kind::ButtonUp: {
        const int b = button_index(in.name);
        buttons_[b] = in.kind == Kind::ButtonDown;
        if (in.x >= 0) {
          x_ = in.x;
          y_ = in.y;
        }
        e.type = buttons_[b] ? SDL_MOUSEBUTTONDOWN : SDL_MOUSEBUTTONUP;
        e.button.windowID = window_id_;
        e.button.button = sdl_button(b);
        e.button.state = buttons_[b] ? SDL_PRESSED : SDL_RELEASED;
        e.button.clicks = 1;
        e.button.x = x_;
        e.button.y = y_;
        break;
      }
      case Kind::Wheel:
        e.type = SDL_MOUSEWHEEL;
        e.wheel.windowID = window_id_;
        e.wheel.y = in.y;
        e.wheel.direction = SDL_MOUSEWHEEL_NORMAL;
        break;
      case Kind::Text:
        e.type = SDL_TEXTINPUT;
        e.text.windowID = window_id_;
        std::strncpy(e.text.text, in.name.c_str(), sizeof e.text.text - 1);
        break;
      case Kind::Screenshot:
        screenshots.push_back(in.name);
        continue;
      case Kind::Resize:  // a real resize: the window system sends the events a drag would
        if (window_ != nullptr) SDL_SetWindowSize(static_cast<SDL_Window*>(window_), in.x, in.y);
        continue;
      case Kind::Quit:
        e.type = SDL_QUIT;
        break;
    }
    SDL_PushEvent(&e);
  }
  if (imgui != nullptr) imgui->set_scripted_pointer(x_, y_, buttons_[0], buttons_[1], buttons_[2]);
}

}  // namespace rubble::modes
