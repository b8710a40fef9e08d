#include "perception/session_plan.hpp"

#include <algorithm>
#include <array>
#include <cctype>

#include "rubble/core/assert.hpp"
#include "rubble/core/hash.hpp"
#include "rubble/core/rng.hpp"

namespace rubble::perception {
namespace {

std::uint64_t mix(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  const std::array<std::uint64_t, 3> v{seed, a, b};
  return hash_bytes(v.data(), sizeof(v), 0x5045524345495645ull);  // "PERCEIVE"
}

constexpr std::uint64_t kSpecStream = 1, kOrderStream = 2;

}  // namespace

const char* staircase_name(int staircase) { return staircase == 0 ? "high" : "low"; }

int latin_square_rows(int n) { return n % 2 == 0 ? n : 2 * n; }

std::vector<int> latin_square_order(int n, int row) {
  RUBBLE_ASSERT(n >= 1, "latin_square_order needs at least one condition");
  const int r = row % latin_square_rows(n);
  std::vector<int> out(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const int k = j % 2 == 0 ? j / 2 : n - (j + 1) / 2;
    out[static_cast<std::size_t>(j)] = ((r % n) + k) % n;
  }
  if (r >= n) std::reverse(out.begin(), out.end());
  return out;
}

std::uint64_t participant_number(const std::string& participant) {
  std::size_t i = participant.size();
  while (i > 0 && std::isdigit(static_cast<unsigned char>(participant[i - 1]))) --i;
  const std::string digits = participant.substr(i);
  if (!digits.empty() && digits.size() <= 18) return std::stoull(digits);
  return hash_bytes(participant.data(), participant.size());
}

SessionPlan::SessionPlan(const Experiment& experiment, const std::string& participant, int session, std::uint64_t seed)
    : experiment_(&experiment) {
  const int n = static_cast<int>(experiment.conditions.size());
  RUBBLE_ASSERT(n >= 1, "SessionPlan needs an experiment with conditions");
  row_ = static_cast<int>((participant_number(participant) + static_cast<std::uint64_t>(session - 1)) %
                          static_cast<std::uint64_t>(latin_square_rows(n)));
  order_ = latin_square_order(n, row_);
  const std::uint64_t who = hash_bytes(participant.data(), participant.size());
  seed_ = mix(seed, who, static_cast<std::uint64_t>(session));
  for (int c = 0; c < n; ++c) staircases_.push_back({Staircase(experiment.high), Staircase(experiment.low)});
}

TrialSpec SessionPlan::next() const {
  RUBBLE_ASSERT(!finished(), "SessionPlan::next after the session finished");
  TrialSpec t;
  t.trial_index = trial_index_;
  t.block = block_;
  t.condition = order_[static_cast<std::size_t>(block_)];
  t.seed = mix(seed_, kSpecStream, static_cast<std::uint64_t>(completed_));
  Rng spec(t.seed);
  t.is_catch = spec.next_double() < experiment_->catch_rate;
  const std::vector<Staircase>& s = staircases_[static_cast<std::size_t>(t.condition)];
  if (s[0].finished())
    t.staircase = 1;
  else if (s[1].finished())
    t.staircase = 0;
  else
    t.staircase = static_cast<int>(spec.uniform_int(0, 1));
  t.delay_frames = t.is_catch ? 0 : s[static_cast<std::size_t>(t.staircase)].requested_frames();
  Rng order(mix(seed_, kOrderStream, static_cast<std::uint64_t>(trial_index_)));
  t.target_interval = static_cast<int>(order.uniform_int(1, 2));
  t.rest_before = rest_pending_;
  return t;
}

StaircaseStep SessionPlan::record(const TrialSpec& trial, const TrialOutcome& outcome) {
  RUBBLE_ASSERT(trial.trial_index == trial_index_, "SessionPlan::record: not the trial next() gave");
  ++trial_index_;
  rest_pending_ = false;
  StaircaseStep step;
  if (outcome.excluded) {
    ++consecutive_exclusions_;
    return step;
  }
  consecutive_exclusions_ = 0;
  ++completed_;
  Staircase& s = staircases_[static_cast<std::size_t>(trial.condition)][static_cast<std::size_t>(trial.staircase)];
  if (!trial.is_catch) {
    step = s.record(outcome.correct);
  } else {
    step.before = step.after = s.value();
  }
  const std::vector<Staircase>& both = staircases_[static_cast<std::size_t>(trial.condition)];
  const int rest_every = experiment_->rest_every;
  if (rest_every > 0 && ++since_rest_ >= rest_every) {
    since_rest_ = 0;
    rest_pending_ = true;
  }
  if (both[0].finished() && both[1].finished()) {
    ++block_;
    // A rest between blocks too (none after the last).
    if (!finished()) {
      rest_pending_ = true;
      since_rest_ = 0;
    }
  }
  return step;
}

bool SessionPlan::operator==(const SessionPlan& o) const {
  return seed_ == o.seed_ && order_ == o.order_ && staircases_ == o.staircases_ && block_ == o.block_ &&
         completed_ == o.completed_;
}

}  // namespace rubble::perception
