#pragma once
// The procedural objects scene files name as `{"generator": NAME, ...}`: brick walls and
// wooden crates, palette-coloured material volumes.

#include <string>

#include <glm/vec3.hpp>

#include "rubble/voxel/material_volume.hpp"

namespace rubble::game {

// Bricks of 8 x 4 voxels (plus mortar), every other course shifted by half a brick, two
// shades so the courses read at a distance. `dims` must be positive.
voxel::MaterialVolume brick_wall(glm::ivec3 dims, std::string name);

// A wooden crate of side `n` voxels (n >= 2): dark edges, lighter planks.
voxel::MaterialVolume crate(int n, std::string name);

}  // namespace rubble::game
