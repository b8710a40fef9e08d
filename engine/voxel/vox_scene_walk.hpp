#pragma once
// The scene-graph walk that fills VoxFile::instances (vox_scene.cpp), called by parse_vox once
// every chunk is read. Private to the voxel module.

#include <string_view>

#include "rubble/voxel/vox_io.hpp"

namespace rubble::voxel {

// Counts what the graph would place (instances, their dense voxels, its depth) against `limits`
// before expanding it, then walks it. Refuses cycles, missing or repeated node ids.
[[nodiscard]] Result<void> walk_vox_scene(VoxFile& file, std::string_view source, const VoxLimits& limits);

}  // namespace rubble::voxel
