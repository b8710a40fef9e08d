#include "scenes/scene_generators.hpp"

#include <algorithm>
#include <cmath>

namespace rubble::scenes {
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

voxel::MaterialVolume solid_box(glm::ivec3 dims, std::string name) {
  voxel::MaterialVolume m = empty_volume(dims, std::move(name));
  m.palette.colours[1] = {200, 160, 100, 255};
  for (auto& v : m.indices.mutable_data()) v = 1;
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

voxel::MaterialVolume barrel(int n, int height, bool hollow, std::string name) {
  RUBBLE_ASSERT(n >= 4 && height >= 4, "a barrel needs at least 4 voxels each way");
  voxel::MaterialVolume m = empty_volume(glm::ivec3(n, height, n), std::move(name));
  m.palette.colours[1] = {150, 98, 56, 255};  // staves
  m.palette.colours[2] = {128, 82, 46, 255};  // staves, the other shade
  m.palette.colours[3] = {70, 70, 76, 255};   // hoops
  m.palette.colours[4] = {112, 72, 40, 255};  // inside
  const float c = 0.5f * static_cast<float>(n);
  const float half_h = 0.5f * static_cast<float>(height);
  const float thick = std::max(1.0f, 0.12f * static_cast<float>(n));
  auto data = m.indices.mutable_data();
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < n; ++x) {
        const float dx = static_cast<float>(x) + 0.5f - c, dz = static_cast<float>(z) + 0.5f - c;
        const float h = (static_cast<float>(y) + 0.5f - half_h) / half_h;  // -1..1
        const float outer = c * (0.85f + 0.15f * (1.0f - h * h));
        const float r = std::sqrt(dx * dx + dz * dz);
        const bool lid = y == 0 || y == height - 1;
        if (r > outer || (hollow && r < outer - thick && !lid)) continue;
        if (r < outer - thick && !lid) {
          data[m.indices.index(x, y, z)] = 4;
          continue;
        }
        const bool hoop = std::abs(std::abs(h) - 0.6f) < 0.08f;
        const int stave = static_cast<int>((std::atan2(dz, dx) + 3.14159265f) / 6.2831853f * 12.0f);
        data[m.indices.index(x, y, z)] = hoop ? 3 : static_cast<std::uint8_t>(1 + stave % 2);
      }
  return m;
}

voxel::MaterialVolume building(glm::ivec3 dims, int wall, int storey, std::string name) {
  RUBBLE_ASSERT(dims.x >= 8 && dims.y >= 8 && dims.z >= 8 && wall >= 1 && storey >= 4, "building: too small");
  voxel::MaterialVolume m = brick_wall(dims, std::move(name));  // brick courses everywhere, then carved
  m.palette.colours[4] = {120, 120, 124, 255};                   // floor slabs
  auto data = m.indices.mutable_data();
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x) {
        const bool in_x = x >= wall && x < dims.x - wall, in_z = z >= wall && z < dims.z - wall;
        const std::size_t i = m.indices.index(x, y, z);
        if (in_x && in_z) {
          // Inside: a slab at the foot of each storey, air above it.
          data[i] = y % storey < wall ? 4 : 0;
          continue;
        }
        // The outer walls: a window in the middle of each 12-voxel bay of every storey, and a
        // door in the middle of the -z side on the ground floor.
        const int along = in_x ? x : z;
        const int level_y = y % storey;
        const bool window = along % 12 >= 4 && along % 12 < 9 && level_y >= storey / 3 && level_y < storey * 3 / 4 &&
                            along >= wall && along < (in_x ? dims.x : dims.z) - wall;
        const bool door = z < wall && y < storey * 3 / 4 && y >= wall && std::abs(x - dims.x / 2) < 4;
        if (window || door) data[i] = 0;
      }
  return m;
}

}  // namespace rubble::scenes
