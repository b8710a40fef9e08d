#pragma once
// The player's HUD in `rubble play`: the crosshair, the tool and its size, the state (paused,
// slow motion, camera), the counts that matter while playing (debris particles against their
// cap, grenades in the air) and a scene picker. Drawn with ImGui between begin and end frame.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/game.hpp"
#include "runtime/object_inspection.hpp"
#include "runtime/player_tools.hpp"

namespace rubble::modes {

struct HudState {
  bool first_person = true;
  bool mouse_captured = false;
  bool paused = false;
  bool slow_motion = false;
  std::string message;  // the last thing worth saying (a scene that did not load, say)
};

// Draws the HUD; returns the name of a scene picked in its list this frame, or "".
std::string play_hud(const runtime::Game& game, const runtime::PlayerTools& tools, const HudState& state,
                     const std::vector<std::string>& scenes);

// The object inspector (I): what the crosshair (or pointer) rests on, or a line saying nothing;
// at the top right, or (centred) at the top middle, between the viewer's panels.
void inspector_panel(const std::optional<runtime::ObjectInspection>& object, bool centred = false);

// The inspected object as the window modes' state files report it (null: none).
nlohmann::json inspection_json(const std::optional<runtime::ObjectInspection>& object);

// The controls, one line each ("WASD: walk"), for the HUD's help and the console.
const std::vector<std::string>& play_controls();

}  // namespace rubble::modes
