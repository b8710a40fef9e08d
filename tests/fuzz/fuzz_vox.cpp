// Fuzzes the .vox importer: any bytes must give a VoxFile or an Error, never a crash, hang or
// huge allocation. Small limits keep each input cheap.
#include <cstdint>
#include <span>

#include "rubble/voxel/vox_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rubble::voxel::VoxLimits limits;
  limits.max_axis = 256;
  limits.max_total_voxels = 1u << 22;
  limits.max_placed_voxels = 1u << 22;
  limits.max_instances = 1024;
  auto file = rubble::voxel::parse_vox(std::span(data, size), "fuzz.vox", limits);
  if (file) {
    for (std::size_t i = 0; i < file.value().models.size(); ++i)
      (void)file.value().material(i, "fuzz").validate();
    // The scene graph's instances (parse_vox bounded them) turned, and their cells as `info`
    // lists them.
    int placed = 0;
    for (const auto& p : file.value().instances) {
      if (++placed > 64) break;
      glm::ivec3 low, high;
      (void)file.value().placed_material(p, low).validate();
      file.value().placed_cells(p, low, high);
    }
  }
  return 0;
}
