#pragma once
// SessionPlan: what a perception session shows next and what each answer does. The conditions
// run in blocks, in a balanced Latin square order (Williams 1949) chosen by the participant
// number and session; each block interleaves the condition's two staircases (one starting
// long, one short) until both have stopped. About `catch_rate` of the trials are catch trials
// (no delay in either interval), which no staircase sees.
//
// Every random choice is a pure function of the seed and of counters the trial log holds, so a
// session rebuilt from its trials.csv continues exactly as it would have: which staircase and
// whether it is a catch trial depend on the number of completed trials (an excluded trial is
// shown again with the same parameters), the interval order on the trial index.

#include <cstdint>
#include <string>
#include <vector>

#include "perception/experiment.hpp"
#include "perception/staircase.hpp"

namespace rubble::perception {

struct TrialSpec {
  int trial_index = 0;         // every trial shown this session, excluded ones included
  int block = 0;               // position in this session's condition order
  int condition = 0;           // index into Experiment::conditions
  int staircase = 0;           // 0: the one starting long ("high"), 1: the one starting short ("low")
  bool is_catch = false;
  int delay_frames = 0;        // requested: 0 on a catch trial
  int target_interval = 1;     // the interval that refines late (1 or 2)
  std::uint64_t seed = 0;      // the seed this trial's choices came from
  bool rest_before = false;    // a rest break comes before this trial
};

struct TrialOutcome {
  bool excluded = false;       // shown again: the stimulus went over budget
  int response = 0;            // 1 or 2 (0 for excluded)
  bool correct = false;
};

const char* staircase_name(int staircase);  // "high", "low"

class SessionPlan {
 public:
  SessionPlan(const Experiment& experiment, const std::string& participant, int session, std::uint64_t seed);

  bool finished() const { return block_ >= static_cast<int>(order_.size()); }
  // The next trial; call record() with what happened before asking again.
  TrialSpec next() const;
  // What the answer did to its staircase (a default step for catch and excluded trials).
  StaircaseStep record(const TrialSpec& trial, const TrialOutcome& outcome);

  const std::vector<int>& condition_order() const { return order_; }
  int latin_square_row() const { return row_; }
  int completed() const { return completed_; }
  int trials_shown() const { return trial_index_; }
  int consecutive_exclusions() const { return consecutive_exclusions_; }
  // The staircases of condition `c`: [0] high, [1] low.
  const std::vector<Staircase>& staircases(int condition) const { return staircases_[static_cast<std::size_t>(condition)]; }
  bool operator==(const SessionPlan& other) const;

 private:
  const Experiment* experiment_;
  std::uint64_t seed_ = 0;
  std::vector<int> order_;
  int row_ = 0;
  std::vector<std::vector<Staircase>> staircases_;  // per condition
  int block_ = 0;
  int completed_ = 0;        // trials answered and not excluded
  int trial_index_ = 0;
  int consecutive_exclusions_ = 0;
  int since_rest_ = 0;
  bool rest_pending_ = false;
};

// The balanced Latin square order of `n` conditions for `row` (0-based; n rows when n is even,
// 2n when odd: the second n rows are the first n reversed), so that over a full set of rows
// each condition comes equally often in each position and after each other condition.
std::vector<int> latin_square_order(int n, int row);
int latin_square_rows(int n);
// The participant's number for counterbalancing: the digits an id ends with ("P07" -> 7), else
// a hash of the id.
std::uint64_t participant_number(const std::string& participant);

}  // namespace rubble::perception
