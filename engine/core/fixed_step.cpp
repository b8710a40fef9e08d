#include "rubble/core/fixed_step.hpp"

#include <algorithm>
#include <cmath>

#include "rubble/core/assert.hpp"

namespace rubble {

FixedStepLoop::FixedStepLoop(const FixedStepSettings& settings) : settings_(settings) {
  RUBBLE_ASSERT(settings.step_seconds > 0.0 && settings.max_steps_per_frame >= 1,
                "FixedStepLoop needs a positive step and a cap of at least one step");
}

FrameSteps FixedStepLoop::advance(double frame_seconds) {
  FrameSteps out;
  if (std::isfinite(frame_seconds) && frame_seconds > 0.0) accumulator_ += frame_seconds;
  const double step = settings_.step_seconds;
  // A hair of tolerance so 1/60 s frames give exactly one step despite rounding.
  const double eps = step * 1e-9;
  auto whole_steps = [&] { return static_cast<long long>((accumulator_ + eps) / step); };
  long long due = whole_steps();
  if (due > settings_.max_steps_per_frame) {
    out.capped = true;
    due = settings_.max_steps_per_frame;
  }
  out.steps = static_cast<int>(due);
  accumulator_ = std::max(0.0, accumulator_ - static_cast<double>(due) * step);
  if (out.capped) {
    const double keep = settings_.policy == OverrunPolicy::CatchUp
                            ? std::min(accumulator_, settings_.max_debt_seconds)
                            : std::fmod(accumulator_, step);  // only the sub-step remainder
    out.dropped_seconds = accumulator_ - keep;
    accumulator_ = keep;
  }
  total_dropped_ += out.dropped_seconds;
  total_steps_ += static_cast<std::uint64_t>(out.steps);
  out.alpha = std::min(1.0, accumulator_ / step);
  return out;
}

}  // namespace rubble
