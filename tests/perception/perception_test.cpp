// The perception library's rules on their own: staircase steps, bounds and stop, the session
// plan's interleaving, catch rate and counterbalancing, the simulated observer, the trial log
// and resume checks, experiment files, and the refinement schedule the stimuli are drawn on.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "perception/experiment.hpp"
#include "runtime/refinement_schedule.hpp"
#include "perception/session_plan.hpp"
#include "perception/session_restore.hpp"
#include "perception/simulated_observer.hpp"
#include "perception/staircase.hpp"
#include "perception/trial_log.hpp"

namespace rubble::perception {
namespace {

TEST(Staircase, ThreeDownOneUpWithFactorTwoThenRootTwo) {
  Staircase s(StaircaseRules{});  // start 30
  EXPECT_EQ(s.requested_frames(), 30);
  EXPECT_EQ(s.record(true).direction, 0);
  EXPECT_EQ(s.record(true).direction, 0);
  StaircaseStep down = s.record(true);  // third correct in a row: down by 2
  EXPECT_EQ(down.direction, -1);
  EXPECT_DOUBLE_EQ(down.after, 15.0);
  StaircaseStep up = s.record(false);  // one wrong: up by 2, the first reversal
  EXPECT_EQ(up.direction, +1);
  EXPECT_TRUE(up.reversal);
  EXPECT_DOUBLE_EQ(up.after, 30.0);
  EXPECT_EQ(s.reversals(), 1);
  s.record(true);
  s.record(true);
  StaircaseStep second = s.record(true);  // the second reversal: from here on sqrt(2)
  EXPECT_TRUE(second.reversal);
  EXPECT_NEAR(second.after, 30.0 / std::sqrt(2.0), 1e-9);
  EXPECT_EQ(s.requested_frames(), 21);
  // A wrong answer inside a run of correct ones resets the run.
  s.record(true);
  s.record(true);
  StaircaseStep reset = s.record(false);
  EXPECT_EQ(reset.direction, +1);
}

TEST(Staircase, StaysWithinItsBoundsAndLeavesZero) {
  StaircaseRules r;
  r.start = 2.0;
  Staircase low(r);
  for (int i = 0; i < 12; ++i) low.record(true);  // always right: down to the bound, and stays
  EXPECT_EQ(low.requested_frames(), 0);
  EXPECT_GE(low.value(), 0.0);
  low.record(false);  // from zero, one step up goes to one frame
  EXPECT_EQ(low.requested_frames(), 1);
  r.start = 30.0;
  Staircase high(r);
  for (int i = 0; i < 10; ++i) high.record(false);
  EXPECT_DOUBLE_EQ(high.value(), 60.0);
}

TEST(Staircase, StopsAtTenReversalsAndFortyTrialsOrAtEighty) {
  Staircase alternating(StaircaseRules{});
  // Three right, one wrong, over and over: a reversal at every step.
  int trials = 0;
  while (!alternating.finished()) {
    alternating.record(trials % 4 != 3);
    ++trials;
  }
  EXPECT_EQ(trials, 40);  // ten reversals come before 40 trials; 40 decides
  EXPECT_GE(alternating.reversals(), 10);
  Staircase stuck(StaircaseRules{});
  trials = 0;
  while (!stuck.finished()) {
    stuck.record(false);  // no reversals ever: the cap decides
    ++trials;
  }
  EXPECT_EQ(trials, 80);
  EXPECT_EQ(stuck.reversals(), 0);
}

Experiment two_conditions() {
  Experiment e;
  e.name = "t";
  e.scene = "gallery";
  e.high.start = 30;
  e.low.start = 2;
  e.conditions = {Condition{"a"}, Condition{"b"}};
  return e;
}

TEST(SessionPlan, InterleavesBothStaircasesAndKeepsAboutTenPercentCatchTrials) {
  const Experiment e = two_conditions();
  SessionPlan plan(e, "P01", 1, 7);
  const SimulatedObserver observer({7.0, 3.0, 0.0, 3});
  int trials = 0, catches = 0;
  std::map<int, int> per_staircase;
  int longest_run = 0, run = 0, last = -1;
  while (!plan.finished()) {
    const TrialSpec t = plan.next();
    ++trials;
    catches += t.is_catch;
    if (t.is_catch) {
      EXPECT_EQ(t.delay_frames, 0);
    }
    EXPECT_TRUE(t.target_interval == 1 || t.target_interval == 2);
    if (t.block == 0) {
      ++per_staircase[t.staircase];
      run = t.staircase == last ? run + 1 : 1;
      longest_run = std::max(longest_run, run);
      last = t.staircase;
    }
    const bool right = observer.correct(t.seed, t.delay_frames);
    plan.record(t, {false, right ? t.target_interval : 3 - t.target_interval, right});
  }
  const double rate = static_cast<double>(catches) / trials;
  EXPECT_GT(rate, 0.05);
  EXPECT_LT(rate, 0.16);
  EXPECT_GE(per_staircase[0], 40);
  EXPECT_GE(per_staircase[1], 40);
  EXPECT_LT(longest_run, 15) << "the staircases are drawn at random, not run one after the other";
  for (int c = 0; c < 2; ++c)
    for (const Staircase& s : plan.staircases(c)) EXPECT_TRUE(s.finished());
}

TEST(SessionPlan, AnExcludedTrialIsShownAgainWithTheSameParameters) {
  const Experiment e = two_conditions();
  SessionPlan plan(e, "P02", 1, 9);
  const TrialSpec first = plan.next();
  plan.record(first, {true, 0, false});
  const TrialSpec again = plan.next();
  EXPECT_EQ(again.trial_index, first.trial_index + 1);
  EXPECT_EQ(again.condition, first.condition);
  EXPECT_EQ(again.staircase, first.staircase);
  EXPECT_EQ(again.is_catch, first.is_catch);
  EXPECT_EQ(again.delay_frames, first.delay_frames);
  EXPECT_EQ(again.seed, first.seed);
  EXPECT_EQ(plan.consecutive_exclusions(), 1);
}

TEST(SessionPlan, BalancedLatinSquareOrders) {
  // Four conditions: over four rows every condition is in every position once, and every
  // ordered pair of neighbours occurs once.
  std::set<std::pair<int, int>> pairs;
  for (int row = 0; row < 4; ++row) {
    const auto o = latin_square_order(4, row);
    for (int j = 0; j + 1 < 4; ++j) pairs.insert({o[static_cast<std::size_t>(j)], o[static_cast<std::size_t>(j) + 1]});
    for (int pos = 0; pos < 4; ++pos) {
      int count = 0;
      for (int r2 = 0; r2 < 4; ++r2) count += latin_square_order(4, r2)[static_cast<std::size_t>(pos)] == o[static_cast<std::size_t>(pos)];
      EXPECT_EQ(count, 1);
    }
  }
  EXPECT_EQ(pairs.size(), 12u);
  EXPECT_EQ(latin_square_rows(5), 10);
  EXPECT_EQ(participant_number("P07"), 7u);
  SessionPlan p7(two_conditions(), "P07", 1, 1), p8(two_conditions(), "P08", 1, 1);
  EXPECT_NE(p7.condition_order(), p8.condition_order());
}

TEST(SimulatedObserver, FollowsItsWeibullAndGuessesOnCatchTrials) {
  const ObserverParams p{7.0, 3.0, 0.0, 1};
  EXPECT_DOUBLE_EQ(p_correct(p, 0.0), 0.5);
  EXPECT_NEAR(p_correct(p, 7.0), 0.75, 1e-12);
  EXPECT_NEAR(p_correct({7.0, 3.0, 0.04, 1}, 1000.0), 0.98, 1e-9);
  const SimulatedObserver o(p);
  int right_at_t = 0, right_at_0 = 0;
  for (std::uint64_t s = 0; s < 4000; ++s) {
    right_at_t += o.correct(s, 7.0);
    right_at_0 += o.correct(s, 0.0);
  }
  EXPECT_NEAR(right_at_t / 4000.0, 0.75, 0.03);
  EXPECT_NEAR(right_at_0 / 4000.0, 0.5, 0.03);
}

TEST(SimulatedObserver, ParsesItsOptionAndRefusesBadValues) {
  auto p = parse_observer("threshold=7,slope=3,lapse=0.02,seed=5");
  ASSERT_TRUE(p) << p.error().message;
  EXPECT_EQ(p.value().seed, 5u);
  for (const char* bad : {"threshold=nan,slope=3,lapse=0", "threshold=7,slope=3", "threshold=7,slope=3,lapse=2",
                          "threshold=7,slope=3,lapse=0,colour=red", "threshold=7x,slope=3,lapse=0", "threshold=-1,slope=3,lapse=0",
                          "threshold=7,slope=3,lapse=0,seed=-4", ""}) {
    auto r = parse_observer(bad);
    EXPECT_FALSE(r) << bad;
    if (!r) {
      EXPECT_NE(r.error().message.find("--simulate-observer"), std::string::npos) << r.error().message;
    }
  }
}

TEST(TrialLog, RowsRoundTripAndACutOffLastLineIsDropped) {
  const auto dir = std::filesystem::temp_directory_path() / ("rubble_trial_log_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto csv = dir / "trials.csv";
  TrialRow row;
  row.participant_id = "P01";
  row.condition_id = "a";
  row.staircase_id = "high";
  row.seed = 18446744073709551615ull;
  row.delay_frames_requested = 12;
  row.step_frames = -6.0;
  row.excluded_reason = "over budget: a 31.0 ms frame (limit 20.0 ms)";
  {
    auto log = TrialLog::open(csv);
    ASSERT_TRUE(log) << log.error().message;
    ASSERT_TRUE(log.value().append(row));
    row.trial_index = 1;
    row.excluded_reason.clear();
    ASSERT_TRUE(log.value().append(row));
  }
  {
    std::ofstream cut(csv, std::ios::app);
    cut << "P01,1,2,a,hi";  // a kill in the middle of a write
  }
  auto file = read_trial_file(csv);
  ASSERT_TRUE(file) << file.error().message;
  ASSERT_EQ(file.value().rows.size(), 2u);
  EXPECT_TRUE(file.value().dropped_partial);
  EXPECT_EQ(file.value().rows[0].seed, row.seed);
  EXPECT_EQ(file.value().rows[0].excluded_reason, "over budget: a 31.0 ms frame (limit 20.0 ms)");
  EXPECT_DOUBLE_EQ(file.value().rows[1].step_frames, -6.0);
  // Reopened at the end of the last complete line, the next row follows it directly.
  {
    auto log = TrialLog::open(csv, file.value().complete_bytes);
    ASSERT_TRUE(log);
    row.trial_index = 2;
    ASSERT_TRUE(log.value().append(row));
  }
  auto again = read_trial_file(csv);
  ASSERT_TRUE(again);
  EXPECT_EQ(again.value().rows.size(), 3u);
  EXPECT_FALSE(again.value().dropped_partial);
  std::filesystem::remove_all(dir);
}

TEST(SessionRestore, RefusesALogFromAnotherSeed) {
  const Experiment e = two_conditions();
  SessionPlan a(e, "P03", 1, 1);
  std::vector<TrialRow> rows;
  for (int i = 0; i < 5; ++i) {
    const TrialSpec t = a.next();
    TrialRow r;
    r.participant_id = "P03";
    r.trial_index = t.trial_index;
    r.condition_id = e.conditions[static_cast<std::size_t>(t.condition)].id;
    r.staircase_id = staircase_name(t.staircase);
    r.is_catch = t.is_catch;
    r.delay_frames_requested = t.delay_frames;
    r.target_interval = t.target_interval;
    r.response = t.target_interval;
    r.correct = true;
    rows.push_back(r);
    a.record(t, {false, t.target_interval, true});
  }
  SessionPlan same(e, "P03", 1, 1);
  auto ok = restore_session(same, e, rows, "P03", 1);
  ASSERT_TRUE(ok) << ok.error().message;
  EXPECT_EQ(ok.value(), 5);
  EXPECT_TRUE(same == a);
  SessionPlan other(e, "P03", 1, 2);
  auto refused = restore_session(other, e, rows, "P03", 1);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("does not follow from this experiment and seed"), std::string::npos);
}

TEST(Experiment, ShippedRefinementExperimentParses) {
  auto e = load_experiment(std::filesystem::path(RUBBLE_SOURCE_DIR) / "assets/experiments/refinement.json");
  ASSERT_TRUE(e) << e.error().message;
  EXPECT_EQ(e.value().conditions.size(), 5u);
  EXPECT_EQ(e.value().high.start, 30.0);
  EXPECT_EQ(e.value().low.start, 2.0);
  EXPECT_EQ(e.value().interval_frames(), 20 + 60 + 12);
}

TEST(Experiment, ErrorsNameTheJsonPath) {
  const std::string base = R"({"name":"x","scene":"gallery","event":{"clip":{"object":"deer"}},"conditions":[)";
  const std::pair<std::string, std::string> cases[] = {
      {base + R"({"id":"a","levels":1}]})", "conditions[0].levels"},
      {base + R"({"id":"a","presentation":"fade"}]})", "conditions[0].presentation"},
      {base + R"({"id":"a"},{"id":"a"}]})", "conditions[1].id"},
      {base + R"({"id":"a","speed":3}]})", "conditions[0].speed"},
      {base + R"(]})", "conditions"},
      {R"({"name":"x","scene":"gallery","event":{"clip":{"object":"deer","axis":"w"}},"conditions":[{"id":"a"}]})", "event.clip.axis"},
      {R"({"name":"x","scene":"gallery","event":{"clip":{"object":"deer"}},"staircase":{"start_high_frames":99},"conditions":[{"id":"a"}]})", "staircase"},
  };
  for (const auto& [text, path] : cases) {
    auto e = parse_experiment(text, "test.json");
    ASSERT_FALSE(e) << text;
    EXPECT_NE(e.error().message.find(path), std::string::npos) << e.error().message;
  }
}

}  // namespace
}  // namespace rubble::perception

