#pragma once
// Renderer: the game's GL side, made only for runs that draw. It owns the context (a window or
// headless), the ray caster, the offscreen target, the debug lines and every object's GPU
// resources (GpuObjects). Main thread only.

#include <memory>
#include <optional>
#include <span>

#include "runtime/caster.hpp"
#include "runtime/gpu_objects.hpp"
#include "rubble/render/cpu_ray_caster.hpp"
#include "rubble/render/debug_lines.hpp"
#include "rubble/render/gl_context.hpp"
#include "rubble/render/gpu_timer.hpp"
#include "rubble/render/image.hpp"
#include "rubble/render/ray_caster.hpp"
#include "rubble/render/render_target.hpp"

namespace rubble::runtime {

class Renderer {
 public:
  static Result<std::unique_ptr<Renderer>> create(const render::GlContextSettings& settings);

  GpuObjects& objects() { return objects_; }
  const GpuObjects& objects() const { return objects_; }
  render::DebugLines& lines() { return *lines_; }
  render::GlContext& context() { return *context_; }
  const render::GlContext& context() const { return *context_; }
  render::TimingMethod timing_method() const { return timer_->method(); }
  // The GL programs built so far: the ray caster's variants and the debug lines'.
  std::vector<std::string> program_names() const;

  Caster caster() const { return drawn_by_; }
  void set_caster(Caster caster) { drawn_by_ = caster; }
  // Ray casts `objects` (solid mode, by the caster set) and the debug lines into the target,
  // the camera's far plane moved out past every object (render::camera_reaching). The CPU
  // caster draws `cpu_objects` (the same objects, as their CPU volumes and octrees) and writes
  // no depth: the debug lines are drawn over it. The GPU wait is its own profile scope
  // (render.gpu; the CPU caster's work is in render.submit).
  Result<void> draw(const render::Camera& camera, std::span<const render::RenderObject> objects,
                    std::span<const render::CpuRenderObject> cpu_objects = {});
  // A cross-fade: `from` and `to` drawn in turn and mixed, (1 - weight) * from + weight * to,
  // into the target (perception stimuli that blend one octree level into the next).
  Result<void> draw_blended(const render::Camera& camera, std::span<const render::RenderObject> from,
                            std::span<const render::RenderObject> to, float weight,
                            std::span<const render::CpuRenderObject> cpu_from = {},
                            std::span<const render::CpuRenderObject> cpu_to = {});
  // Window mode: copies the image to the window (the caller swaps after its UI).
  void blit_to_window();
  render::Image read_image() const { return target_->read_color(); }
  int width() const { return target_->width(); }
  int height() const { return target_->height(); }

 private:
  Renderer() = default;
  std::unique_ptr<render::GlContext> context_;
  std::unique_ptr<render::RenderTarget> target_;
  std::optional<render::RayCaster> caster_;
  std::optional<render::DebugLines> lines_;
  std::unique_ptr<render::GpuTimer> timer_;
  GpuObjects objects_;
  Caster drawn_by_ = Caster::Octree;
};

}  // namespace rubble::runtime
