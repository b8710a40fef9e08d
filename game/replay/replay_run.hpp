#pragma once
// Plays a replay headless, tick by tick, as `rubble replay` and `rubble record` need: one fixed
// step a frame, the octree jobs on a work-unit budget (so the picture is the same on every run
// and thread count), the state hashed at the replay's checks (and every 60 ticks and at the
// end), optionally paced at 60 Hz and with the error against run time measured.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "replay/error_tracker.hpp"
#include "runtime/game.hpp"
#include "replay/replay_report.hpp"

namespace rubble::replay {

// Work units (ProgressiveSettings: about 8K voxels, 4K cells or 256 nodes each) the octree
// jobs get a tick unless told otherwise: about 1 ms of one core here (a unit took 4 to 11 us in
// the courtyard and viewer replays, 2026-12-15, docs/replay.md), so it fits a 60 Hz frame with
// room to spare, and a large object still takes frames to rebuild (the strategies differ).
inline constexpr std::uint32_t kDefaultOctreeBudget = 96;

enum class Pacing { Timedemo, Paced };  // as fast as it goes, or at 60 Hz against the frame budget

struct ReplayPlayOptions {
  Pacing pacing = Pacing::Timedemo;
  int threads = 0;                       // octree workers (0: hardware threads - 1)
  runtime::RebuildStrategy strategy = runtime::RebuildStrategy::KeepComplete;
  std::uint32_t octree_budget = kDefaultOctreeBudget;
  bool render = true;
  glm::ivec2 size{320, 240};
  std::int64_t ticks = -1;               // -1: the replay's (else the scene's duration)
  bool measure_error = false;
  bool compare_octrees = true;           // false: the checks' octree hashes are not comparable
  std::function<void(std::int64_t tick, std::int64_t ticks)> progress;  // every tick
  std::function<bool()> stop;            // asked before every tick: true ends the play there (Ctrl-C)
};

struct ReplayMismatch {
  std::int64_t tick = 0;
  std::string subsystem;
  std::uint64_t expected = 0, got = 0;
};

struct ReplayPlay {
  std::unique_ptr<runtime::Game> game;           // after the last tick (its costs feed the report)
  std::int64_t ticks = 0;
  std::vector<scenes::ReplayCheck> checks;      // what this run saw: every 60 ticks and at the end
  int checks_compared = 0, checks_ok = 0;
  int checks_unreached = 0;             // check lines after the ticks played (a shorter --ticks)
  std::optional<ReplayMismatch> first_mismatch;
  ErrorCurve error;                     // with measure_error
  std::vector<double> frame_ms;         // of game.frame() alone
  bool interrupted = false;             // stopped by options.stop before its last tick
};

// Plays `scene` (its events and checks are the replay's).
Result<ReplayPlay> play_replay(scenes::Scene scene, const ReplayPlayOptions& options);

// Writes a session's events (`played`, as Game::played() holds them) as a replay of `header`'s
// scene to `out`, with the checks a replay of it sees: the written file is played back headless
// exactly as `rubble replay` will (`how`: budget, strategy, threads), and its hashes are written
// as check lines. `header.scene` is the scene as this process opens it; the file holds it as
// replay_scene_as_written gives it (a scene file relative to `out`'s folder). Returns the events
// and checks written.
Result<scenes::Scene> write_recording(const scenes::ReplayHeader& header, const scenes::Scene& played, const std::filesystem::path& data_dir,
                              const ReplayPlayOptions& how, const std::filesystem::path& out);

// What a report needs from a play.
ReplayRun replay_run_of(const ReplayPlay& play, const std::string& replay, Pacing pacing, std::size_t warmup_frames);

}  // namespace rubble::replay
