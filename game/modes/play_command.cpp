#include "modes/play_command.hpp"

#include <SDL_hints.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "modes/commands.hpp"
#include "cli/options.hpp"
#include "runtime/game.hpp"
#include "cli/interrupt.hpp"
#include "runtime/json_file.hpp"
#include "runtime/renderer.hpp"
#include "modes/play_window.hpp"
#include "replay/replay_run.hpp"
#include "scenes/scene_content_hash.hpp"
#include "rubble/core/file.hpp"
#include "rubble/core/log.hpp"
#include "rubble/core/stats.hpp"
#include "rubble/render/gl_context.hpp"

namespace rubble::modes {
namespace {

int fail(const std::string& message) {
  log_error("rubble play: ", message);
  return 1;
}

// The headline of a run, for people, from the game's own counters.
void print_summary(const runtime::Game& game) {
  const runtime::OctreeSyncStats& o = game.octrees().stats();
  const runtime::GameCounters& g = game.counters();
  const std::vector<double> frames(o.edit_to_complete_frames.begin(), o.edit_to_complete_frames.end());
  const std::vector<double> first(o.create_to_first_level_frames.begin(), o.create_to_first_level_frames.end());
  std::printf("\n%s", game.costs().table().c_str());
  std::printf("octrees: %llu builds (%llu incremental, %llu superseded), %llu publications; edit to complete "
              "octree on screen: median %.0f frames (%.2f ms), p99 %.0f frames; new object to first level: "
              "median %.0f frames\n",
              static_cast<unsigned long long>(o.builds_submitted), static_cast<unsigned long long>(o.incremental_builds),
              static_cast<unsigned long long>(o.builds_superseded), static_cast<unsigned long long>(o.publications),
              median(frames), median(o.edit_to_complete_ms), percentile(frames, 99.0), median(first));
  if (const physics::PhysicsWorld* w = game.simulation().existing_world())
    std::printf("game: %llu shots, %llu blasts, %llu damage events, %llu new bodies, %llu debris islands; at most "
                "%zu bodies and %zu voxel objects\n",
                static_cast<unsigned long long>(g.shots), static_cast<unsigned long long>(g.blasts),
                static_cast<unsigned long long>(g.damage_events), static_cast<unsigned long long>(g.new_bodies),
                static_cast<unsigned long long>(w->counters().debris_islands), g.max_bodies, g.max_voxel_objects);
  else
    std::printf("game: nothing in this scene moves, so no physics world was created\n");
  if (const runtime::Renderer* r = game.renderer())
    std::printf("renderer: %s, GPU time by %s%s\n", game.gl_context()->renderer().c_str(),
                render::timing_method_name(r->timing_method()),
                game.gl_context()->is_software() ? " (a software rasteriser: render.gpu is CPU work on the same cores)" : "");
  else
    std::printf("renderer: none (--no-render)\n");
}

// The files of one headless run. They are a set: cost.json is written last and names the run
// (run_id) and the other files with their sizes, so a cost.json on disk means the whole set of
// that run is there; the previous run's set is removed before the run starts, so a kill leaves
// nothing, some complete files of this run without their cost.json, or the whole set, never a
// mixture of two runs or half a file (the writer renames complete temporaries into place).
void remove_previous_run(const std::filesystem::path& out) {
  std::error_code ec;
  // cost.json first: without it, what is left is no longer claimed as a set.
  for (const char* name : {"cost.json", "cost.txt", "screenshot.png"}) std::filesystem::remove(out / name, ec);
}

// What a run writes and reads, for the one overlap check: --record onto the run's own
// cost.json or screenshot (or onto its scene file) is refused before anything is written.
Result<void> check_play_outputs(const PlayOptions& o) {
  const std::filesystem::path out(o.out);
  std::vector<NamedPath> outputs;
  for (const char* name : {"cost.json", "cost.txt", "screenshot.png", "window.png"})
    outputs.push_back({std::string("the run's ") + name, out / name});
  if (!o.record.empty()) outputs.push_back({"--record", o.record});
  std::vector<NamedPath> inputs;
  std::error_code ec;
  if (std::filesystem::is_regular_file(o.scene, ec)) inputs.push_back({"the scene file", o.scene});
  if (!o.input_script.empty()) inputs.push_back({"--input-script", o.input_script});
  return check_outputs_distinct(outputs, inputs);
}

int run_headless(runtime::Game& game, const PlayOptions& o, int frames) {
  const std::filesystem::path out = o.out;
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) return fail("cannot create " + out.string() + ": " + ec.message());
  // Two runs into one --out would mix their sets: the second is refused.
  auto lock = FolderLock::acquire(out, "a headless play run's files");
  if (!lock) return fail(lock.error().message);
  remove_previous_run(out);
  const std::string run_id = unique_run_id();
  cli::install_interrupt_handlers();
  const int every = std::max(1, frames / 8);
  int done = 0;
  for (int i = 0; i < frames && !cli::interrupted(); ++i) {
    if (auto ok = game.frame(1.0 / 60.0); !ok) return fail(ok.error().message);
    done = i + 1;
    if (!o.quiet && ((i + 1) % every == 0 || i + 1 == frames)) {
      const auto& cpu = game.costs().cpu_frame_ms();
      std::printf("frame %4d/%d  scene %5.2f s  CPU frame %6.2f ms  objects %zu  bodies %zu\n", i + 1, frames,
                  game.scene_time(), cpu.back(), game.octrees().tracked(),
                  game.world() ? game.world()->body_count() : std::size_t{0});
      std::fflush(stdout);
    }
  }
  const bool stopped = cli::interrupted();
  if (stopped)
    std::printf("rubble play: interrupted by signal %d after %d of %d frames; writing what it has\n",
                cli::interrupt_signal(), done, frames);
  nlohmann::json report = game.report_json();
  report["run_id"] = run_id;
  report["seed"] = game.scene().replay.seed;
  report["frames_requested"] = frames;
  report["frames_run"] = done;
  report["interrupted"] = stopped;
  print_summary(game);
  nlohmann::json files = nlohmann::json::object();
  std::vector<std::string> written;
  if (game.has_renderer() && done == 0) {
    std::printf("no frames run, so no screenshot\n");
  } else if (game.has_renderer()) {
    auto image = game.screenshot();
    if (!image) return fail(image.error().message);
    if (auto ok = runtime::write_png_file(out / "screenshot.png", image.value()); !ok) return fail(ok.error().message);
    written.push_back("screenshot.png");
  }
  const std::string table = (stopped ? str("interrupted by signal ", cli::interrupt_signal(), " after ", done, " of ", frames,
                                           " frames: the figures are those frames'\n")
                                     : std::string()) +
                            game.costs().table();
  if (auto ok = runtime::write_text_file(out / "cost.txt", table); !ok) return fail(ok.error().message);
  written.push_back("cost.txt");
  for (const std::string& name : written) files[name] = std::filesystem::file_size(out / name, ec);
  report["files"] = files;
  if (auto ok = runtime::write_json_file(out / "cost.json", report); !ok) return fail(ok.error().message);
  if (files.contains("screenshot.png")) std::printf("wrote %s\n", (out / "screenshot.png").string().c_str());
  std::printf("wrote %s and %s\n", (out / "cost.json").string().c_str(), (out / "cost.txt").string().c_str());
  return stopped ? cli::interrupted_exit_code() : 0;
}

}  // namespace

