#pragma once
// Game: one running scene and its fixed 60 Hz frame. A frame runs, each phase timed into the
// FrameProfiler (and so into the CostReport) against the 16.67 ms budget:
//   input (scripted shots and blasts, or the player's) -> simulation (Bullet steps, damage,
//   connectivity, shape rebuilds) -> octree.schedule (snapshots, builds queued on the pool,
//   stale ones cancelled) -> octree.collect (finished builds and new coarse levels) ->
//   gpu.upload (dirty boxes of textures, octree buffers) -> render (ray cast every object:
//   render.submit on the CPU, render.gpu waiting for the GPU) -> ui -> present.
// Subsystems a scene does not use are never created: no physics world when nothing can move,
// no GL context when the run does not draw (benchmarks, tests). Octree workers read snapshots
// only; Bullet and GL stay on the calling thread.

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <unordered_map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "runtime/caster.hpp"
#include "runtime/cost_report.hpp"
#include "runtime/debris_particles.hpp"
#include "runtime/object_octrees.hpp"
#include "runtime/object_registry.hpp"
#include "runtime/physics_volumes.hpp"
#include "runtime/refinement_schedule.hpp"
#include "runtime/static_objects.hpp"
#include "rubble/core/profile.hpp"
#include "rubble/physics/simulation.hpp"
#include "rubble/render/camera.hpp"
#include "rubble/render/cpu_ray_caster.hpp"
#include "rubble/render/image.hpp"
#include "rubble/render/ray_caster.hpp"
#include "scenes/scene.hpp"

namespace rubble::render {
class GlContext;
}

namespace rubble::runtime {

class Renderer;
class GpuObjects;

struct GameSettings {
  bool render = true;        // false: no GL context at all
  bool window = false;       // a window (needs a display) instead of headless rendering
  int width = 320;
  int height = 240;
  int octree_threads = 0;    // 0: hardware threads - 1
  octree::BuildScheduler::Backend octree_backend = octree::BuildScheduler::Backend::Pool;
  RebuildStrategy strategy = RebuildStrategy::KeepComplete;
  // Replays: octree work counted in units per tick instead of wall time (ObjectOctreesSettings).
  std::uint32_t octree_units_per_tick = 0;
  OverrunPolicy overrun = OverrunPolicy::DropTime;
  bool debug_lines = true;   // tracers, ground grid
  // Every octree build finishes inside the frame that queued it (perception stimuli: what is
  // drawn when is then set by `refinement` alone, never by the machine).
  bool octrees_in_frame = false;
  // How each new version of an object already on screen is drawn, coarse to fine (off: as built).
  RefinementSchedule refinement;
  // The scene's script (shots, blasts, carves, clips, camera moves) runs; a person playing in a
  // window turns it off (rubble play --replay turns it back on).
  bool scripted_events = true;
  bool resizable_window = false;  // the player may resize the window (play); stimuli keep theirs
  Caster caster = Caster::Octree;  // which caster draws (play --renderer)
};

// A wire box the driver asks for this frame (a thrown grenade, the held prop, the brush).
struct MarkerBox {
  glm::mat4 model{1.0f};
  glm::vec3 half_extents{0.05f};
  glm::vec4 colour{1.0f};
};

// What the debug lines show over the objects.
struct DebugView {
  bool collision_shapes = false;  // every voxel body's merged boxes as Bullet has them
  int octree_level = -1;          // the nodes of this level of every object's octree (-1: none)
  std::vector<MarkerBox> markers;  // drawn every frame until the driver changes them
};

// Optional per-frame work of a window driver, timed as the ui and present phases.
struct FrameHooks {
  std::function<void()> input;
  std::function<void()> ui;
  std::function<void()> present;
};

struct GameCounters {
  std::uint64_t frames = 0;
  std::uint64_t shots = 0;
  std::uint64_t blasts = 0;
  std::uint64_t carves = 0;
  std::uint64_t clips = 0;
  std::uint64_t damage_events = 0;
  std::uint64_t new_bodies = 0;
  std::size_t max_bodies = 0;
  std::size_t max_voxel_objects = 0;
};

// What a scene made the game create (cost.json's `created` and the run's first log line), so
// that a benchmark shows what it paid for.
struct CreatedSubsystems {
  bool physics_world = false;
  int octree_worker_threads = 0;
  bool renderer = false;
  std::vector<std::string> gl_programs;
  std::size_t static_objects = 0;  // in the store of objects that never move or break
  std::size_t physics_objects = 0;  // voxel bodies made at load (pieces that break off come later)
  // Every drawn object has a 3D texture of its palette indices and a 1D texture of its palette;
  // no scene object carries a transfer-function texture (a .raw's is baked into its palette).
  std::uint64_t volume_textures = 0, palette_textures = 0, transfer_function_textures = 0;

