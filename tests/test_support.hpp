#pragma once
// Helpers shared by the test suites.

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

namespace rubble::test {

// Thrown by the test assert handler; EXPECT_THROW(..., AssertionFailure) checks an assert fires.
struct AssertionFailure : std::logic_error {
  using std::logic_error::logic_error;
};

// ../shared/testdata, or $RUBBLE_DATA if set (the one variable the program reads too).
inline std::filesystem::path testdata_dir() {
  if (const char* env = std::getenv("RUBBLE_DATA"); env != nullptr && *env != '\0') return env;
  return RUBBLE_TESTDATA_DIR;
}

// A fresh empty directory under the system temp dir for one test.
inline std::filesystem::path scratch_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("rubble-test-" + name + "-" +
                                                       std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A file's text for a test's checks and messages, or "(missing)" when it cannot be read.
inline std::string text_or_missing(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "(missing)";
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace rubble::test
