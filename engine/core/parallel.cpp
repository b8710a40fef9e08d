#include "rubble/core/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

#if defined(__SANITIZE_THREAD__)
#define RUBBLE_STD_THREAD_POOL 1
#else
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

namespace rubble {

bool parallel_uses_std_threads() {
#ifdef RUBBLE_STD_THREAD_POOL
  return true;
#else
  return false;
#endif
}

void parallel_for(int begin, int end, int grain, const std::function<void(int, int)>& body) {
  if (end <= begin) return;
  grain = std::max(1, grain);
#ifdef RUBBLE_STD_THREAD_POOL
  std::atomic<int> next{begin};
  auto work = [&] {
    for (int b; (b = next.fetch_add(grain)) < end;) body(b, std::min(end, b + grain));
  };
  const int chunks = (end - begin + grain - 1) / grain;
  const int threads = std::min(chunks, std::max(1, static_cast<int>(std::thread::hardware_concurrency())));
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
#else
  tbb::parallel_for(tbb::blocked_range<int>(begin, end, static_cast<std::size_t>(grain)),
                    [&](const tbb::blocked_range<int>& r) { body(r.begin(), r.end()); });
#endif
}

}  // namespace rubble
