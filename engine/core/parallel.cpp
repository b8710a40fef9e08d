#include "rubble/core/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <vector>

#include "rubble/core/assert.hpp"

#if defined(__SANITIZE_THREAD__)
#define RUBBLE_STD_THREAD_POOL 1
#else
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#endif

namespace rubble {
namespace {

int hardware_threads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

#ifdef RUBBLE_STD_THREAD_POOL
// ThreadSanitizer: chunks handed out to `threads` std::threads, the calling thread one of them.
void std_thread_for(int threads, int begin, int end, int grain, const std::function<void(int, int)>& body) {
  std::atomic<int> next{begin};
  auto work = [&] {
    for (int b; (b = next.fetch_add(grain)) < end;) body(b, std::min(end, b + grain));
  };
  const int chunks = (end - begin + grain - 1) / grain;
  const int n = std::min(chunks, threads);
  std::vector<std::thread> pool;
  for (int i = 1; i < n; ++i) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
}
#else
void tbb_for(int begin, int end, int grain, const std::function<void(int, int)>& body) {
  tbb::parallel_for(tbb::blocked_range<int>(begin, end, static_cast<std::size_t>(grain)),
                    [&](const tbb::blocked_range<int>& r) { body(r.begin(), r.end()); });
}
#endif

}  // namespace

int default_worker_threads() { return std::max(1, hardware_threads() - 1); }

void parallel_for(int begin, int end, int grain, const std::function<void(int, int)>& body) {
  parallel_for_limited(0, begin, end, grain, body);
}

void parallel_for_limited(int threads, int begin, int end, int grain, const std::function<void(int, int)>& body) {
  if (end <= begin) return;
  grain = std::max(1, grain);
#ifdef RUBBLE_STD_THREAD_POOL
  std_thread_for(threads > 0 ? threads : hardware_threads(), begin, end, grain, body);
#else
  if (threads <= 0) {
    tbb_for(begin, end, grain, body);
    return;
  }
  tbb::task_arena arena(threads);  // the same workers, at most `threads` of them on this loop
  arena.execute([&] { tbb_for(begin, end, grain, body); });
#endif
}

// Dedicated threads (and every pool under ThreadSanitizer): each takes the oldest task.
struct WorkerPool::Threads {
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<std::function<void()>> queue;
  bool stopping = false;
  std::vector<std::thread> threads;

  explicit Threads(int n) {
    for (int i = 0; i < n; ++i) threads.emplace_back([this] { work(); });
  }
  ~Threads() {
    {
      std::lock_guard lock(mutex);
      stopping = true;
    }
    changed.notify_all();
    for (std::thread& t : threads) t.join();
  }
  void work() {
    std::unique_lock lock(mutex);
    for (;;) {
      changed.wait(lock, [this] { return stopping || !queue.empty(); });
      if (queue.empty()) return;  // stopping, and nothing is left to run
      std::function<void()> task = std::move(queue.front());
      queue.pop_front();
      lock.unlock();
      task();
      task = nullptr;  // its captures go before the lock is taken again
      lock.lock();
    }
  }
};

#ifdef RUBBLE_STD_THREAD_POOL
struct WorkerPool::Arena {};
#else
struct WorkerPool::Arena {
  // No slot reserved for the caller: tasks are enqueued, never executed from it
  // (task_arena::execute would make the main thread wait for a free slot, i.e. for a worker to
  // finish a whole task).
  explicit Arena(int threads) : arena(threads, 0) {
    // oneTBB runs at most cores - 1 workers unless told otherwise; only ever raise the limit
    // (the smallest of several global_controls wins).
    if (threads + 1 > hardware_threads())
      more_workers = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                           static_cast<std::size_t>(threads + 1));
  }
  ~Arena() {
    // Enqueued tasks touch this pool until their very last statement.
    while (pending.load(std::memory_order_acquire) > 0) std::this_thread::yield();
  }
  std::unique_ptr<tbb::global_control> more_workers;
  tbb::task_arena arena;
  std::atomic<int> pending{0};  // tasks enqueued and not yet returned
};
#endif

WorkerPool::WorkerPool(Kind kind, int threads) : threads_(threads) {
  RUBBLE_ASSERT(threads >= 1, "WorkerPool needs at least one thread");
#ifndef RUBBLE_STD_THREAD_POOL
  if (kind == Kind::Pool) {
    arena_ = std::make_unique<Arena>(threads);
    return;
  }
#else
  (void)kind;
#endif
  own_threads_ = std::make_unique<Threads>(threads);
}

WorkerPool::~WorkerPool() = default;

void WorkerPool::enqueue(std::function<void()> task) {
#ifndef RUBBLE_STD_THREAD_POOL
  if (arena_) {
    Arena* a = arena_.get();
    a->pending.fetch_add(1, std::memory_order_relaxed);
    a->arena.enqueue([a, task = std::move(task)] {
      task();
      a->pending.fetch_sub(1, std::memory_order_release);  // last touch of the pool
    });
    return;
  }
#endif
  {
    std::lock_guard lock(own_threads_->mutex);
    own_threads_->queue.push_back(std::move(task));
  }
  own_threads_->changed.notify_one();
}

}  // namespace rubble
