// `rubble perceive`: a perception-test session (docs/perception.md). Each trial shows the
// experiment's deformation twice, once refined at once and once over D frames, and asks which
// interval refined late; two staircases per condition home in on the delay people notice.
// Every trial is a synced row of DIR/trials.csv before the next begins; --resume rebuilds the
// staircases from it. With --simulate-observer a model observer answers (--headless: no window,
// no waiting).

#include <chrono>
#include <cstdio>
#include <ctime>
#include <deque>
#include <limits>
#include <sstream>

#include <SDL.h>
#include <nlohmann/json.hpp>

#include "modes/commands.hpp"
#include "cli/interrupt.hpp"
#include "perception/experiment.hpp"
#include "runtime/json_file.hpp"
#include "cli/options.hpp"
#include "modes/perceive_screens.hpp"
#include "modes/perceive_stimulus.hpp"
#include "modes/play_command.hpp"
#include "rubble/core/file.hpp"
#include "rubble/core/log.hpp"
#include "rubble/voxel/json_parse.hpp"
#include "scenes/scene.hpp"
#include "perception/session_plan.hpp"
#include "perception/session_restore.hpp"
#include "perception/simulated_observer.hpp"
#include "perception/trial_log.hpp"

namespace rubble::modes {
namespace {

using namespace rubble::perception;

struct PerceiveOptions {
  std::string experiment = "refinement";
  std::string participant;
  int session = 1;
  std::string out;
  bool resume = false;
  std::string observer;
  bool headless = false;
  std::string seed;                 // empty: the experiment's
  double viewing_distance_cm = 0.0; // as measured by the researcher (0: not given)
  std::string size = "800x600";
  std::string data_dir;
  int threads = 0;
  std::string screenshots;
  std::string keys;
  int max_trials = -1;
};

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

bool pseudonymous(const std::string& id) {
  if (id.empty() || id.size() > 32) return false;
  for (const char c : id)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') return false;
  return true;
}

std::string observer_label(const std::optional<ObserverParams>& o) {
  if (!o) return "person";
  char buf[128];
  std::snprintf(buf, sizeof buf, "sim threshold=%g slope=%g lapse=%g seed=%llu", o->threshold, o->slope, o->lapse,
                static_cast<unsigned long long>(o->seed));
  return buf;
}

// session.json: one entry per run of the session (a resumed session adds one). Read and
// checked once, before any file of the session is made; the run's entry is then written into
// this document (the folder lock keeps every other rubble process out meanwhile).
Result<nlohmann::json> read_session_json(const std::filesystem::path& path) {
  nlohmann::json doc = {{"rubble_perception_sessions", 1}, {"runs", nlohmann::json::array()}};
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(path, ec))) return doc;
  const auto refuse = [&] {
    return make_error(path.string(), ": exists but is not a Rubble session file; move it away (nothing was written)");
  };
  if (!std::filesystem::is_regular_file(std::filesystem::symlink_status(path, ec))) return refuse();
  auto text = read_file_text(path, 16u << 20);
  if (!text) return refuse();
  auto parsed = voxel::parse_json_text(text.value(), path.string());
  if (!parsed || !parsed.value().is_object() || !parsed.value().contains("runs") || !parsed.value()["runs"].is_array())
    return refuse();
  for (const auto& r : parsed.value()["runs"])
    if (!r.is_object()) return refuse();
  return std::move(parsed).value();
}

Result<void> write_session_json(const std::filesystem::path& path, nlohmann::json& doc, const nlohmann::json& run) {
  nlohmann::json& runs = doc["runs"];
  bool replaced = false;
  for (auto& r : runs)
    if (r.value("run_id", "") == run["run_id"]) {
      r = run;
      replaced = true;
    }
  if (!replaced) runs.push_back(run);
  return runtime::write_json_file(path, doc);
}

int fail(const std::string& message) {
  log_error("rubble perceive: ", message);
  return 1;
}

