#include "scene_generators.hpp"

namespace rubble::game {
namespace {

voxel::MaterialVolume empty_volume(glm::ivec3 dims, std::string name) {
  voxel::MaterialVolume m;
  auto v = voxel::Volume8::create(dims);
  RUBBLE_ASSERT(v.ok(), "generated volumes have checked dims");
  m.indices = std::move(v).value();
  m.name = std::move(name);
  m.palette.size = 256;
  return m;
}

}  // namespace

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

voxel::MaterialVolume crate(int n, std::string name) {
  RUBBLE_ASSERT(n >= 2, "a crate needs at least 2 voxels a side");
  voxel::MaterialVolume m = empty_volume(glm::ivec3(n), std::move(name));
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

}  // namespace rubble::game
