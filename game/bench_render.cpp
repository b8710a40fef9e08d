// `rubble bench render --json OUT` (filled in below).
#include "commands.hpp"

namespace rubble::game {
void register_bench_render_command(CLI::App& bench) { (void)bench; }
}  // namespace rubble::game
