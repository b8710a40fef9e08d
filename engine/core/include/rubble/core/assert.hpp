#pragma once
// RUBBLE_ASSERT: checks programmer errors in every build. A failed assert calls the installed
// handler (tests install one that fails the running test); if the handler returns, we abort.

namespace rubble {

// Called with the failed expression, the message, and where it failed.
using AssertHandler = void (*)(const char* expression, const char* message, const char* file,
                               int line);

// Installs `handler` (nullptr restores the default, which prints to stderr) and returns the
// previous one.
AssertHandler set_assert_handler(AssertHandler handler);

namespace detail {
[[noreturn]] void assert_failed(const char* expression, const char* message, const char* file,
                                int line);
}  // namespace detail

}  // namespace rubble

#define RUBBLE_ASSERT(cond, message)                                          \
  do {                                                                        \
    if (!(cond)) [[unlikely]]                                                 \
      ::rubble::detail::assert_failed(#cond, (message), __FILE__, __LINE__); \
  } while (false)
