#pragma once
// Scenes: what a run of the game holds. A scene lists its voxel objects (props that move,
// walls that break), the scripted shots and blasts of its replay, and where the camera looks.
// A scene with no props and no shots or blasts needs no physics (nothing can move or break);
// the game then never creates a physics world. Scenes are data: assets/scenes/NAME.json, read by
// scene_file.hpp.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "rubble/core/result.hpp"
#include "rubble/voxel/dirty_box.hpp"
#include "rubble/voxel/material_volume.hpp"

namespace rubble::scenes {

// prop: a dynamic body. wall: static and destructible; pieces that lose the anchor fall.
// static: never moves or breaks (scenery; drawn, and collided with when there is physics).
enum class ObjectKind : std::uint8_t { Prop, Wall, Static };

struct SceneObject {
  voxel::MaterialVolume volume;
  ObjectKind kind = ObjectKind::Prop;
  float voxel_size = 0.1f;   // metres
  float density = 600.0f;    // kg/m^3
  glm::dvec3 position{0.0};  // world position of the volume's low corner
  double yaw_degrees = 0.0;  // about +y
  glm::vec3 velocity{0.0f};  // props: m/s at the start
  // Walls: the voxels in this box hold the wall up. Empty: its bottom layer (y == 0).
  voxel::DirtyBox anchor;
};

// A projectile fired at `time_s` (scene time) from `from` with `velocity`.
struct ScriptedShot {
  double time_s = 0.0;
  glm::dvec3 from{0.0};
  glm::vec3 velocity{0.0f};
  // As a replay names it (velocity = normalize(to - from) * speed), kept so a recording writes
  // the very numbers it read.
  glm::dvec3 to{0.0};
  double speed = 0.0;
};

// An explosion: carves every voxel object within `radius` of `point` and pushes what moves.
struct ScriptedBlast {
  double time_s = 0.0;
  glm::dvec3 point{0.0};
  float radius = 0.5f;
  float impulse = 50.0f;  // N s at the centre, falling off with distance
};

// A sphere of voxels removed from every object it touches (a replay's `carve`; nothing is pushed).
struct ScriptedCarve {
  double time_s = 0.0;
  glm::dvec3 point{0.0};
  float radius = 0.2f;
};

// The 2011 study's deformation (a replay's `clip`): the first `percent` of the named object
// along `axis` (0 x, 1 y, 2 z) emptied.
struct ScriptedClip {
  double time_s = 0.0;
  std::string object;
  int axis = 0;
  float percent = 0.0f;
};

// A replay's checkpoint: the state hashes its recording saw at the end of tick `tick`.
struct ReplayCheck {
  std::int64_t tick = 0;
  std::uint64_t state = 0, physics = 0, volumes = 0, octrees = 0;
};

// A replay's length at most: an hour at the 60 Hz step, as a scene's duration_s (checked
// before a tick is played; `record --ticks` takes the same bound).
inline constexpr std::int64_t kMaxReplayTicks = 3600 * 60;

// The octree rebuild strategies by name, in the order of runtime's RebuildStrategy: a
// replay's header is checked against them where it is read.
inline constexpr std::array<std::string_view, 3> kRebuildStrategyNames{"keep-complete", "incremental", "study"};

// A replay file's header.
struct ReplayHeader {
  std::string scene;         // the scene it plays: a shipped scene's name or a scene file
  std::uint64_t seed = 0;
  double tick_hz = 60.0;
  std::int64_t ticks = 0;    // its length
  std::string build;         // the build that recorded it (record writes it; optional)
  std::string scene_hash;    // of the scene and its assets when recorded (optional)
  // What the checks were recorded with (record writes them): the octree hashes hold for this
  // rebuild strategy and work-unit budget only.
  std::string strategy;
  std::uint32_t octree_budget = 0;
};

struct SceneCamera {
  glm::vec3 target{0.0f};
  float radius = 3.0f;          // of the scene around the target
  float azimuth_degrees = 20.0f;
  float elevation_degrees = 15.0f;
  float distance = 2.5f;        // in radii
};

// How a scene wants its octrees built and its physics stepped (a scene file's `settings`).
// Unset values keep the game's defaults; the command line (play --threads) wins over the scene.
struct SceneSettings {
  float octree_threshold = 0.0f;     // alpha 0..1 above which a voxel counts
  int octree_max_depth = -1;         // -1: full depth (exact to the voxel)
  bool octree_dedicated_thread = false;  // one dedicated worker thread instead of the pool
  int octree_workers = 0;            // pool threads; 0: hardware threads - 1
  int physics_substeps = 4;          // internal steps per 1/60 s step (4 = 240 Hz)
  int solver_iterations = 10;
};

struct Scene {
  std::string name;
  std::string description;
  std::vector<SceneObject> objects;
  std::vector<ScriptedShot> shots;     // sorted by time
  std::vector<ScriptedBlast> blasts;   // sorted by time
  std::vector<ScriptedCarve> carves;   // sorted by time
  std::vector<ScriptedClip> clips;     // sorted by time
  struct CameraMove {
    double time_s = 0.0;
    SceneCamera camera;
  };
  std::vector<CameraMove> camera_moves;  // sorted by time
  std::vector<ReplayCheck> checks;       // sorted by tick
  ReplayHeader replay;                   // of the replay loaded into the scene, if any
  bool ground = true;
  double duration_s = 8.0;             // a headless run's length
  SceneCamera camera;
  SceneSettings settings;
  float projectile_radius = 0.02f;
  float projectile_mass = 0.05f;
  float damage_radius = 0.25f;         // metres carved where a projectile hits
  float penetration = 0.15f;           // the carve's centre, past the hit along the shot

  // True when something can move or break: the scene needs physics.
  bool needs_physics() const;
  // Why a clip (the study's deformation) of `object` cannot be played in this scene, or "" when
  // it can: it names no object, or a physics object (clips edit static objects; every object
  // is static when the scene plays without physics: `physics` is needs_physics() of the scene
  // with the events it will play). The one rule for replays and experiments.
  std::string clip_problem(std::string_view object, bool physics) const;
};

// The shipped scenes (assets/scenes/*.json), by name, with their descriptions; a scene without
// one is listed as "(no description)", a file that cannot be read with its error instead.
struct SceneInfo {
  std::string name;
  std::string description;
  std::filesystem::path path;
};
std::vector<SceneInfo> scene_list();

// Whether a scene name is a file's path rather than a shipped scene's name: it holds a '/',
// ends in .json, or is a MagicaVoxel file (is_vox_path: .vox in any case).
bool names_scene_file(std::string_view name);

// Loads a scene: a shipped one by name ("demo", the default), or any scene file
// (names_scene_file): a .vox (any case) as the file places its models, else a JSON scene file.
// `data_dir` holds the shared test data that scene files name; a missing or bad file is an
// error that names the file and the place in it.
Result<Scene> make_scene(std::string_view name_or_file, const std::filesystem::path& data_dir);

// Where the shared test data is: $RUBBLE_DATA, else the checkout's ../shared/testdata.
std::filesystem::path default_data_dir();
// Where the shipped assets (scenes/, replays/) are: $RUBBLE_ASSETS, else the checkout's assets/.
std::filesystem::path default_assets_dir();

}  // namespace rubble::scenes
