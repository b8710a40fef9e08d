#include "scene.hpp"

#include <algorithm>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "rubble/core/file.hpp"
#include "rubble/voxel/json_parse.hpp"
#include "scene_file.hpp"

namespace rubble::game {

bool Scene::needs_physics() const {
  if (!shots.empty() || !blasts.empty() || !carves.empty()) return true;
  for (const SceneObject& o : objects)
    if (o.kind == ObjectKind::Prop) return true;
  return false;
}

std::vector<SceneInfo> scene_list() {
  std::vector<SceneInfo> out;
  std::error_code ec;
  const std::filesystem::path dir = default_assets_dir() / "scenes";
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() != ".json") continue;
    SceneInfo info{entry.path().stem().string(), "", entry.path()};
    auto bytes = read_file_bytes(entry.path(), 16u << 20);
    nlohmann::json doc;  // the one JSON reader (depth and keys checked); null when unreadable
    if (bytes) {
      const std::string_view text(reinterpret_cast<const char*>(bytes->data()), bytes->size());
      if (auto parsed = voxel::parse_json_text(text, entry.path().string())) doc = std::move(parsed).value();
    }
    if (doc.is_object() && doc.contains("description") && doc["description"].is_string())
      info.description = doc["description"].get<std::string>();
    else
      info.description = "(cannot be read: run it to see why)";
    out.push_back(std::move(info));
  }
  std::sort(out.begin(), out.end(), [](const SceneInfo& a, const SceneInfo& b) { return a.name < b.name; });
  return out;
}

Result<Scene> make_scene(std::string_view name, const std::filesystem::path& data_dir) {
  const auto ends_with = [&](std::string_view ext) {
    return name.size() > ext.size() && name.substr(name.size() - ext.size()) == ext;
  };
  if (ends_with(".vox")) return load_vox_scene(std::filesystem::path(name));
  const bool is_file = name.find('/') != std::string_view::npos || ends_with(".json");
  if (is_file) return load_scene_file(std::filesystem::path(name), data_dir);
  const std::filesystem::path path = default_assets_dir() / "scenes" / (std::string(name) + ".json");
  if (!std::filesystem::is_regular_file(path)) {
    std::string known;
    for (const SceneInfo& i : scene_list()) known += std::string(known.empty() ? "" : ", ") + i.name;
    return make_error("unknown scene '", name, "' (known: ", known.empty() ? "none found" : known, "; scenes are read from ",
                      path.parent_path().string(), ", set $RUBBLE_ASSETS to move them)");
  }
  return load_scene_file(path, data_dir);
}

namespace {

// The one rule for the folders the program reads: the environment variable if set, else the
// checkout's folder this build was made from (if it is still there), else a path relative to
// the working directory.
std::filesystem::path locate_dir(const char* env_var, const char* built_in, const char* fallback) {
  if (const char* env = std::getenv(env_var); env != nullptr && *env != '\0') return env;
  if (built_in != nullptr && std::filesystem::exists(built_in)) return built_in;
  return fallback;
}

}  // namespace

std::filesystem::path default_data_dir() {
#ifdef RUBBLE_DEFAULT_DATA_DIR
  return locate_dir("RUBBLE_DATA", RUBBLE_DEFAULT_DATA_DIR, "../shared/testdata");
#else
  return locate_dir("RUBBLE_DATA", nullptr, "../shared/testdata");
#endif
}

std::filesystem::path default_assets_dir() {
#ifdef RUBBLE_DEFAULT_ASSETS_DIR
  return locate_dir("RUBBLE_ASSETS", RUBBLE_DEFAULT_ASSETS_DIR, "assets");
#else
  return locate_dir("RUBBLE_ASSETS", nullptr, "assets");
#endif
}

}  // namespace rubble::game
