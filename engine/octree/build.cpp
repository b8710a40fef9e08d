#include "rubble/octree/build.hpp"

#include "rubble/core/profile.hpp"
#include "rubble/octree/octree_builder.hpp"

namespace rubble::octree {

template <class T>
Octree build_octree(const voxel::DenseVolume<T>& volume, const AlphaLut& alpha, const BuildSettings& settings) {
  RUBBLE_PROFILE_SCOPE("octree.build");
  OctreeBuilder builder(volume.dims(), settings);
  const VolumeAlphaReader<T> reader(volume, alpha);
  builder.compute_all(reader);
  return builder.emit(reader);
}

template Octree build_octree(const voxel::Volume8&, const AlphaLut&, const BuildSettings&);
template Octree build_octree(const voxel::Volume16&, const AlphaLut&, const BuildSettings&);

}  // namespace rubble::octree
