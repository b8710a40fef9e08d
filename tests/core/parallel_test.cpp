// The one thread pool (rubble/core/parallel.hpp): every index once, at most the workers asked
// for at once, background tasks off the calling thread and all run before the pool goes.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "rubble/core/parallel.hpp"

namespace rubble {
namespace {

TEST(ParallelFor, RunsEveryIndexOnceWithAtMostTheThreadsAskedFor) {
  for (int threads : {0, 1, 2, 3}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    std::vector<std::atomic<int>> seen(1000);
    std::atomic<int> running{0}, most{0};
    parallel_for_limited(threads, 0, 1000, 7, [&](int b, int e) {
      const int now = ++running;
      int m = most.load();
      while (now > m && !most.compare_exchange_weak(m, now)) {
      }
      for (int i = b; i < e; ++i) ++seen[static_cast<std::size_t>(i)];
      std::this_thread::sleep_for(std::chrono::microseconds(50));  // let chunks overlap
      --running;
    });
    for (const auto& s : seen) ASSERT_EQ(s.load(), 1);
    if (threads > 0) {
      EXPECT_LE(most.load(), threads);
    }
  }
  int calls = 0;
  parallel_for(5, 5, 1, [&](int, int) { ++calls; });
  EXPECT_EQ(calls, 0) << "an empty range runs nothing";
}

TEST(WorkerPool, RunsEveryTaskOffTheCallingThreadBeforeItGoes) {
  for (const WorkerPool::Kind kind : {WorkerPool::Kind::Pool, WorkerPool::Kind::DedicatedThreads}) {
    std::atomic<int> ran{0}, on_caller{0};
    const std::thread::id caller = std::this_thread::get_id();
    {
      WorkerPool pool(kind, 2);
      EXPECT_EQ(pool.threads(), 2);
      for (int i = 0; i < 200; ++i)
        pool.enqueue([&] {
          on_caller += std::this_thread::get_id() == caller;
          ++ran;
        });
    }
    EXPECT_EQ(ran.load(), 200);
    EXPECT_EQ(on_caller.load(), 0);
  }
}

TEST(WorkerPool, OneDedicatedThreadRunsTasksInTheOrderTheyCame) {
  std::mutex m;
  std::vector<int> order;
  {
    WorkerPool pool(WorkerPool::Kind::DedicatedThreads, 1);
    for (int i = 0; i < 50; ++i)
      pool.enqueue([&, i] {
        std::lock_guard lock(m);
        order.push_back(i);
      });
  }
  ASSERT_EQ(order.size(), 50u);
  EXPECT_TRUE(std::is_sorted(order.begin(), order.end()));
}

}  // namespace
}  // namespace rubble
