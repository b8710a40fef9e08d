#include "play_window.hpp"

#include <SDL.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "rubble/core/clock.hpp"
#include "json_file.hpp"
#include "rubble/core/file.hpp"
#include "rubble/ui/frame_costs_panel.hpp"
#include "rubble/ui/imgui_layer.hpp"

namespace rubble::game {
namespace {

struct Orbit {
  glm::vec3 target;
  float radius, azimuth, elevation, distance;
  render::Camera camera() const { return render::Camera::orbit(target, radius, azimuth, elevation, distance * radius); }
};

// The last frame's phases (depth 0 and 1) for the overlay.
void last_phases(const FrameProfiler& profiler, std::vector<ui::PhaseTime>& out) {
  out.clear();
  if (profiler.frame_count() == 0) return;
  const ProfileFrame& f = profiler.frame(0);
  for (std::size_t i = 0; i < f.sample_count; ++i)
    if (f.samples[i].depth <= 1) {
      // A scope run several times in the frame (one per fixed step) is one bar.
      const ProfileSample& s = f.samples[i];
      auto same = std::find_if(out.begin(), out.end(), [&](const ui::PhaseTime& p) { return p.name == s.name; });
      if (same != out.end())
        same->ms += ns_to_ms(s.duration_ns);
      else
        out.push_back({s.name, static_cast<int>(s.depth), ns_to_ms(s.duration_ns)});
    }
}

}  // namespace

int run_window(Game& game, const PlayOptions& options) {
  auto layer = ui::ImGuiLayer::create(*game.gl_context());
  if (!layer) {
    std::fprintf(stderr, "rubble play: %s\n", layer.error().message.c_str());
    return 1;
  }
  ui::ImGuiLayer& imgui = *layer.value();
  const SceneCamera& c = game.scene().camera;
  Orbit orbit{c.target, c.radius, c.azimuth_degrees, c.elevation_degrees, c.distance};
  SceneCamera noted = c;
  bool running = true, dragging = false;
  int mouse_x = 0, mouse_y = 0;
  std::vector<ui::PhaseTime> phases;
  std::vector<float> frame_history, cpu_history;
  ui::ViewControls view;
  view.collision_shapes = options.shapes;
  view.show_octree_level = options.octree_level >= 0;
  if (options.octree_level >= 0) view.octree_level = options.octree_level;
  std::printf("controls: left click fires, right drag orbits, wheel zooms, B blasts at the pointer, Esc quits\n");

  auto pointer_ray = [&](int x, int y) {
    int w = 0, h = 0;
    SDL_GetWindowSize(static_cast<SDL_Window*>(game.gl_context()->sdl_window()), &w, &h);
    return render::pixel_ray(game.camera, w, h, x, y);
  };

  FrameHooks hooks;
  hooks.input = [&] {
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
      imgui.process_event(&e);
      if (e.type == SDL_QUIT) running = false;
      if (e.type == SDL_KEYDOWN && !imgui.wants_keyboard()) {
        if (e.key.keysym.sym == SDLK_ESCAPE) running = false;
        if (e.key.keysym.sym == SDLK_b && game.world() != nullptr) {
          // Where the pointer's ray first meets something (an object or the ground).
          const render::Ray r = pointer_ray(mouse_x, mouse_y);
          const glm::dvec3 from(r.origin);
          if (auto hit = game.world()->ray_cast(from, from + glm::dvec3(r.direction) * 100.0)) game.blast(hit->point);
        }
      }
      if (e.type == SDL_MOUSEMOTION) {
        mouse_x = e.motion.x;
        mouse_y = e.motion.y;
        if (dragging) {
          orbit.azimuth -= 0.4f * static_cast<float>(e.motion.xrel);
          orbit.elevation = std::clamp(orbit.elevation + 0.4f * static_cast<float>(e.motion.yrel), -5.0f, 85.0f);
        }
      }
      // Releasing the orbit button ends the drag wherever the pointer is.
      if (e.type == SDL_MOUSEBUTTONUP && e.button.button == SDL_BUTTON_RIGHT) dragging = false;
      if (imgui.wants_mouse()) continue;
      if (e.type == SDL_MOUSEBUTTONDOWN && e.button.button == SDL_BUTTON_LEFT && game.world() != nullptr) {
        const render::Ray r = pointer_ray(e.button.x, e.button.y);
        game.fire(glm::dvec3(r.origin + r.direction * 0.3f), r.direction * 300.0f);
      }
      if (e.type == SDL_MOUSEBUTTONDOWN && e.button.button == SDL_BUTTON_RIGHT) dragging = true;
      if (e.type == SDL_MOUSEWHEEL && e.wheel.y != 0) {
        const int y = e.wheel.direction == SDL_MOUSEWHEEL_FLIPPED ? -e.wheel.y : e.wheel.y;
        orbit.distance = std::clamp(orbit.distance * (y > 0 ? 0.9f : 1.1f), 0.5f, 8.0f);
      }
    }
    game.camera = orbit.camera();
    // The player's view is part of a recorded session (play --record).
    const SceneCamera now{orbit.target, orbit.radius, orbit.azimuth, orbit.elevation, orbit.distance};
    if (now.azimuth_degrees != noted.azimuth_degrees || now.elevation_degrees != noted.elevation_degrees ||
        now.distance != noted.distance) {
      game.note_camera(now);
      noted = now;
    }
  };
  hooks.ui = [&] {
    if (!game.has_renderer()) return;
    // The ray-cast image first, then the UI over it.
    game.show_image();
    last_phases(game.profiler(), phases);
    const auto& f = game.costs().frame_ms();
    const auto& cpu = game.costs().cpu_frame_ms();
    frame_history.assign(f.end() - static_cast<std::ptrdiff_t>(std::min<std::size_t>(f.size(), 240)), f.end());
    cpu_history.assign(cpu.end() - static_cast<std::ptrdiff_t>(std::min<std::size_t>(cpu.size(), 240)), cpu.end());
    imgui.begin_frame();
    ui::frame_costs_panel(phases, kFrameBudgetMs, frame_history, cpu_history);
    ui::view_panel(view);
    game.debug_view.collision_shapes = view.collision_shapes;
    game.debug_view.octree_level = view.show_octree_level ? view.octree_level : -1;
    imgui.end_frame();
  };
  const int frame_limit = options.frames;  // -1: until the window closes
  std::string write_failure;
  std::uint64_t frames = 0;
  hooks.present = [&] {
    // The last frame of a limited run is kept as window.png, UI and all, before it is shown.
    if (frame_limit >= 0 && frames + 1 >= static_cast<std::uint64_t>(frame_limit)) {
      std::error_code ec;
      std::filesystem::create_directories(options.out, ec);
      const std::filesystem::path png = std::filesystem::path(options.out) / "window.png";
      if (auto ok = write_png_file(png, game.gl_context()->read_window()); ok)
        std::printf("wrote %s\n", png.string().c_str());
      else
        write_failure = ok.error().message;
    }
    game.gl_context()->swap();
  };

  std::int64_t last = now_ns();
  while (running && (frame_limit < 0 || frames < static_cast<std::uint64_t>(frame_limit))) {
    const std::int64_t now = now_ns();
    const double dt = view.paused ? 0.0 : static_cast<double>(now - last) * 1e-9;
    last = now;
    if (auto ok = game.frame(dt, &hooks); !ok) {
      std::fprintf(stderr, "rubble play: %s\n", ok.error().message.c_str());
      return 1;
    }
    ++frames;
  }
  std::error_code ec;
  std::filesystem::create_directories(options.out, ec);
  const std::filesystem::path report = std::filesystem::path(options.out) / "cost.json";
  std::printf("%s", game.costs().table().c_str());
  if (auto ok = write_json_file(report, game.report_json()); !ok) write_failure = ok.error().message;
  if (!write_failure.empty()) {
    std::fprintf(stderr, "rubble play: %s\n", write_failure.c_str());
    return 1;
  }
  std::printf("wrote %s\n", report.string().c_str());
  return 0;
}

}  // namespace rubble::game
