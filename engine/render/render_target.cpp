#include "rubble/render/render_target.hpp"

#include <algorithm>

#include "gl.hpp"
#include "rubble/core/assert.hpp"

namespace rubble::render {

RenderTarget::RenderTarget(int width, int height) : width_(width), height_(height) {
  RUBBLE_ASSERT(width > 0 && height > 0, "RenderTarget needs a positive size");
  glCreateFramebuffers(1, &fbo_);
  glCreateTextures(GL_TEXTURE_2D, 1, &color_);
  glTextureStorage2D(color_, 1, GL_RGBA8, width, height);
  glCreateTextures(GL_TEXTURE_2D, 1, &steps_);
  glTextureStorage2D(steps_, 1, GL_R32UI, width, height);
  glCreateRenderbuffers(1, &depth_);
  glNamedRenderbufferStorage(depth_, GL_DEPTH_COMPONENT24, width, height);
  glNamedFramebufferTexture(fbo_, GL_COLOR_ATTACHMENT0, color_, 0);
  glNamedFramebufferRenderbuffer(fbo_, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  glNamedFramebufferDrawBuffer(fbo_, GL_COLOR_ATTACHMENT0);
  RUBBLE_ASSERT(glCheckNamedFramebufferStatus(fbo_, GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE,
                "RenderTarget: framebuffer incomplete");
}

RenderTarget::~RenderTarget() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &color_);
  glDeleteTextures(1, &steps_);
  glDeleteRenderbuffers(1, &depth_);
}

void RenderTarget::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
}

void RenderTarget::bind_and_clear(glm::vec4 background) {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
  glClearNamedFramebufferfv(fbo_, GL_COLOR, 0, &background.x);
  const GLuint zero = 0;
  glClearTexImage(steps_, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
  const GLfloat one = 1.0f;
  glClearNamedFramebufferfv(fbo_, GL_DEPTH, 0, &one);
}

Image RenderTarget::read_color() const {
  Image im;
  im.width = width_;
  im.height = height_;
  im.rgba.resize(static_cast<std::size_t>(width_) * height_ * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(color_, 0, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(im.rgba.size()), im.rgba.data());
  im.flip_rows();  // GL's first row is the bottom one
  return im;
}

void RenderTarget::write_color(const Image& image) {
  RUBBLE_ASSERT(image.width == width_ && image.height == height_, "RenderTarget::write_color: the image must match the target");
  Image flipped = image;
  flipped.flip_rows();  // GL's first row is the bottom one
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTextureSubImage2D(color_, 0, 0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, flipped.rgba.data());
}

std::vector<std::uint32_t> RenderTarget::read_steps() const {
  std::vector<std::uint32_t> steps(static_cast<std::size_t>(width_) * height_);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glGetTextureImage(steps_, 0, GL_RED_INTEGER, GL_UNSIGNED_INT,
                    static_cast<GLsizei>(steps.size() * sizeof(std::uint32_t)), steps.data());
  const std::size_t row = static_cast<std::size_t>(width_);
  for (int y = 0; y < height_ / 2; ++y)
    std::swap_ranges(steps.begin() + static_cast<std::ptrdiff_t>(y * row),
                     steps.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                     steps.begin() + static_cast<std::ptrdiff_t>((height_ - 1 - y) * row));
  return steps;
}

StepStats RenderTarget::step_stats(std::uint32_t step_cap) const {
  StepStats s;
  double sum = 0.0;
  for (std::uint32_t n : read_steps()) {
    if (n == 0) continue;
    ++s.rays;
    sum += n;
    s.max = std::max(s.max, n);
    if (n >= step_cap) ++s.capped;
  }
  s.mean = s.rays ? sum / double(s.rays) : 0.0;
  return s;
}

void RenderTarget::blit_to_default(int window_width, int window_height) const {
  glBlitNamedFramebuffer(fbo_, 0, 0, 0, width_, height_, 0, 0, window_width, window_height,
                         GL_COLOR_BUFFER_BIT, GL_LINEAR);
  // Whatever draws next (the UI) draws into the window.
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, window_width, window_height);
}

}  // namespace rubble::render
