#pragma once
// BuildScheduler: runs ProgressiveBuilds off the main thread, under one of two policies set by
// the octree work budget:
//
// - unbounded (budget 0, play): each build runs to completion as soon as a worker is free, on
//   the pool (core/parallel.hpp's WorkerPool: oneTBB, no slot kept for the main thread) or on
//   one dedicated thread (the 2011 study's mode). Builds are taken by priority: larger on
//   screen first, then older deformations first.
// - a budget of N work units a tick (replays): each tick the builds in flight share N units
//   (equal shares, larger on screen first, then by object), run on the pool beside the rest of
//   the frame. What a build has done after a tick then depends on the units it was given
//   alone, never on the machine, the thread count or the pacing.
//
// Usage, from one thread (the main thread), once a frame: submit() the new builds; collect()
// the finished ones and publish them; then start_tick(). Under a budget the workers run the
// tick's units from start_tick() until wait_tick(), which collect(), submit() and wait_idle()
// call first: between wait_tick() and start_tick() no worker touches a build, so the caller
// may look at them (done(), latest()) and get the same answer on every run. Unbounded,
// start_tick() and wait_tick() do nothing and builds run all the time.
//
// Submitting a build for an object cancels its queued or running one (it is stale); a build
// that is already complete is still delivered, and the caller decides by its version. Workers
// only produce data; the caller publishes it.

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "rubble/core/parallel.hpp"
#include "rubble/octree/progressive_build.hpp"

namespace rubble::octree {

// The octree work budget (`--octree-budget` on the command line, "octree_budget" in a replay's
// header): ProgressiveBuild work units (ProgressiveSettings: about 8K voxels, 4K cells or 256
// nodes each) that the builds in flight share each tick. 0: unbounded.
using OctreeBudget = std::uint32_t;
inline constexpr OctreeBudget kUnboundedOctreeBudget = 0;
// What a replay plays with when neither the command line nor the replay names a budget: about
// 1 ms of one core here (a unit took 4 to 11 us in the courtyard and viewer replays,
// 2026-12-15, docs/replay.md), so it fits a 60 Hz frame with room to spare, and a large object
// still takes frames to rebuild (the strategies differ).
inline constexpr OctreeBudget kDefaultOctreeBudget = 96;
// The budget a replay plays with: the command line's, else the one the replay was recorded with
// (its header's), else kDefaultOctreeBudget; 0 in either means not given.
constexpr OctreeBudget octree_budget_or_default(OctreeBudget command_line, OctreeBudget recorded) {
  return command_line > 0 ? command_line : recorded > 0 ? recorded : kDefaultOctreeBudget;
}

class BuildScheduler {
 public:
  enum class Backend { Pool, DedicatedThread };

  // threads: pool size; 0 = hardware threads - 1 (at least 1). Ignored for DedicatedThread.
  // octree_budget > 0: that many units a tick, on the pool whatever the backend (units, not
  // time, decide what is done, so the thread that runs them does not matter).
  explicit BuildScheduler(Backend backend = Backend::Pool, int threads = 0,
                          OctreeBudget octree_budget = kUnboundedOctreeBudget);
  ~BuildScheduler();  // cancels what is queued, waits for what runs
  BuildScheduler(const BuildScheduler&) = delete;
  BuildScheduler& operator=(const BuildScheduler&) = delete;

  // Queues `build` for `object_id`; screen_size (e.g. projected pixels) and the time of the
  // edit (now_ns clock) set its priority.
  void submit(std::uint64_t object_id, std::shared_ptr<ProgressiveBuild> build, float screen_size,
              std::int64_t edit_time_ns);

  struct Finished {
    std::uint64_t object_id = 0;
    std::shared_ptr<ProgressiveBuild> build;
  };
  // Builds completed since the last call, cancelled builds left out: unbounded, oldest first;
  // under a budget, by object, then in submission order.
  std::vector<Finished> collect();
  // Under a budget: hands the tick's units to the workers and returns at once (nothing to do
  // when no build is in flight). Unbounded: nothing.
  void start_tick();
  // Under a budget: blocks until the tick's units have run. Unbounded: nothing.
  void wait_tick();
  // Blocks until nothing is queued or running; under a budget, runs every build in flight to
  // completion on the calling thread (those units are not counted in units_run()).
  void wait_idle();

  int threads() const { return threads_; }
  OctreeBudget octree_budget() const { return octree_budget_; }
  std::size_t cancelled_count() const;
  // Under a budget, over the scheduler's life: units the ticks ran (they add up the same on
  // every machine) and the worker time they took, all threads together (ms).
  std::uint64_t units_run() const;
  double busy_ms() const;
  // Under a budget: nodes the builds of the last tick added to their published octrees,
  // counted by the collect() after it (0 before the first tick).
  std::uint64_t nodes_built_last_tick() const { return nodes_built_last_tick_; }

 private:
  struct Job {
    std::uint64_t object_id;
    std::shared_ptr<ProgressiveBuild> build;
    float screen_size;
    std::int64_t edit_time_ns;
  };
  struct TickJob {
    std::shared_ptr<ProgressiveBuild> build;
    std::uint32_t share = 0;          // of the budget: at most this many units, fewer if the build completes first
    std::size_t nodes_at_start = 0;   // of its published octree, for nodes_built_last_tick
  };
  bool budgeted() const { return octree_budget_ > 0; }
  // Unbounded: takes the best queued job (or none) and runs it to completion or cancellation.
  void run_one();
  // Budget: runs tick job i's units.
  void run_tick_job(std::size_t i);
  std::vector<Finished> collect_budgeted();

  int threads_ = 1;
  OctreeBudget octree_budget_ = kUnboundedOctreeBudget;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Job> queue_;  // unbounded: not yet started; under a budget: every build not yet delivered
  std::vector<Job> running_;
  std::vector<Finished> finished_;
  std::size_t cancelled_ = 0;
  int in_flight_ = 0;  // unbounded: queued + running
  // Budget: this tick's jobs and how many have run their units.
  std::vector<TickJob> tick_;
  std::size_t tick_done_ = 0;
  std::uint64_t units_run_ = 0;
  std::int64_t busy_ns_ = 0;
  std::uint64_t nodes_built_last_tick_ = 0;
  std::unique_ptr<WorkerPool> workers_;  // last: its tasks touch the members above
};

}  // namespace rubble::octree
