#include <gtest/gtest.h>

#include <thread>

#include "rubble/core/profile.hpp"
#include "test_support.hpp"

namespace rubble {
namespace {

void busy_wait_us(int us) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::microseconds(us);
  while (std::chrono::steady_clock::now() < end) {
  }
}

TEST(Profiler, RecordsNestedScopesPerFrame) {
  FrameProfiler profiler(4, 16);
  profiler.make_current();
  profiler.begin_frame();
  {
    RUBBLE_PROFILE_SCOPE("outer");
    busy_wait_us(200);
    {
      RUBBLE_PROFILE_SCOPE("inner");
      busy_wait_us(100);
    }
  }
  profiler.end_frame();
  FrameProfiler::clear_current();
  ASSERT_EQ(profiler.frame_count(), 1u);
  const ProfileFrame& f = profiler.frame(0);
  ASSERT_EQ(f.sample_count, 2u);
  EXPECT_STREQ(f.samples[0].name, "outer");
  EXPECT_EQ(f.samples[0].depth, 0u);
  EXPECT_STREQ(f.samples[1].name, "inner");
  EXPECT_EQ(f.samples[1].depth, 1u);
  EXPECT_GE(f.total_ms("outer"), f.total_ms("inner"));
  EXPECT_GE(f.total_ms("inner"), 0.1);
  EXPECT_GE(f.duration_ns, f.samples[0].duration_ns);
}

TEST(Profiler, RingBufferKeepsTheLatestFrames) {
  FrameProfiler profiler(3, 4);
  profiler.make_current();
  for (int i = 0; i < 10; ++i) {
    profiler.begin_frame();
    for (int k = 0; k <= i % 3; ++k) RUBBLE_PROFILE_SCOPE("step");
    profiler.end_frame();
  }
  FrameProfiler::clear_current();
  ASSERT_EQ(profiler.frame_count(), 3u);
  EXPECT_EQ(profiler.frame(0).index, 9u);
  EXPECT_EQ(profiler.frame(2).index, 7u);
  EXPECT_EQ(profiler.frame(0).sample_count, 1u);  // frame 9: 9 % 3 + 1 scopes
  EXPECT_EQ(profiler.frame(1).sample_count, 3u);  // frame 8
  EXPECT_THROW((void)profiler.frame(3), test::AssertionFailure);
}

TEST(Profiler, OverflowIsCountedNotWritten) {
  FrameProfiler profiler(1, 2);
  profiler.make_current();
  profiler.begin_frame();
  for (int k = 0; k < 5; ++k) RUBBLE_PROFILE_SCOPE("many");
  profiler.end_frame();
  FrameProfiler::clear_current();
  EXPECT_EQ(profiler.frame(0).sample_count, 2u);
  EXPECT_EQ(profiler.frame(0).dropped_samples, 3u);
}

TEST(Profiler, ScopesWithoutCurrentProfilerOrFrameRecordNothing) {
  FrameProfiler profiler(2, 4);
  { RUBBLE_PROFILE_SCOPE("no profiler"); }
  profiler.make_current();
  { RUBBLE_PROFILE_SCOPE("outside a frame"); }
  std::thread other([] { RUBBLE_PROFILE_SCOPE("other thread"); });
  other.join();
  profiler.begin_frame();
  profiler.end_frame();
  FrameProfiler::clear_current();
  EXPECT_EQ(profiler.frame(0).sample_count, 0u);
}

TEST(Profiler, MisuseAsserts) {
  FrameProfiler profiler(2, 4);
  EXPECT_THROW(profiler.end_frame(), test::AssertionFailure);
  profiler.begin_frame();
  EXPECT_THROW(profiler.begin_frame(), test::AssertionFailure);
}

}  // namespace
}  // namespace rubble
