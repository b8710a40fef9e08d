#pragma once
// Rebuilding a session from its trials.csv (--resume): each row of the session is checked
// against what the plan gives for that trial (condition, staircase, catch, delay), so a log
// from another experiment, seed or participant is refused instead of silently continued, and
// then its answer is recorded. The plan then stands where the killed session stood.

#include <vector>

#include "rubble/core/result.hpp"
#include "perception/session_plan.hpp"
#include "perception/trial_log.hpp"

namespace rubble::perception {

// The rows of this participant and session, in order; returns how many were applied.
Result<int> restore_session(SessionPlan& plan, const Experiment& experiment, const std::vector<TrialRow>& rows,
                            const std::string& participant, int session);

}  // namespace rubble::perception
