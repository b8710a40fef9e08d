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

int run_perceive(const PerceiveOptions& o) {
  if (!pseudonymous(o.participant))
    return fail("--participant must be a pseudonymous code of 1 to 32 letters, digits, '-' or '_' (such as P07), "
                "never a name or an e-mail address; got '" + o.participant + "'");
  std::optional<ObserverParams> observer;
  if (!o.observer.empty()) {
    auto p = parse_observer(o.observer);
    if (!p) return fail(p.error().message);
    observer = p.value();
  }
  if (o.headless && !observer) return fail("--headless needs --simulate-observer: a person needs a window to answer");
  if (!o.headless && !display_available())
    return fail("no display to open the session's window on (set DISPLAY, use xvfb-run, or run a simulated observer "
                "with --headless)");
  auto experiment_file = find_experiment(o.experiment);
  if (!experiment_file) return fail(experiment_file.error().message);
  auto experiment = load_experiment(experiment_file.value());
  if (!experiment) return fail(experiment.error().message);
  const Experiment& e = experiment.value();
  // --seed was checked by its validator.
  const std::uint64_t seed = o.seed.empty() ? e.seed : cli::parse_unsigned(o.seed).value_or(e.seed);
  const auto size = cli::parse_size(o.size);
  if (!size) return fail(size.error().message);

  auto player = StimulusPlayer::create(e, cli::data_dir_from(o.data_dir), o.threads);
  if (!player) return fail(player.error().message);

  // Everything is checked before any file of the session is made or touched: the folder (one
  // process at a time), trials.csv (Rubble's, and this session's rows when resuming) and
  // session.json. A refusal leaves every file as it was.
  const std::filesystem::path dir(o.out);
  std::error_code ec;
  if (o.resume && !std::filesystem::is_directory(dir, ec))
    return fail("--resume: " + dir.string() + " does not exist, so there is no session to resume; leave --resume "
                "out to start it, or check --out");
  std::filesystem::create_directories(dir, ec);
  if (ec) return fail("cannot make " + dir.string() + ": " + ec.message());
  auto lock = FolderLock::acquire(dir, "a perception session");
  if (!lock) return fail(lock.error().message);
  const std::filesystem::path csv = dir / "trials.csv";
  const std::filesystem::path session_json = dir / "session.json";
  if (std::filesystem::is_symlink(csv, ec) || std::filesystem::is_symlink(session_json, ec))
    return fail(dir.string() + ": trials.csv or session.json is a symbolic link; a session writes only its own files "
                "(nothing was written)");
  auto sessions = read_session_json(session_json);
  if (!sessions) return fail(sessions.error().message);

  SessionPlan plan(e, o.participant, o.session, seed);
  std::optional<std::uint64_t> cut;
  int restored = 0, mine = 0, others = 0;
  if (std::filesystem::exists(csv, ec)) {
    auto file = read_trial_file(csv);
    if (!file) return fail(file.error().message);
    for (const TrialRow& r : file->rows) (r.participant_id == o.participant && r.session_id == o.session ? mine : others)++;
    if (mine > 0 && !o.resume)
      return fail(csv.string() + " already holds " + std::to_string(mine) + " trials of participant " + o.participant +
                  " session " + std::to_string(o.session) + ": pass --resume to continue it, or another --session");
    if (file->dropped_partial) {
      std::printf("perceive: %s ended in a cut-off line (a trial that never finished); it is dropped\n", csv.c_str());
      cut = file->complete_bytes;
    }
    auto applied = restore_session(plan, e, file->rows, o.participant, o.session);
    if (!applied) return fail(applied.error().message);
    restored = applied.value();
  }
  if (o.resume && !std::filesystem::exists(csv, ec))
    return fail("--resume: " + dir.string() + " holds no trials.csv, so there is nothing to resume; check --out, or "
                "leave --resume out to start the session (nothing was written)");
  if (o.resume && mine == 0)
    return fail("--resume: " + csv.string() + " holds no trials of participant " + o.participant + " session " +
                std::to_string(o.session) + (others > 0 ? " (only " + std::to_string(others) + " of other participants or sessions)" : "") +
                ", so there is nothing to resume; check --participant, --session and --out, or leave --resume out "
                "to start it (nothing was written)");
  if (o.resume) std::printf("perceive: resumed after %d trials (%d completed)\n", restored, plan.completed());
  if (plan.finished()) {
    std::printf("perceive: participant %s session %d is already complete (%d trials)\n", o.participant.c_str(), o.session,
                plan.trials_shown());
    return 0;
  }

  std::deque<std::string> keys;
  {
    std::stringstream ks(o.keys);
    for (std::string k; std::getline(ks, k, ',');)
      if (!k.empty()) keys.push_back(k);
  }
  // Rendering: a window for a person; headless only when pictures were asked for.
  PerceiveScreens screens = PerceiveScreens::headless();
  if (!o.headless) {
    auto w = PerceiveScreens::create_window(size->x, size->y, keys, o.screenshots);
    if (!w) return fail(w.error().message);
    screens = std::move(w.value());
  } else if (!o.screenshots.empty()) {
    render::GlContextSettings gs;
    gs.width = size->x;
    gs.height = size->y;
    SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");  // Ctrl-C is ours (interrupt.hpp), not SDL's
    auto r = runtime::Renderer::create(gs);
    if (!r) return fail(r.error().message);
    screens.renderer() = std::move(r.value());
  }
  // In a window SDL turns Ctrl-C into a quit event (the session stops as with Esc); headless
  // runs stop at the next trial on SIGINT or SIGTERM.
  if (!screens.windowed()) cli::install_interrupt_handlers();

  // The first file the session makes, once everything above was checked.
  auto log = TrialLog::open(csv, cut);
  if (!log) return fail(log.error().message);

  nlohmann::json run = {{"run_id", unique_run_id()},
                        {"resumed", o.resume},
                        {"participant_id", o.participant},
                        {"session_id", o.session},
                        {"build", "rubble 0.1.0 (" __DATE__ ")"},
                        {"experiment", {{"name", e.name}, {"file", e.source.string()}}},
                        {"seed", seed},
                        {"observer", observer_label(observer)},
                        {"viewing_distance_cm", o.viewing_distance_cm > 0 ? nlohmann::json(o.viewing_distance_cm) : nlohmann::json()},
                        {"display", {{"window", screens.windowed()},
                                     {"width", size->x},
                                     {"height", size->y},
                                     {"refresh_hz", screens.refresh_hz() > 0 ? nlohmann::json(screens.refresh_hz()) : nlohmann::json()},
                                     {"gl_renderer", screens.renderer() ? screens.renderer()->context().renderer() : std::string()}}},
                        {"latin_square_row", plan.latin_square_row()},
                        {"condition_order", nlohmann::json::array()},
                        {"resumed_after_trials", restored},
                        {"started_utc", utc_now()},
                        {"ended_utc", nullptr},
                        {"end", "running"}};
  for (const int c : plan.condition_order()) run["condition_order"].push_back(e.conditions[static_cast<std::size_t>(c)].id);
  if (auto ok = write_session_json(session_json, sessions.value(), run); !ok) return fail(ok.error().message);

  const auto finish = [&](const std::string& end, int code) {
    run["ended_utc"] = utc_now();
    run["end"] = end;
    run["trials_shown"] = plan.trials_shown();
    run["trials_completed"] = plan.completed();
    run["interrupted"] = cli::interrupted();
    const Result<void> written = write_session_json(session_json, sessions.value(), run);
    if (!written) return fail(written.error().message);
    std::printf("perceive: %s; %d trials in %s, session in %s\n", end.c_str(), plan.trials_shown(), csv.c_str(),
                session_json.c_str());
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
    for (int i = 0; i < 2; ++i) {
      const int delay = t.target_interval == i + 1 ? t.delay_frames : 0;
      Result<std::unique_ptr<runtime::Game>> game = make_error("not loaded");
      const bool go = screens.fixation(e.fixation_ms, [&] { game = player->prepare(c, delay, std::move(screens.renderer())); },
                                       t.trial_index == 0 && i == 0 ? "fixation.png" : nullptr);
      if (!game) return fail(game.error().message);
      if (!go) {
        screens.renderer() = game.value()->release_renderer();
        return finish("stopped", 0);
      }
      runtime::Game& g = *game.value();
      const auto present = [&] { return screens.present_game_frame(g); };
      // The first trial's late interval, a few frames into its refinement, is kept as a picture.
      const auto on_frame = [&](runtime::Game& played, int f) {
        if (!kept_interval && delay == t.delay_frames && f == e.lead_frames + delay / 3) {
          screens.keep_game_frame(played, "interval.png");
          kept_interval = true;
        }
      };
      auto r = player->play(g, c, screens.renderer(), screens.windowed() ? StimulusPlayer::Present(present)
                                                                          : StimulusPlayer::Present(), on_frame);
      if (!r) return fail(r.error().message);
      results[i] = r.value();
      if (screens.stop_requested()) return finish("stopped", 0);
    }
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
    std::string excluded;
    // Only what a person watches can hitch: headless frames are timed and kept, never excluded.
    if (screens.windowed() && max_ms > e.max_frame_ms) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "over budget: a %.1f ms frame (limit %.1f ms)", max_ms, e.max_frame_ms);
      excluded = buf;
    } else if (prompt.refining_frames != 0 || late.refining_frames != t.delay_frames) {
      excluded = "delay shown differs from the one asked for";
    }
    out.excluded = !excluded.empty();
    const double value_before = plan.staircases(t.condition)[static_cast<std::size_t>(t.staircase)].value();
    const StaircaseStep step = plan.record(t, out);
    TrialRow row;
    row.participant_id = o.participant;
    row.session_id = o.session;
    row.trial_index = t.trial_index;
    row.condition_id = c.id;
    row.staircase_id = staircase_name(t.staircase);
    row.is_catch = t.is_catch;
    row.seed = t.seed;
    row.scene = player->scene().name;
    row.delay_frames_requested = t.delay_frames;
    row.delay_frames_shown = late.refining_frames;
    row.target_interval = t.target_interval;
    row.response = a.interval;
    row.correct = out.correct;
    row.rt_ms = a.rt_ms;
    row.max_frame_ms_in_stimulus = max_ms;
    row.excluded_reason = excluded;
    row.reversal = step.reversal;
    row.step_frames = step.after - step.before;
    row.staircase_value = value_before;
    row.block = t.block;
    row.presentation = std::string(presentation_name(c.presentation));
    row.levels = c.levels;
    row.observer = observer_label(observer);
    row.time_utc = utc_now();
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
  for (const int ci : plan.condition_order()) {
    const auto& s = plan.staircases(ci);
    std::printf("perceive: %-24s high: %d trials, %d reversals, ends at %.1f frames; low: %d trials, %d reversals, "
                "ends at %.1f frames\n",
                e.conditions[static_cast<std::size_t>(ci)].id.c_str(), s[0].trials(), s[0].reversals(), s[0].value(),
                s[1].trials(), s[1].reversals(), s[1].value());
  }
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