// What the options name, each checked: the observer, the experiment, the seed, the size.
struct SessionInputs {
  std::optional<ObserverParams> observer;
  Experiment experiment;
  std::uint64_t seed = 0;
  glm::ivec2 size{0};
};

Result<SessionInputs> check_inputs(const PerceiveOptions& o) {
  if (!pseudonymous(o.participant))
    return make_error("--participant must be a pseudonymous code of 1 to 32 letters, digits, '-' or '_' (such as P07), "
                      "never a name or an e-mail address; got '" + o.participant + "'");
  SessionInputs in;
  if (!o.observer.empty()) {
    RUBBLE_TRY(in.observer, parse_observer(o.observer));
  }
  if (o.headless && !in.observer) return make_error("--headless needs --simulate-observer: a person needs a window to answer");
  if (!o.headless && !display_available())
    return make_error("no display to open the session's window on (set DISPLAY, use xvfb-run, or run a simulated "
                      "observer with --headless)");
  RUBBLE_TRY(const std::filesystem::path experiment_file, find_experiment(o.experiment));
  RUBBLE_TRY(in.experiment, load_experiment(experiment_file));
  // --seed was checked by its validator.
  in.seed = o.seed.empty() ? in.experiment.seed : cli::parse_unsigned(o.seed).value_or(in.experiment.seed);
  RUBBLE_TRY(in.size, cli::parse_size(o.size));
  return in;
}

// The session's folder, locked (one process at a time), and its two files' paths; session.json
// read and checked.
struct SessionFolder {
  FolderLock lock;
  std::filesystem::path dir, csv, session_json;
  nlohmann::json sessions;
};

Result<SessionFolder> open_session_folder(const PerceiveOptions& o) {
  const std::filesystem::path dir(o.out);
  std::error_code ec;
  if (o.resume && !std::filesystem::is_directory(dir, ec))
    return make_error("--resume: " + dir.string() + " does not exist, so there is no session to resume; leave --resume "
                      "out to start it, or check --out");
  std::filesystem::create_directories(dir, ec);
  if (ec) return make_error("cannot make " + dir.string() + ": " + ec.message());
  RUBBLE_TRY(FolderLock lock, FolderLock::acquire(dir, "a perception session"));
  SessionFolder f{std::move(lock), dir, dir / "trials.csv", dir / "session.json", {}};
  if (std::filesystem::is_symlink(f.csv, ec) || std::filesystem::is_symlink(f.session_json, ec))
    return make_error(dir.string() + ": trials.csv or session.json is a symbolic link; a session writes only its own "
                      "files (nothing was written)");
  RUBBLE_TRY(f.sessions, read_session_json(f.session_json));
  return f;
}

// This session's rows of trials.csv replayed into the plan (none when the file is new); a
// session with rows needs --resume, --resume a session with rows.
struct RestoredTrials {
  std::optional<std::uint64_t> cut;  // where a cut-off last line starts, to be dropped
  int restored = 0;
};

Result<RestoredTrials> restore_trials(const PerceiveOptions& o, const Experiment& e, const SessionFolder& f,
                                      SessionPlan& plan) {
  RestoredTrials rt;
  const std::filesystem::path& csv = f.csv;
  std::error_code ec;
  int mine = 0, others = 0;
  if (std::filesystem::exists(csv, ec)) {
    RUBBLE_TRY(const TrialFile file, read_trial_file(csv));
    for (const TrialRow& r : file.rows) (r.participant_id == o.participant && r.session_id == o.session ? mine : others)++;
    if (mine > 0 && !o.resume)
      return make_error(csv.string() + " already holds " + std::to_string(mine) + " trials of participant " +
                        o.participant + " session " + std::to_string(o.session) +
                        ": pass --resume to continue it, or another --session");
    if (file.dropped_partial) {
      std::printf("perceive: %s ended in a cut-off line (a trial that never finished); it is dropped\n", csv.c_str());
      rt.cut = file.complete_bytes;
    }
    RUBBLE_TRY(rt.restored, restore_session(plan, e, file.rows, o.participant, o.session));
  }
  if (o.resume && !std::filesystem::exists(csv, ec))
    return make_error("--resume: " + f.dir.string() + " holds no trials.csv, so there is nothing to resume; check --out, "
                      "or leave --resume out to start the session (nothing was written)");
  if (o.resume && mine == 0)
    return make_error("--resume: " + csv.string() + " holds no trials of participant " + o.participant + " session " +
                      std::to_string(o.session) +
                      (others > 0 ? " (only " + std::to_string(others) + " of other participants or sessions)" : "") +
                      ", so there is nothing to resume; check --participant, --session and --out, or leave --resume "
                      "out to start it (nothing was written)");
  return rt;
}

