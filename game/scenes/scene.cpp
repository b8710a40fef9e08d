#include "scene.hpp"

#include <algorithm>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "rubble/core/file.hpp"
#include "scene_file.hpp"

namespace rubble::game {

bool Scene::needs_physics() const {
  if (!shots.empty() || !blasts.empty()) return true;
  for (const SceneObject& o : objects)
    if (!o.is_static) return true;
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
    const auto doc = bytes ? nlohmann::json::parse(bytes->begin(), bytes->end(), nullptr, false) : nlohmann::json();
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

std::filesystem::path default_data_dir() {
  if (const char* env = std::getenv("RUBBLE_DATA"); env != nullptr && *env != '\0') return env;
#ifdef RUBBLE_DEFAULT_DATA_DIR
  if (std::filesystem::exists(RUBBLE_DEFAULT_DATA_DIR)) return RUBBLE_DEFAULT_DATA_DIR;
#endif
  return "../shared/testdata";
}

std::filesystem::path default_assets_dir() {
  if (const char* env = std::getenv("RUBBLE_ASSETS"); env != nullptr && *env != '\0') return env;
#ifdef RUBBLE_DEFAULT_ASSETS_DIR
  if (std::filesystem::exists(RUBBLE_DEFAULT_ASSETS_DIR)) return RUBBLE_DEFAULT_ASSETS_DIR;
#endif
  return "assets";
}

}  // namespace rubble::game
