#pragma once
// `rubble bench physics`: the work-precision table of the physics settings (internal rate x
// solver iterations against penetration, stack drift, energy gain and tunnels on stability
// scenarios 1, 2, 3 and 7), fracture costs, and Bullet's own benchmark scenes as peer anchors
// measured in the same run.

#include <CLI/CLI.hpp>

namespace rubble::bench {

void register_bench_physics_command(CLI::App& bench);

}  // namespace rubble::bench
