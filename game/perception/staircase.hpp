#pragma once
// Staircase: an adaptive up-down staircase on the rebuild delay in whole frames (Levitt 1971's
// transformed rule; 3-down/1-up converges on 79.4 % correct). Three correct answers in a row
// shorten the delay (harder), one wrong answer lengthens it. Steps are multiplicative: a factor
// of 2 until the second reversal, then sqrt(2); the value is kept exact and shown rounded to a
// whole frame. Catch trials never reach a staircase.

#include <cstdint>
#include <vector>

namespace rubble::perception {

struct StaircaseRules {
  double start = 30.0;          // frames
  double min_frames = 0.0;
  double max_frames = 60.0;
  int down = 3;                 // correct answers in a row for one step down
  int up = 1;                   // wrong answers in a row for one step up
  double initial_factor = 2.0;
  double final_factor = 1.41421356237309505;
  int factor_switch_reversals = 2;  // the final factor from this many reversals on
  int stop_reversals = 10;      // it stops once it has this many reversals...
  int min_trials = 40;          // ...and at least this many trials,
  int max_trials = 80;          // or at this many trials whatever the reversals
};

// What one answer did to a staircase.
struct StaircaseStep {
  double before = 0.0;     // the value the trial used (frames, exact)
  double after = 0.0;      // the value the next trial uses
  int direction = 0;       // -1 down, +1 up, 0 no step (inside a run)
  bool reversal = false;   // this step went the other way from the last step
};

class Staircase {
 public:
  explicit Staircase(const StaircaseRules& rules);

  // The delay the next trial shows, in whole frames.
  int requested_frames() const;
  double value() const { return value_; }
  StaircaseStep record(bool correct);
  bool finished() const;

  int trials() const { return trials_; }
  int reversals() const { return static_cast<int>(reversal_values_.size()); }
  const std::vector<double>& reversal_values() const { return reversal_values_; }
  double factor() const;
  const StaircaseRules& rules() const { return rules_; }
  // Equal state: value, runs, direction, trials, reversals (a resumed session must match).
  bool operator==(const Staircase& other) const;

 private:
  double step_down(double v) const;
  double step_up(double v) const;

  StaircaseRules rules_;
  double value_ = 0.0;
  int correct_run_ = 0;
  int wrong_run_ = 0;
  int last_direction_ = 0;
  int trials_ = 0;
  std::vector<double> reversal_values_;  // the value at each reversal (before its step)
};

}  // namespace rubble::perception
