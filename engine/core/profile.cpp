#include "rubble/core/profile.hpp"

#include "rubble/core/clock.hpp"

namespace rubble {
namespace {
// Slots for scopes that record nothing: opened outside a frame, or past the frame's capacity.
constexpr std::size_t kNoSlot = static_cast<std::size_t>(-1);
constexpr std::size_t kDroppedSlot = static_cast<std::size_t>(-2);
thread_local FrameProfiler* t_current = nullptr;
}  // namespace

double ProfileFrame::total_ms(std::string_view name) const {
  std::int64_t total = 0;
  for (std::size_t i = 0; i < sample_count; ++i)
    if (name == samples[i].name) total += samples[i].duration_ns;
  return ns_to_ms(total);
}

FrameProfiler::FrameProfiler(std::size_t frame_capacity, std::size_t samples_per_frame)
    : frames_(frame_capacity),
      storage_(frame_capacity * samples_per_frame),
      samples_per_frame_(samples_per_frame) {
  RUBBLE_ASSERT(frame_capacity > 0 && samples_per_frame > 0,
                "FrameProfiler needs room for at least one frame and one sample");
  for (std::size_t i = 0; i < frames_.size(); ++i)
    frames_[i].samples = storage_.data() + i * samples_per_frame_;
}

void FrameProfiler::begin_frame() {
  RUBBLE_ASSERT(!in_frame_, "FrameProfiler::begin_frame called twice without end_frame");
  ProfileFrame& f = writing_frame();
  f.index = completed_;
  f.start_ns = now_ns();
  f.duration_ns = 0;
  f.sample_count = 0;
  f.dropped_samples = 0;
  depth_ = 0;
  in_frame_ = true;
}

void FrameProfiler::end_frame() {
  RUBBLE_ASSERT(in_frame_, "FrameProfiler::end_frame called without begin_frame");
  RUBBLE_ASSERT(depth_ == 0, "FrameProfiler::end_frame called with profile scopes still open");
  ProfileFrame& f = writing_frame();
  f.duration_ns = now_ns() - f.start_ns;
  ++completed_;
  in_frame_ = false;
}

const ProfileFrame& FrameProfiler::frame(std::size_t age) const {
  RUBBLE_ASSERT(age < frame_count(), "FrameProfiler::frame: no completed frame that old");
  return frames_[(completed_ - 1 - age) % frames_.size()];
}

void FrameProfiler::make_current() { t_current = this; }
void FrameProfiler::clear_current() { t_current = nullptr; }
FrameProfiler* FrameProfiler::current() { return t_current; }

std::size_t FrameProfiler::open_scope(const char* name) {
  if (!in_frame_) return kNoSlot;
  ProfileFrame& f = writing_frame();
  if (f.sample_count == samples_per_frame_) {
    ++f.dropped_samples;
    ++depth_;
    return kDroppedSlot;
  }
  auto* samples = const_cast<ProfileSample*>(f.samples);
  const std::size_t slot = f.sample_count++;
  samples[slot] = ProfileSample{name, depth_++, now_ns(), 0};
  return slot;
}

void FrameProfiler::close_scope(std::size_t slot) {
  if (slot == kNoSlot) return;
  RUBBLE_ASSERT(in_frame_ && depth_ > 0, "profile scope closed after its frame ended");
  --depth_;
  if (slot == kDroppedSlot) return;
  ProfileFrame& f = writing_frame();
  auto* samples = const_cast<ProfileSample*>(f.samples);
  samples[slot].duration_ns = now_ns() - samples[slot].start_ns;
}

ProfileScope::ProfileScope(const char* name) : profiler_(t_current), slot_(kNoSlot) {
  if (profiler_ != nullptr) slot_ = profiler_->open_scope(name);
}

ProfileScope::~ProfileScope() {
  if (profiler_ != nullptr) profiler_->close_scope(slot_);
}

}  // namespace rubble
