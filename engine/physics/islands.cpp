#include "rubble/physics/islands.hpp"

namespace rubble::physics {

void find_islands(const voxel::Volume8& volume, const voxel::DirtyBox& anchor_in, IslandMap& out) {
  const glm::ivec3 d = volume.dims();
  const voxel::DirtyBox anchor = anchor_in.clamped(d);
  const auto data = volume.data();
  out.labels.assign(data.size(), 0);
  out.islands.clear();
  const std::size_t sx = 1, sy = static_cast<std::size_t>(d.x),
                    sz = static_cast<std::size_t>(d.x) * d.y;
  for (std::size_t seed = 0; seed < data.size(); ++seed) {
    if (data[seed] == 0 || out.labels[seed] != 0) continue;
    Island island;
    island.label = static_cast<std::uint32_t>(out.islands.size() + 1);
    out.labels[seed] = island.label;
    out.stack.clear();
    out.stack.push_back(static_cast<std::uint32_t>(seed));
    bool first = true;
    while (!out.stack.empty()) {
      const std::size_t i = out.stack.back();
      out.stack.pop_back();
      const int x = static_cast<int>(i % sy);
      const int y = static_cast<int>((i / sy) % static_cast<std::size_t>(d.y));
      const int z = static_cast<int>(i / sz);
      const glm::ivec3 p(x, y, z);
      ++island.voxels;
      if (first) {
        island.bounds = {p, p + 1};
        first = false;
      } else {
        island.bounds.min = glm::min(island.bounds.min, p);
        island.bounds.max = glm::max(island.bounds.max, p + 1);
      }
      if (!island.anchored && anchor.contains(p)) island.anchored = true;
      auto visit = [&](bool inside, std::size_t j) {
        if (inside && data[j] != 0 && out.labels[j] == 0) {
          out.labels[j] = island.label;
          out.stack.push_back(static_cast<std::uint32_t>(j));
        }
      };
      visit(x > 0, i - sx);
      visit(x + 1 < d.x, i + sx);
      visit(y > 0, i - sy);
      visit(y + 1 < d.y, i + sy);
      visit(z > 0, i - sz);
      visit(z + 1 < d.z, i + sz);
    }
    out.islands.push_back(island);
  }
}

voxel::MaterialVolume crop_island(const voxel::MaterialVolume& source, const IslandMap& map,
                                  const Island& island) {
  voxel::MaterialVolume result;
  result.palette = source.palette;
  result.name = source.name;
  const glm::ivec3 size = island.bounds.size();
  auto created = voxel::Volume8::create(size, source.indices.spacing());
  RUBBLE_ASSERT(created.ok(), "crop_island: an island is never larger than its source");
  result.indices = std::move(created).value();
  auto dst = result.indices.mutable_data();
  const auto src = source.indices.data();
  for (int z = 0; z < size.z; ++z)
    for (int y = 0; y < size.y; ++y)
      for (int x = 0; x < size.x; ++x) {
        const glm::ivec3 p = island.bounds.min + glm::ivec3(x, y, z);
        const std::size_t i = source.indices.index(p.x, p.y, p.z);
        if (map.labels[i] == island.label) dst[result.indices.index(x, y, z)] = src[i];
      }
  return result;
}

voxel::DirtyBox erase_island(voxel::Volume8& volume, const IslandMap& map, const Island& island) {
  auto data = volume.mutable_data();
  const voxel::DirtyBox& b = island.bounds;
  for (int z = b.min.z; z < b.max.z; ++z)
    for (int y = b.min.y; y < b.max.y; ++y)
      for (int x = b.min.x; x < b.max.x; ++x) {
        const std::size_t i = volume.index(x, y, z);
        if (map.labels[i] == island.label) data[i] = 0;
      }
  return b;
}

}  // namespace rubble::physics