bool display_available() {
  const char* driver = std::getenv("SDL_VIDEODRIVER");
  if (driver != nullptr && std::string(driver) == "offscreen") return false;
  const char* x = std::getenv("DISPLAY");
  const char* wl = std::getenv("WAYLAND_DISPLAY");
  return (x != nullptr && *x != '\0') || (wl != nullptr && *wl != '\0');
}

int run_play(const PlayOptions& o) {
  if (o.list_scenes) {
    for (const scenes::SceneInfo& s : scenes::scene_list()) std::printf("%-10s %s\n", s.name.c_str(), s.description.c_str());
    return 0;
  }
  if (o.window && (o.headless || o.no_render)) return fail("--window cannot be combined with --headless or --no-render");
  if (o.window && !display_available())
    return fail("--window: no display to open a window on ($DISPLAY and $WAYLAND_DISPLAY are unset, or "
                "SDL_VIDEODRIVER=offscreen); leave --window out for a headless run");
  if (auto ok = check_play_outputs(o); !ok) return fail(ok.error().message);
  const std::filesystem::path data = cli::data_dir_from(o.data_dir);
  auto scene = scenes::make_scene(o.scene, data);
  if (!scene) return fail(scene.error().message);

  bool window = !o.no_render && !o.headless && (o.window || display_available());
  // A headless run stops cleanly on Ctrl-C / SIGTERM (interrupt.hpp), so SDL must leave the
  // signals to us; in a window SDL turns them into a quit event, which the window loop handles.
  // Installed before the game starts, so a Ctrl-C while it loads is seen too (run_headless
  // installs them again, for the fallback from a window that did not open).
  if (!window) {
    SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
    cli::install_interrupt_handlers();
  }
  const int frames = o.frames >= 0 ? o.frames : static_cast<int>(scene.value().duration_s * 60.0 + 0.5);
  if (!o.size.empty())
    if (auto size = cli::parse_size(o.size); !size) return fail(size.error().message);
  if (!window && (o.replay || !o.input_script.empty()))
    std::printf("rubble play: %s is for a window; a headless run always plays the scene's script\n",
                o.replay ? "--replay" : "--input-script");
  auto create = [&](scenes::Scene s, std::unique_ptr<runtime::Renderer> renderer) -> Result<std::unique_ptr<runtime::Game>> {
    auto size = cli::parse_size(o.size.empty() ? (window ? "800x500" : "320x240") : o.size);
    if (!size) return size.error();
    runtime::GameSettings gs;
    gs.render = !o.no_render;
    gs.window = window;
    gs.resizable_window = window;
    gs.width = size.value().x;
    gs.height = size.value().y;
    gs.octree_threads = o.threads;
    // A person playing shoots for themselves; the scene's script plays with --replay (and always
    // headless, where it is the run).
    gs.scripted_events = !window || o.replay;
    gs.caster = runtime::caster_from_name(o.renderer).value_or(runtime::Caster::Octree);  // checked by the option
    return runtime::Game::create(std::move(s), gs, std::move(renderer));
  };
  auto start = [&](scenes::Scene s) { return create(std::move(s), nullptr); };
  const std::string scene_hash = o.record.empty() ? std::string() : scenes::scene_content_hash(scene.value());
  auto game = start(std::move(scene).value());
  if (!game && window && !o.window) {
    // A display was found but the game did not start in a window (most often: no GL 4.5
    // window on it, a remote X server, say): the main job still runs, headless. Whatever else
    // went wrong fails again there and is reported.
    std::printf("rubble play: could not start in a window (%s); trying headless\n", game.error().message.c_str());
    window = false;
    auto again = scenes::make_scene(o.scene, data);
    if (!again) return fail(again.error().message);
    game = start(std::move(again).value());
  }
  if (!game) return fail(game.error().message);
  game.value()->debug_view.collision_shapes = o.shapes;
  game.value()->debug_view.octree_level = o.octree_level;
  if (!o.quiet) {
    // The first line says what the scene made the game create (and so what the run pays for).
    const runtime::Game& g = *game.value();
    std::printf("%s\n", g.created().line().c_str());
    std::printf("rubble play: scene '%s'%s%s%s, %s", g.scene().name.c_str(), g.scene().description.empty() ? "" : " (",
                g.scene().description.c_str(), g.scene().description.empty() ? "" : ")",
                window ? "in a window" : o.no_render ? "no renderer" : "headless");
    if (g.has_renderer())
      std::printf(", %dx%d, drawn by the %s caster", g.renderer()->width(), g.renderer()->height(),
                  runtime::caster_name(g.renderer()->caster()));
    std::printf("\n");
  }
  GameStarter starter{[&](const std::string& name) { return scenes::make_scene(name, data); }, create};
  const int status = window ? run_window(game.value(), o, starter) : run_headless(*game.value(), o, frames);
  if (status != 0 || o.record.empty()) return status;
  // The session as a replay: its events (the scripted ones and the player's), with the checks
  // a replay of them sees.
  scenes::ReplayHeader h;
  h.scene = o.scene;
  h.seed = game.value()->scene().replay.seed;
  h.ticks = static_cast<std::int64_t>(game.value()->simulation().loop().total_steps());
  h.build = "rubble 0.1.0 (" __DATE__ ")";
  h.scene_hash = scene_hash;
  h.strategy = std::string(runtime::strategy_name(runtime::RebuildStrategy::KeepComplete));
  h.octree_budget = octree::kDefaultOctreeBudget;
  replay::ReplayPlayOptions how;
  how.threads = o.threads;
  auto written = replay::write_recording(h, game.value()->played(), data, how, o.record);
  if (!written) return fail("--record: " + written.error().message);
  std::printf("recorded %s: %zu shots, %zu blasts, %zu camera moves, %zu checks over %lld ticks\n", o.record.c_str(),
              written.value().shots.size(), written.value().blasts.size(), written.value().camera_moves.size(),
              written.value().checks.size(), static_cast<long long>(h.ticks));
  return 0;
}

