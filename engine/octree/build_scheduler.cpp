#include "rubble/octree/build_scheduler.hpp"

#include <algorithm>

#include "rubble/core/parallel.hpp"

#if !defined(__SANITIZE_THREAD__)
#include <tbb/task_arena.h>
#include <tbb/task_group.h>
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
  explicit Impl(int threads) : arena(threads, 0) {}
  tbb::task_arena arena;
  tbb::task_group group;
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
#if !defined(__SANITIZE_THREAD__)
  if (impl_) impl_->arena.execute([this] { impl_->group.wait(); });
#endif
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
    for (Job& j : running_)
      if (j.object_id == object_id) j.build->cancel();
    queue_.push_back({object_id, std::move(build), screen_size, edit_time_ns});
    ++in_flight_;
  }
  if (!impl_) {
    changed_.notify_all();
    return;
  }
#if !defined(__SANITIZE_THREAD__)
  impl_->arena.execute([this] { impl_->group.run([this] { run_one(); }); });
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
    if (job.build->done() && !job.build->cancelled())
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
#if !defined(__SANITIZE_THREAD__)
  if (impl_) impl_->arena.execute([this] { impl_->group.wait(); });
#endif
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return in_flight_ == 0; });
}

std::size_t BuildScheduler::cancelled_count() const {
  std::lock_guard lock(mutex_);
  return cancelled_;
}

}  // namespace rubble::octree
