#pragma once
// FixedStepLoop: turns variable frame times into a whole number of fixed simulation steps
// (60 Hz by default). One long frame cannot spiral: at most max_steps_per_frame steps run, and
// what does not fit is either dropped (the game slows down for that frame, explicitly counted)
// or carried as debt and caught up over the next frames, never more than the cap per frame.

#include <cstdint>

namespace rubble {

enum class OverrunPolicy : std::uint8_t {
  DropTime,  // time beyond the cap is discarded and counted in dropped_seconds
  CatchUp,   // time beyond the cap is kept (up to max_debt_seconds) and run on later frames
};

struct FixedStepSettings {
  double step_seconds = 1.0 / 60.0;
  int max_steps_per_frame = 4;
  OverrunPolicy policy = OverrunPolicy::DropTime;
  double max_debt_seconds = 0.25;  // CatchUp: debt beyond this is dropped after all
};

// What one frame gets.
struct FrameSteps {
  int steps = 0;               // fixed steps to run now
  double dropped_seconds = 0;  // time thrown away this frame
  double alpha = 0;            // leftover / step, for interpolating the render
  bool capped = false;         // the cap was hit this frame
};

class FixedStepLoop {
 public:
  explicit FixedStepLoop(const FixedStepSettings& settings = {});

  // Adds a frame's elapsed real time (negative or non-finite counts as 0) and says how many
  // fixed steps to run.
  FrameSteps advance(double frame_seconds);

  const FixedStepSettings& settings() const { return settings_; }
  std::uint64_t total_steps() const { return total_steps_; }
  double total_dropped_seconds() const { return total_dropped_; }
  double pending_seconds() const { return accumulator_; }

 private:
  FixedStepSettings settings_;
  double accumulator_ = 0.0;
  std::uint64_t total_steps_ = 0;
  double total_dropped_ = 0.0;
};

}  // namespace rubble
