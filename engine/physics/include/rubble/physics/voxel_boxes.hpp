#pragma once
// Greedy merging of a volume's solid voxels into axis-aligned boxes: the children of a voxel
// body's compound collision shape. One box per voxel is far too slow in Bullet (216 crates of
// 8^3: 24 ms per step as single voxels, 0.13 ms merged), so shapes are always merged.

#include <cstdint>
#include <vector>

#include "rubble/voxel/dense_volume.hpp"
#include "rubble/voxel/dirty_box.hpp"

namespace rubble::physics {

// A half-open box of voxels [min, max) in volume coordinates.
using VoxelBox = voxel::DirtyBox;

// Reusable buffers so repeated merges do not allocate once they have grown.
struct BoxMergeScratch {
  std::vector<std::uint8_t> used;
};

// Covers every non-zero voxel of `volume` inside `region` exactly once with boxes that hold
// only non-zero voxels: runs along x, grown along y, then along z. Appends to `out`.
void merge_voxel_boxes(const voxel::Volume8& volume, const voxel::DirtyBox& region,
                       std::vector<VoxelBox>& out, BoxMergeScratch& scratch);

// The whole volume, fresh buffers.
std::vector<VoxelBox> merge_voxel_boxes(const voxel::Volume8& volume);

}  // namespace rubble::physics
