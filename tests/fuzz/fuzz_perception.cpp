// Fuzzes the perception parsers: experiment files, trials.csv lines (read back on --resume) and
// the --simulate-observer option. Any bytes give a value or an Error, never a crash; an
// experiment that parses is then planned for a few hundred trials (its rules must hold).
#include <cstdint>
#include <string>
#include <string_view>

#include "perception/experiment.hpp"
#include "perception/session_plan.hpp"
#include "perception/simulated_observer.hpp"
#include "perception/trial_log.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rubble::perception;
  const std::string text(reinterpret_cast<const char*>(data), size);
  (void)parse_csv_line(text, 2);
  (void)parse_observer(text);
  auto e = parse_experiment(text, "fuzz.json");
  if (!e) return 0;
  SessionPlan plan(e.value(), "P01", 1, 1);
  for (int i = 0; i < 300 && !plan.finished(); ++i) {
    const TrialSpec t = plan.next();
    plan.record(t, {i % 7 == 6, t.target_interval, (i % 5) != 0});
  }
  return 0;
}
