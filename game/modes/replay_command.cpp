// `rubble replay FILE` and `rubble record --scene S --out FILE`: scripted replays played
// deterministically, verified against their checks, measured and reported (docs/replay.md).

#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "modes/commands.hpp"
#include "cli/interrupt.hpp"
#include "cli/options.hpp"
#include "replay/replay_checks.hpp"
#include "scenes/replay_file.hpp"
#include "replay/replay_report.hpp"
#include "replay/replay_run.hpp"
#include "scenes/scene_content_hash.hpp"
#include "rubble/core/file.hpp"
#include "rubble/core/log.hpp"
#include "scenes/scene_file.hpp"

namespace rubble::modes {
namespace {

int fail(const char* command, const std::string& message) {
  log_error("rubble ", command, ": ", message);
  return 1;
}

struct ReplayOptions {
  std::string file, data_dir, report_dir, size = "320x240", strategy;
  bool headless = false, paced = false, timedemo = false, verify = false, no_render = false, quiet = false;
  bool measure_error = false;
  int threads = 0, warmup = 30;
  octree::OctreeBudget octree_budget = 0;  // 0: the replay's (octree_budget_or_default)
};

// One play of the replay with `strategy`, its progress on one line.
Result<replay::ReplayPlay> play_once(const ReplayOptions& o, runtime::RebuildStrategy strategy, octree::OctreeBudget octree_budget,
                                     bool compare_octrees) {
  RUBBLE_TRY(scenes::Scene scene, scenes::load_replay_scene(o.file, cli::data_dir_from(o.data_dir)));
  RUBBLE_TRY(const glm::ivec2 size, cli::parse_size(o.size));
  replay::ReplayPlayOptions p;
  p.pacing = o.paced ? replay::Pacing::Paced : replay::Pacing::Timedemo;
  p.threads = o.threads;
  p.strategy = strategy;
  p.octree_budget = octree_budget;
  p.render = !o.no_render;
  p.size = size;
  p.measure_error = o.measure_error;
  p.compare_octrees = compare_octrees;
  p.stop = [] { return cli::interrupted(); };
  const std::string label(runtime::strategy_name(strategy));
  if (!o.quiet)
    p.progress = [&](std::int64_t tick, std::int64_t ticks) {
      if (tick % 60 == 0 || tick == ticks) {
        std::printf("\r  %s: tick %lld/%lld", label.c_str(), static_cast<long long>(tick), static_cast<long long>(ticks));
        std::fflush(stdout);
      }
    };
  auto play = replay::play_replay(std::move(scene), p);
  if (!o.quiet) std::printf("\n");
  return play;
}

// One play's figures on the console, named by its strategy: the report's own (the frames after
// the warm-up, summarise_replay), so the two never disagree.
void print_play_summary(const replay::ReplayPlay& play, const replay::ReplayRun& run) {
  const replay::ReplaySummary s = replay::summarise_replay(run);
  const replay::FrameTimeStats& f = s.frame_ms;
  std::printf("%s: %zu frames measured (after %zu warm-up): frame median %.2f ms, p99 %.2f ms, max %.2f ms, %zu over "
              "16.67 ms; average %.1f FPS, 1%% low %.1f FPS\n",
              s.strategy.c_str(), s.frames, s.warmup_frames, f.p50, f.p99, f.max, s.over_budget_frames, s.average_fps,
              s.low_fps_1pct);
  const runtime::OctreeSyncStats& os = play.game->octrees().stats();
  if (os.work_units > 0)  // work over the whole play, warm-up included: the octrees' total
    std::printf("%s: octree work over all %zu ticks: %llu units in %.1f ms of worker time (%.1f us a unit, %.2f ms a "
                "tick)\n",
                s.strategy.c_str(), play.frame_ms.size(), static_cast<unsigned long long>(os.work_units), os.work_ms,
                1000.0 * os.work_ms / static_cast<double>(os.work_units),
                os.work_ms / static_cast<double>(std::max<std::size_t>(1, play.frame_ms.size())));
}

int run_replay(const ReplayOptions& o) {
  if (o.paced && o.timedemo) return fail("replay", "--paced and --timedemo exclude each other");
  // The report's folder: checked against the replay it reads, locked against a second run, and
  // its earlier set cleared before the play, so a run killed while playing leaves no report that
  // looks complete.
  std::optional<FolderLock> report_lock;
  if (!o.report_dir.empty()) {
    std::vector<NamedPath> outputs;
    for (const std::string& name : replay::replay_report_files())
      outputs.push_back({"the report's " + name, std::filesystem::path(o.report_dir) / name});
    if (auto ok = check_outputs_distinct(outputs, {{"the replay", o.file}}); !ok) return fail("replay", ok.error().message);
    std::error_code ec;
    std::filesystem::create_directories(o.report_dir, ec);
    if (ec) return fail("replay", o.report_dir + ": cannot make the report folder (" + ec.message() + ")");
    auto lock = FolderLock::acquire(o.report_dir, "a replay report");
    if (!lock) return fail("replay", lock.error().message);
    report_lock.emplace(std::move(lock).value());
  }
  scenes::Scene header_only;
  {
    auto probe = scenes::load_replay_scene(o.file, cli::data_dir_from(o.data_dir));
    if (!probe) return fail("replay", probe.error().message);
    header_only.replay = probe.value().replay;
    if (!header_only.replay.scene_hash.empty() && header_only.replay.scene_hash != scenes::scene_content_hash(probe.value()))
      std::printf("rubble replay: warning: the scene's content changed since this replay was recorded; its checks "
                  "may not match\n");
  }
  // The earlier report goes only once this replay is known to play: a replay refused above
  // leaves it as it was.
  if (!o.report_dir.empty())
    if (auto ok = replay::clear_replay_report(o.report_dir); !ok) return fail("replay", ok.error().message);
  const scenes::ReplayHeader& h = header_only.replay;
  // The checks hold for the strategy and budget they were recorded with.
  const runtime::RebuildStrategy recorded = runtime::strategy_from_name(h.strategy).value_or(runtime::RebuildStrategy::KeepComplete);
  const octree::OctreeBudget octree_budget = octree::octree_budget_or_default(o.octree_budget, h.octree_budget);
  const octree::OctreeBudget recorded_budget = octree::octree_budget_or_default(0, h.octree_budget);
  std::vector<runtime::RebuildStrategy> strategies;
  if (o.strategy == "all")
    strategies = {runtime::RebuildStrategy::KeepComplete, runtime::RebuildStrategy::Incremental, runtime::RebuildStrategy::Study};
  else
    strategies = {o.strategy.empty() ? recorded : runtime::strategy_from_name(o.strategy).value()};
  std::string names;
  for (runtime::RebuildStrategy s : strategies) names += (names.empty() ? "" : ", ") + std::string(runtime::strategy_name(s));
  std::printf("rubble replay: %s (scene '%s', %lld ticks), %s, octree budget %u units a tick, %s %s%s\n", o.file.c_str(),
              h.scene.c_str(), static_cast<long long>(h.ticks), o.paced ? "paced at 60 Hz" : "timedemo", octree_budget,
              strategies.size() > 1 ? "strategies" : "strategy", names.c_str(), o.no_render ? ", no renderer" : "");
  // Ctrl-C / SIGTERM end the play at the next tick; what it has is reported, marked
  // interrupted. Installed before the game starts SDL, which then leaves them alone.
  cli::install_interrupt_handlers();
  std::vector<replay::ReplayPlay> plays;
  for (runtime::RebuildStrategy s : strategies) {
    if (cli::interrupted()) break;
    const bool comparable = s == recorded && octree_budget == recorded_budget;
    auto play = play_once(o, s, octree_budget, comparable);
    if (!play) return fail("replay", play.error().message);
    plays.push_back(std::move(play).value());
  }
  if (plays.empty()) return cli::interrupted_exit_code();
  const replay::ReplayPlay& main = plays.front();
  if (main.interrupted)
    std::printf("rubble replay: interrupted by signal %d after %zu of %lld ticks; reporting what it has\n",
                cli::interrupt_signal(), main.frame_ms.size(), static_cast<long long>(main.ticks));
  const replay::Pacing pacing = o.paced ? replay::Pacing::Paced : replay::Pacing::Timedemo;
  const std::size_t warmup = static_cast<std::size_t>(std::max(0, o.warmup));
  for (const replay::ReplayPlay& p : plays) print_play_summary(p, replay::replay_run_of(p, o.file, pacing, warmup));
  std::printf("checks: %d of %d matched (%s); final state hash %s\n", main.checks_ok, main.checks_compared,
              std::string(runtime::strategy_name(strategies.front())).c_str(),
              main.checks.empty() ? "-" : scenes::hash_hex(main.checks.back().state).c_str());
  int status = 0;
  if (main.first_mismatch) {
    const replay::ReplayMismatch& m = *main.first_mismatch;
    std::printf("first mismatch: tick %lld, %s hash %s (recorded %s)\n", static_cast<long long>(m.tick), m.subsystem.c_str(),
                scenes::hash_hex(m.got).c_str(), scenes::hash_hex(m.expected).c_str());
    if (o.verify) {
      log_error("rubble replay: verify failed: the ", m.subsystem, " state diverged at tick ", m.tick);
      status = 3;
    }
  } else if (o.verify && main.checks_unreached > 0 && !main.interrupted) {
    log_error("rubble replay: verify failed: ", main.checks_unreached, " check line(s) lie after the ", main.ticks,
              " ticks played");
    status = 3;
  } else if (o.verify && main.checks_compared == 0) {
    log_error("rubble replay: --verify: the replay has no check lines (record writes them)");
    status = 3;
  } else if (o.verify) {
    std::printf("verify: every check matched\n");
  }
  if (!o.report_dir.empty()) {
    replay::ReplayRun run = replay::replay_run_of(main, o.file, pacing, warmup);
    run.error_vs_time.clear();
    for (const replay::ReplayPlay& p : plays)
      if (o.measure_error) run.error_vs_time.push_back(p.error);
    if (auto ok = replay::write_replay_report(run, o.report_dir); !ok) return fail("replay", ok.error().message);
    std::printf("wrote %s/report.md (summary.json, frames.csv, plots)\n", o.report_dir.c_str());
  }
  return cli::interrupted() ? cli::interrupted_exit_code() : status;
}

struct RecordOptions {
  std::string scene = "demo", out, from, data_dir, strategy = "keep-complete";
  std::int64_t ticks = -1;
  octree::OctreeBudget octree_budget = octree::kDefaultOctreeBudget;
  int threads = 0;
};

int run_record(const RecordOptions& o) {
  const auto data = cli::data_dir_from(o.data_dir);
  // The session: the scene's scripted replay (or another replay's events), played headless;
  // what the game ran is what is written.
  auto scene = o.from.empty() ? scenes::make_scene(o.scene, data) : scenes::load_replay_scene(o.from, data);
  if (!scene) return fail("record", scene.error().message);
  scenes::ReplayHeader h;
  h.scene = o.from.empty() ? o.scene : scenes::replay_scene_as_opened(scene.value().replay.scene, o.from);
  h.seed = scene.value().replay.seed;
  h.tick_hz = 60.0;
  h.build = "rubble 0.1.0 (" __DATE__ ")";
  h.scene_hash = scenes::scene_content_hash(scene.value());
  h.strategy = o.strategy;
  h.octree_budget = o.octree_budget;
  replay::ReplayPlayOptions p;
  p.render = false;
  p.threads = o.threads;
  p.strategy = runtime::strategy_from_name(o.strategy).value();
  p.octree_budget = o.octree_budget;
  p.ticks = o.ticks;
  auto session = replay::play_replay(std::move(scene).value(), p);
  if (!session) return fail("record", session.error().message);
  h.ticks = session.value().ticks;
  auto written = replay::write_recording(h, session.value().game->played(), data, p, o.out);
  if (!written) return fail("record", written.error().message);
  const scenes::Scene& events = written.value();
  std::printf("rubble record: wrote %s: %zu shots, %zu blasts, %zu carves, %zu clips, %zu checks over %lld ticks\n",
              o.out.c_str(), events.shots.size(), events.blasts.size(), events.carves.size(), events.clips.size(),
              events.checks.size(), static_cast<long long>(h.ticks));
  return 0;
}

}  // namespace

void register_replay_commands(CLI::App& app) {
  auto r = std::make_shared<ReplayOptions>();
  CLI::App* replay = app.add_subcommand("replay", "Play a replay file deterministically: verify its checks, measure, report");
  replay->add_option("file", r->file, "The replay (.jsonl)")->required()->check(CLI::ExistingFile);
  replay->add_flag("--headless", r->headless, "Never open a window (replays always run headless for now)");
  replay->add_flag("--paced", r->paced, "Run at 60 Hz against the frame budget (workers compete with the main thread)");
  replay->add_flag("--timedemo", r->timedemo, "Run as fast as it goes (the default)");
  cli::add_threads_option(replay, r->threads, "Octree worker threads (0: cores - 1)");
  replay->add_option("--strategy", r->strategy,
                     "Rebuild strategy: keep-complete, incremental, study, or all (one run each; default: the "
                     "replay's)")
      ->check(CLI::IsMember({"keep-complete", "incremental", "study", "all"}));
  replay->add_option("--octree-budget", r->octree_budget,
                     "Octree work units per tick (default: the replay's, else " +
                         std::to_string(octree::kDefaultOctreeBudget) + ")")
      ->check(CLI::PositiveNumber);
  replay->add_option("--report", r->report_dir, "Write summary.json, frames.csv, plots and report.md here");
  replay->add_flag("--verify", r->verify, "Exit 3 unless every check line matches (names the first tick and subsystem)");
  replay->add_flag("--no-render", r->no_render, "No renderer: simulation and octrees only");
  replay->add_flag("--measure-error", r->measure_error,
                   "Error against run time after each deformation of a large object (renders each one twice a frame)");
  replay->add_option("--size", r->size, "Image size WIDTHxHEIGHT")->capture_default_str();
  replay->add_option("--warmup", r->warmup, "Frames left out of the statistics")->capture_default_str()->check(CLI::NonNegativeNumber);
  replay->add_flag("--quiet", r->quiet, "No progress line");
  cli::add_data_option(replay, r->data_dir);
  replay->callback([r] { cli::exit_code() = run_replay(*r); });

  auto c = std::make_shared<RecordOptions>();
  CLI::App* record = app.add_subcommand("record", "Record a replay file with checks: a scene's scripted session, headless");
  record->add_option("--scene", c->scene, "The scene (its own replay is the session)")->capture_default_str();
  record->add_option("--from", c->from, "Re-record another replay's events (and its scene) instead")->check(CLI::ExistingFile);
  record->add_option("--out", c->out, "The replay to write (.jsonl)")->required();
  record->add_option("--ticks", c->ticks, "Length (default: the scene's or the replay's)")->check(cli::integer_in(1, scenes::kMaxReplayTicks));
  record->add_option("--octree-budget", c->octree_budget, "Octree work units per tick the checks hold for")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  record->add_option("--strategy", c->strategy, "Rebuild strategy the checks hold for")
      ->capture_default_str()
      ->check(CLI::IsMember({"keep-complete", "incremental", "study"}));
  cli::add_threads_option(record, c->threads, "Octree worker threads (the checks do not depend on it)");
  cli::add_data_option(record, c->data_dir);
  record->callback([c] { cli::exit_code() = run_record(*c); });
}

}  // namespace rubble::modes
