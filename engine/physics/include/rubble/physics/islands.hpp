#pragma once
// Connectivity of a voxel object: 6-connected islands of solid voxels, which of them reach an
// anchor region (the ground, or a declared region of a wall), and cropping an island out into
// its own material volume (a new object after a fracture).

#include <cstdint>
#include <optional>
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

// One flood of the local pass (find_detached_islands): a union-find node; the root holds the
// group's work list, voxel count, bounds and state.
struct FloodGroup {
  std::uint32_t parent = 0;
  std::uint32_t frontier = 0;   // index into LocalFloodScratch::frontiers (roots only)
  std::uint64_t voxels = 0;     // voxels popped so far (all of them once the flood is exhausted)
  voxel::DirtyBox bounds;       // of the popped voxels
  std::uint32_t first = 0;      // smallest linear index popped: the reference's island order
  std::uint32_t turn = 0;       // last round the group was listed in
  bool anchored = false;
};

struct LocalFloodScratch {
  std::vector<FloodGroup> groups;
  std::vector<std::vector<std::uint32_t>> frontiers;  // kept with their capacity between passes
  std::vector<std::uint32_t> seeds, active, next_active;
};

// Per-voxel labels (0 = empty) and the islands they name. Kept by the caller and reused, so a
// fracture pass allocates nothing once the buffers have grown.
struct IslandMap {
  std::vector<std::uint32_t> labels;
  std::vector<Island> islands;
  std::vector<std::uint32_t> stack;  // flood-fill work list
  // Labels grow from pass to pass: a label below next_label was written by an earlier pass, so
  // the local pass treats it as unvisited and never clears `labels` in full (only when the
  // counter would wrap).
  std::uint32_t next_label = 1;
  LocalFloodScratch local;
};

// What one find_detached_islands pass cost.
struct DetachStats {
  std::uint64_t seeds = 0;    // solid voxels 6-adjacent to an empty voxel of the carved box
  std::uint64_t groups = 0;   // floods after joining face-adjacent seeds
  std::uint64_t visited = 0;  // voxels popped by all floods (the whole-object pass visits all)
};

// Labels every 6-connected island of non-zero voxels. A voxel inside `anchor` (cut to the
// volume; empty means no anchor) marks its island anchored. labels[0, volume size) is
// rewritten; the buffer never shrinks and next_label never goes down, so the local pass can
// share the map.
void find_islands(const voxel::Volume8& volume, const voxel::DirtyBox& anchor, IslandMap& out);

// What broke off after a carve, looking only near it. `carved` holds every voxel the carve
// emptied (its DirtyBox). Precondition: before the carve every island of the object reached
// `anchor` (walls), or the object was one island (props, anchor = nullopt); apply_damage keeps
// that true by splitting off everything that breaks. Seeds are the solid voxels 6-adjacent to
// an empty voxel of `carved` (inside it grown by one); their floods run interleaved, at most
// `voxels_per_turn` voxels each per round, and join (union-find) where they meet. Walls: a flood
// that reaches the anchor stops, anchored (each pops the neighbour toward the anchor first);
// an exhausted one is a detached island. Props: the floods stop once one is unfinished; it is
// the body that stays if it has already popped more voxels than the largest finished piece,
// otherwise it runs on until it has or until it is exhausted too; the largest piece (ties: the
// first in raster order) stays, as with find_islands. So the cost follows the pieces that break
// off, not the object.
// out.islands gets only the detached islands, in find_islands' order (by first voxel in raster
// order), each with the voxel count, bounds and a label that crop_island and erase_island use.
DetachStats find_detached_islands(const voxel::Volume8& volume, const voxel::DirtyBox& carved,
                                  const std::optional<voxel::DirtyBox>& anchor, IslandMap& out,
                                  int voxels_per_turn = 64);

// The island as its own volume: dims = island.bounds.size(), same palette and spacing, only
// the island's voxels kept. The new volume's voxel (0,0,0) is the source's bounds.min.
voxel::MaterialVolume crop_island(const voxel::MaterialVolume& source, const IslandMap& map,
                                  const Island& island);

// Empties every voxel of `island` in `volume`; returns the box it touched.
voxel::DirtyBox erase_island(voxel::Volume8& volume, const IslandMap& map, const Island& island);

}  // namespace rubble::physics
