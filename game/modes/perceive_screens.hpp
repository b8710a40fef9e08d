#pragma once
// What a perception session shows between the stimuli, and how it hears the answers: in a
// window, ImGui screens (instructions, the fixation mark, the response prompt, rest breaks)
// and the keys 1/2 or Left/Right, Space to go on, Esc to stop; headless, nothing at all (a
// simulated observer answers). A key script (--keys) feeds the window's own event queue, so a
// scripted session takes the same path as a person's.

#include <chrono>
#include <deque>
#include <functional>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "runtime/game.hpp"
#include "runtime/renderer.hpp"
#include "rubble/ui/imgui_layer.hpp"

namespace rubble::modes {

struct Answer {
  int interval = 0;    // 1 or 2; 0: the session was stopped (Esc or the window closed)
  double rt_ms = 0.0;  // from the prompt to the key
};

class PerceiveScreens {
 public:
  // A window of `size` (renderer made here) or nothing (headless: every call returns at once).
  static Result<PerceiveScreens> create_window(int width, int height, std::deque<std::string> key_script,
                                               std::filesystem::path screenshots);
  static PerceiveScreens headless() { return PerceiveScreens(); }
  PerceiveScreens(PerceiveScreens&&) noexcept;
  PerceiveScreens& operator=(PerceiveScreens&&) noexcept;
  ~PerceiveScreens();

  bool windowed() const { return imgui_ != nullptr; }
  std::unique_ptr<runtime::Renderer>& renderer() { return renderer_; }

  // Text until Space (false: stopped with Esc or by closing the window).
  bool message(const std::string& title, const std::string& text, const char* screenshot = nullptr);
  // The fixation mark for `ms`; `work` (loading the next interval) runs once its first frame
  // is on screen, so a slow load lengthens nothing but this wait.
  bool fixation(int ms, const std::function<void()>& work, const char* screenshot = nullptr);
  Answer ask(const char* screenshot = nullptr);
  // Window mode: shows the frame the game drew and waits for the next 60 Hz tick; returns the
  // time since the previous present in ms (what the viewer saw as the frame's duration).
  // (The renderer is the game's while it plays.)
  double present_game_frame(runtime::Game& game);
  // Keeps the game's picture of this frame as DIR/name (when --screenshots was given).
  void keep_game_frame(const runtime::Game& game, const char* name);
  bool stop_requested() const { return stop_; }
  double refresh_hz() const { return refresh_hz_; }

 private:
  PerceiveScreens() = default;
  enum class Key { None, Continue, One, Two, Stop };
  Key poll();
  void press_scripted_key();
  void show(bool keep, const char* screenshot);
  void pace();
  void keep_window(const char* name);
  void keep(const render::Image& image, const char* name) const;

  std::unique_ptr<runtime::Renderer> renderer_;
  // The window's context: it lives with the renderer, which is lent to each interval's Game.
  render::GlContext* context_ = nullptr;
  std::unique_ptr<ui::ImGuiLayer> imgui_;
  std::deque<std::string> script_;
  std::filesystem::path screenshots_;
  std::chrono::steady_clock::time_point next_tick_{}, last_present_{};
  double refresh_hz_ = 0.0;
  bool stop_ = false;
};

}  // namespace rubble::modes
