#include "modes/play_window.hpp"

#include <SDL.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/trigonometric.hpp>
#include <nlohmann/json.hpp>

#include "runtime/first_person.hpp"
#include "modes/input_script_player.hpp"
#include "runtime/json_file.hpp"
#include "runtime/object_inspection.hpp"
#include "modes/play_hud.hpp"
#include "runtime/player_tools.hpp"
#include "runtime/renderer.hpp"
#include "rubble/core/clock.hpp"
#include "rubble/core/file.hpp"
#include "rubble/core/log.hpp"
#include "rubble/ui/frame_costs_panel.hpp"
#include "rubble/ui/imgui_layer.hpp"

namespace rubble::modes {
namespace {

constexpr double kSlowMotion = 0.25;
constexpr double kStallMs = 100.0;  // a frame this long is shown in the overlay as a stall

struct Orbit {
  glm::vec3 target;
  float radius, azimuth, elevation, distance;
  render::Camera camera() const { return render::Camera::orbit(target, radius, azimuth, elevation, distance * radius); }
};

Orbit orbit_of(const scenes::SceneCamera& c) { return {c.target, c.radius, c.azimuth_degrees, c.elevation_degrees, c.distance}; }

// The first-person view as an orbit around a point 3 m ahead, so --record keeps it.
scenes::SceneCamera scene_camera_of(const runtime::FirstPersonCamera& fp, float radius) {
  const glm::vec3 f = fp.forward();
  constexpr float kAhead = 3.0f;
  return {fp.eye() + f * kAhead, radius, glm::degrees(std::atan2(-f.x, -f.z)), glm::degrees(std::asin(-f.y)),
          kAhead / radius};
}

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

// Everything the window adds to a game: cameras, tools, keys, pause, the overlay's state.
class PlayWindow {
 public:
  PlayWindow(std::unique_ptr<runtime::Game>& game, const PlayOptions& options, const GameStarter& starter,
             ui::ImGuiLayer& imgui, std::optional<InputScriptPlayer> script)
      : game_(game), options_(options), starter_(starter), imgui_(imgui), script_(std::move(script)) {
    for (const scenes::SceneInfo& s : scenes::scene_list()) scenes_.push_back(s.name);
    view_.collision_shapes = options.shapes;
    view_.show_octree_level = options.octree_level >= 0;
    if (options.octree_level >= 0) view_.octree_level = options.octree_level;
    reset_cameras();
    capture(true);
  }

  int run();

 private:
  runtime::Game& game() { return *game_; }
  void reset_cameras() {
    orbit_ = orbit_of(game().scene().camera);
    fp_ = runtime::FirstPersonCamera::from(orbit_.camera());
    noted_ = game().scene().camera;
  }
  void capture(bool on) {
    captured_ = on && hud_.first_person;
    // Under a virtual X server relative mode may be refused; the motion events still come.
    SDL_SetRelativeMouseMode(captured_ ? SDL_TRUE : SDL_FALSE);
  }
  render::Ray aim_ray() const;
  void handle(const SDL_Event& e);
  void key_down(SDL_Keycode key);
  void input();
  void draw_ui();
  void present();
  void restart(const std::string& scene);
  nlohmann::json state_json() const;

