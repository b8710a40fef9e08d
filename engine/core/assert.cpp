#include "rubble/core/assert.hpp"

#include <atomic>
#include <cstdio>
#include <cstdlib>

namespace rubble {
namespace {

// Straight to stderr, not through core/log: the process aborts next, and a programmer error
// must be seen even when a test has replaced the log's sink.
void default_assert_handler(const char* expression, const char* message, const char* file,
                            int line) {
  std::fprintf(stderr, "%s:%d: assertion failed: %s\n  %s\n", file, line, expression, message);
  std::fflush(stderr);
}

std::atomic<AssertHandler> g_handler{&default_assert_handler};

}  // namespace

AssertHandler set_assert_handler(AssertHandler handler) {
  return g_handler.exchange(handler != nullptr ? handler : &default_assert_handler);
}

namespace detail {
void assert_failed(const char* expression, const char* message, const char* file, int line) {
  g_handler.load()(expression, message, file, line);
  // A handler may throw (tests do); one that returns must not let the program go on.
  std::abort();
}
}  // namespace detail

}  // namespace rubble
