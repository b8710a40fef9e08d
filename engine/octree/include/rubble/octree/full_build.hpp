#pragma once
// Full octree builds: bottom-up in one pass over the voxels (an alpha-sum and min/max
// pyramid), parallel over bricks with oneTBB. Under SubdivisionRule::Study the result has the
// same nodes and averages as the seed builders.

#include "rubble/octree/alpha_lut.hpp"
#include "rubble/octree/octree.hpp"
#include "rubble/voxel/dense_volume.hpp"

namespace rubble::octree {

struct BuildSettings {
  int depth = -1;          // -1: the full depth L; otherwise 0..L (clamped to L)
  float threshold = 0.0f;  // 0..1: a child exists if one of its voxels (exact) or its average (study) is above it
  SubdivisionRule rule = SubdivisionRule::Exact;
};

template <class T>
Octree build_octree(const voxel::DenseVolume<T>& volume, const AlphaLut& alpha,
                    const BuildSettings& settings = {});

// The same octree with the 2011 study's threading instead of the pool: one std::thread per
// root octant for the voxel pass (8 workers), then the calling thread reduces and emits.
template <class T>
Octree build_octree_octants(const voxel::DenseVolume<T>& volume, const AlphaLut& alpha,
                            const BuildSettings& settings = {});

}  // namespace rubble::octree
