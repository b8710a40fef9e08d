#include "rubble/voxel/material_volume.hpp"

namespace rubble::voxel {

Result<void> MaterialVolume::validate() const {
  const glm::ivec3 d = indices.dims();
  const auto data = indices.data();
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (data[i] < palette.size) continue;
    const int x = static_cast<int>(i % static_cast<std::size_t>(d.x));
    const int y = static_cast<int>((i / static_cast<std::size_t>(d.x)) % static_cast<std::size_t>(d.y));
    const int z = static_cast<int>(i / (static_cast<std::size_t>(d.x) * static_cast<std::size_t>(d.y)));
    return make_error(name.empty() ? "material volume" : name, ": voxel (", x, ",", y, ",", z,
                      ") uses palette index ", int(data[i]), " but the palette has only ",
                      palette.size, " entries");
  }
  return success();
}

}  // namespace rubble::voxel
