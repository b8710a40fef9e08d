#include "rubble/octree/build_scheduler.hpp"

#include <algorithm>
#include <thread>

#include "rubble/core/parallel.hpp"

#if !defined(__SANITIZE_THREAD__)
#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#endif

namespace rubble::octree {

#if defined(__SANITIZE_THREAD__)
// Under ThreadSanitizer the pool is plain worker threads (see rubble/core/parallel.hpp).
struct BuildScheduler::Impl {
  explicit Impl(int) {}
};
#else
struct BuildScheduler::Impl {
  // No slot reserved for the main thread: it only submits and collects, the workers build.
  // Jobs are enqueued, never executed: task_arena::execute would make the main thread wait
  // for a free slot, i.e. for a worker to finish a whole build.
  explicit Impl(int threads) : arena(threads, 0) {
    // oneTBB runs at most cores - 1 workers unless told otherwise; only ever raise the limit
    // (the smallest of several global_controls wins).
    const int hw = static_cast<int>(std::thread::hardware_concurrency());
    if (threads + 1 > hw)
      more_workers = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                           static_cast<std::size_t>(threads + 1));
  }
  std::unique_ptr<tbb::global_control> more_workers;
  tbb::task_arena arena;
};
#endif

BuildScheduler::BuildScheduler(Backend backend, int threads) : backend_(backend) {
  const int hw = static_cast<int>(std::thread::hardware_concurrency());
  threads_ = backend_ == Backend::DedicatedThread ? 1 : (threads > 0 ? threads : std::max(1, hw - 1));
  if (backend_ == Backend::DedicatedThread || parallel_uses_std_threads()) {
    for (int i = 0; i < threads_; ++i) workers_.emplace_back([this] { dedicated_loop(); });
    return;
  }
  impl_ = std::make_unique<Impl>(threads_);
}

BuildScheduler::~BuildScheduler() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    for (Job& j : queue_) j.build->cancel();
    for (Job& j : running_) j.build->cancel();
  }
  changed_.notify_all();
  for (auto& w : workers_) w.join();
  // Enqueued pool tasks touch this scheduler until their very last statement.
  while (pool_tasks_.load(std::memory_order_acquire) > 0) std::this_thread::yield();
}

void BuildScheduler::submit(std::uint64_t object_id, std::shared_ptr<ProgressiveBuild> build, float screen_size,
                            std::int64_t edit_time_ns) {
  RUBBLE_ASSERT(build != nullptr, "BuildScheduler::submit needs a build");
  {
    std::lock_guard lock(mutex_);
    // A new edit makes every older build of this object stale.
    for (auto it = queue_.begin(); it != queue_.end();) {
      if (it->object_id == object_id) {
        it->build->cancel();
        ++cancelled_;
        --in_flight_;
        it = queue_.erase(it);
      } else {
        ++it;
      }
    }
    // A running build that is already complete is not stale: it is delivered, and the caller
    // decides by its version.
    for (Job& j : running_)
      if (j.object_id == object_id && !j.build->done()) j.build->cancel();
    queue_.push_back({object_id, std::move(build), screen_size, edit_time_ns});
    ++in_flight_;
  }
  if (!impl_) {
    changed_.notify_all();
    return;
  }
#if !defined(__SANITIZE_THREAD__)
  pool_tasks_.fetch_add(1, std::memory_order_relaxed);
  impl_->arena.enqueue([this] {
    run_one();
    pool_tasks_.fetch_sub(1, std::memory_order_release);  // last touch of `this`
  });
#endif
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

void BuildScheduler::dedicated_loop() {
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
    }
    run_one();
  }
}

std::vector<BuildScheduler::Finished> BuildScheduler::collect() {
  std::lock_guard lock(mutex_);
  std::vector<Finished> out;
  out.swap(finished_);
  return out;
}

void BuildScheduler::wait_idle() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return in_flight_ == 0; });
}

std::size_t BuildScheduler::cancelled_count() const {
  std::lock_guard lock(mutex_);
  return cancelled_;
}

}  // namespace rubble::octree
