#include "runtime/renderer.hpp"

#include <algorithm>
#include <cmath>


#include "rubble/core/profile.hpp"

namespace rubble::runtime {

std::vector<std::string> Renderer::program_names() const {
  std::vector<std::string> names = caster_->program_names();
  names.emplace_back("debug_lines");
  return names;
}

Result<std::unique_ptr<Renderer>> Renderer::create(const render::GlContextSettings& settings) {
  std::unique_ptr<Renderer> r(new Renderer());
  RUBBLE_TRY(r->context_, render::GlContext::create(settings));
  RUBBLE_TRY(render::RayCaster caster, render::RayCaster::create());
  r->caster_.emplace(std::move(caster));
  // Compile the one variant the game draws now, not in the first frame.
  if (auto ok = r->caster_->prepare(render::RenderMode::Solid, render::Traversal::Octree); !ok) return ok.error();
  RUBBLE_TRY(render::DebugLines lines, render::DebugLines::create());
  r->lines_.emplace(std::move(lines));
  r->target_ = std::make_unique<render::RenderTarget>(settings.width, settings.height);
  r->timer_ = std::make_unique<render::GpuTimer>(render::timing_method_for(*r->context_));
  return r;
}

Result<void> Renderer::draw(const render::Camera& camera_in, std::span<const render::RenderObject> objects,
                            std::span<const render::CpuRenderObject> cpu_objects) {
  const render::Camera camera = render::camera_reaching(camera_in, objects);
  render::RenderSettings rs;
  rs.mode = render::RenderMode::Solid;
  rs.traversal = drawn_by_ == Caster::BruteForce ? render::Traversal::BruteForce : render::Traversal::Octree;
  rs.background = {0.55f, 0.66f, 0.78f, 1.0f};
  {
    RUBBLE_PROFILE_SCOPE("render.submit");
    timer_->begin();
    if (drawn_by_ == Caster::Cpu) {
      RUBBLE_ASSERT(cpu_objects.size() == objects.size(), "the CPU caster needs every object's CPU volume and octree");
      const render::Image image = render::cpu_render_solid(camera, target_->width(), target_->height(), cpu_objects, rs);
      target_->bind_and_clear(rs.background);
      target_->write_color(image);
    } else if (auto ok = caster_->render(*target_, camera, objects, rs); !ok) {
      return ok.error();
    }
    if (lines_->line_count() > 0) lines_->draw(*target_, camera);
  }
  RUBBLE_PROFILE_SCOPE("render.gpu");
  (void)timer_->end_ms();  // waits for the GPU; the scope above records the time
  return success();
}

Result<void> Renderer::draw_blended(const render::Camera& camera, std::span<const render::RenderObject> from,
                                   std::span<const render::RenderObject> to, float weight,
                                   std::span<const render::CpuRenderObject> cpu_from,
                                   std::span<const render::CpuRenderObject> cpu_to) {
  RUBBLE_TRY_VOID(draw(camera, from, cpu_from));
  const render::Image a = target_->read_color();
  RUBBLE_TRY_VOID(draw(camera, to, cpu_to));
  render::Image b = target_->read_color();
  const float w = std::clamp(weight, 0.0f, 1.0f);
  for (std::size_t i = 0; i < b.rgba.size(); ++i)
    b.rgba[i] = static_cast<std::uint8_t>(std::lround((1.0f - w) * a.rgba[i] + w * b.rgba[i]));
  target_->write_color(b);
  return success();
}

void Renderer::blit_to_window() {
  // Stretched to the window as it is now: a resized window shows the whole image.
  int w = 0, h = 0;
  context_->drawable_size(w, h);
  target_->blit_to_default(w > 0 ? w : target_->width(), h > 0 ? h : target_->height());
}

}  // namespace rubble::runtime
