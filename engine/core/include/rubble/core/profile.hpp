#pragma once
// Profiling scopes: RUBBLE_PROFILE_SCOPE("octree.build") records a named CPU time into the
// current frame of the FrameProfiler made current on this thread. Frames live in a ring
// buffer whose memory is allocated once, so recording never allocates. Scopes on a thread
// without a current profiler, or outside begin_frame()/end_frame(), cost a branch and record
// nothing.

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "rubble/core/result.hpp"

namespace rubble {

// One timed scope. `name` must outlive the profiler (use string literals).
struct ProfileSample {
  const char* name;
  std::uint32_t depth;  // nesting depth inside the frame, 0 = outermost
  std::int64_t start_ns;
  std::int64_t duration_ns;
};

// One frame's samples, in the order the scopes were opened.
struct ProfileFrame {
  std::uint64_t index = 0;
  std::int64_t start_ns = 0;
  std::int64_t duration_ns = 0;
  std::size_t sample_count = 0;
  std::size_t dropped_samples = 0;  // scopes that did not fit in the per-frame capacity
  const ProfileSample* samples = nullptr;

  // Sum of the durations of every sample with this name, in milliseconds.
  double total_ms(std::string_view name) const;
};

class FrameProfiler {
 public:
  FrameProfiler(std::size_t frame_capacity = 240, std::size_t samples_per_frame = 256);

  void begin_frame();
  void end_frame();
  bool in_frame() const { return in_frame_; }

  // Completed frames held (at most frame_capacity).
  std::size_t frame_count() const { return completed_ < frames_.size() ? completed_ : frames_.size(); }
  // A completed frame by age: 0 is the latest.
  const ProfileFrame& frame(std::size_t age) const;

  // Makes this profiler the one RUBBLE_PROFILE_SCOPE records into on the calling thread.
  void make_current();
  static void clear_current();
  static FrameProfiler* current();

  // Used by ProfileScope.
  std::size_t open_scope(const char* name);
  void close_scope(std::size_t slot);

 private:
  ProfileFrame& writing_frame() { return frames_[completed_ % frames_.size()]; }

  std::vector<ProfileFrame> frames_;
  std::vector<ProfileSample> storage_;  // frames_.size() * samples_per_frame_
  std::size_t samples_per_frame_;
  std::uint64_t completed_ = 0;
  std::uint32_t depth_ = 0;
  bool in_frame_ = false;
};

// RAII scope; prefer the macro.
class ProfileScope {
 public:
  explicit ProfileScope(const char* name);
  ~ProfileScope();
  ProfileScope(const ProfileScope&) = delete;
  ProfileScope& operator=(const ProfileScope&) = delete;

 private:
  FrameProfiler* profiler_;
  std::size_t slot_;
};

}  // namespace rubble

#define RUBBLE_PROFILE_SCOPE(name) \
  ::rubble::ProfileScope RUBBLE_TRY_CONCAT(rubble_profile_scope_, __LINE__)(name)
