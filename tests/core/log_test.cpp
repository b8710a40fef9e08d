// core/log: every diagnostic goes to one sink, stderr unless a test installs its own, and the
// stderr line is the message as given (the integration tests read those lines).

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "rubble/core/log.hpp"

namespace rubble {
namespace {

struct Logged {
  LogLevel level;
  std::string message;
};
std::vector<Logged> g_logged;

void capture(LogLevel level, std::string_view message) { g_logged.push_back({level, std::string(message)}); }

TEST(Log, AnInstalledSinkHearsEveryLevelWithItsMessage) {
  g_logged.clear();
  const LogSink before = set_log_sink(&capture);
  log_info("bench octree: ", "menger", " 64x64x64 ...");
  log_warning("rubble render: warning: --iso ", 3.5, " is below every value");
  log_error("rubble play: ", "cannot open 'x.json'");
  EXPECT_EQ(set_log_sink(before), &capture);  // restored; the previous sink comes back
  ASSERT_EQ(g_logged.size(), 3u);
  EXPECT_EQ(g_logged[0].level, LogLevel::Info);
  EXPECT_EQ(g_logged[0].message, "bench octree: menger 64x64x64 ...");
  EXPECT_EQ(g_logged[1].level, LogLevel::Warning);
  EXPECT_EQ(g_logged[1].message, "rubble render: warning: --iso 3.5 is below every value");
  EXPECT_EQ(g_logged[2].level, LogLevel::Error);
  EXPECT_EQ(g_logged[2].message, "rubble play: cannot open 'x.json'");
}

TEST(Log, TheDefaultSinkWritesTheMessageAsOneLineOnStderr) {
  const LogSink before = set_log_sink(nullptr);  // nullptr: back to stderr
  testing::internal::CaptureStderr();
  log_error("rubble info: ", "a.vox: not a MagicaVoxel file");
  log_info("bench octree: ", 7);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "rubble info: a.vox: not a MagicaVoxel file\nbench octree: 7\n");
  set_log_sink(before);
}

}  // namespace
}  // namespace rubble
