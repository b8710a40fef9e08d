// `rubble render --iso` above every value of the data is refused the same way at 8 and 16 bits
// and in volume and iso mode (as `view` refuses it), not only where it also passes the bit
// depth's largest value.

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <vector>

#include "rubble/core/file.hpp"
#include "run_rubble.hpp"
#include "test_support.hpp"

namespace rubble {
namespace {

std::string q(const std::filesystem::path& p) { return test::shell_quoted(p); }

// 8^3 voxels of values 0..max at `bits` (little-endian at 16).
std::filesystem::path write_ramp(const std::filesystem::path& dir, int bits, unsigned max) {
  std::vector<std::uint8_t> bytes;
  for (unsigned i = 0; i < 512; ++i) {
    const unsigned v = i * max / 511;
    bytes.push_back(static_cast<std::uint8_t>(v & 0xff));
    if (bits == 16) bytes.push_back(static_cast<std::uint8_t>(v >> 8));
  }
  const auto path = dir / ("ramp" + std::to_string(bits) + ".raw");
  EXPECT_TRUE(write_file_bytes(path, bytes));
  return path;
}

TEST(IsoRange, AboveTheDataIsRefusedAtEitherBitDepthInEitherMode) {
  const auto dir = test::scratch_dir("iso-range");
  struct Case {
    int bits;
    unsigned max;
    const char* above;  // above every value, within the bit depth
    const char* inside;
  };
  for (const Case c : {Case{8, 100, "200", "50"}, Case{16, 4000, "5000", "2000"}}) {
    const std::string file = q(write_ramp(dir, c.bits, c.max)) + " --dims 8 8 8 --bits " + std::to_string(c.bits) +
                             " --size 32x24";
    for (const char* mode : {"volume", "iso"}) {
      SCOPED_TRACE(std::to_string(c.bits) + "-bit, " + mode + " mode");
      const CommandRun above =
          run_headless("render " + file + " --mode " + mode + " --iso " + c.above + " --out " + q(dir / "a.png"));
      EXPECT_EQ(above.exit_code, 1) << above.output;
      EXPECT_TRUE(has(above, std::string("--iso ") + c.above + " is above every value in")) << above.output;
      EXPECT_TRUE(has(above, "(0.." + std::to_string(c.max) + ")")) << above.output;
      EXPECT_FALSE(std::filesystem::exists(dir / "a.png"));
      const CommandRun inside =
          run_headless("render " + file + " --mode " + mode + " --iso " + c.inside + " --out " + q(dir / "b.png"));
      EXPECT_EQ(inside.exit_code, 0) << inside.output;
      EXPECT_TRUE(has(inside, std::string("iso ") + c.inside)) << inside.output;
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rubble
