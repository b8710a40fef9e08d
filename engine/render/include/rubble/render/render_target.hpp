#pragma once
// RenderTarget: an offscreen framebuffer the casters draw into: RGBA8 colour and 24-bit depth,
// plus an R32UI image where the casters add the traversal steps of each pixel's rays when asked
// (RenderSettings::count_steps; an image, not an attachment, so rays that miss and discard are
// still counted).

#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include "rubble/render/image.hpp"

namespace rubble::render {

// Steps per ray over the pixels whose ray entered an object's box.
struct StepStats {
  std::uint64_t rays = 0;         // pixels with at least one step
  double mean = 0.0;
  std::uint32_t max = 0;
  std::uint64_t capped = 0;       // rays that stopped at the step cap
};

class RenderTarget {
 public:
  RenderTarget(int width, int height);
  ~RenderTarget();
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  // Binds it for drawing (keeping what it holds).
  void bind();
  // Binds it for drawing and clears colour, depth and steps.
  void bind_and_clear(glm::vec4 background);
  Image read_color() const;
  // Replaces the colour with `image` (same size, top row first): a composited frame.
  void write_color(const Image& image);
  std::vector<std::uint32_t> read_steps() const;  // top row first
  // Statistics of read_steps(); rays at exactly `step_cap` steps are counted as capped.
  StepStats step_stats(std::uint32_t step_cap) const;
  std::uint32_t step_texture() const { return steps_; }
  // Copies the colour to the window's default framebuffer (window mode).
  void blit_to_default(int window_width, int window_height) const;

 private:
  int width_ = 0;
  int height_ = 0;
  std::uint32_t fbo_ = 0;
  std::uint32_t color_ = 0;
  std::uint32_t steps_ = 0;
  std::uint32_t depth_ = 0;
};

}  // namespace rubble::render
