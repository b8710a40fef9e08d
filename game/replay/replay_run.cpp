#include "replay/replay_run.hpp"

#include <chrono>
#include <cstdio>
#include <thread>

#include "runtime/renderer.hpp"
#include "replay/replay_checks.hpp"
#include "scenes/replay_file.hpp"
#include "rubble/core/clock.hpp"
#include "rubble/core/file.hpp"
#include "rubble/core/hash.hpp"
#include "rubble/render/gpu_timer.hpp"

namespace rubble::replay {

Result<ReplayPlay> play_replay(scenes::Scene scene, const ReplayPlayOptions& o) {
  ReplayPlay play;
  const double tick_hz = scene.replay.tick_hz > 0.0 ? scene.replay.tick_hz : 60.0;
  if (std::abs(tick_hz - 60.0) > 1e-9)
    return make_error("the replay ticks at ", tick_hz, " Hz; the game's fixed step is 60 Hz");
  play.ticks = o.ticks >= 0 ? o.ticks
               : scene.replay.ticks > 0 ? scene.replay.ticks
                                        : static_cast<std::int64_t>(std::llround(scene.duration_s * 60.0));
  const std::vector<scenes::ReplayCheck> expected = scene.checks;
  runtime::GameSettings gs;
  gs.render = o.render;
  gs.window = false;
  gs.width = o.size.x;
  gs.height = o.size.y;
  gs.octree_threads = o.threads;
  gs.strategy = o.strategy;
  gs.octree_units_per_tick = o.octree_budget;
  RUBBLE_TRY(play.game, runtime::Game::create(std::move(scene), gs));
  runtime::Game& game = *play.game;
  ErrorTracker tracker({.images = o.render});
  std::size_t next_check = 0;
  const auto frame_ns = std::chrono::nanoseconds(16'666'667);
  auto deadline = std::chrono::steady_clock::now() + frame_ns;
  for (std::int64_t tick = 1; tick <= play.ticks; ++tick) {
    if (o.stop && o.stop()) {
      play.interrupted = true;
      break;
    }
    const std::int64_t t0 = now_ns();
    RUBBLE_TRY_VOID(game.frame(1.0 / 60.0));
    play.frame_ms.push_back(ns_to_ms(now_ns() - t0));
    const std::int64_t done = static_cast<std::int64_t>(game.simulation().loop().total_steps());
    const bool listed = next_check < expected.size() && expected[next_check].tick <= done;
    if (listed || done % kCheckEveryTicks == 0 || tick == play.ticks) {
      const runtime::StateHashes h = game.hashes();
      play.checks.push_back(make_check(done, h));
      while (next_check < expected.size() && expected[next_check].tick <= done) {
        const scenes::ReplayCheck& want = expected[next_check++];
        ++play.checks_compared;
        const auto where = want.tick == done ? diverged(want, h, o.compare_octrees) : std::optional<std::string_view>("tick");
        if (!where) {
          ++play.checks_ok;
          continue;
        }
        if (!play.first_mismatch) {
          const std::string s(*where);
          const std::uint64_t e = s == "physics" ? want.physics : s == "volumes" ? want.volumes
                                : s == "octrees" ? want.octrees : want.state;
          const std::uint64_t g = s == "physics" ? h.physics : s == "volumes" ? h.volumes
                                : s == "octrees" ? h.octrees : h.state;
          play.first_mismatch = ReplayMismatch{want.tick, s, e, g};
        }
      }
    }
    if (o.measure_error) tracker.after_frame(game, play.frame_ms.back());
    if (o.progress) o.progress(tick, play.ticks);
    if (o.pacing == Pacing::Paced) {
      // 60 Hz against the frame budget: wait for the next deadline, or start late (and do not
      // try to catch up: a long frame is a long frame).
      const auto now = std::chrono::steady_clock::now();
      if (now < deadline) std::this_thread::sleep_until(deadline);
      deadline = std::max(deadline, now) + frame_ns;
    }
  }
  if (o.measure_error) play.error = tracker.curve(std::string(runtime::strategy_name(o.strategy)));
  play.checks_unreached = static_cast<int>(expected.size() - next_check);
  // The parser refuses events after the last tick; one that still did not run (its time
  // rounds past the last step) is refused here rather than dropped.
  if (!play.interrupted && o.ticks < 0 && game.script_left() > 0)
    return make_error("the replay's last ", game.script_left(), " event(s) did not run by its last tick, ", play.ticks,
                      " (an event at tick T runs at the start of tick T + 1): end the replay later");
  return play;
}

Result<scenes::Scene> write_recording(const scenes::ReplayHeader& named, const scenes::Scene& played, const std::filesystem::path& data_dir,
                              const ReplayPlayOptions& how, const std::filesystem::path& out) {
  scenes::ReplayHeader header = named;
  header.scene = scenes::replay_scene_as_written(named.scene, out);
  RUBBLE_TRY_VOID(write_file_text(out, scenes::replay_text(header, played)));
  RUBBLE_TRY(scenes::Scene again, scenes::load_replay_scene(out, data_dir));
  ReplayPlayOptions p = how;
  p.render = false;
  p.measure_error = false;
  p.pacing = Pacing::Timedemo;
  p.ticks = header.ticks;
  RUBBLE_TRY(const ReplayPlay checked, play_replay(std::move(again), p));
  scenes::Scene events = checked.game->played();
  events.checks = checked.checks;
  RUBBLE_TRY_VOID(write_file_text(out, scenes::replay_text(header, events)));
  return events;
}

ReplayRun replay_run_of(const ReplayPlay& play, const std::string& replay, Pacing pacing, std::size_t warmup_frames) {
  const runtime::Game& g = *play.game;
  const runtime::OctreeSyncStats& s = g.octrees().stats();
  ReplayRun r;
  r.replay = replay;
  r.interrupted = play.interrupted;
  r.scene = g.scene().name;
  r.pacing = pacing == Pacing::Paced ? "paced" : "timedemo";
  r.strategy = std::string(runtime::strategy_name(g.octrees().strategy()));
  r.threads = g.octrees().threads();
  r.timing_method = g.renderer() ? render::timing_method_name(g.renderer()->timing_method()) : "no renderer";
  r.warmup_frames = warmup_frames;
  r.costs = &g.costs();
  r.octree_jobs_started = s.builds_submitted;
  r.octree_jobs_finished = s.builds_completed;
  r.octree_jobs_cancelled = s.builds_superseded;
  r.frames_to_first_level = s.edit_to_first_level_frames;
  r.frames_to_full = s.edit_to_complete_frames;
  r.nodes_built_per_frame = s.nodes_built_per_frame;
  r.checkpoints_ok = play.checks_ok;
  r.checkpoints_total = play.checks_compared;
  r.final_hash = play.checks.empty() ? std::string() : scenes::hash_hex(play.checks.back().state);
  if (!play.error.points.empty() || play.error.deformations > 0) r.error_vs_time.push_back(play.error);
  return r;
}

}  // namespace rubble::replay
