#pragma once
// parallel_for: runs body(chunk_begin, chunk_end) over [begin, end) in chunks of about `grain`
// on oneTBB's pool. Under ThreadSanitizer it runs on plain std::threads instead: Debian's
// libtbb is not instrumented, so TSan cannot see the synchronisation inside it and would
// report every hand-over between tasks as a race.

#include <functional>

namespace rubble {

void parallel_for(int begin, int end, int grain, const std::function<void(int, int)>& body);

// True in builds where parallel work runs on std::thread (ThreadSanitizer).
bool parallel_uses_std_threads();

}  // namespace rubble
