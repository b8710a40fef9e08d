#pragma once
// WorkUnitRunner: runs a fixed number of work units of each of a batch of ProgressiveBuilds on
// its own threads, so what a build has done after a tick depends only on the units it was
// given, never on how fast the machine was or how many threads ran. A replay's octree jobs
// use it: the main thread starts a tick's batch after collecting and waits for it before it
// next looks at a build, so the workers run beside the rest of the frame.

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "rubble/octree/progressive_build.hpp"

namespace rubble::runtime {

class WorkUnitRunner {
 public:
  struct Job {
    std::shared_ptr<octree::ProgressiveBuild> build;
    std::uint32_t units = 0;  // at most this many; fewer if the build completes first
  };

  explicit WorkUnitRunner(int threads);
  ~WorkUnitRunner();
  WorkUnitRunner(const WorkUnitRunner&) = delete;
  WorkUnitRunner& operator=(const WorkUnitRunner&) = delete;

  // Hands the workers a batch (the previous one must have been waited for). Returns at once.
  void start(std::vector<Job> jobs);
  // Blocks until every job of the batch has run its units.
  void wait();
  int threads() const { return static_cast<int>(workers_.size()); }
  // Units run over the runner's life (they add up the same on every machine).
  std::uint64_t units_run() const;
  // Worker time spent running units, all threads together (ms).
  double busy_ms() const;

 private:
  void work();

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Job> jobs_;
  std::size_t next_ = 0;      // the next job to take
  std::size_t finished_ = 0;  // jobs of the batch done
  std::uint64_t units_run_ = 0;
  std::int64_t busy_ns_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace rubble::runtime
