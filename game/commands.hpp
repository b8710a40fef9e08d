#pragma once
// Each mode of the `rubble` program registers itself here; main.cpp only wires them up.
// A command adds its CLI11 subcommand and a callback that sets the exit code.

#include <CLI/CLI.hpp>

namespace rubble::game {

// Where a command's callback leaves the program's exit status.
int& exit_code();

void register_play_command(CLI::App& app);
void register_info_command(CLI::App& app);
void register_render_command(CLI::App& app);

// `rubble bench ...`: each benchmark is a subcommand of `bench`.
void register_bench_octree_command(CLI::App& bench);
void register_bench_physics_command(CLI::App& bench);
void register_bench_render_command(CLI::App& bench);

}  // namespace rubble::game
