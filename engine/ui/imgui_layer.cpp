#include "rubble/ui/imgui_layer.hpp"

#include <SDL.h>
#include <backends/imgui_impl_opengl3.h>
#include <backends/imgui_impl_sdl.h>
#include <imgui.h>

namespace rubble::ui {

Result<std::unique_ptr<ImGuiLayer>> ImGuiLayer::create(render::GlContext& context) {
  if (context.sdl_window() == nullptr) return make_error("the UI needs a window; this GL context is headless");
  std::unique_ptr<ImGuiLayer> layer(new ImGuiLayer());
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the user's files
  ImGui::StyleColorsDark();
  if (!ImGui_ImplSDL2_InitForOpenGL(static_cast<SDL_Window*>(context.sdl_window()), context.sdl_gl_context())) {
    ImGui::DestroyContext();
    return make_error("Dear ImGui: the SDL2 back-end did not start");
  }
  if (!ImGui_ImplOpenGL3_Init("#version 450")) {
    ImGui_ImplSDL2_Shutdown();
    ImGui::DestroyContext();
    return make_error("Dear ImGui: the OpenGL3 back-end did not start");
  }
  layer->initialised_ = true;
  return layer;
}

ImGuiLayer::~ImGuiLayer() {
  if (!initialised_) return;
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplSDL2_Shutdown();
  ImGui::DestroyContext();
}

void ImGuiLayer::process_event(const void* sdl_event) {
  ImGui_ImplSDL2_ProcessEvent(static_cast<const SDL_Event*>(sdl_event));
}

bool ImGuiLayer::wants_mouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool ImGuiLayer::wants_keyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

void ImGuiLayer::begin_frame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplSDL2_NewFrame();
  if (scripted_) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(static_cast<float>(pointer_x_), static_cast<float>(pointer_y_));
    for (int i = 0; i < 3; ++i) io.MouseDown[i] = buttons_[i];
  }
  ImGui::NewFrame();
}

void ImGuiLayer::set_scripted_pointer(int x, int y, bool left, bool right, bool middle) {
  scripted_ = true;
  pointer_x_ = x;
  pointer_y_ = y;
  buttons_[0] = left;
  buttons_[1] = right;
  buttons_[2] = middle;
}

void ImGuiLayer::end_frame() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace rubble::ui
