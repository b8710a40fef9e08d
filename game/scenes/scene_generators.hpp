#pragma once
// The procedural objects scene files name as `{"generator": NAME, ...}`: brick walls and
// wooden crates, palette-coloured material volumes.

#include <string>

#include <glm/vec3.hpp>

#include "rubble/voxel/material_volume.hpp"

namespace rubble::scenes {

// Bricks of 8 x 4 voxels (plus mortar), every other course shifted by half a brick, two
// shades so the courses read at a distance. `dims` must be positive.
voxel::MaterialVolume brick_wall(glm::ivec3 dims, std::string name);

// A solid box of one colour (the stability scenarios' crates and debris). `dims` positive.
voxel::MaterialVolume solid_box(glm::ivec3 dims, std::string name);

// A wooden crate of side `n` voxels (n >= 2): dark edges, lighter planks.
voxel::MaterialVolume crate(int n, std::string name);

// A closed barrel `n` voxels across and `height` tall (both >= 4): bulging staves around the
// y axis, two iron hoops, a lid and a bottom; hollow inside if `hollow` (a hollow barrel is
// many more collision boxes: a solid one looks the same from outside).
voxel::MaterialVolume barrel(int n, int height, bool hollow, std::string name);

// A brick building of `dims` (each >= 8): outer walls `wall` voxels thick, a floor slab every
// `storey` voxels, window openings on every side, a door on the -z side; hollow inside.
voxel::MaterialVolume building(glm::ivec3 dims, int wall, int storey, std::string name);

}  // namespace rubble::scenes
