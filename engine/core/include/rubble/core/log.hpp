#pragma once
// The one way the program reports diagnostics (errors, warnings, progress notes) to the
// person running it: one line each, written to stderr as given ("rubble render: ..."), so
// stdout keeps only a mode's real output (tables, JSON). The sink is replaceable so tests can
// capture what a diagnostic says.

#include <string_view>

#include "rubble/core/result.hpp"

namespace rubble {

enum class LogLevel { Info, Warning, Error };

using LogSink = void (*)(LogLevel level, std::string_view message);

// Installs a sink (nullptr restores stderr); returns the previous one.
LogSink set_log_sink(LogSink sink);
void log_message(LogLevel level, std::string_view message);

template <class... Args>
void log_info(const Args&... args) { log_message(LogLevel::Info, str(args...)); }
template <class... Args>
void log_warning(const Args&... args) { log_message(LogLevel::Warning, str(args...)); }
template <class... Args>
void log_error(const Args&... args) { log_message(LogLevel::Error, str(args...)); }

}  // namespace rubble