  nlohmann::json to_json() const;
  std::string line() const;  // "created: physics off (nothing moves); ..."
};

// Hashes of a run's state, by subsystem, for a replay's checkpoints: the same replay gives the
// same hashes on every run and thread count, and the first that differs says where it went
// wrong.
struct StateHashes {
  std::uint64_t physics = 0;  // every body's pose and velocity (0 without a physics world)
  std::uint64_t volumes = 0;  // every object's voxels and edit version
  std::uint64_t octrees = 0;  // what every object shows: its last published octree
  std::uint64_t state = 0;    // all three and the tick

  bool operator==(const StateHashes&) const = default;
};

class Game {
 public:
  // Fails when the renderer cannot start (no display for a window, no GL 4.5, a shader that
  // does not build) or a scene object is refused by the physics world.
  static Result<std::unique_ptr<Game>> create(scenes::Scene scene, const GameSettings& settings);
  // The same with the renderer (window or headless context) of an earlier Game, taken with
  // release_renderer(): a session of many short runs keeps one window. Null: made as usual.
  static Result<std::unique_ptr<Game>> create(scenes::Scene scene, const GameSettings& settings,
                                              std::unique_ptr<Renderer> renderer);
  // Hands the renderer over (its objects dropped); the game draws no more.
  std::unique_ptr<Renderer> release_renderer();
  ~Game();
  Game(const Game&) = delete;
  Game& operator=(const Game&) = delete;

  // One frame in which `frame_seconds` of real time passed (a headless run passes 1/60).
  Result<void> frame(double frame_seconds, const FrameHooks* hooks = nullptr);

  // Scene time: fixed steps run x step length.
  double scene_time() const;
  bool finished() const { return scene_time() >= scene_.duration_s; }
  const scenes::Scene& scene() const { return scene_; }
  bool has_physics() const { return simulation_.has_world(); }
  bool has_renderer() const { return renderer_ != nullptr; }
  const Renderer* renderer() const { return renderer_.get(); }
  Renderer* renderer() { return renderer_.get(); }
  render::GlContext* gl_context();
  const render::GlContext* gl_context() const;

  // A projectile from `from` at `velocity` (the player's gun).
  void fire(glm::dvec3 from, glm::vec3 velocity);
  // An explosion at `point` now (the player's grenade), as a scripted blast would be.
  void blast(glm::dvec3 point, float radius = 0.5f, float impulse = 300.0f);
  // A sphere carved from every voxel object it reaches (the player's brush), as a scripted
  // carve would be.
  void carve(glm::dvec3 point, float radius);
  // The crater radius of shots from now on (metres, > 0; the player's wheel).
  void set_shot_radius(float radius);
  float shot_radius() const { return simulation_.projectile_damage_radius(); }
  // The debris particles' counts (live, spawned, capped).
  const DebrisStats& debris() const { return debris_.stats(); }
  // Waits for the octree jobs in flight and publishes them (end of a run, tests).
  void finish_octrees();

  // Window mode: copies the rendered image to the window (before the UI is drawn over it).
  void show_image();
  // Draws the state as it is now again, without a step (tests: one state by every caster).
  Result<void> redraw();
  // The caster that draws from now on (no-op without a renderer).
  void set_caster(Caster caster);
  // The last rendered image (the renderer's colour buffer).
  Result<render::Image> screenshot() const;

