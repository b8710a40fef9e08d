// The `rubble` program: one binary, one subcommand per mode (see modes/commands.hpp and bench/benchmarks.hpp).

#include <CLI/CLI.hpp>
#include <iostream>

#include "bench/benchmarks.hpp"
#include "modes/commands.hpp"
#include "cli/options.hpp"
#include "modes/play_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Rubble: a voxel destruction game that measures what its octrees cost."};
  app.set_version_flag("--version", "rubble 0.1.0");
  app.require_subcommand(0, 1);

  rubble::modes::register_play_command(app);
  rubble::modes::register_info_command(app);
  rubble::modes::register_render_command(app);
  rubble::modes::register_replay_commands(app);
  rubble::modes::register_perceive_command(app);
  rubble::modes::register_view_command(app);
  rubble::modes::register_octree_command(app);
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks that print tables and write JSON");
  bench->require_subcommand(1);
  rubble::bench::register_bench_physics_command(*bench);
  rubble::bench::register_bench_render_command(*bench);
  rubble::bench::register_bench_octree_command(*bench);
  rubble::bench::register_bench_suite_command(*bench);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (app.get_subcommands().empty()) {
    // No mode: the main job, `rubble play` with its defaults: the demo in a window when there
    // is a display, else a headless run of the demo that writes a screenshot and a cost report.
    std::cout << "rubble: no mode given; running `rubble play` (rubble --help lists the modes)\n";
    return rubble::modes::run_play({});
  }
  return rubble::cli::exit_code();
}
