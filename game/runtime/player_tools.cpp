#include "runtime/player_tools.hpp"

#include <algorithm>
#include <cstdio>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

namespace rubble::runtime {
namespace {

constexpr float kShotSpeed = 300.0f;     // m/s, as the scripted shots
constexpr float kGrenadeSpeed = 11.0f;   // m/s, a throw
constexpr float kThrowSpeed = 12.0f;     // a carried prop, thrown
constexpr float kCarryDistance = 2.0f;   // m in front of the eye

std::optional<physics::RayHit> view_hit(Game& game, const render::Ray& view) {
  physics::PhysicsWorld* w = game.world();
  if (w == nullptr) return std::nullopt;
  const glm::dvec3 from(view.origin);
  return w->ray_cast(from, from + glm::dvec3(view.direction) * double(PlayerTools::kReachM));
}

float step_radius(float r, int clicks, float lo, float hi) {
  for (int i = 0; i < std::abs(clicks); ++i) r *= clicks > 0 ? 1.15f : 1.0f / 1.15f;
  return std::clamp(r, lo, hi);
}

}  // namespace

const char* tool_name(PlayerTool tool) {
  switch (tool) {
    case PlayerTool::Gun: return "gun";
    case PlayerTool::Grenade: return "grenade";
    case PlayerTool::Brush: return "carve brush";
    case PlayerTool::Grab: return "grab";
  }
  return "?";
}

void PlayerTools::primary(Game& game, const render::Ray& view, bool pressed) {
  physics::PhysicsWorld* w = game.world();
  if (w == nullptr) return;  // nothing in this scene can be hit
  switch (tool) {
    case PlayerTool::Gun:
      if (!pressed) return;
      game.fire(glm::dvec3(view.origin + view.direction * 0.3f), view.direction * kShotSpeed);
      ++counters_.shots;
      return;
    case PlayerTool::Grenade: {
      if (!pressed) return;
      physics::BoxDesc g;
      g.half_extents = glm::vec3(0.04f);
      g.mass = 0.4f;
      g.position = glm::dvec3(view.origin + view.direction * 0.5f);
      g.linear_velocity = view.direction * kGrenadeSpeed + glm::vec3(0.0f, 2.0f, 0.0f);
      grenades_.push_back({w->add_box(g), game.scene_time() + kFuseS});
      ++counters_.grenades_thrown;
      return;
    }
    case PlayerTool::Brush: {
      held_frames_ = pressed ? 0 : held_frames_ + 1;
      if (held_frames_ % kBrushEveryFrames != 0) return;
      if (auto hit = view_hit(game, view)) {
        game.carve(hit->point, brush_radius_);
        ++counters_.brush_carves;
      }
      return;
    }
    case PlayerTool::Grab: {
      if (!pressed) return;
      if (held_) {  // a second click throws it along the view
        if (w->alive(*held_)) w->set_velocity(*held_, view.direction * kThrowSpeed, glm::vec3(0.0f));
        held_.reset();
        ++counters_.throws;
        return;
      }
      auto hit = view_hit(game, view);
      if (!hit || !w->alive(hit->body)) return;
      const physics::BodyState s = w->state(hit->body);
      const bool movable = (s.kind == physics::BodyKind::VoxelProp || s.kind == physics::BodyKind::Box) && s.mass > 0.0;
      if (!movable) return;  // walls and the ground stay where they are
      held_ = hit->body;
      ++counters_.grabs;
      return;
    }
  }
}

void PlayerTools::secondary(Game& game) {
  if (tool != PlayerTool::Grab || !held_) return;
  if (physics::PhysicsWorld* w = game.world(); w && w->alive(*held_)) w->set_velocity(*held_, glm::vec3(0.0f), glm::vec3(0.0f));
  held_.reset();
  ++counters_.drops;
}

void PlayerTools::adjust(Game& game, int clicks) {
  switch (tool) {
    case PlayerTool::Gun: game.set_shot_radius(step_radius(game.shot_radius(), clicks, 0.03f, 1.0f)); return;
    case PlayerTool::Grenade: blast_radius_ = step_radius(blast_radius_, clicks, 0.1f, 2.0f); return;
    case PlayerTool::Brush: brush_radius_ = step_radius(brush_radius_, clicks, 0.03f, 1.0f); return;
    case PlayerTool::Grab: return;
  }
}

void PlayerTools::update(Game& game, const render::Ray& view) {
  game.debug_view.markers.clear();
  physics::PhysicsWorld* w = game.world();
  if (w == nullptr) return;
  const double now = game.scene_time();
  std::erase_if(grenades_, [&](const Grenade& g) {
    if (!w->alive(g.body)) return true;
    if (now < g.explodes_at) return false;
    const glm::dvec3 at = w->state(g.body).position;
    w->remove_body(g.body);
    game.blast(at, blast_radius_);
    ++counters_.grenades_exploded;
    return true;
  });
  for (const Grenade& g : grenades_) {
    const physics::BodyState s = w->state(g.body);
    game.debug_view.markers.push_back(
        {glm::translate(glm::mat4(1.0f), glm::vec3(s.position)) * glm::mat4_cast(glm::quat(s.orientation)),
         glm::vec3(0.04f), glm::vec4(1.0f, 0.35f, 0.1f, 1.0f)});
  }
  if (held_ && !w->alive(*held_)) held_.reset();  // blown apart in our hands
  if (held_) {
    // Carried: a velocity towards the point in front of the eye, so it still collides.
    const physics::BodyState s = w->state(*held_);
    const glm::vec3 target = view.origin + view.direction * kCarryDistance;
    glm::vec3 v = (target - glm::vec3(s.position)) * 12.0f;
    if (const float speed = glm::length(v); speed > 20.0f) v *= 20.0f / speed;
    w->set_velocity(*held_, v, s.angular_velocity * 0.8f);
    game.debug_view.markers.push_back({glm::translate(glm::mat4(1.0f), glm::vec3(s.position)), glm::vec3(0.08f),
                                       glm::vec4(0.3f, 0.8f, 1.0f, 1.0f)});
  }
  if (tool == PlayerTool::Brush)
    if (auto hit = view_hit(game, view))  // where the brush would dig, its size
      game.debug_view.markers.push_back({glm::translate(glm::mat4(1.0f), glm::vec3(hit->point)),
                                         glm::vec3(brush_radius_), glm::vec4(0.9f, 0.9f, 0.3f, 1.0f)});
}

void PlayerTools::reset() {
  grenades_.clear();
  held_.reset();
  held_frames_ = 0;
}

float PlayerTools::size_m(const Game& game) const {
  switch (tool) {
    case PlayerTool::Gun: return game.shot_radius();
    case PlayerTool::Grenade: return blast_radius_;
    case PlayerTool::Brush: return brush_radius_;
    case PlayerTool::Grab: return 0.0f;
  }
  return 0.0f;
}

std::string PlayerTools::hud_line(const Game& game) const {
  char buf[96];
  const int key = static_cast<int>(tool) + 1;
  switch (tool) {
    case PlayerTool::Gun: std::snprintf(buf, sizeof buf, "[%d] gun  crater %.2f m (wheel)", key, size_m(game)); break;
    case PlayerTool::Grenade:
      std::snprintf(buf, sizeof buf, "[%d] grenade  blast %.2f m, fuse %.1f s", key, size_m(game), kFuseS);
      break;
    case PlayerTool::Brush: std::snprintf(buf, sizeof buf, "[%d] carve brush  %.2f m (hold)", key, size_m(game)); break;
    case PlayerTool::Grab:
      std::snprintf(buf, sizeof buf, "[%d] grab  %s", key, held_ ? "holding: click throws, right drops" : "click a prop");
      break;
  }
  return buf;
}

nlohmann::json PlayerTools::to_json(const Game& game) const {
  const PlayerToolCounters& c = counters_;
  return {{"tool", tool_name(tool)},       {"size_m", size_m(game)},
          {"shots", c.shots},              {"grenades_thrown", c.grenades_thrown},
          {"grenades_exploded", c.grenades_exploded}, {"brush_carves", c.brush_carves},
          {"grabs", c.grabs},              {"throws", c.throws},
          {"drops", c.drops},              {"holding", holding()}};
}

}  // namespace rubble::runtime