  render::Camera camera;
  DebugView debug_view;
  const CostReport& costs() const { return costs_; }
  const ObjectOctrees& octrees() const { return octrees_; }
  // The objects' GPU resources, or null without a renderer.
  const GpuObjects* gpu_objects() const;
  const GameCounters& counters() const { return counters_; }
  physics::PhysicsWorld* world() { return simulation_.has_world() ? &simulation_.world() : nullptr; }
  // The voxel objects: ids and where each lives. The id of a physics body's object, if it has
  // one (projectiles and boxes do not).
  const ObjectRegistry& objects() const { return objects_; }
  std::optional<ObjectId> object_of(physics::BodyHandle body) const;
  // The objects that never move or break.
  const StaticObjects& static_objects() const { return statics_; }
  const physics::Simulation& simulation() const { return simulation_; }
  const FrameProfiler& profiler() const { return profiler_; }
  // Everything a run's report holds: costs, octree delays, physics counters, settings.
  nlohmann::json report_json() const;
  // What this scene made the game create: the physics world or not, octree worker threads,
  // the GL programs, the objects and their textures (so far).
  CreatedSubsystems created() const;
  StateHashes hashes() const;
  // Every shot, blast, carve, clip and scripted camera move the game has run so far, scripted
  // or the player's, at the scene time it ran (what `record` writes); only the event lists are
  // filled.
  const scenes::Scene& played() const { return played_; }
  // The scene's scripted events (shots, blasts, carves, clips, camera moves) not run yet.
  std::size_t script_left() const {
    return scene_.shots.size() - next_shot_ + scene_.blasts.size() - next_blast_ + scene_.carves.size() - next_carve_ +
           scene_.clips.size() - next_clip_ + scene_.camera_moves.size() - next_camera_;
  }
  // The player moved the camera (window mode): noted in played() at this scene time.
  void note_camera(const scenes::SceneCamera& c) { played_.camera_moves.push_back({scene_time(), c}); }
  // The object events of the last frame (creations, edits, removals), in order.
  std::span<const ObjectEvent> frame_events() const { return object_events_; }
  // The voxel objects drawn last frame.
  std::size_t drawn_objects() const { return drawn_objects_; }
  // Whether this frame drew some object below full detail under GameSettings::refinement.
  bool refining() const { return refining_; }

 private:
  Game(scenes::Scene scene, const GameSettings& settings);
  Result<void> load();
  void run_script();
  void apply_blast(const scenes::ScriptedBlast& blast);
  void apply_carve(const scenes::ScriptedCarve& carve);
  void apply_clip(const scenes::ScriptedClip& clip);
  void expire_projectiles();
  void sync_octrees();
  Result<void> render_frame();
  float screen_size(ObjectId id) const;
  void note_refinements(std::span<const OctreePublication> published);
  DrawnLevels drawn_levels(ObjectId id, int depth) const;

  struct LiveProjectile {
    physics::BodyHandle body;
    double fired_at = 0.0;
  };

  scenes::Scene scene_;
  GameSettings settings_;
  FrameProfiler profiler_;
  CostReport costs_;
  physics::Simulation simulation_;
  ObjectOctrees octrees_;
  std::unique_ptr<Renderer> renderer_;
  ObjectRegistry objects_;
  StaticObjects statics_;                  // static objects; every object when nothing moves
  std::unique_ptr<PhysicsVolumes> bodies_;  // the world's voxel bodies, with a world
  std::vector<ObjectEvent> object_events_;  // reused each frame
  std::size_t loaded_bodies_ = 0;           // voxel bodies the scene put in the world
  scenes::Scene played_;
  std::size_t next_shot_ = 0, next_blast_ = 0, next_carve_ = 0, next_clip_ = 0, next_camera_ = 0;
  std::vector<LiveProjectile> projectiles_;
  std::vector<physics::BodyHandle> scratch_bodies_;
  std::vector<physics::ShapeBox> scratch_boxes_;
  GameCounters counters_;
  std::size_t drawn_objects_ = 0;
  std::vector<render::RenderObject> render_objects_;  // reused each frame
  std::vector<render::RenderObject> blend_objects_;   // the level faded into (refinement blend)
  std::vector<render::CpuRenderObject> cpu_objects_, cpu_blend_objects_;  // the same, for the CPU caster
  std::unordered_map<std::uint64_t, std::uint64_t> refined_since_;  // object key -> frame its version showed
  bool refining_ = false;
  DebrisParticles debris_;
  double debris_time_s_ = 0.0;  // the scene time the particles were last moved to
};

}  // namespace rubble::runtime
