#include "modes/perceive_screens.hpp"

#include <SDL.h>

#include <cstdio>
#include <thread>

#include "runtime/json_file.hpp"
#include "rubble/core/log.hpp"
#include "rubble/ui/message_screen.hpp"

namespace rubble::modes {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kTick = std::chrono::nanoseconds(16'666'667);  // 60 Hz

SDL_Keycode keycode_of(const std::string& name) {
  if (name == "space") return SDLK_SPACE;
  if (name == "1") return SDLK_1;
  if (name == "2") return SDLK_2;
  if (name == "left") return SDLK_LEFT;
  if (name == "right") return SDLK_RIGHT;
  if (name == "esc") return SDLK_ESCAPE;
  return SDLK_UNKNOWN;
}

}  // namespace

PerceiveScreens::PerceiveScreens(PerceiveScreens&&) noexcept = default;
PerceiveScreens& PerceiveScreens::operator=(PerceiveScreens&&) noexcept = default;
PerceiveScreens::~PerceiveScreens() {
  imgui_.reset();  // before the context it draws with
  renderer_.reset();
}

Result<PerceiveScreens> PerceiveScreens::create_window(int width, int height, std::deque<std::string> key_script,
                                                       std::filesystem::path screenshots) {
  for (const std::string& k : key_script)
    if (keycode_of(k) == SDLK_UNKNOWN)
      return make_error("--keys: unknown key '", k, "' (known: space, 1, 2, left, right, esc)");
  PerceiveScreens s;
  render::GlContextSettings gs;
  gs.width = width;
  gs.height = height;
  gs.headless = false;
  gs.title = "Rubble: perception session";
  RUBBLE_TRY(s.renderer_, runtime::Renderer::create(gs));
  s.context_ = &s.renderer_->context();
  RUBBLE_TRY(s.imgui_, ui::ImGuiLayer::create(*s.context_));
  s.script_ = std::move(key_script);
  s.screenshots_ = std::move(screenshots);
  SDL_DisplayMode mode{};
  if (SDL_GetWindowDisplayMode(static_cast<SDL_Window*>(s.context_->sdl_window()), &mode) == 0)
    s.refresh_hz_ = mode.refresh_rate;
  s.next_tick_ = s.last_present_ = Clock::now();
  return s;
}

// The key script's next key goes into SDL's queue, where poll() finds it as a person's.
void PerceiveScreens::press_scripted_key() {
  if (script_.empty()) return;
  SDL_Event e{};
  e.type = SDL_KEYDOWN;
  e.key.keysym.sym = keycode_of(script_.front());
  script_.pop_front();
  SDL_PushEvent(&e);
}

PerceiveScreens::Key PerceiveScreens::poll() {
  Key key = Key::None;
  SDL_Event e;
  while (SDL_PollEvent(&e)) {
    if (imgui_) imgui_->process_event(&e);
    if (e.type == SDL_QUIT) key = Key::Stop;
    if (e.type != SDL_KEYDOWN || e.key.repeat) continue;
    switch (e.key.keysym.sym) {
      case SDLK_SPACE: key = key == Key::None ? Key::Continue : key; break;
      case SDLK_1: case SDLK_KP_1: case SDLK_LEFT: key = key == Key::None ? Key::One : key; break;
      case SDLK_2: case SDLK_KP_2: case SDLK_RIGHT: key = key == Key::None ? Key::Two : key; break;
      case SDLK_ESCAPE: key = Key::Stop; break;
      default: break;
    }
  }
  if (key == Key::Stop) stop_ = true;
  return key;
}

void PerceiveScreens::keep(const render::Image& image, const char* name) const {
  if (name == nullptr || screenshots_.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(screenshots_, ec);
  if (auto ok = runtime::write_png_file(screenshots_ / name, image); !ok) log_warning("rubble perceive: warning: ", ok.error().message);
}

void PerceiveScreens::keep_window(const char* name) {
  if (name != nullptr && !screenshots_.empty()) keep(context_->read_window(), name);
}

// One UI frame: drawn, kept if asked, shown, then paced to the next tick.
void PerceiveScreens::show(bool keep, const char* screenshot) {
  if (keep) keep_window(screenshot);
  context_->swap();
  pace();
}

void PerceiveScreens::pace() {
  const auto now = Clock::now();
  next_tick_ += kTick;
  if (next_tick_ < now) next_tick_ = now;  // behind: start counting again from now
  std::this_thread::sleep_until(next_tick_);
  last_present_ = Clock::now();
}

bool PerceiveScreens::message(const std::string& title, const std::string& text, const char* screenshot) {
  if (!windowed()) return true;
  bool kept = false;
  for (;;) {
    if (kept) press_scripted_key();  // once the screen was shown
    const Key k = poll();
    if (k == Key::Stop) return false;
    if (k == Key::Continue) return true;
    imgui_->begin_frame();
    ui::message_screen(title, text + "\n\nPress Space to continue (Esc stops and keeps every answer so far).", false);
    imgui_->end_frame();
    show(!kept, screenshot);
    kept = true;
  }
}

bool PerceiveScreens::fixation(int ms, const std::function<void()>& work, const char* screenshot) {
  if (!windowed()) {
    if (work) work();
    return true;
  }
  const auto until = Clock::now() + std::chrono::milliseconds(ms);
  bool kept = false;
  do {
    if (poll() == Key::Stop) return false;
    imgui_->begin_frame();
    ui::message_screen("", "", true);
    imgui_->end_frame();
    show(!kept, screenshot);
    if (!kept && work) work();
    kept = true;
  } while (Clock::now() < until);
  return true;
}

Answer PerceiveScreens::ask(const char* screenshot) {
  if (!windowed()) return {};
  const auto shown = Clock::now();
  bool kept = false;
  for (;;) {
    if (kept) press_scripted_key();
    const Key k = poll();
    if (k == Key::Stop) return {};
    if (k == Key::One || k == Key::Two)
      return {k == Key::One ? 1 : 2, std::chrono::duration<double, std::milli>(Clock::now() - shown).count()};
    imgui_->begin_frame();
    ui::message_screen("Which interval refined late?", "1 or Left: the first      2 or Right: the second", false);
    imgui_->end_frame();
    show(!kept, screenshot);
    kept = true;
  }
}

double PerceiveScreens::present_game_frame(runtime::Game& game) {
  if (poll() == Key::Stop) stop_ = true;
  const auto before = last_present_;
  game.show_image();
  game.gl_context()->swap();
  pace();
  return std::chrono::duration<double, std::milli>(last_present_ - before).count();
}

void PerceiveScreens::keep_game_frame(const runtime::Game& game, const char* name) {
  if (name == nullptr || screenshots_.empty()) return;
  if (auto image = game.screenshot()) keep(image.value(), name);
}

}  // namespace rubble::modes
