// `rubble bench suite --report DIR`: every shipped replay, paced and timedemo, with every
// rebuild strategy, then bench octree, render and physics, written as one report
// (DIR/report.md, each run's own report under DIR/replays/, each benchmark's JSON and table).

#include <sys/wait.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bench/benchmarks.hpp"
#include "cli/interrupt.hpp"
#include "cli/options.hpp"
#include "scenes/replay_file.hpp"
#include "replay/replay_report.hpp"
#include "replay/replay_run.hpp"
#include "rubble/core/file.hpp"
#include "rubble/core/log.hpp"
#include "scenes/scene.hpp"

namespace rubble::bench {
namespace {

struct SuiteOptions {
  std::string report_dir = "out/suite", data_dir;
  bool quick = false;
  int threads = 0;
};

struct SuiteRow {
  std::string replay, pacing, strategy, dir;
  replay::ReplaySummary s;
};

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// The folder under DIR/replays of one run's report.
std::string run_name(const std::filesystem::path& replay, replay::Pacing pacing, runtime::RebuildStrategy strategy) {
  return replay.stem().string() + "-" + (pacing == replay::Pacing::Paced ? "paced" : "timedemo") + "-" +
         std::string(runtime::strategy_name(strategy));
}

// How a benchmark run by the suite ended.
enum class BenchEnd { Passed, Failed, Interrupted };

// Runs another benchmark of this binary, its table into DIR/NAME.txt and its JSON beside it.
// std::system ignores SIGINT in this process while the child runs; a Ctrl-C at the terminal
// reaches the child, which keeps its rows and exits 128 + the signal: that is read as the
// suite's own interrupt.
BenchEnd run_benchmark(const std::filesystem::path& dir, const std::string& name, const std::string& args) {
  const std::filesystem::path txt = dir / (name + ".txt"), json = dir / (name + ".json");
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);  // this binary
  if (ec) return BenchEnd::Failed;
  const std::string cmd = "'" + self.string() + "' bench " + name + " " + args + " --json '" + json.string() + "' > '" +
                          txt.string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc == 0) return BenchEnd::Passed;
  if (WIFSIGNALED(rc) || (WIFEXITED(rc) && (WEXITSTATUS(rc) == 128 + SIGINT || WEXITSTATUS(rc) == 128 + SIGTERM)))
    return BenchEnd::Interrupted;
  return BenchEnd::Failed;
}