  std::unique_ptr<runtime::Game>& game_;
  const PlayOptions& options_;
  const GameStarter& starter_;
  ui::ImGuiLayer& imgui_;
  std::optional<InputScriptPlayer> script_;
  std::vector<std::string> scenes_, screenshots_;
  Orbit orbit_{};
  runtime::FirstPersonCamera fp_;
  scenes::SceneCamera noted_;
  runtime::PlayerTools tools_;
  HudState hud_;
  runtime::MoveKeys keys_;
  ui::ViewControls view_;
  bool inspector_open_ = false;
  std::optional<runtime::ObjectInspection> inspected_, last_inspected_;
  runtime::InspectionCache inspection_cache_;
  bool running_ = true, captured_ = false, dragging_ = false, left_held_ = false, minimised_ = false;
  int mouse_x_ = 0, mouse_y_ = 0;
  std::string pending_restart_;
  std::uint64_t frames_ = 0, restarts_ = 0, stalls_ = 0;
  double last_frame_ms_ = 0.0, last_stall_ms_ = 0.0, dropped_ms_ = 0.0, walked_m_ = 0.0;
  std::uint64_t stall_frame_ = 0;
  std::size_t counted_frames_ = 0, over_budget_ = 0;  // of this game's cost report (a restart starts a new one)
  std::string write_failure_;
  std::vector<ui::PhaseTime> phases_;
  std::vector<float> frame_history_, cpu_history_;
};

render::Ray PlayWindow::aim_ray() const {
  if (hud_.first_person) return {fp_.eye(), fp_.forward()};  // the crosshair
  int w = 0, h = 0;
  SDL_GetWindowSize(static_cast<SDL_Window*>(game_->gl_context()->sdl_window()), &w, &h);
  return render::pixel_ray(game_->camera, w, h, mouse_x_, mouse_y_);
}

void PlayWindow::key_down(SDL_Keycode key) {
  switch (key) {
    case SDLK_ESCAPE:
      if (captured_)
        capture(false);  // first the pointer comes back; a second Esc quits
      else
        running_ = false;
      break;
    case SDLK_TAB: capture(!captured_); break;
    case SDLK_1: tools_.tool = runtime::PlayerTool::Gun; break;
    case SDLK_2: tools_.tool = runtime::PlayerTool::Grenade; break;
    case SDLK_3: tools_.tool = runtime::PlayerTool::Brush; break;
    case SDLK_4: tools_.tool = runtime::PlayerTool::Grab; break;
    case SDLK_r: pending_restart_ = game().scene().name; break;
    case SDLK_p: view_.paused = !view_.paused; break;
    case SDLK_t: hud_.slow_motion = !hud_.slow_motion; break;
    case SDLK_i: inspector_open_ = !inspector_open_; break;
    case SDLK_c:
      hud_.first_person = !hud_.first_person;
      if (hud_.first_person) fp_ = runtime::FirstPersonCamera::from(game().camera);
      capture(hud_.first_person);
      break;
    case SDLK_b:
      if (physics::PhysicsWorld* w = game().world()) {
        const render::Ray r = aim_ray();
        const glm::dvec3 from(r.origin);
        if (auto hit = w->ray_cast(from, from + glm::dvec3(r.direction) * 100.0)) game().blast(hit->point);
      }
      break;
    default: break;
  }
}

void PlayWindow::handle(const SDL_Event& e) {
  imgui_.process_event(&e);
  switch (e.type) {
    case SDL_QUIT: running_ = false; return;
    case SDL_WINDOWEVENT:
      if (e.window.event == SDL_WINDOWEVENT_FOCUS_LOST) {  // keys held then are never released to us
        keys_ = {};
        left_held_ = dragging_ = false;
        capture(false);
      }
      if (e.window.event == SDL_WINDOWEVENT_MINIMIZED) minimised_ = true;
      if (e.window.event == SDL_WINDOWEVENT_RESTORED || e.window.event == SDL_WINDOWEVENT_SHOWN) minimised_ = false;
      return;
    case SDL_KEYDOWN:
    case SDL_KEYUP: {
      const bool down = e.type == SDL_KEYDOWN;
      const SDL_Keycode k = e.key.keysym.sym;
      // Releases always count (a key let go over the UI must not stay held).
      if (down && imgui_.wants_keyboard() && !captured_) return;
      if (k == SDLK_w || k == SDLK_UP) keys_.forward = down;
      if (k == SDLK_s || k == SDLK_DOWN) keys_.back = down;
      if (k == SDLK_a || k == SDLK_LEFT) keys_.left = down;
      if (k == SDLK_d || k == SDLK_RIGHT) keys_.right = down;
      if (k == SDLK_SPACE) keys_.jump = down;
      if (k == SDLK_LCTRL || k == SDLK_RCTRL) keys_.crouch = down;
      if (down && e.key.repeat == 0) key_down(k);
      return;
    }
    case SDL_MOUSEMOTION:
      mouse_x_ = e.motion.x;
      mouse_y_ = e.motion.y;
      if (hud_.first_person && captured_) fp_.look(static_cast<float>(e.motion.xrel), static_cast<float>(e.motion.yrel));
      if (dragging_) {
        orbit_.azimuth -= 0.4f * static_cast<float>(e.motion.xrel);
        orbit_.elevation = std::clamp(orbit_.elevation + 0.4f * static_cast<float>(e.motion.yrel), -5.0f, 85.0f);
      }
      return;
    case SDL_MOUSEBUTTONUP:
      if (e.button.button == SDL_BUTTON_LEFT) left_held_ = false;
      if (e.button.button == SDL_BUTTON_RIGHT) dragging_ = false;
      return;
    case SDL_MOUSEBUTTONDOWN:
      if (imgui_.wants_mouse() && !captured_) return;
      if (e.button.button == SDL_BUTTON_LEFT) {
        if (hud_.first_person && !captured_) {  // a click into the scene takes the pointer back
          capture(true);
          return;
        }
        mouse_x_ = e.button.x;
        mouse_y_ = e.button.y;
        left_held_ = true;
        tools_.primary(game(), aim_ray(), true);
      }
      if (e.button.button == SDL_BUTTON_RIGHT) {
        if (hud_.first_person)
          tools_.secondary(game());
        else
          dragging_ = true;
      }
      return;
    case SDL_MOUSEWHEEL: {
      if (imgui_.wants_mouse() && !captured_) return;
      const int y = e.wheel.direction == SDL_MOUSEWHEEL_FLIPPED ? -e.wheel.y : e.wheel.y;
      if (y == 0) return;
      if (hud_.first_person)
        tools_.adjust(game(), y);
      else
        orbit_.distance = std::clamp(orbit_.distance * (y > 0 ? 0.9f : 1.1f), 0.5f, 8.0f);
      return;
    }
    default: return;
  }
}

void PlayWindow::input() {
  if (script_) script_->push(frames_, &imgui_, screenshots_);
  SDL_Event e;
  while (SDL_PollEvent(&e)) handle(e);
  if (left_held_) tools_.primary(game(), aim_ray(), false);  // the brush digs while held
  if (hud_.first_person) {
    const glm::vec3 before = fp_.feet;
    fp_.step(std::min(last_frame_ms_, 100.0) * 1e-3, keys_, [this](glm::vec3 from, glm::vec3 to) {  // real time, even paused
      const physics::PhysicsWorld* w = game().world();
      return w != nullptr && w->ray_cast(glm::dvec3(from), glm::dvec3(to)).has_value();
    });
    walked_m_ += glm::length(glm::vec2(fp_.feet.x - before.x, fp_.feet.z - before.z));
    game().camera = fp_.camera();
  } else {
    game().camera = orbit_.camera();
  }
  tools_.update(game(), aim_ray());
  if (inspector_open_) {
    const render::Ray r = aim_ray();
    inspected_ = runtime::inspect_at(game(), r.origin, r.direction, 100.0f, &inspection_cache_);
    if (inspected_) last_inspected_ = inspected_;
  }
  // The player's view is part of a recorded session (play --record).
  const scenes::SceneCamera now = hud_.first_person ? scene_camera_of(fp_, orbit_.radius)
                                            : scenes::SceneCamera{orbit_.target, orbit_.radius, orbit_.azimuth, orbit_.elevation,
                                                          orbit_.distance};
  if (now.target != noted_.target || now.azimuth_degrees != noted_.azimuth_degrees ||
      now.elevation_degrees != noted_.elevation_degrees || now.distance != noted_.distance) {
    game().note_camera(now);
    noted_ = now;
  }
}

void PlayWindow::draw_ui() {
  if (!game().has_renderer()) return;
  game().show_image();  // the ray-cast image first, then the UI over it
  last_phases(game().profiler(), phases_);
  const auto& f = game().costs().frame_ms();
  const auto& cpu = game().costs().cpu_frame_ms();
  frame_history_.assign(f.end() - static_cast<std::ptrdiff_t>(std::min<std::size_t>(f.size(), 240)), f.end());
  cpu_history_.assign(cpu.end() - static_cast<std::ptrdiff_t>(std::min<std::size_t>(cpu.size(), 240)), cpu.end());
  ui::FrameTotals totals;
  totals.frames = f.size();
  for (; counted_frames_ < f.size(); ++counted_frames_) over_budget_ += f[counted_frames_] > runtime::kFrameBudgetMs;  // new frames only
  totals.over_budget = over_budget_;
  totals.dropped_ms = dropped_ms_;
  totals.last_stall_ms = frames_ - stall_frame_ < 180 ? last_stall_ms_ : 0.0;  // shown for 3 s
  imgui_.begin_frame();
  ui::frame_costs_panel(phases_, runtime::kFrameBudgetMs, frame_history_, cpu_history_, totals);
  ui::view_panel(view_);
  hud_.paused = view_.paused;
  hud_.mouse_captured = captured_;
  if (inspector_open_) inspector_panel(inspected_);
  if (const std::string picked = play_hud(game(), tools_, hud_, scenes_); !picked.empty()) pending_restart_ = picked;
  game().debug_view.collision_shapes = view_.collision_shapes;
  game().debug_view.octree_level = view_.show_octree_level ? view_.octree_level : -1;
  imgui_.end_frame();
}

void PlayWindow::present() {
  std::error_code ec;
  const std::filesystem::path out(options_.out);
  const bool last = options_.frames >= 0 && frames_ + 1 >= static_cast<std::uint64_t>(options_.frames);
  if (last) screenshots_.push_back("window.png");  // a limited run keeps its last frame, UI and all
  if (!screenshots_.empty()) {
    std::filesystem::create_directories(out, ec);
    const render::Image im = game().gl_context()->read_window();
    for (const std::string& name : screenshots_) {
      if (auto ok = runtime::write_png_file(out / name, im); ok)
        std::printf("wrote %s\n", (out / name).string().c_str());
      else
        write_failure_ = ok.error().message;
    }
    screenshots_.clear();
  }
  game().gl_context()->swap();
}

void PlayWindow::restart(const std::string& scene) {
  auto loaded = starter_.load(scene);
  if (!loaded) {
    hud_.message = loaded.error().message;
    log_error("rubble play: ", hud_.message);
    return;
  }
  auto next = starter_.create(std::move(loaded).value(), game().release_renderer());
  if (!next) {
    write_failure_ = "restart: " + next.error().message;
    running_ = false;
    return;
  }
  game_ = std::move(next).value();
  counted_frames_ = over_budget_ = 0;
  tools_.reset();
  reset_cameras();
  hud_.message.clear();
  ++restarts_;
  std::printf("rubble play: restarted scene '%s'\n", game().scene().name.c_str());
}

nlohmann::json PlayWindow::state_json() const {
  using nlohmann::json;
  return {{"scene", game_->scene().name},
          {"camera", hud_.first_person ? "first_person" : "orbit"},
          {"player", {{"feet", {fp_.feet.x, fp_.feet.y, fp_.feet.z}},
                      {"yaw_deg", fp_.yaw_degrees},
                      {"pitch_deg", fp_.pitch_degrees},
                      {"crouched", fp_.crouched},
                      {"walked_m", walked_m_}}},
          {"tools", tools_.to_json(*game_)},
          {"paused", view_.paused},
          {"slow_motion", hud_.slow_motion},
          {"restarts", restarts_},
          {"frames", frames_},
          {"stalls", stalls_},
          {"dropped_ms", dropped_ms_},
          {"scripted_replay", options_.replay},
          {"debris_particles_live", game_->debris().live},
          {"inspector_open", inspector_open_},
          {"last_inspected", inspection_json(last_inspected_)}};
}

int PlayWindow::run() {
  runtime::FrameHooks hooks;
  hooks.input = [this] { input(); };
  hooks.ui = [this] { draw_ui(); };
  hooks.present = [this] { present(); };
  std::int64_t last = now_ns();
  while (running_ && (options_.frames < 0 || frames_ < static_cast<std::uint64_t>(options_.frames))) {
    if (!pending_restart_.empty()) {
      restart(pending_restart_);
      pending_restart_.clear();
      if (!running_) break;
    }
    const std::int64_t now = now_ns();
    last_frame_ms_ = ns_to_ms(now - last);
    last = now;
    if (last_frame_ms_ > kStallMs && frames_ > 0) {  // shown, not hidden: the overlay names it
      ++stalls_;
      last_stall_ms_ = last_frame_ms_;
      stall_frame_ = frames_;
    }
    const double scale = view_.paused || minimised_ ? 0.0 : hud_.slow_motion ? kSlowMotion : 1.0;
    const double before = game().simulation().loop().total_dropped_seconds();
    if (auto ok = game().frame(last_frame_ms_ * 1e-3 * scale, &hooks); !ok) {
      log_error("rubble play: ", ok.error().message);
      return 1;
    }
    dropped_ms_ += (game().simulation().loop().total_dropped_seconds() - before) * 1e3;
    // At most 60 frames a second: without vsync (a virtual X server) the loop would spin, and
    // a frame must carry at least one fixed step of scene time. Minimised, nothing to show.
    const double spent_ms = ns_to_ms(now_ns() - now);
    if (minimised_)
      SDL_Delay(50);
    else if (spent_ms < runtime::kFrameBudgetMs)
      SDL_Delay(static_cast<Uint32>(runtime::kFrameBudgetMs - spent_ms));
    ++frames_;
    if (script_ && script_->done() && options_.frames < 0 && frames_ > script_->last_frame() + 1) running_ = false;
  }
  capture(false);
  const std::filesystem::path out(options_.out);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  std::printf("%s", game().costs().table().c_str());
  nlohmann::json report = game().report_json();
  report["window"] = state_json();
  if (auto ok = runtime::write_json_file(out / "cost.json", report); !ok) write_failure_ = ok.error().message;
  if (!write_failure_.empty()) {
    log_error("rubble play: ", write_failure_);
    return 1;
  }
  std::printf("wrote %s\n", (out / "cost.json").string().c_str());
  return 0;
}

}  // namespace

int run_window(std::unique_ptr<runtime::Game>& game, const PlayOptions& options, const GameStarter& starter) {
  auto layer = ui::ImGuiLayer::create(*game->gl_context());
  if (!layer) {
    log_error("rubble play: ", layer.error().message);
    return 1;
  }
  std::optional<InputScriptPlayer> script;
  if (!options.input_script.empty()) {
    auto parsed = cli::load_input_script(options.input_script);
    if (!parsed) {
      log_error("rubble play: --input-script: ", parsed.error().message);
      return 1;
    }
    auto player = InputScriptPlayer::create(std::move(parsed).value(), game->gl_context()->sdl_window());
    if (!player) {
      log_error("rubble play: --input-script: ", player.error().message);
      return 1;
    }
    script = std::move(player).value();
  }
  std::printf("controls:");
  for (const std::string& line : play_controls()) std::printf("  %s;", line.c_str());
  std::printf("\n");
  PlayWindow window(game, options, starter, *layer.value(), std::move(script));
  return window.run();
}

}  // namespace rubble::modes