// Rendering: a window for a person (fed the --keys script); headless only when pictures were
// asked for.
Result<PerceiveScreens> open_screens(const PerceiveOptions& o, glm::ivec2 size) {
  std::deque<std::string> keys;
  std::stringstream ks(o.keys);
  for (std::string k; std::getline(ks, k, ',');)
    if (!k.empty()) keys.push_back(k);
  if (!o.headless) return PerceiveScreens::create_window(size.x, size.y, keys, o.screenshots);
  PerceiveScreens screens = PerceiveScreens::headless();
  if (!o.screenshots.empty()) {
    render::GlContextSettings gs;
    gs.width = size.x;
    gs.height = size.y;
    SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");  // Ctrl-C is ours (interrupt.hpp), not SDL's
    RUBBLE_TRY(screens.renderer(), runtime::Renderer::create(gs));
  }
  return screens;
}

// This run's entry in session.json, as it starts.
nlohmann::json run_entry(const PerceiveOptions& o, const SessionInputs& in, PerceiveScreens& screens,
                         const SessionPlan& plan, int restored) {
  const Experiment& e = in.experiment;
  nlohmann::json run = {{"run_id", unique_run_id()},
                        {"resumed", o.resume},
                        {"participant_id", o.participant},
                        {"session_id", o.session},
                        {"build", "rubble 0.1.0 (" __DATE__ ")"},
                        {"experiment", {{"name", e.name}, {"file", e.source.string()}}},
                        {"seed", in.seed},
                        {"observer", observer_label(in.observer)},
                        {"viewing_distance_cm", o.viewing_distance_cm > 0 ? nlohmann::json(o.viewing_distance_cm) : nlohmann::json()},
                        {"display", {{"window", screens.windowed()},
                                     {"width", in.size.x},
                                     {"height", in.size.y},
                                     {"refresh_hz", screens.refresh_hz() > 0 ? nlohmann::json(screens.refresh_hz()) : nlohmann::json()},
                                     {"gl_renderer", screens.renderer() ? screens.renderer()->context().renderer() : std::string()}}},
                        {"latin_square_row", plan.latin_square_row()},
                        {"condition_order", nlohmann::json::array()},
                        {"resumed_after_trials", restored},
                        {"started_utc", utc_now()},
                        {"ended_utc", nullptr},
                        {"end", "running"}};
  for (const int c : plan.condition_order()) run["condition_order"].push_back(e.conditions[static_cast<std::size_t>(c)].id);
  return run;
}

// How one trial's showing ended: both intervals played, the participant stopped, or an error.
enum class Shown { Both, Stopped };

