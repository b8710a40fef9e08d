#pragma once
// SimulatedObserver: answers trials without a person. At a delay of D frames it is correct
// with probability 0.5 + (0.5 - lapse/2) * (1 - 2^(-(D/threshold)^slope)): a Weibull
// psychometric function with a guess rate of 0.5, through 75 % correct at D = threshold when
// lapse = 0. At D = 0 (catch trials) it guesses. Its draws are keyed by the trial's seed, so an
// answer does not depend on the timing of the machine or on how often a trial was repeated.

#include <cstdint>
#include <string_view>

#include "rubble/core/result.hpp"

namespace rubble::perception {

struct ObserverParams {
  double threshold = 7.0;   // frames
  double slope = 3.0;
  double lapse = 0.0;
  std::uint64_t seed = 1;
};

// "threshold=T,slope=B,lapse=L[,seed=S]": every number finite, threshold > 0, slope > 0,
// lapse in [0, 1]; each key at most once.
Result<ObserverParams> parse_observer(std::string_view text);

double p_correct(const ObserverParams& p, double delay_frames);

class SimulatedObserver {
 public:
  explicit SimulatedObserver(const ObserverParams& params) : params_(params) {}
  // Whether it answers a trial correctly: `trial_seed` identifies the trial (TrialSpec::seed).
  bool correct(std::uint64_t trial_seed, double delay_frames_shown) const;
  const ObserverParams& params() const { return params_; }

 private:
  ObserverParams params_;
};

}  // namespace rubble::perception
