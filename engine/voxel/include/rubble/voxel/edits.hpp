#pragma once
// Edits on dense volumes. Each returns the DirtyBox of the voxels whose value changed (empty if
// none did) and bumps the volume's version, so derived data knows it is stale.

#include <glm/vec3.hpp>

#include "rubble/voxel/dense_volume.hpp"
#include "rubble/voxel/dirty_box.hpp"

namespace rubble::voxel {

enum class Axis { X = 0, Y = 1, Z = 2 };

// Sets every voxel of `box` (cut to the volume) to `value`.
template <class T>
DirtyBox set_box(DenseVolume<T>& volume, const DirtyBox& box, T value);

// Sets every voxel whose centre lies within `radius` of `centre` (voxel units; voxel (i,j,k)
// has its centre at (i+0.5, j+0.5, k+0.5)) to `value`.
template <class T>
DirtyBox set_sphere(DenseVolume<T>& volume, glm::vec3 centre, float radius, T value);

// Empties a sphere: set_sphere with value 0.
template <class T>
DirtyBox carve_sphere(DenseVolume<T>& volume, glm::vec3 centre, float radius) {
  return set_sphere(volume, centre, radius, T{0});
}

// The 2011 study's deformation: empties the first `percent` (0..100) of the volume along
// `axis`, i.e. every voxel with coordinate < round(percent/100 * dim) along that axis.
template <class T>
DirtyBox clip_along_axis(DenseVolume<T>& volume, Axis axis, float percent);

}  // namespace rubble::voxel