// Plays the trial's two intervals into results[0..1], the late one `delay_frames` slow. The
// first trial's late interval, a few frames into its refinement, is kept as a picture.
Result<Shown> play_intervals(const Experiment& e, const TrialSpec& t, const Condition& c, const StimulusPlayer& player,
                             PerceiveScreens& screens, bool& kept_interval, IntervalResult (&results)[2]) {
  for (int i = 0; i < 2; ++i) {
    const int delay = t.target_interval == i + 1 ? t.delay_frames : 0;
    Result<std::unique_ptr<runtime::Game>> game = make_error("not loaded");
    const bool go = screens.fixation(e.fixation_ms, [&] { game = player.prepare(c, delay, std::move(screens.renderer())); },
                                     t.trial_index == 0 && i == 0 ? "fixation.png" : nullptr);
    if (!game) return game.error();
    if (!go) {
      screens.renderer() = game.value()->release_renderer();
      return Shown::Stopped;
    }
    runtime::Game& g = *game.value();
    const auto present = [&] { return screens.present_game_frame(g); };
    const auto on_frame = [&](runtime::Game& played, int f) {
      if (!kept_interval && delay == t.delay_frames && f == e.lead_frames + delay / 3) {
        screens.keep_game_frame(played, "interval.png");
        kept_interval = true;
      }
    };
    RUBBLE_TRY(results[i], player.play(g, c, screens.renderer(), screens.windowed() ? StimulusPlayer::Present(present)
                                                                                   : StimulusPlayer::Present(), on_frame));
    if (screens.stop_requested()) return Shown::Stopped;
  }
  return Shown::Both;
}

// Why a trial is excluded (empty: it counts). Only what a person watches can hitch: headless
// frames are timed and kept, never excluded.
std::string exclusion_reason(const Experiment& e, const TrialSpec& t, bool windowed, const IntervalResult& late,
                             const IntervalResult& prompt, double max_ms) {
  if (windowed && max_ms > e.max_frame_ms) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "over budget: a %.1f ms frame (limit %.1f ms)", max_ms, e.max_frame_ms);
    return buf;
  }
  if (prompt.refining_frames != 0 || late.refining_frames != t.delay_frames)
    return "delay shown differs from the one asked for";
  return {};
}

// What one trial's row of trials.csv holds besides its staircase step and answer.
struct TrialRecord {
  const TrialSpec& t;
  const Condition& c;
  const IntervalResult& late;
  Answer answer;
  bool correct = false;
  double max_ms = 0.0;
  std::string excluded;
  StaircaseStep step;
  double value_before = 0.0;
};

TrialRow trial_row(const PerceiveOptions& o, const std::optional<ObserverParams>& observer, const StimulusPlayer& player,
                   const TrialRecord& r) {
  TrialRow row;
  row.participant_id = o.participant;
  row.session_id = o.session;
  row.trial_index = r.t.trial_index;
  row.condition_id = r.c.id;
  row.staircase_id = staircase_name(r.t.staircase);
  row.is_catch = r.t.is_catch;
  row.seed = r.t.seed;
  row.scene = player.scene().name;
  row.delay_frames_requested = r.t.delay_frames;
  row.delay_frames_shown = r.late.refining_frames;
  row.target_interval = r.t.target_interval;
  row.response = r.answer.interval;
  row.correct = r.correct;
  row.rt_ms = r.answer.rt_ms;
  row.max_frame_ms_in_stimulus = r.max_ms;
  row.excluded_reason = r.excluded;
  row.reversal = r.step.reversal;
  row.step_frames = r.step.after - r.step.before;
  row.staircase_value = r.value_before;
  row.block = r.t.block;
  row.presentation = std::string(presentation_name(r.c.presentation));
  row.levels = r.c.levels;
  row.observer = observer_label(observer);
  row.time_utc = utc_now();
  return row;
}

void print_staircase_ends(const Experiment& e, const SessionPlan& plan) {
  for (const int ci : plan.condition_order()) {
    const auto& s = plan.staircases(ci);
    std::printf("perceive: %-24s high: %d trials, %d reversals, ends at %.1f frames; low: %d trials, %d reversals, "
                "ends at %.1f frames\n",
                e.conditions[static_cast<std::size_t>(ci)].id.c_str(), s[0].trials(), s[0].reversals(), s[0].value(),
                s[1].trials(), s[1].reversals(), s[1].value());
  }
}

