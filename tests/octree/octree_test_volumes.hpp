#pragma once
// Volumes the octree tests share: edge-case shapes and random content.

#include "rubble/core/rng.hpp"
#include "rubble/voxel/dense_volume.hpp"
#include "rubble/voxel/edits.hpp"

namespace rubble::test {

// Random blobs of random values on a mostly empty background.
inline voxel::Volume8 random_blobs(glm::ivec3 dims, std::uint64_t seed, int blobs = 6) {
  auto v = voxel::Volume8::create(dims).value();
  Rng rng(seed);
  for (int i = 0; i < blobs; ++i) {
    const glm::vec3 c(rng.uniform(0, static_cast<float>(dims.x)), rng.uniform(0, static_cast<float>(dims.y)),
                      rng.uniform(0, static_cast<float>(dims.z)));
    const float r = rng.uniform(0.5f, static_cast<float>(std::max({dims.x, dims.y, dims.z})) * 0.4f);
    voxel::set_sphere(v, c, r, static_cast<std::uint8_t>(rng.uniform_int(1, 255)));
  }
  return v;
}

inline voxel::Volume8 checkerboard(glm::ivec3 dims) {
  auto v = voxel::Volume8::create(dims).value();
  auto data = v.mutable_data();
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x) data[v.index(x, y, z)] = ((x + y + z) & 1) ? 255 : 0;
  return v;
}

inline voxel::Volume8 filled(glm::ivec3 dims, std::uint8_t value) {
  auto v = voxel::Volume8::create(dims).value();
  for (auto& x : v.mutable_data()) x = value;
  return v;
}

}  // namespace rubble::test
