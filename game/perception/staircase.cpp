#include "perception/staircase.hpp"

#include <algorithm>
#include <cmath>

#include "rubble/core/assert.hpp"

namespace rubble::perception {

Staircase::Staircase(const StaircaseRules& rules) : rules_(rules), value_(rules.start) {
  RUBBLE_ASSERT(rules.min_frames >= 0.0 && rules.min_frames <= rules.start && rules.start <= rules.max_frames,
                "Staircase: start must lie within [min, max]");
  RUBBLE_ASSERT(rules.initial_factor > 1.0 && rules.final_factor > 1.0, "Staircase: step factors must exceed 1");
  RUBBLE_ASSERT(rules.down >= 1 && rules.up >= 1, "Staircase: runs of at least one answer");
}

int Staircase::requested_frames() const { return static_cast<int>(std::lround(value_)); }

double Staircase::factor() const {
  return reversals() >= rules_.factor_switch_reversals ? rules_.final_factor : rules_.initial_factor;
}

// Below one frame a multiplicative step would never reach zero: it goes to the bound.
double Staircase::step_down(double v) const {
  const double next = v / factor();
  return next < 1.0 ? rules_.min_frames : std::max(next, rules_.min_frames);
}

// From zero a multiplicative step would stay at zero: it goes to one frame.
double Staircase::step_up(double v) const { return std::min(std::max(v * factor(), 1.0), rules_.max_frames); }

StaircaseStep Staircase::record(bool correct) {
  StaircaseStep s;
  s.before = value_;
  ++trials_;
  if (correct) {
    wrong_run_ = 0;
    if (++correct_run_ >= rules_.down) s.direction = -1;
  } else {
    correct_run_ = 0;
    if (++wrong_run_ >= rules_.up) s.direction = +1;
  }
  if (s.direction != 0) {
    correct_run_ = wrong_run_ = 0;
    s.reversal = last_direction_ != 0 && s.direction != last_direction_;
    if (s.reversal) reversal_values_.push_back(value_);
    last_direction_ = s.direction;
    value_ = s.direction < 0 ? step_down(value_) : step_up(value_);
  }
  s.after = value_;
  return s;
}

bool Staircase::finished() const {
  if (trials_ >= rules_.max_trials) return true;
  return reversals() >= rules_.stop_reversals && trials_ >= rules_.min_trials;
}

bool Staircase::operator==(const Staircase& o) const {
  return value_ == o.value_ && correct_run_ == o.correct_run_ && wrong_run_ == o.wrong_run_ &&
         last_direction_ == o.last_direction_ && trials_ == o.trials_ && reversal_values_ == o.reversal_values_;
}

}  // namespace rubble::perception