int run_perceive(const PerceiveOptions& o) {
  auto inputs = check_inputs(o);
  if (!inputs) return fail(inputs.error().message);
  const SessionInputs& in = inputs.value();
  const Experiment& e = in.experiment;
  const std::optional<ObserverParams>& observer = in.observer;
  auto player = StimulusPlayer::create(e, cli::data_dir_from(o.data_dir), o.threads);
  if (!player) return fail(player.error().message);

  // Everything is checked before any file of the session is made or touched: the folder (one
  // process at a time), trials.csv (Rubble's, and this session's rows when resuming) and
  // session.json. A refusal leaves every file as it was.
  auto folder = open_session_folder(o);
  if (!folder) return fail(folder.error().message);
  SessionFolder& f = folder.value();
  SessionPlan plan(e, o.participant, o.session, in.seed);
  auto restored = restore_trials(o, e, f, plan);
  if (!restored) return fail(restored.error().message);
  if (o.resume) std::printf("perceive: resumed after %d trials (%d completed)\n", restored->restored, plan.completed());
  if (plan.finished()) {
    std::printf("perceive: participant %s session %d is already complete (%d trials)\n", o.participant.c_str(), o.session,
                plan.trials_shown());
    return 0;
  }

  auto opened = open_screens(o, in.size);
  if (!opened) return fail(opened.error().message);
  PerceiveScreens& screens = opened.value();
  // In a window SDL turns Ctrl-C into a quit event (the session stops as with Esc); headless
  // runs stop at the next trial on SIGINT or SIGTERM.
  if (!screens.windowed()) cli::install_interrupt_handlers();

  // The first file the session makes, once everything above was checked.
  auto log = TrialLog::open(f.csv, restored->cut);
  if (!log) return fail(log.error().message);

  nlohmann::json run = run_entry(o, in, screens, plan, restored->restored);
  if (auto ok = write_session_json(f.session_json, f.sessions, run); !ok) return fail(ok.error().message);

  const auto finish = [&](const std::string& end, int code) {
    run["ended_utc"] = utc_now();
    run["end"] = end;
    run["trials_shown"] = plan.trials_shown();
    run["trials_completed"] = plan.completed();
    run["interrupted"] = cli::interrupted();
    const Result<void> written = write_session_json(f.session_json, f.sessions, run);
    if (!written) return fail(written.error().message);
    std::printf("perceive: %s; %d trials in %s, session in %s\n", end.c_str(), plan.trials_shown(), f.csv.c_str(),
                f.session_json.c_str());
    return code;
  };

  // A resumed session shows the instructions again: the participant may have been away a while.
  if (!screens.message(e.name, e.instructions, "instructions.png")) return finish("stopped", 0);
  const SimulatedObserver sim(observer.value_or(ObserverParams{}));
  int shown_this_run = 0;
  bool kept_interval = false;
  while (!plan.finished()) {
    if (o.max_trials >= 0 && shown_this_run >= o.max_trials) return finish("paused after --max-trials", 0);
    if (cli::interrupted())
      return finish("interrupted by signal " + std::to_string(cli::interrupt_signal()), cli::interrupted_exit_code());
    const TrialSpec t = plan.next();
    const Condition& c = e.conditions[static_cast<std::size_t>(t.condition)];
    if (t.rest_before && !screens.message("A short rest", "Take a break; go on when you are ready.")) return finish("stopped", 0);
    IntervalResult results[2];
    const Result<Shown> shown = play_intervals(e, t, c, player.value(), screens, kept_interval, results);
    if (!shown) return fail(shown.error().message);
    if (shown.value() == Shown::Stopped) return finish("stopped", 0);
    const IntervalResult& late = results[t.target_interval - 1];
    const IntervalResult& prompt = results[2 - t.target_interval];
    Answer a;
    if (observer) {
      const bool right = sim.correct(t.seed, late.refining_frames);
      a.interval = right ? t.target_interval : 3 - t.target_interval;
    } else {
      a = screens.ask(t.trial_index == 0 ? "response.png" : nullptr);
      if (a.interval == 0) return finish("stopped", 0);
    }
    TrialOutcome out;
    out.response = a.interval;
    out.correct = a.interval == t.target_interval;
    const double max_ms = std::max(late.max_frame_ms, prompt.max_frame_ms);
    const std::string excluded = exclusion_reason(e, t, screens.windowed(), late, prompt, max_ms);
    out.excluded = !excluded.empty();
    const double value_before = plan.staircases(t.condition)[static_cast<std::size_t>(t.staircase)].value();
    const StaircaseStep step = plan.record(t, out);
    const TrialRow row = trial_row(o, observer, player.value(), {t, c, late, a, out.correct, max_ms, excluded, step, value_before});
    if (auto ok = log->append(row); !ok) return fail(ok.error().message + " (the session stops: its answers could not be saved)");
    ++shown_this_run;
    if (!excluded.empty()) std::printf("perceive: trial %d excluded (%s); it is shown again\n", t.trial_index, excluded.c_str());
    if (plan.consecutive_exclusions() >= e.max_consecutive_exclusions)
      // Named by what excluded them: a frame over budget is this display; a delay not shown is
      // the stimulus (the game did not refine as asked).
      return finish("stopped: " + std::to_string(plan.consecutive_exclusions()) + " trials in a row were excluded (" +
                        excluded + "); " +
                        (excluded.starts_with("over budget") ? "this display cannot show the stimulus in time"
                                                             : "the stimulus does not show the delays asked for"),
                    1);
    if (t.trial_index % 20 == 19)
      std::printf("perceive: %d trials, block %d of %zu (%s)\n", t.trial_index + 1, t.block + 1,
                  plan.condition_order().size(), c.id.c_str());
  }
  screens.message("Thank you", "The session is complete.");
  print_staircase_ends(e, plan);
  return finish("completed", 0);
}

}  // namespace

