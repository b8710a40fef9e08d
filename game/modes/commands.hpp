#pragma once
// Each mode of the `rubble` program registers itself here; main.cpp only wires them up.
// A command adds its CLI11 subcommand and a callback that sets the exit code (cli/options.hpp).

#include <CLI/CLI.hpp>

namespace rubble::modes {

void register_play_command(CLI::App& app);
void register_info_command(CLI::App& app);
void register_render_command(CLI::App& app);
void register_perceive_command(CLI::App& app);
void register_view_command(CLI::App& app);
void register_octree_command(CLI::App& app);
// `rubble replay` and `rubble record` (replay_command.cpp): modes, benchmarks at heart.
void register_replay_commands(CLI::App& app);

}  // namespace rubble::modes
