#include "rubble/core/log.hpp"

#include <atomic>
#include <cstdio>

namespace rubble {
namespace {

const char* level_name(LogLevel level) {
  switch (level) {
    case LogLevel::Debug: return "debug";
    case LogLevel::Info: return "info";
    case LogLevel::Warning: return "warning";
    case LogLevel::Error: return "error";
  }
  return "?";
}

void stderr_sink(LogLevel level, std::string_view message) {
  std::fprintf(stderr, "[%s] %.*s\n", level_name(level), static_cast<int>(message.size()),
               message.data());
}

std::atomic<LogSink> g_sink{&stderr_sink};
std::atomic<LogLevel> g_level{LogLevel::Info};

}  // namespace

LogSink set_log_sink(LogSink sink) { return g_sink.exchange(sink ? sink : &stderr_sink); }
void set_log_level(LogLevel level) { g_level.store(level); }

void log_message(LogLevel level, std::string_view message) {
  if (level < g_level.load()) return;
  g_sink.load()(level, message);
}

}  // namespace rubble
