#pragma once
// Minimal levelled logging to stderr; the sink is replaceable so tests and the UI can capture it.

#include <string_view>

#include "rubble/core/result.hpp"

namespace rubble {

enum class LogLevel { Debug, Info, Warning, Error };

using LogSink = void (*)(LogLevel level, std::string_view message);

// Installs a sink (nullptr restores stderr); returns the previous one.
LogSink set_log_sink(LogSink sink);
// Messages below this level are dropped (default: Info).
void set_log_level(LogLevel level);
void log_message(LogLevel level, std::string_view message);

template <class... Args>
void log_info(const Args&... args) { log_message(LogLevel::Info, str(args...)); }
template <class... Args>
void log_warning(const Args&... args) { log_message(LogLevel::Warning, str(args...)); }
template <class... Args>
void log_error(const Args&... args) { log_message(LogLevel::Error, str(args...)); }

}  // namespace rubble
