#pragma once
// Runs the real `rubble` binary (RUBBLE_BINARY) as a user would, for the integration tests.

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace rubble {

struct CommandRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Whether the run printed `text` (anywhere in stdout or stderr).
inline bool has(const CommandRun& r, const std::string& text) { return r.output.find(text) != std::string::npos; }

namespace test {
// A path in single quotes for a shell command (built by append: GCC 12 -O3 takes
// "'" + s + "'" for an overlapping memcpy, -Wrestrict).
inline std::string shell_quoted(const std::filesystem::path& p) {
  std::string quoted(1, '\'');
  quoted.append(p.string());
  quoted.push_back('\'');
  return quoted;
}
}  // namespace test

// Runs a shell command line, its output collected and its exit status kept.
inline CommandRun run_shell(const std::string& cmd) {
  CommandRun r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.output.append(buf, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline CommandRun run_rubble(const std::string& args, const std::string& cwd = "") {
  return run_shell((cwd.empty() ? "" : "cd '" + cwd + "' && ") + "'" RUBBLE_BINARY "' " + args + " 2>&1");
}

// A command that draws headless: GL through SDL's offscreen driver; Mesa keeps a few blocks
// until exit that LeakSanitizer would blame on us (see tests/render/lsan.supp), so leak checks
// are off for these child processes.
inline CommandRun run_headless(const std::string& args) {
  ::setenv("SDL_VIDEODRIVER", "offscreen", 1);
  ::setenv("ASAN_OPTIONS", "detect_leaks=0", 1);
  return run_rubble(args, RUBBLE_SOURCE_DIR);
}

}  // namespace rubble
