// Test entry point: a failed RUBBLE_ASSERT fails the test that hit it (by throwing, which
// gtest reports as a failure of that test) instead of aborting the whole binary.

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "rubble/core/assert.hpp"
#include "test_support.hpp"

namespace {
void throwing_assert_handler(const char* expression, const char* message, const char* file, int line) {
  throw rubble::test::AssertionFailure(std::string(file) + ":" + std::to_string(line) +
                                       ": RUBBLE_ASSERT(" + expression + ") failed: " + message);
}
}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  rubble::set_assert_handler(&throwing_assert_handler);
  return RUN_ALL_TESTS();
}
