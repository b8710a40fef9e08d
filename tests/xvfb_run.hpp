#pragma once
// Runs a command in a window on a virtual X server (xvfb-run), for the UI tests.

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace rubble::test {

struct XvfbRun {
  std::string output;  // stdout and stderr together
  int exit_code = -1;  // the command's own (-1: it never reported one)
};

inline bool xvfb_available() { return std::system("command -v xvfb-run > /dev/null 2>&1") == 0; }

// `command` is a shell command line (a program and its arguments, quoted as the shell wants),
// run from the source tree with SDL's real video driver and no leak check (GL drivers leak by
// design). Its exit status is read from a line the shell prints after it, not from xvfb-run's
// own, which can be 5 when xvfb-run fails to remove its temporary directory after the command
// ended well (seen under the asan preset).
inline XvfbRun run_under_xvfb(const std::string& command, const std::string& screen = "1024x768x24") {
  static std::atomic<int> counter{0};
  const std::filesystem::path script = std::filesystem::temp_directory_path() /
                                       ("rubble-xvfb-" + std::to_string(::getpid()) + "-" +
                                        std::to_string(counter++) + ".sh");
  {
    std::ofstream out(script);
    out << "cd '" RUBBLE_SOURCE_DIR "' || exit 97\n" << command << "\necho \"[command exit $?]\"\n";
  }
  const std::string cmd = "env -u SDL_VIDEODRIVER ASAN_OPTIONS=detect_leaks=0 xvfb-run -a -s '-screen 0 " + screen +
                          "' sh '" + script.string() + "' 2>&1";
  XvfbRun r;
  if (FILE* pipe = ::popen(cmd.c_str(), "r")) {
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) r.output.append(buf, n);
    (void)::pclose(pipe);
  }
  std::error_code ec;
  std::filesystem::remove(script, ec);
  const std::string marker = "[command exit ";
  if (const std::size_t at = r.output.rfind(marker); at != std::string::npos)
    r.exit_code = std::atoi(r.output.c_str() + at + marker.size());
  return r;
}

}  // namespace rubble::test
