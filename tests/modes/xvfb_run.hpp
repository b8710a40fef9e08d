#pragma once
// Runs a command in a window on a virtual X server (xvfb-run), for the UI tests.

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "run_rubble.hpp"

namespace rubble::test {

inline bool xvfb_available() { return std::system("command -v xvfb-run > /dev/null 2>&1") == 0; }

// `command` is a shell command line (a program and its arguments, quoted as the shell wants),
// run from the source tree with SDL's real video driver and no leak check (GL drivers leak by
// design). Its exit status is read from a line the shell prints after it, not from xvfb-run's
// own, which can be 5 when xvfb-run fails to remove its temporary directory after the command
// ended well (seen under the asan preset).
inline CommandRun run_under_xvfb(const std::string& command, const std::string& screen = "1024x768x24") {
  static std::atomic<int> counter{0};
  const std::filesystem::path script = std::filesystem::temp_directory_path() /
                                       ("rubble-xvfb-" + std::to_string(::getpid()) + "-" +
                                        std::to_string(counter++) + ".sh");
  {
    std::ofstream out(script);
    out << "cd '" RUBBLE_SOURCE_DIR "' || exit 97\n" << command << "\necho \"[command exit $?]\"\n";
  }
  CommandRun r = run_shell("env -u SDL_VIDEODRIVER ASAN_OPTIONS=detect_leaks=0 xvfb-run -a -s '-screen 0 " + screen +
                           "' sh '" + script.string() + "' 2>&1");
  std::error_code ec;
  std::filesystem::remove(script, ec);
  const std::string marker = "[command exit ";
  const std::size_t at = r.output.rfind(marker);
  r.exit_code = at == std::string::npos ? -1 : std::atoi(r.output.c_str() + at + marker.size());
  return r;
}

}  // namespace rubble::test
