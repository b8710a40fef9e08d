#include "perception/session_restore.hpp"

#include <cmath>

namespace rubble::perception {

Result<int> restore_session(SessionPlan& plan, const Experiment& experiment, const std::vector<TrialRow>& rows,
                            const std::string& participant, int session) {
  int applied = 0;
  for (const TrialRow& row : rows) {
    if (row.participant_id != participant || row.session_id != session) continue;
    const auto bad = [&](const char* what, auto expected, auto got) {
      return make_error("trials.csv trial ", row.trial_index, " of participant ", participant, " session ", session,
                        " does not follow from this experiment and seed (", what, ": expected ", expected, ", found ",
                        got, "); was it recorded with another experiment file or --seed?");
    };
    if (plan.finished()) return bad("trials", "none (the session had finished)", "more");
    const TrialSpec t = plan.next();
    const Condition& c = experiment.conditions[static_cast<std::size_t>(t.condition)];
    if (row.trial_index != t.trial_index) return bad("trial_index", t.trial_index, row.trial_index);
    if (row.condition_id != c.id) return bad("condition", c.id, row.condition_id);
    if (row.staircase_id != staircase_name(t.staircase)) return bad("staircase", staircase_name(t.staircase), row.staircase_id);
    if (row.is_catch != t.is_catch) return bad("is_catch", t.is_catch, row.is_catch);
    if (row.delay_frames_requested != t.delay_frames) return bad("delay_frames_requested", t.delay_frames, row.delay_frames_requested);
    if (row.target_interval != t.target_interval) return bad("target_interval", t.target_interval, row.target_interval);
    TrialOutcome o;
    o.excluded = !row.excluded_reason.empty();
    o.response = row.response;
    o.correct = row.correct;
    plan.record(t, o);
    ++applied;
  }
  return applied;
}

}  // namespace rubble::perception
