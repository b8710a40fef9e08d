#pragma once
// Scene files: a scene as data (assets/scenes/*.json) and its scripted replay
// (assets/replays/*.jsonl). The format is in README.md ("Scene files"). Every problem is
// refused with the file, the JSON path of the value (`objects[3].source.dims`) and what was
// expected; nothing is half-loaded.
//
// Paths inside a scene file resolve against the scene file's folder first, then the data
// directory (the shared test data); absolute paths are taken as they are.

#include <filesystem>
#include <string_view>

#include "rubble/core/result.hpp"
#include "scenes/scene.hpp"

namespace rubble::scenes {

// Where a scene file's relative paths are looked up.
struct ScenePaths {
  std::filesystem::path scene_dir;  // the folder of the scene file
  std::filesystem::path data_dir;   // then here
};

// Limits that keep a hostile or mistaken file from asking for unbounded memory: checked before
// anything is allocated for an object.
struct SceneLimits {
  int max_objects = 4096;
  int max_generated_axis = 512;                 // voxels per axis of a generated object
  std::uint64_t max_voxels = std::uint64_t{1} << 30;  // all objects together
};

// Parses scene JSON text; `source` names it in messages.
Result<Scene> parse_scene(std::string_view json_text, std::string_view source, const ScenePaths& paths,
                          const SceneLimits& limits = {});
Result<Scene> load_scene_file(const std::filesystem::path& path, const std::filesystem::path& data_dir);
// A MagicaVoxel file played as a scene (`play --scene FILE.vox`): every model of its scene
// graph an object where the file places it (hidden nodes and layers left out), walls for what
// stands on the ground and props for the rest, on the ground and centred; no replay.
Result<Scene> load_vox_scene(const std::filesystem::path& path, float voxel_size = 0.05f);

// Reads a replay (JSON lines): a header {"rubble_replay": 1, "scene": ..., "seed": N,
// "tick_hz": 60, "ticks": N}, then events in tick order: {"tick": N, "fire": {"from": [x,y,z],
// "to": [x,y,z], "speed": m/s}} and {"tick": N, "blast": {"at": [x,y,z], "radius": m,
// "impulse": N s}}. Adds the events to `scene` (times = tick / tick_hz); a bad line is refused
// with its line number.
Result<void> parse_replay(std::string_view text, std::string_view source, Scene& scene);
Result<void> load_replay(const std::filesystem::path& path, Scene& scene);

}  // namespace rubble::scenes
