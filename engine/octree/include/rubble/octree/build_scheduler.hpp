#pragma once
// BuildScheduler: runs ProgressiveBuilds off the main thread, either on oneTBB's pool (one
// core left for the main thread) or on one dedicated worker thread. Builds are taken by
// priority: larger on screen first, then older deformations first. Submitting a build for an
// object cancels its queued or running one (it is stale). The main thread collects finished
// builds and publishes them; workers only produce data.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "rubble/octree/progressive_build.hpp"

namespace rubble::octree {

class BuildScheduler {
 public:
  enum class Backend { Pool, DedicatedThread };

  // threads: pool size; 0 = hardware threads - 1 (at least 1). Ignored for DedicatedThread.
  explicit BuildScheduler(Backend backend = Backend::Pool, int threads = 0);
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
  // Builds completed since the last call, oldest first; cancelled builds are not returned.
  std::vector<Finished> collect();
  // Blocks until nothing is queued or running.
  void wait_idle();
  int threads() const { return threads_; }
  std::size_t cancelled_count() const;

 private:
  struct Job {
    std::uint64_t object_id;
    std::shared_ptr<ProgressiveBuild> build;
    float screen_size;
    std::int64_t edit_time_ns;
  };
  // Takes the best queued job (or none) and runs it to completion or cancellation.
  void run_one();
  void dedicated_loop();

  struct Impl;
  std::unique_ptr<Impl> impl_;
  Backend backend_;
  int threads_ = 1;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Job> queue_;
  std::vector<Job> running_;
  std::vector<Finished> finished_;
  std::size_t cancelled_ = 0;
  int in_flight_ = 0;  // queued + running
  bool stopping_ = false;
  std::vector<std::thread> workers_;  // the dedicated thread, or the pool under ThreadSanitizer
  std::atomic<int> pool_tasks_{0};    // oneTBB tasks enqueued and not yet returned
};

}  // namespace rubble::octree
