#include "scenes/scene.hpp"

#include <algorithm>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "rubble/core/file.hpp"
#include "rubble/voxel/json_parse.hpp"
#include "scenes/scene_file.hpp"
#include "scenes/volume_files.hpp"

namespace rubble::scenes {

bool Scene::needs_physics() const {
  if (!shots.empty() || !blasts.empty() || !carves.empty()) return true;
  for (const SceneObject& o : objects)
    if (o.kind == ObjectKind::Prop) return true;
  return false;
}

std::string Scene::clip_problem(std::string_view object, bool physics) const {
  const auto it = std::find_if(objects.begin(), objects.end(), [&](const SceneObject& o) { return o.volume.name == object; });
  if (it == objects.end()) {
    std::string names;
    for (const SceneObject& o : objects) names += (names.empty() ? "" : ", ") + o.volume.name;
    return str("no object named \"", object, "\" in scene '", name, "' (its objects: ", names, ")");
  }
  if (it->kind != ObjectKind::Static && physics)
    return str("\"", object, "\" is a physics object (a ", it->kind == ObjectKind::Prop ? "prop" : "wall",
               ") in scene '", name, "'; clips edit static objects (break walls and props with carve)");
  return {};
}

std::vector<SceneInfo> scene_list() {
  std::vector<SceneInfo> out;
  std::error_code ec;
  const std::filesystem::path dir = default_assets_dir() / "scenes";
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() != ".json") continue;
    SceneInfo info{entry.path().stem().string(), "", entry.path()};
    // Only the description is read here (a scene's volumes load when it plays); "description"
    // is optional in a scene file, so a scene without one is listed as such, not as unreadable.
    auto bytes = read_file_text(entry.path(), 16u << 20);
    auto doc = bytes ? voxel::parse_json_text(bytes.value(), entry.path().string()) : Result<nlohmann::json>(bytes.error());
    const nlohmann::json* d = nullptr;
    if (doc && doc->is_object() && doc->contains("description")) d = &doc.value()["description"];
    if (!doc)
      info.description = "(cannot be read: " + doc.error().message + ")";
    else if (!doc->is_object())
      info.description = "(cannot be read: not a JSON object; run it to see why)";
    else if (d == nullptr)
      info.description = "(no description)";
    else if (d->is_string())
      info.description = d->get<std::string>();
    else
      info.description = "(cannot be read: its description is not a string; run it to see why)";
    out.push_back(std::move(info));
  }
  std::sort(out.begin(), out.end(), [](const SceneInfo& a, const SceneInfo& b) { return a.name < b.name; });
  return out;
}

bool names_scene_file(std::string_view name) {
  return name.find('/') != std::string_view::npos || is_vox_path(std::filesystem::path(name)) ||
         (name.size() > 5 && name.ends_with(".json"));
}

Result<Scene> make_scene(std::string_view name, const std::filesystem::path& data_dir) {
  if (is_vox_path(std::filesystem::path(name))) return load_vox_scene(std::filesystem::path(name));
  if (names_scene_file(name)) return load_scene_file(std::filesystem::path(name), data_dir);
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

}  // namespace rubble::scenes
