#pragma once
// MaterialVolume: a game object's voxels as palette indices (0 = empty) plus its palette.

#include <string>

#include "rubble/voxel/dense_volume.hpp"
#include "rubble/voxel/palette.hpp"

namespace rubble::voxel {

struct MaterialVolume {
  Volume8 indices;
  Palette palette;
  std::string name;

  // Fails, naming the first offending voxel, if a voxel's index is >= palette.size.
  Result<void> validate() const;
};

}  // namespace rubble::voxel
