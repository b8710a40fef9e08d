#include "renderer.hpp"

#include <algorithm>
#include <cmath>


#include "rubble/core/profile.hpp"

namespace rubble::game {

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

Result<void> Renderer::draw(const render::Camera& camera, std::span<const render::RenderObject> objects) {
  render::RenderSettings rs;
  rs.mode = render::RenderMode::Solid;
  rs.traversal = render::Traversal::Octree;
  rs.background = {0.55f, 0.66f, 0.78f, 1.0f};
  {
    RUBBLE_PROFILE_SCOPE("render.submit");
    timer_->begin();
    if (auto ok = caster_->render(*target_, camera, objects, rs); !ok) return ok.error();
    if (lines_->line_count() > 0) lines_->draw(*target_, camera);
  }
  RUBBLE_PROFILE_SCOPE("render.gpu");
  (void)timer_->end_ms();  // waits for the GPU; the scope above records the time
  return success();
}

Result<void> Renderer::draw_blended(const render::Camera& camera, std::span<const render::RenderObject> from,
                                   std::span<const render::RenderObject> to, float weight) {
  RUBBLE_TRY_VOID(draw(camera, from));
  const render::Image a = target_->read_color();
  RUBBLE_TRY_VOID(draw(camera, to));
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

}  // namespace rubble::game
