#pragma once
// The windowed game: first person (mouse look, WASD, jump, crouch) or an orbit camera, the
// player's tools (gun, grenade, carve brush, grab), restart, pause, slow motion, a scene picker,
// the HUD and the frame-costs overlay. The scene's scripted replay is off unless --replay.
// With --input-script the window plays a scripted input sequence (UI tests, no human).

#include <functional>
#include <memory>
#include <string>

#include "runtime/game.hpp"
#include "modes/play_command.hpp"

namespace rubble::runtime {
class Renderer;
}

namespace rubble::modes {

// Makes the game of a scene on the window's renderer (restart, the scene picker). The scene
// is loaded first: a scene that does not load leaves the running game as it is.
struct GameStarter {
  std::function<Result<scenes::Scene>(const std::string& scene)> load;
  std::function<Result<std::unique_ptr<runtime::Game>>(scenes::Scene scene, std::unique_ptr<runtime::Renderer> renderer)> create;
};

// Runs until the window closes (or --frames); `game` is the game running at the end (a restart
// replaces it). Writes the cost report, with the window's own state, to options.out on exit.
int run_window(std::unique_ptr<runtime::Game>& game, const PlayOptions& options, const GameStarter& starter);

}  // namespace rubble::modes
