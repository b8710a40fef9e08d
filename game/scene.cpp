#include "scene.hpp"

#include <cmath>
#include <cstdlib>

#include "rubble/core/rng.hpp"
#include "rubble/voxel/vox_io.hpp"

namespace rubble::game {
namespace {

voxel::MaterialVolume empty_volume(glm::ivec3 dims, std::string name) {
  voxel::MaterialVolume m;
  auto v = voxel::Volume8::create(dims);
  RUBBLE_ASSERT(v.ok(), "scene volumes have small fixed dims");
  m.indices = std::move(v).value();
  m.name = std::move(name);
  m.palette.size = 256;
  return m;
}

// Bricks of 8 x 4 voxels (plus mortar), every other course shifted by half a brick, two
// shades so the courses read at a distance.
voxel::MaterialVolume brick_wall(glm::ivec3 dims, std::string name) {
  voxel::MaterialVolume m = empty_volume(dims, std::move(name));
  m.palette.colours[1] = {172, 74, 52, 255};
  m.palette.colours[2] = {150, 62, 45, 255};
  m.palette.colours[3] = {190, 182, 168, 255};
  auto data = m.indices.mutable_data();
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x) {
        const int course = y / 5;
        const int xs = x + (course % 2) * 4;
        const bool mortar = y % 5 == 4 || xs % 9 == 8;
        data[m.indices.index(x, y, z)] = mortar ? 3 : static_cast<std::uint8_t>(1 + ((xs / 9 + course) % 2));
      }
  return m;
}

// A wooden crate: dark edges, lighter planks.
voxel::MaterialVolume crate(int n) {
  voxel::MaterialVolume m = empty_volume(glm::ivec3(n), "crate");
  m.palette.colours[1] = {196, 150, 92, 255};
  m.palette.colours[2] = {120, 84, 48, 255};
  auto data = m.indices.mutable_data();
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const int edges = (x == 0 || x == n - 1) + (y == 0 || y == n - 1) + (z == 0 || z == n - 1);
        data[m.indices.index(x, y, z)] = edges >= 2 ? 2 : 1;
      }
  return m;
}

Result<voxel::MaterialVolume> vox_model(const std::filesystem::path& data_dir, const char* file) {
  const std::filesystem::path path = data_dir / "vox" / file;
  RUBBLE_TRY(voxel::VoxFile vox, voxel::load_vox(path));
  if (vox.models.empty()) return make_error(path.string(), ": holds no model");
  return vox.material(0, file);
}

Scene demo_scene(const std::filesystem::path& data_dir, std::uint64_t seed, Result<void>& status) {
  Scene s;
  s.name = "demo";
  s.description = "a brick wall and a pillar shot apart, crates, a knight and a teapot, one blast";
  s.duration_s = 8.0;
  s.camera = {glm::vec3(0.0f, 1.1f, 0.0f), 3.6f, 22.0f, 14.0f, 1.9f};

  const glm::ivec3 wall_dims(96, 48, 6);
  s.objects.push_back({brick_wall(wall_dims, "wall"), 0.05f, 1800.0f, glm::dvec3(-2.4, 0.0, -0.15), 0.0, true});
  s.objects.push_back({brick_wall(glm::ivec3(10, 60, 6), "pillar"), 0.05f, 1800.0f, glm::dvec3(2.9, 0.0, 0.5), 0.0, true});
  for (int i = 0; i < 3; ++i)
    s.objects.push_back({crate(8), 0.1f, 500.0f, glm::dvec3(-3.6, 0.8 * i + 0.001, 0.9), 4.0 * i, false});
  auto knight = vox_model(data_dir, "chr_knight.vox");
  auto teapot = vox_model(data_dir, "teapot.vox");
  if (!knight) status = Result<void>(knight.error());
  else if (!teapot) status = Result<void>(teapot.error());
  if (!knight || !teapot) return s;
  s.objects.push_back({std::move(knight).value(), 0.05f, 900.0f, glm::dvec3(0.9, 0.001, 1.6), -30.0, false});
  // The teapot is a breakable statue: as a dynamic prop its 28K-voxel shell is ~2000 merged
  // boxes resting on the ground, which cost 5 ms of every 60 Hz step (measured in this scene).
  s.objects.push_back({std::move(teapot).value(), 0.015f, 1200.0f, glm::dvec3(-1.9, 0.0, 1.8), 10.0, true});

  // The replay: a gun beside the camera cuts a slot across the wall (the top breaks off and
  // falls), knocks out the pillar's foot, then a blast where the wall's top came down, then
  // shots at the props. Seeded spread, so every run with the same seed is the same replay.
  Rng rng(seed);
  const glm::dvec3 gun(0.4, 1.5, 7.0);
  auto shoot = [&](double t, glm::dvec3 aim) {
    aim += glm::dvec3(rng.uniform(-0.02f, 0.02f), rng.uniform(-0.02f, 0.02f), 0.0);
    s.shots.push_back({t, gun, glm::vec3(glm::normalize(aim - gun) * 300.0)});
  };
  double t = 0.5;
  for (int i = 0; i < 37; ++i, t += 0.08) shoot(t, glm::dvec3(-2.34 + i * 0.13, 0.55 + 0.03 * std::sin(i * 0.7), 0.15));
  for (int i = 0; i < 10; ++i, t += 0.08) shoot(t, glm::dvec3(2.95 + 0.1 * (i % 5), 0.45 + 0.1 * (i / 5), 0.8));
  s.blasts.push_back({t + 0.8, glm::dvec3(0.0, 0.3, 0.6), 0.6f, 400.0f});
  t += 1.4;
  for (int i = 0; i < 6; ++i, t += 0.15) shoot(t, glm::dvec3(-3.2, 0.4 + 0.8 * (i % 3), 1.3));
  for (int i = 0; i < 4; ++i, t += 0.15) shoot(t, glm::dvec3(1.4, 0.5, 1.9));
  for (int i = 0; i < 6; ++i, t += 0.15) shoot(t, glm::dvec3(-1.6 + 0.15 * i, 0.4, 2.3));
  return s;
}