int run_suite(const SuiteOptions& o) {
  const std::filesystem::path dir(o.report_dir);
  std::error_code ec;
  std::filesystem::create_directories(dir / "replays", ec);
  if (ec) {
    log_error("rubble bench suite: cannot create ", dir.string(), ": ", ec.message());
    return 1;
  }
  std::vector<std::filesystem::path> replays;
  for (const auto& e : std::filesystem::directory_iterator(scenes::default_assets_dir() / "replays"))
    if (e.path().extension() == ".jsonl") replays.push_back(e.path());
  std::sort(replays.begin(), replays.end());
  if (o.quick)  // CI: the demo and the viewer (a physics scene and the study's clip sweep)
    std::erase_if(replays, [](const auto& p) { return p.stem() != "demo" && p.stem() != "viewer"; });
  const std::vector<replay::Pacing> pacings = o.quick ? std::vector<replay::Pacing>{replay::Pacing::Timedemo} : std::vector<replay::Pacing>{replay::Pacing::Paced, replay::Pacing::Timedemo};
  const std::vector<runtime::RebuildStrategy> strategies{runtime::RebuildStrategy::KeepComplete, runtime::RebuildStrategy::Incremental, runtime::RebuildStrategy::Study};
  const std::size_t total = replays.size() * pacings.size() * strategies.size() + 3;
  // One suite at a time in DIR; the earlier suite's set (report.md, its marker, first; the
  // benchmarks' tables and JSON; the reports of the runs this suite makes) is cleared before
  // anything runs, so a suite killed midway leaves no report.md and none of the last one's files.
  auto lock = FolderLock::acquire(dir, "a benchmark suite");
  if (!lock) {
    log_error("rubble bench suite: ", lock.error().message);
    return 1;
  }
  {
    std::vector<std::string> names{"report.md"};
    for (const char* b : {"octree", "render", "physics"})
      for (const char* ext : {".json", ".txt"}) names.push_back(b + std::string(ext));
    for (const std::string& name : names)
      if (std::filesystem::remove(dir / name, ec); ec) {
        log_error("rubble bench suite: cannot remove the earlier suite's ", (dir / name).string(), ": ", ec.message());
        return 1;
      }
    for (const auto& replay : replays)
      for (const replay::Pacing pacing : pacings)
        for (const runtime::RebuildStrategy strategy : strategies)
          if (auto ok = replay::clear_replay_report(dir / "replays" / run_name(replay, pacing, strategy)); !ok) {
            log_error("rubble bench suite: ", ok.error().message);
            return 1;
          }
  }
  std::size_t step = 0;
  std::vector<SuiteRow> rows;
  // Ctrl-C / SIGTERM: the run in progress stops at its next tick, the rest are skipped, and the
  // report says so (installed before any game starts SDL, which then leaves them alone).
  cli::install_interrupt_handlers();
  bool stopped = false;
  for (const auto& replay : replays) {
    for (const replay::Pacing pacing : pacings) {
      for (const runtime::RebuildStrategy strategy : strategies) {
        if (cli::interrupted()) break;
        const std::string pace = pacing == replay::Pacing::Paced ? "paced" : "timedemo";
        const std::string name = run_name(replay, pacing, strategy);
        std::printf("[%zu/%zu] replay %s, %s, %s\n", ++step, total, replay.stem().string().c_str(), pace.c_str(),
                    std::string(runtime::strategy_name(strategy)).c_str());
        std::fflush(stdout);
        auto scene = scenes::load_replay_scene(replay, cli::data_dir_from(o.data_dir));
        if (!scene) {
          log_error("rubble bench suite: ", scene.error().message);
          return 1;
        }
        replay::ReplayPlayOptions p;
        p.pacing = pacing;
        p.threads = o.threads;
        p.strategy = strategy;
        p.octree_budget = octree::octree_budget_or_default(0, scene.value().replay.octree_budget);
        p.render = !o.quick;
        p.measure_error = p.render && pacing == replay::Pacing::Timedemo;  // the extra renders would break the pacing
        p.compare_octrees = runtime::strategy_name(strategy) == scene.value().replay.strategy;
        p.stop = [] { return cli::interrupted(); };
        auto play = replay::play_replay(std::move(scene).value(), p);
        if (!play) {
          log_error("rubble bench suite: ", replay.string(), ": ", play.error().message);
          return 1;
        }
        const replay::ReplayRun run = replay::replay_run_of(play.value(), replay.string(), pacing, 30);
        if (auto ok = replay::write_replay_report(run, dir / "replays" / name); !ok) {
          log_error("rubble bench suite: ", ok.error().message);
          return 1;
        }
        rows.push_back({replay.stem().string(), pace, std::string(runtime::strategy_name(strategy)), "replays/" + name,
                        replay::summarise_replay(run)});
      }
    }
  }
  struct Bench {
    const char* name;
    std::string args;
  };
  const std::vector<Bench> benches =
      o.quick ? std::vector<Bench>{{"octree", "--only nucleon --quick --repeats 1"},
                                   {"render", "--width 64 --height 48 --frames 1 --no-cpu"},
                                   {"physics", "--quick --seconds 0.1 --table-only"}}
              : std::vector<Bench>{{"octree", ""}, {"render", ""}, {"physics", ""}};
  std::vector<std::string> failed;
  stopped = cli::interrupted();
  for (const Bench& b : benches) {
    if (stopped) break;
    std::printf("[%zu/%zu] bench %s %s\n", ++step, total, b.name, b.args.c_str());
    std::fflush(stdout);
    const BenchEnd end = run_benchmark(dir, b.name, b.args);
    if (end == BenchEnd::Failed) failed.push_back(b.name);
    stopped = end == BenchEnd::Interrupted || cli::interrupted();
  }

  std::string md = "# Rubble benchmark suite\n\n";
  if (stopped)
    md += "**Interrupted** (Ctrl-C or SIGTERM) after " + std::to_string(step) + " of " + std::to_string(total) +
          " steps: the rows below are the runs that finished before it; the run it stopped is marked interrupted in "
          "its own report.\n\n";
  md += o.quick ? "Quick run (CI): the demo and viewer replays, timedemo, no renderer; small benchmark settings.\n\n"
                : "Every shipped replay, paced (60 Hz) and timedemo, with each rebuild strategy; then bench octree, "
                  "render and physics.\n\n";
  md += "## Replays\n\nEach row links its own report (frame statistics, phases, octree latencies, plots).\n\n";
  md += "| replay | pacing | strategy | frames | mean ms | p99 ms | 1% low FPS | over 16.67 ms | frames to full p95 | "
        "error AUC (RMSE x ms) | checks |\n|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const SuiteRow& r : rows) {
    const std::string auc = r.s.error_vs_time.empty() ? "-" : fmt("%.1f", r.s.error_vs_time.front().auc_ms);
    md += "| [" + r.replay + "](" + r.dir + "/report.md) | " + r.pacing + " | " + r.strategy + " | " +
          std::to_string(r.s.frames) + " | " + fmt("%.2f", r.s.frame_ms.mean) + " | " + fmt("%.2f", r.s.frame_ms.p99) +
          " | " + fmt("%.1f", r.s.low_fps_1pct) + " | " + std::to_string(r.s.over_budget_frames) + " | " +
          fmt("%.1f", r.s.octree.frames_to_full.p95) + " | " + auc + " | " + std::to_string(r.s.checkpoints_ok) + "/" +
          std::to_string(r.s.checkpoints_total) + " |\n";
  }
  md += "\n## The 2011 study's figures beside Rubble's\n\n"
        "From `rubble bench octree`: build time per depth for the study's builder (seed DFS) and Rubble's, and the "
        "progressive modes (main thread in leftover frame time, one worker thread, the study's per-octant threads) "
        "with their first-level and full times and frame overruns. Its JSON is `octree.json`.\n\n```\n";
  {
    auto text = read_file_text(dir / "octree.txt", 16u << 20);
    md += text ? text.value() : "(bench octree wrote no table)\n";
  }
  md += "```\n\n## Render and physics\n\nTables of `rubble bench render` and `rubble bench physics` (JSON beside them):\n\n";
  for (const char* n : {"render", "physics"}) {
    auto text = read_file_text(dir / (std::string(n) + ".txt"), 16u << 20);
    md += "### " + std::string(n) + "\n\n```\n" + (text ? text.value() : std::string("(no table)\n")) + "```\n\n";
  }
  if (!failed.empty()) {
    md += "**Failed:**";
    for (const auto& f : failed) md += " bench " + f;
    md += " (see their .txt files).\n";
  }
  if (auto ok = write_file_text(dir / "report.md", md); !ok) {
    log_error("rubble bench suite: ", ok.error().message);
    return 1;
  }
  std::printf("wrote %s\n", (dir / "report.md").string().c_str());
  if (stopped) {
    // A Ctrl-C at the terminal may have reached only the benchmark running then (std::system
    // ignores SIGINT here meanwhile): its exit status told us, and it is taken as SIGINT.
    const int signal = cli::interrupted() ? cli::interrupt_signal() : SIGINT;
    log_error("rubble bench suite: interrupted by signal ", signal, " after ", step, " of ", total, " steps");
    return 128 + signal;
  }
  if (!failed.empty()) {
    log_error("rubble bench suite: ", failed.size(), " benchmark(s) failed");
    return 1;
  }
  return 0;
}

}  // namespace

void register_bench_suite_command(CLI::App& bench) {
  auto o = std::make_shared<SuiteOptions>();
  CLI::App* suite = bench.add_subcommand("suite", "Every shipped replay (paced, timedemo, each strategy) and every benchmark, one report");
  suite->add_option("--report", o->report_dir, "Where report.md and everything it links go")->capture_default_str();
  suite->add_flag("--quick", o->quick, "CI: two replays, timedemo, no renderer, small benchmarks");
  cli::add_threads_option(suite, o->threads, "Octree worker threads (0: cores - 1)");
  cli::add_data_option(suite, o->data_dir);
  suite->callback([o] { cli::exit_code() = run_suite(*o); });
}

}  // namespace rubble::bench
