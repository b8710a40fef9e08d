#pragma once
// The 2011 study's rotation adaptation: instead of rebuilding the octree of a rotated object,
// rotate the centres of its leaf nodes (the cubes stay axis-aligned). That is fast but leaves
// gaps and overlaps; this measures both against an octree rebuilt from the rotated volume.

#include <glm/vec3.hpp>

#include "rubble/octree/full_build.hpp"

namespace rubble::octree {

struct RotationError {
  double angle_deg = 0.0;
  double rotate_ms = 0.0;         // rotating the leaf centres
  double rebuild_ms = 0.0;        // resampling the rotated volume and building its octree
  double gap_fraction = 0.0;      // voxels covered by the rebuilt octree but by no rotated cube
  double overlap_fraction = 0.0;  // voxels covered by two or more rotated cubes
  std::size_t leaves = 0;
};

// Both fractions are relative to the rebuilt octree's covered voxels. Rotation is about the
// volume's centre around `axis`; the rotated volume is resampled (nearest voxel) on the same grid.
template <class T>
RotationError measure_rotation(const voxel::DenseVolume<T>& volume, const AlphaLut& alpha,
                               const BuildSettings& settings, float angle_deg, glm::vec3 axis = {0, 1, 0});

}  // namespace rubble::octree
