#pragma once
// Error of an octree cut at each depth against the full-resolution volume: the mean absolute
// alpha error and the fraction of misclassified voxels of the volume reconstructed from the
// nodes (each voxel takes the average of the deepest node at or above that depth that holds
// it; 0 where no node exists). With the time to reach each depth, this is the
// error-against-run-time curve.

#include <vector>

#include "rubble/octree/alpha_lut.hpp"
#include "rubble/octree/octree.hpp"
#include "rubble/voxel/dense_volume.hpp"

namespace rubble::octree {

struct DepthError {
  int depth = 0;
  double alpha_mae = 0.0;               // mean |reconstructed - true| alpha, alpha in 0..1
  double misclassified_fraction = 0.0;  // voxels whose (alpha > threshold) differs
  std::uint64_t misclassified_voxels = 0;  // the same as a count
};

// `tree` must be a complete octree of `volume` built to its full depth with `alpha`.
template <class T>
std::vector<DepthError> error_per_depth(const voxel::DenseVolume<T>& volume, const AlphaLut& alpha,
                                        const Octree& tree);

}  // namespace rubble::octree
