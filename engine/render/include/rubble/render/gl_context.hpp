#pragma once
// GlContext: an OpenGL 4.5 core context, either in a window (SDL2) or headless (SDL2's
// offscreen driver over EGL, which needs no X server; Mesa llvmpipe on machines without a GPU).
// One per thread that draws; worker threads never touch GL.

#include <memory>
#include <string>

#include "rubble/core/result.hpp"
#include "rubble/render/image.hpp"

namespace rubble::render {

struct GlContextSettings {
  int width = 320;
  int height = 240;
  bool headless = true;       // offscreen: no window is shown, images are read back
  bool debug_output = false;  // GL_KHR_debug messages to the log (always on in debug builds)
  bool resizable = false;     // a window the user may resize (its drawable size then changes)
  std::string title = "Rubble";
};

class GlContext {
 public:
  // Creates the context and makes it current, or says why not (no display, no GL 4.5).
  static Result<std::unique_ptr<GlContext>> create(const GlContextSettings& settings);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& renderer() const { return renderer_; }
  // GL_VERSION.
  const std::string& version() const { return version_; }
  // A software rasteriser (llvmpipe, softpipe, SwiftShader): its timer queries are not
  // trustworthy, so GPU cost is measured with glFinish-fenced CPU time instead.
  bool is_software() const { return software_; }
  bool headless() const { return headless_; }
  // Shows the default framebuffer (window mode); nothing to do headless.
  void swap();
  // What the window shows now (its back buffer, UI included), top row first; window mode only.
  Image read_window() const;
  // The window's drawable size in pixels (it changes when the window is resized); the
  // headless context has none and gives 0 x 0.
  void drawable_size(int& width, int& height) const;
  // The SDL_Window* and SDL_GLContext behind it, for UI back-ends that need them (null
  // window when headless).
  void* sdl_window() const { return headless_ ? nullptr : window_; }
  void* sdl_gl_context() const { return context_; }

 private:
  GlContext() = default;
  void* window_ = nullptr;   // SDL_Window*
  void* context_ = nullptr;  // SDL_GLContext
  std::string renderer_;
  std::string version_;
  bool software_ = false;
  bool headless_ = true;
};

}  // namespace rubble::render
