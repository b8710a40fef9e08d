#pragma once
// The windowed demo: the scene's replay plays while the player shoots. Left click fires
// through the pointer, right drag orbits, the wheel zooms, B sets off a blast where the pointer
// points, Esc quits. The frame-costs overlay shows every phase against the budget.

#include "game.hpp"
#include "play_command.hpp"

namespace rubble::game {

// Runs until the window closes; writes the cost report to options.out on exit.
int run_window(Game& game, const PlayOptions& options);

}  // namespace rubble::game
