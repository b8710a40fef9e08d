#pragma once
// The one thread pool: every piece of parallel work in Rubble runs on oneTBB's workers through
// this header, except the 2011 study's own thread models where they are what is measured
// (WorkerPool::Kind::DedicatedThreads here; the octant threads of build_octree_octants and the
// seed builders).
//
// - parallel_for: body(chunk_begin, chunk_end) over [begin, end) in chunks of about `grain`,
//   the calling thread one of the workers; it returns when every chunk is done.
// - WorkerPool: tasks enqueued from one thread (the main thread) that run off it, at most
//   `threads` at once; the caller never runs one and never waits for a slot.
//
// Under ThreadSanitizer both run on plain std::threads instead: Debian's libtbb is not
// instrumented, so TSan cannot see the synchronisation inside it and would report every
// hand-over between tasks as a race.

#include <functional>
#include <memory>

namespace rubble {

void parallel_for(int begin, int end, int grain, const std::function<void(int, int)>& body);
// The same with at most `threads` workers at once (threads <= 0: as many as the pool has).
void parallel_for_limited(int threads, int begin, int end, int grain, const std::function<void(int, int)>& body);

class WorkerPool {
 public:
  enum class Kind {
    Pool,              // oneTBB's workers: a task arena of `threads` slots, none kept for the caller
    DedicatedThreads,  // `threads` std::threads of its own, started here and kept until the end: the
                       // study's "one dedicated thread" mode, measured against the pool (bench octree)
  };
  WorkerPool(Kind kind, int threads);  // threads >= 1
  ~WorkerPool();                       // runs what is still queued and waits for every task to return
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Queues `task`; it runs on a worker, in enqueue order as far as the workers allow. A task's
  // return is its last touch of anything the pool's owner holds: the destructor waits for it.
  void enqueue(std::function<void()> task);
  int threads() const { return threads_; }

 private:
  struct Arena;    // oneTBB
  struct Threads;  // std::thread
  int threads_;
  std::unique_ptr<Arena> arena_;
  std::unique_ptr<Threads> own_threads_;
};

// Threads a pool of background workers gets when asked for 0: the hardware's threads less the
// main thread's (at least 1).
int default_worker_threads();

}  // namespace rubble
