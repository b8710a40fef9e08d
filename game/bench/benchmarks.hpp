#pragma once
// `rubble bench ...`: each benchmark registers itself as a subcommand of `bench`. The
// benchmarks use the runtime and the scenes, and the shared options (modes/options.hpp);
// never another mode's command file.

#include <CLI/CLI.hpp>

namespace rubble::game {

void register_bench_octree_command(CLI::App& bench);
void register_bench_physics_command(CLI::App& bench);
void register_bench_render_command(CLI::App& bench);
void register_bench_suite_command(CLI::App& bench);
// `rubble replay` and `rubble record` (replay_command.cpp): top-level modes, benchmarks at heart.
void register_replay_commands(CLI::App& app);

}  // namespace rubble::game
