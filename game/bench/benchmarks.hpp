#pragma once
// `rubble bench ...`: each benchmark registers itself as a subcommand of `bench`. The
// benchmarks use the runtime and the scenes, and the shared options (cli/options.hpp);
// never another mode's command file.

#include <CLI/CLI.hpp>

namespace rubble::bench {

void register_bench_octree_command(CLI::App& bench);
void register_bench_physics_command(CLI::App& bench);
void register_bench_render_command(CLI::App& bench);
void register_bench_suite_command(CLI::App& bench);

}  // namespace rubble::bench
