#include "rubble/render/gl_context.hpp"

#include <algorithm>

#include <SDL.h>

#include <cstdlib>
#include <string_view>

#include "gl.hpp"
#include "rubble/core/log.hpp"

namespace rubble::render {
namespace {

void GLAPIENTRY on_debug_message(GLenum /*source*/, GLenum type, GLuint /*id*/, GLenum severity,
                                 GLsizei length, const GLchar* message, const void* /*user*/) {
  if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) return;
  const std::string_view text(message, length > 0 ? static_cast<std::size_t>(length) : std::string_view(message).size());
  if (severity == GL_DEBUG_SEVERITY_HIGH || type == GL_DEBUG_TYPE_ERROR)
    log_error("GL error: ", text);
  else
    log_warning("GL warning: ", text);
}

bool contains(const std::string& haystack, std::string_view needle) {
  return haystack.find(needle) != std::string::npos;
}

}  // namespace

Result<std::unique_ptr<GlContext>> GlContext::create(const GlContextSettings& settings) {
  // Headless work uses SDL's offscreen driver (EGL surfaceless/pbuffer, no X server) unless the
  // user chose a driver, e.g. SDL_VIDEODRIVER=x11 under xvfb-run.
  if (settings.headless && std::getenv("SDL_VIDEODRIVER") == nullptr)
    SDL_SetHint(SDL_HINT_VIDEODRIVER, "offscreen");
  if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0)
    return make_error("cannot start SDL video (", SDL_GetError(),
                      "); headless runs need SDL_VIDEODRIVER=offscreen and Mesa's EGL");
#ifdef RUBBLE_GL_DEBUG
  const bool debug = true;
#else
  const bool debug = settings.debug_output;
#endif
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 4);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 5);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_FLAGS, debug ? SDL_GL_CONTEXT_DEBUG_FLAG : 0);
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 24);

  const Uint32 flags = SDL_WINDOW_OPENGL | (settings.headless ? SDL_WINDOW_HIDDEN : SDL_WINDOW_SHOWN) |
                      (settings.resizable && !settings.headless ? Uint32{SDL_WINDOW_RESIZABLE} : Uint32{0});
  SDL_Window* window = SDL_CreateWindow(settings.title.c_str(), SDL_WINDOWPOS_UNDEFINED,
                                        SDL_WINDOWPOS_UNDEFINED, settings.width, settings.height, flags);
  if (window == nullptr) {
    Error e = make_error("cannot create a window: ", SDL_GetError());
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
    return e;
  }
  SDL_GLContext context = SDL_GL_CreateContext(window);
  if (context == nullptr) {
    Error e = make_error("cannot create an OpenGL 4.5 core context: ", SDL_GetError());
    SDL_DestroyWindow(window);
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
    return e;
  }
  std::unique_ptr<GlContext> ctx(new GlContext());
  ctx->window_ = window;
  ctx->context_ = context;
  ctx->headless_ = settings.headless;
  if (epoxy_gl_version() < 45) return make_error("OpenGL 4.5 is needed, the driver gives ", epoxy_gl_version());
  ctx->renderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  ctx->version_ = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  ctx->software_ = contains(ctx->renderer_, "llvmpipe") || contains(ctx->renderer_, "softpipe") ||
                   contains(ctx->renderer_, "SwiftShader") || contains(ctx->renderer_, "Software");
  if (debug) {
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(&on_debug_message, nullptr);
  }
  SDL_GL_SetSwapInterval(0);
  return ctx;
}

GlContext::~GlContext() {
  if (context_ != nullptr) SDL_GL_DeleteContext(static_cast<SDL_GLContext>(context_));
  if (window_ != nullptr) SDL_DestroyWindow(static_cast<SDL_Window*>(window_));
  SDL_QuitSubSystem(SDL_INIT_VIDEO);
}

void GlContext::swap() {
  if (!headless_) SDL_GL_SwapWindow(static_cast<SDL_Window*>(window_));
}

void GlContext::drawable_size(int& width, int& height) const {
  width = height = 0;
  if (!headless_) SDL_GL_GetDrawableSize(static_cast<SDL_Window*>(window_), &width, &height);
}

Image GlContext::read_window() const {
  RUBBLE_ASSERT(!headless_, "read_window: a headless context has no window");
  int w = 0, h = 0;
  SDL_GL_GetDrawableSize(static_cast<SDL_Window*>(window_), &w, &h);
  Image im;
  im.width = w;
  im.height = h;
  im.rgba.resize(static_cast<std::size_t>(w) * h * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, im.rgba.data());
  im.flip_rows();  // GL's first row is the bottom one
  return im;
}


}  // namespace rubble::render