void register_play_command(CLI::App& app) {
  auto opt = std::make_shared<PlayOptions>();
  CLI::App* play = app.add_subcommand("play", "Run a scene: a window with a display, else a headless measured replay");
  play->add_option("--scene", opt->scene, "Scene to run: a shipped scene's name (--list-scenes) or a scene file (.json)")
      ->capture_default_str();
  play->add_flag("--list-scenes", opt->list_scenes, "List the scenes and exit");
  cli::add_data_option(play, opt->data_dir);
  play->add_option("--out", opt->out, "Headless: where screenshot.png, cost.json and cost.txt go")->capture_default_str();
  play->add_option("--size", opt->size, "Image size WIDTHxHEIGHT (default 320x240 headless, 800x500 in a window)");
  play->add_option("--frames", opt->frames,
                   "Frames to run (default: the scene's length headless; a window runs until closed and, with "
                   "--frames, saves window.png at the end)")
      ->check(cli::integer_in(0, 1000000));
  cli::add_threads_option(play, opt->threads, "Octree worker threads (0: cores - 1)");
  play->add_flag("--headless", opt->headless, "Never open a window");
  play->add_flag("--window", opt->window, "Open a window (fails without a display)");
  play->add_flag("--no-render", opt->no_render, "No renderer at all: simulation and octrees only");
  play->add_flag("--quiet", opt->quiet, "No progress lines");
  play->add_flag("--shapes", opt->shapes, "Draw every body's collision boxes over the objects");
  play->add_option("--record", opt->record,
                   "Write the session (your shots, blasts and camera, and the scene's script) as a replay with checks");
  play->add_flag("--replay", opt->replay, "Window: play the scene's scripted shots and blasts too (off while you play)");
  play->add_option("--input-script", opt->input_script,
                   "Window: play this scripted input sequence (keys, mouse, screenshots; see docs/game.md)")
      ->check(CLI::ExistingFile);
  play->add_option("--octree-level", opt->octree_level, "Draw the nodes of this octree level (the 2011 study's view)")
      ->check(cli::integer_in(0, 12));
  play->add_option("--renderer", opt->renderer,
                   "The caster that draws the game: octree (GPU, the default), bruteforce (GPU marcher) or cpu "
                   "(CPU octree caster; debug lines drawn over it)")
      ->check(CLI::IsMember({"octree", "bruteforce", "cpu"}))
      ->capture_default_str();
  play->callback([opt] { cli::exit_code() = run_play(*opt); });
}

}  // namespace rubble::modes