Scene gallery_scene(const std::filesystem::path& data_dir, Result<void>& status) {
  Scene s;
  s.name = "gallery";
  s.description = "static .vox models and nothing that moves: no physics is created";
  s.duration_s = 1.0;
  s.camera = {glm::vec3(0.0f, 1.0f, 0.0f), 3.0f, 30.0f, 20.0f, 1.8f};
  const char* files[] = {"monu1.vox", "chr_knight.vox", "deer.vox"};
  const glm::dvec3 where[] = {{-3.2, 0.0, -1.5}, {1.0, 0.0, 0.5}, {-0.5, 0.0, 1.2}};
  const float sizes[] = {0.05f, 0.05f, 0.02f};
  for (int i = 0; i < 3; ++i) {
    auto m = vox_model(data_dir, files[i]);
    if (!m) {
      status = Result<void>(m.error());
      return s;
    }
    s.objects.push_back({std::move(m).value(), sizes[i], 1000.0f, where[i], 0.0, true});
  }
  return s;
}

}  // namespace

bool Scene::needs_physics() const {
  if (!shots.empty() || !blasts.empty()) return true;
  for (const SceneObject& o : objects)
    if (!o.is_static) return true;
  return false;
}

std::vector<SceneInfo> scene_list() {
  return {{"demo", "a brick wall and a pillar shot apart, crates, a knight and a teapot, one blast (default)"},
          {"gallery", "static .vox models and nothing that moves: no physics is created"}};
}

Result<Scene> make_scene(std::string_view name, const std::filesystem::path& data_dir, std::uint64_t seed) {
  Result<void> status = success();
  Scene s;
  if (name == "demo") {
    s = demo_scene(data_dir, seed, status);
  } else if (name == "gallery") {
    s = gallery_scene(data_dir, status);
  } else {
    std::string known;
    for (const SceneInfo& i : scene_list()) known += std::string(known.empty() ? "" : ", ") + std::string(i.name);
    return make_error("unknown scene '", name, "' (known: ", known, ")");
  }
  if (!status) return make_error("scene '", name, "': ", status.error().message);
  return s;
}

std::filesystem::path default_data_dir() {
  if (const char* env = std::getenv("RUBBLE_DATA"); env != nullptr && *env != '\0') return env;
#ifdef RUBBLE_DEFAULT_DATA_DIR
  if (std::filesystem::exists(RUBBLE_DEFAULT_DATA_DIR)) return RUBBLE_DEFAULT_DATA_DIR;
#endif
  return "../shared/testdata";
}

}  // namespace rubble::game
