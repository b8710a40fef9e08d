#include "rubble/octree/build_scheduler.hpp"

#include <algorithm>

#include "rubble/core/assert.hpp"
#include "rubble/core/clock.hpp"

namespace rubble::octree {

BuildScheduler::BuildScheduler(Backend backend, int threads, OctreeBudget octree_budget)
    : octree_budget_(octree_budget) {
  const bool dedicated = backend == Backend::DedicatedThread && !budgeted();
  threads_ = dedicated ? 1 : (threads > 0 ? threads : default_worker_threads());
  workers_ = std::make_unique<WorkerPool>(dedicated ? WorkerPool::Kind::DedicatedThreads : WorkerPool::Kind::Pool,
                                          threads_);
}

BuildScheduler::~BuildScheduler() {
  {
    std::lock_guard lock(mutex_);
    for (Job& j : queue_) j.build->cancel();
    for (Job& j : running_) j.build->cancel();
  }
  workers_.reset();  // every task has returned: nothing touches this scheduler any more
}

void BuildScheduler::submit(std::uint64_t object_id, std::shared_ptr<ProgressiveBuild> build, float screen_size,
                            std::int64_t edit_time_ns) {
  RUBBLE_ASSERT(build != nullptr, "BuildScheduler::submit needs a build");
  wait_tick();
  {
    std::lock_guard lock(mutex_);
    // A new edit makes every older build of this object stale. One that is already complete
    // (under a budget: in an earlier tick, not yet collected) is not: it is delivered.
    for (auto it = queue_.begin(); it != queue_.end();) {
      if (it->object_id == object_id && !it->build->done()) {
        it->build->cancel();
        ++cancelled_;
        if (!budgeted()) --in_flight_;
        it = queue_.erase(it);
      } else {
        ++it;
      }
    }
    for (Job& j : running_)
      if (j.object_id == object_id && !j.build->done()) j.build->cancel();
    queue_.push_back({object_id, std::move(build), screen_size, edit_time_ns});
    if (!budgeted()) ++in_flight_;
  }
  if (!budgeted()) workers_->enqueue([this] { run_one(); });
}

void BuildScheduler::run_one() {
  Job job;
  {
    std::lock_guard lock(mutex_);
    if (queue_.empty()) return;  // its job was cancelled or taken by another worker
    auto best = std::min_element(queue_.begin(), queue_.end(), [](const Job& a, const Job& b) {
      if (a.screen_size != b.screen_size) return a.screen_size > b.screen_size;
      return a.edit_time_ns < b.edit_time_ns;
    });
    job = *best;
    queue_.erase(best);
    running_.push_back(job);
  }
  job.build->run_to_completion();
  {
    std::lock_guard lock(mutex_);
    running_.erase(std::find_if(running_.begin(), running_.end(),
                                [&](const Job& j) { return j.build == job.build; }));
    // Complete is complete, even if a newer submission asked it to stop after its last unit.
    if (job.build->done())
      finished_.push_back({job.object_id, job.build});
    else
      ++cancelled_;
    --in_flight_;
  }
  changed_.notify_all();
}

std::vector<BuildScheduler::Finished> BuildScheduler::collect() {
  if (budgeted()) return collect_budgeted();
  std::lock_guard lock(mutex_);
  std::vector<Finished> out;
  out.swap(finished_);
  return out;
}

std::vector<BuildScheduler::Finished> BuildScheduler::collect_budgeted() {
  wait_tick();
  std::lock_guard lock(mutex_);
  nodes_built_last_tick_ = 0;
  for (const TickJob& j : tick_) {
    const auto latest = j.build->latest();
    const std::size_t now = latest ? latest->nodes.size() : 0;
    nodes_built_last_tick_ += now > j.nodes_at_start ? now - j.nodes_at_start : 0;
  }
  tick_.clear();
  tick_done_ = 0;
  // By object, then in submission order: the same order on every run.
  std::stable_sort(queue_.begin(), queue_.end(), [](const Job& a, const Job& b) { return a.object_id < b.object_id; });
  std::vector<Finished> out;
  for (auto it = queue_.begin(); it != queue_.end();) {
    if (it->build->done()) {
      out.push_back({it->object_id, it->build});
    } else if (it->build->cancelled()) {
      ++cancelled_;
    } else {
      ++it;
      continue;
    }
    it = queue_.erase(it);
  }
  return out;
}

void BuildScheduler::start_tick() {
  if (!budgeted()) return;
  wait_tick();
  {
    std::lock_guard lock(mutex_);
    tick_.clear();
    tick_done_ = 0;
    // Largest on screen first, then by object, then oldest: the budget's share goes the same
    // way every run.
    std::vector<const Job*> live;
    for (const Job& j : queue_)
      if (!j.build->done() && !j.build->cancelled()) live.push_back(&j);
    if (live.empty()) return;
    std::stable_sort(live.begin(), live.end(), [](const Job* a, const Job* b) {
      if (a->screen_size != b->screen_size) return a->screen_size > b->screen_size;
      return a->object_id < b->object_id;
    });
    const std::size_t n = std::min<std::size_t>(live.size(), octree_budget_);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t share = octree_budget_ / static_cast<std::uint32_t>(n) + (i < octree_budget_ % n ? 1u : 0u);
      const auto latest = live[i]->build->latest();
      tick_.push_back({live[i]->build, share, latest ? latest->nodes.size() : 0});
    }
  }
  for (std::size_t i = 0; i < tick_.size(); ++i) workers_->enqueue([this, i] { run_tick_job(i); });
}

void BuildScheduler::run_tick_job(std::size_t i) {
  ProgressiveBuild& build = *tick_[i].build;  // tick_ stays as it is until wait_tick() returns
  const std::uint32_t share = tick_[i].share;
  const std::int64_t t0 = now_ns();
  const std::uint64_t before = build.units_done();
  for (std::uint32_t u = 0; u < share && build.step(); ++u) {
  }
  const std::uint64_t ran = build.units_done() - before;
  const std::int64_t spent = now_ns() - t0;
  std::lock_guard lock(mutex_);
  units_run_ += ran;
  busy_ns_ += spent;
  if (++tick_done_ == tick_.size()) changed_.notify_all();
}

void BuildScheduler::wait_tick() {
  if (!budgeted()) return;
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return tick_done_ == tick_.size(); });
}

void BuildScheduler::wait_idle() {
  if (!budgeted()) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return in_flight_ == 0; });
    return;
  }
  wait_tick();
  // No tick runs: the builds are the calling thread's until the next start_tick().
  std::vector<std::shared_ptr<ProgressiveBuild>> live;
  {
    std::lock_guard lock(mutex_);
    for (const Job& j : queue_)
      if (!j.build->cancelled()) live.push_back(j.build);
  }
  for (const auto& b : live) b->run_to_completion();
}

std::size_t BuildScheduler::cancelled_count() const {
  std::lock_guard lock(mutex_);
  return cancelled_;
}

std::uint64_t BuildScheduler::units_run() const {
  std::lock_guard lock(mutex_);
  return units_run_;
}

double BuildScheduler::busy_ms() const {
  std::lock_guard lock(mutex_);
  return ns_to_ms(busy_ns_);
}

}  // namespace rubble::octree
