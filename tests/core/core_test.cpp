#include <gtest/gtest.h>

#include <set>

#include "rubble/core/assert.hpp"
#include "rubble/core/file.hpp"
#include "rubble/core/hash.hpp"
#include "rubble/core/result.hpp"
#include "rubble/core/rng.hpp"
#include "test_support.hpp"

namespace rubble {
namespace {

TEST(Assert, FailedAssertFailsTheTestThroughTheHandler) {
  EXPECT_THROW(RUBBLE_ASSERT(1 + 1 == 3, "arithmetic is broken"), test::AssertionFailure);
  EXPECT_NO_THROW(RUBBLE_ASSERT(1 + 1 == 2, "never shown"));
}

TEST(Assert, MessageNamesExpressionAndMessage) {
  try {
    RUBBLE_ASSERT(false && "x", "the message");
    FAIL() << "assert did not fire";
  } catch (const test::AssertionFailure& e) {
    EXPECT_NE(std::string(e.what()).find("the message"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("core_test.cpp"), std::string::npos);
  }
}

TEST(AssertDeathTest, DefaultHandlerAborts) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(
      {
        set_assert_handler(nullptr);
        RUBBLE_ASSERT(false, "boom for the death test");
      },
      "boom for the death test");
}

Result<int> parse_positive(int v) {
  if (v <= 0) return make_error("value ", v, " is not positive");
  return v;
}

Result<int> doubled(int v) {
  RUBBLE_TRY(const int x, parse_positive(v));
  return 2 * x;
}

TEST(Result, CarriesValueOrMessage) {
  auto ok = parse_positive(3);
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok.value(), 3);
  auto bad = parse_positive(-2);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "value -2 is not positive");
  EXPECT_EQ(doubled(4).value(), 8);
  EXPECT_EQ(doubled(0).error().message, "value 0 is not positive");
}

TEST(Result, ValueOfAnErrorAsserts) {
  auto bad = parse_positive(-1);
  EXPECT_THROW((void)bad.value(), test::AssertionFailure);
  Result<void> fine = success();
  EXPECT_TRUE(fine);
  EXPECT_THROW((void)fine.error(), test::AssertionFailure);
}

TEST(Rng, SameSeedSameSequenceOtherSeedOtherSequence) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 1000; ++i) {
    const auto va = a.next_u64();
    EXPECT_EQ(va, b.next_u64());
    if (i == 0) {
      EXPECT_NE(va, c.next_u64());
    }
  }
}

TEST(Rng, UniformIntStaysInRangeAndCoversIt) {
  Rng r(7);
  std::set<std::int64_t> seen;
  for (int i = 0; i < 10000; ++i) {
    const auto v = r.uniform_int(-3, 3);
    ASSERT_GE(v, -3);
    ASSERT_LE(v, 3);
    seen.insert(v);
  }
  EXPECT_EQ(seen.size(), 7u);
  double sum = 0;
  for (int i = 0; i < 100000; ++i) {
    const double d = r.next_double();
    ASSERT_GE(d, 0.0);
    ASSERT_LT(d, 1.0);
    sum += d;
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.01);
}

TEST(Hash, IncrementalEqualsOneShotAndDependsOnEveryByte) {
  std::vector<std::uint8_t> bytes(1000);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>(i * 7);
  StateHasher h;
  h.add_bytes(bytes.data(), 400);
  h.add_bytes(bytes.data() + 400, 600);
  EXPECT_EQ(h.digest(), hash_bytes(bytes.data(), bytes.size()));
  const auto before = hash_bytes(bytes.data(), bytes.size());
  bytes[999] ^= 1;
  EXPECT_NE(before, hash_bytes(bytes.data(), bytes.size()));
  EXPECT_NE(hash_bytes(bytes.data(), 10, 1), hash_bytes(bytes.data(), 10, 2));
}

TEST(File, MissingAndTooLargeFilesGiveMessages) {
  auto missing = read_file_bytes("/nonexistent/rubble/file.bin", 100);
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("no such file"), std::string::npos);
  const auto dir = test::scratch_dir("file");
  ASSERT_TRUE(write_file_text(dir / "a.txt", "hello world"));
  EXPECT_EQ(read_file_text(dir / "a.txt", 100).value(), "hello world");
  auto big = read_file_text(dir / "a.txt", 5);
  ASSERT_FALSE(big);
  EXPECT_NE(big.error().message.find("more than the limit"), std::string::npos);
  auto directory = read_file_text(dir, 5);
  ASSERT_FALSE(directory);
  EXPECT_NE(directory.error().message.find("not a regular file"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// The one checked writer (issue 14): a full device, a folder and a missing folder are errors
// with the reason; a failed write leaves neither half a file nor its temporary; a good one
// replaces the old file whole.
TEST(File, TheCheckedWriterReportsEveryFailure) {
  const std::string text(100000, 'x');
  auto full = write_file_text("/dev/full", text);
  ASSERT_FALSE(full);
  EXPECT_NE(full.error().message.find("/dev/full: write failed after 0 of 100000 bytes"), std::string::npos)
      << full.error().message;
  EXPECT_NE(full.error().message.find("No space left on device"), std::string::npos) << full.error().message;
  EXPECT_TRUE(std::filesystem::exists("/dev/full"));  // written in place, never renamed over
  const auto dir = test::scratch_dir("writer");
  auto folder = write_file_text(dir, "x");
  ASSERT_FALSE(folder);
  EXPECT_NE(folder.error().message.find("is a folder"), std::string::npos) << folder.error().message;
  auto missing = write_file_text(dir / "no" / "such" / "a.txt", "x");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("cannot create"), std::string::npos) << missing.error().message;
  ASSERT_TRUE(write_file_text(dir / "a.txt", "old"));
  ASSERT_TRUE(write_file_text(dir / "a.txt", "new and longer"));
  EXPECT_EQ(read_file_text(dir / "a.txt", 100).value(), "new and longer");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1) << "no temporary left";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rubble
