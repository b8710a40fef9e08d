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

 private:
  ImGuiLayer() = default;
  bool initialised_ = false;
};

}  // namespace rubble::ui
