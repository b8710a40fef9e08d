#pragma once
// Connectivity of a voxel object: 6-connected islands of solid voxels, which of them reach an
// anchor region (the ground, or a declared region of a wall), and cropping an island out into
// its own material volume (a new object after a fracture).

#include <cstdint>
#include <vector>

#include "rubble/voxel/dirty_box.hpp"
#include "rubble/voxel/material_volume.hpp"

namespace rubble::physics {

struct Island {
  std::uint32_t label = 0;   // 1-based; labels[] holds it for each voxel of the island
  std::uint64_t voxels = 0;
  voxel::DirtyBox bounds;    // tight box of the island's voxels
  bool anchored = false;     // holds a voxel inside the anchor region
};

// Per-voxel labels (0 = empty) and the islands they name. Kept by the caller and reused, so a
// fracture pass allocates nothing once the buffers have grown.
struct IslandMap {
  std::vector<std::uint32_t> labels;
  std::vector<Island> islands;
  std::vector<std::uint32_t> stack;  // flood-fill work list
};

// Labels every 6-connected island of non-zero voxels. A voxel inside `anchor` (cut to the
// volume; empty means no anchor) marks its island anchored.
void find_islands(const voxel::Volume8& volume, const voxel::DirtyBox& anchor, IslandMap& out);

// The island as its own volume: dims = island.bounds.size(), same palette and spacing, only
// the island's voxels kept. The new volume's voxel (0,0,0) is the source's bounds.min.
voxel::MaterialVolume crop_island(const voxel::MaterialVolume& source, const IslandMap& map,
                                  const Island& island);

// Empties every voxel of `island` in `volume`; returns the box it touched.
voxel::DirtyBox erase_island(voxel::Volume8& volume, const IslandMap& map, const Island& island);

}  // namespace rubble::physics