namespace rubble::perception {
namespace {

TEST(RefinementSchedule, PopShowsEachCoarseLevelInTurnAndFullDetailAtFrameD) {
  const runtime::RefinementSchedule s{6, 3, false};
  EXPECT_EQ(s.at(0, 7).level, 5);
  EXPECT_EQ(s.at(2, 7).level, 5);
  EXPECT_EQ(s.at(3, 7).level, 6);
  EXPECT_EQ(s.at(5, 7).level, 6);
  EXPECT_TRUE(s.at(5, 7).coarse);
  EXPECT_TRUE(s.at(6, 7).full());
  EXPECT_EQ(s.at(6, 7).level, 7);
  int coarse = 0;
  for (int k = 0; k < 100; ++k) coarse += s.at(k, 7).coarse;
  EXPECT_EQ(coarse, 6) << "exactly D frames below full detail";
  EXPECT_TRUE((runtime::RefinementSchedule{0, 3, false}.at(0, 7).full()));
  // A single-frame delay with five levels still shows only coarse levels before frame 1.
  EXPECT_EQ((runtime::RefinementSchedule{1, 5, false}.at(0, 7).level), 3);
}

TEST(RefinementSchedule, BlendCrossFadesIntoTheNextLevel) {
  const runtime::RefinementSchedule s{4, 3, true};
  const runtime::DrawnLevels d = s.at(1, 7);  // halfway from level 5 to level 6
  EXPECT_EQ(d.level, 5);
  EXPECT_EQ(d.next, 6);
  EXPECT_FLOAT_EQ(d.weight_next, 0.5f);
  const runtime::DrawnLevels e = s.at(3, 7);
  EXPECT_EQ(e.level, 6);
  EXPECT_EQ(e.next, 7);
  EXPECT_FLOAT_EQ(e.weight_next, 0.5f);
  EXPECT_TRUE(s.at(4, 7).full());
}

}  // namespace
}  // namespace rubble::perception
