#pragma once
// The player's tools in `rubble play`: a gun (fast projectiles; the crater radius is set with
// the wheel), a grenade (a small box thrown along the view that bounces and explodes when its
// fuse runs out), a carve brush (removes a sphere where the view ray meets an object, again
// and again while the button is held) and grab (pick a prop up, carry it in front of the
// camera, throw it). Every deformation goes through Game::fire / blast / carve, the damage
// path the replays take, and so is recorded by --record.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "runtime/game.hpp"
#include "rubble/render/camera.hpp"

namespace rubble::runtime {

enum class PlayerTool : std::uint8_t { Gun, Grenade, Brush, Grab };
const char* tool_name(PlayerTool tool);

struct PlayerToolCounters {
  std::uint64_t shots = 0, grenades_thrown = 0, grenades_exploded = 0, brush_carves = 0;
  std::uint64_t grabs = 0, throws = 0, drops = 0;
};

class PlayerTools {
 public:
  static constexpr float kReachM = 12.0f;     // how far the brush and grab reach
  static constexpr double kFuseS = 1.5;
  static constexpr int kBrushEveryFrames = 6;  // a held brush digs ten times a second

  PlayerTool tool = PlayerTool::Gun;

  // The tool's button went down (`pressed`) or is still held, along the view ray.
  void primary(Game& game, const render::Ray& view, bool pressed);
  // The other button: grab drops what it holds; the other tools do nothing.
  void secondary(Game& game);
  // The wheel: the crater (gun), blast (grenade) or brush radius, in `clicks` steps.
  void adjust(Game& game, int clicks);
  // Once a frame: grenade fuses, the held prop follows the view, the markers to draw.
  void update(Game& game, const render::Ray& view);
  // Drops what is held and forgets the grenades (the scene restarts).
  void reset();

  float size_m(const Game& game) const;  // the current tool's radius
  bool holding() const { return held_.has_value(); }
  std::size_t grenades_live() const { return grenades_.size(); }
  const PlayerToolCounters& counters() const { return counters_; }
  std::string hud_line(const Game& game) const;  // "[1] gun  crater 0.15 m"
  nlohmann::json to_json(const Game& game) const;

 private:
  struct Grenade {
    physics::BodyHandle body;
    double explodes_at = 0.0;
  };
  std::vector<Grenade> grenades_;
  std::optional<physics::BodyHandle> held_;
  float blast_radius_ = 0.5f, brush_radius_ = 0.2f;
  std::uint64_t held_frames_ = 0;
  PlayerToolCounters counters_;
};

}  // namespace rubble::runtime
