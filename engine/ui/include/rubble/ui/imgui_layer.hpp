#pragma once
// ImGuiLayer: Dear ImGui on a windowed GlContext (SDL2 and OpenGL3 back-ends). Between
// begin_frame() and end_frame() any ImGui:: call may be made; end_frame() draws the UI into the
// window's framebuffer. Headless contexts have no window and get no UI.

#include <memory>

#include "rubble/core/result.hpp"
#include "rubble/render/gl_context.hpp"

namespace rubble::ui {

class ImGuiLayer {
 public:
  // Fails for a headless context or when a back-end cannot start.
  static Result<std::unique_ptr<ImGuiLayer>> create(render::GlContext& context);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  // Hands one SDL_Event (as const void*, to keep SDL out of this header) to ImGui.
  void process_event(const void* sdl_event);
  // True while the pointer or the keyboard is over the UI: the game should not react.
  bool wants_mouse() const;
  bool wants_keyboard() const;

  void begin_frame();
  void end_frame();

  // A scripted pointer (UI tests): from now on every begin_frame() takes the pointer position
  // and buttons from here, not from SDL's mouse state, which pushed events never change.
  void set_scripted_pointer(int x, int y, bool left, bool right, bool middle);

 private:
  ImGuiLayer() = default;
  bool initialised_ = false;
  bool scripted_ = false;
  int pointer_x_ = 0, pointer_y_ = 0;
  bool buttons_[3] = {false, false, false};
};

}  // namespace rubble::ui