void register_perceive_command(CLI::App& app) {
  auto opt = std::make_shared<PerceiveOptions>();
  CLI::App* cmd = app.add_subcommand("perceive", "A perception-test session: which rebuild delays people notice "
                                                 "(two-interval forced choice, adaptive staircases; docs/perception.md)");
  cmd->add_option("--experiment", opt->experiment, "an experiment file, or a name in assets/experiments")
      ->capture_default_str();
  cmd->add_option("--participant", opt->participant, "the participant's pseudonymous code (letters, digits, - and _)")
      ->required();
  cmd->add_option("--session", opt->session, "the session number")->check(cli::integer_in(1, 1000))->capture_default_str();
  cmd->add_option("--out", opt->out, "the folder for trials.csv and session.json")->required();
  cmd->add_flag("--resume", opt->resume, "continue the session from its last completed trial in DIR/trials.csv");
  cmd->add_option("--simulate-observer", opt->observer,
                  "a model observer answers: threshold=T,slope=B,lapse=L[,seed=S] (frames; Weibull, guess rate 0.5)");
  cmd->add_flag("--headless", opt->headless, "no window and no waiting (needs --simulate-observer)");
  cmd->add_option("--seed", opt->seed, "the session's seed (default: the experiment's)")
      ->check(cli::unsigned_in(0, std::numeric_limits<std::uint64_t>::max()));
  cmd->add_option("--viewing-distance-cm", opt->viewing_distance_cm, "the eye-to-screen distance measured by the researcher")
      ->check(cli::finite_in(1.0, 1000.0));
  cmd->add_option("--size", opt->size, "window size WIDTHxHEIGHT")->capture_default_str();
  cli::add_data_option(cmd, opt->data_dir);
  cli::add_threads_option(cmd, opt->threads, "octree worker threads (0: hardware threads - 1)");
  cmd->add_option("--screenshots", opt->screenshots,
                  "keep pictures of the instruction screen, a fixation mark, an interval and the prompt in DIR");
  cmd->add_option("--keys", opt->keys, "a key script fed to the window (space,1,2,left,right,esc; comma-separated)");
  cmd->add_option("--max-trials", opt->max_trials, "stop after this many trials (resume later with --resume)")
      ->check(cli::integer_in(0, 100000));
  cmd->callback([opt] { cli::exit_code() = run_perceive(*opt); });
}

}  // namespace rubble::modes
