#pragma once
// Replay files (JSON lines, docs/formats.md): the scene a replay names, loaded with the
// replay's events in place of its own, and the writer `rubble record` uses. The reader is
// parse_replay in scene_file.hpp.

#include <filesystem>
#include <cstdint>
#include <string>

#include "rubble/core/result.hpp"
#include "scenes/scene.hpp"

namespace rubble::scenes {

// The scene the replay's header names (a shipped scene, or a scene file relative to the
// replay's folder), with the replay's events and checks instead of its own.
Result<Scene> load_replay_scene(const std::filesystem::path& replay, const std::filesystem::path& data_dir);

// The one rule for the scene path in a replay's header: a scene file's relative path is
// relative to the replay's folder (a shipped scene's name and an absolute path are kept), so a
// replay finds its scene from any working folder. As_opened turns the header's name into one
// this process opens; as_written turns a path this process opens (relative to the working
// folder) into the header's, for a replay written at `replay`.
std::string replay_scene_as_opened(const std::string& header_scene, const std::filesystem::path& replay);
std::string replay_scene_as_written(const std::string& scene, const std::filesystem::path& replay);

// A replay's text: `header` as the first line, then every event and check of `events` merged
// in tick order (ticks = time_s * tick_hz, rounded). Checks come last in their tick.
std::string replay_text(const ReplayHeader& header, const Scene& events);

// A hash as a check line writes it: 16 lower-case hex digits.
std::string hash_hex(std::uint64_t hash);

}  // namespace rubble::scenes
