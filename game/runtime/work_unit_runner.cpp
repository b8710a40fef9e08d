#include "runtime/work_unit_runner.hpp"

#include <algorithm>

#include "rubble/core/assert.hpp"
#include "rubble/core/clock.hpp"

namespace rubble::runtime {

WorkUnitRunner::WorkUnitRunner(int threads) {
  RUBBLE_ASSERT(threads >= 1, "WorkUnitRunner needs at least one thread");
  for (int i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

WorkUnitRunner::~WorkUnitRunner() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void WorkUnitRunner::start(std::vector<Job> jobs) {
  {
    std::lock_guard lock(mutex_);
    RUBBLE_ASSERT(finished_ == jobs_.size(), "WorkUnitRunner::start before the last batch was waited for");
    jobs_ = std::move(jobs);
    next_ = 0;
    finished_ = 0;
  }
  changed_.notify_all();
}

void WorkUnitRunner::wait() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return finished_ == jobs_.size(); });
}

std::uint64_t WorkUnitRunner::units_run() const {
  std::lock_guard lock(mutex_);
  return units_run_;
}

double WorkUnitRunner::busy_ms() const {
  std::lock_guard lock(mutex_);
  return ns_to_ms(busy_ns_);
}

void WorkUnitRunner::work() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || next_ < jobs_.size(); });
    if (stopping_) return;
    const Job job = jobs_[next_++];
    lock.unlock();
    const std::int64_t t0 = now_ns();
    const std::uint64_t before = job.build->units_done();
    for (std::uint32_t i = 0; i < job.units && job.build->step(); ++i) {
    }
    const std::uint64_t ran = job.build->units_done() - before;
    const std::int64_t spent = now_ns() - t0;
    lock.lock();
    units_run_ += ran;
    busy_ns_ += spent;
    if (++finished_ == jobs_.size()) changed_.notify_all();
  }
}

}  // namespace rubble::runtime
