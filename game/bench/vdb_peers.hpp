#pragma once
// Peers for the octree benchmark, measured in the same run: NanoVDB's GridBuilder and
// OpenVDB's copyFromDense, each building its sparse grid from the same dense alphas.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace rubble::bench {

struct PeerBuild {
  double ms = 0.0;          // one build
  std::size_t nodes = 0;    // active voxels (NanoVDB/OpenVDB keep voxels, not averages)
  std::size_t bytes = 0;    // size of the resulting grid
};

// `alpha`: x-fastest alphas (0..255) of a dims volume; voxels with alpha 0 are inactive.
PeerBuild nanovdb_grid_builder(const std::vector<std::uint8_t>& alpha, glm::ivec3 dims);
PeerBuild openvdb_copy_from_dense(const std::vector<std::uint8_t>& alpha, glm::ivec3 dims);

}  // namespace rubble::bench
