#include "rubble/core/log.hpp"

#include <atomic>
#include <cstdio>

namespace rubble {
namespace {

// The line as given: the message names its mode and says "warning" itself where it is one,
// as users and the integration tests read it.
void stderr_sink(LogLevel /*level*/, std::string_view message) {
  std::fprintf(stderr, "%.*s\n", static_cast<int>(message.size()), message.data());
}

std::atomic<LogSink> g_sink{&stderr_sink};

}  // namespace

LogSink set_log_sink(LogSink sink) { return g_sink.exchange(sink ? sink : &stderr_sink); }

void log_message(LogLevel level, std::string_view message) { g_sink.load()(level, message); }

}  // namespace rubble
