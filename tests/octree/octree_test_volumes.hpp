#pragma once
// Volumes the octree tests share: edge-case shapes and random content.

#include "rubble/core/rng.hpp"
#include "rubble/octree/alpha_lut.hpp"
#include "rubble/voxel/dense_volume.hpp"
#include "rubble/voxel/edits.hpp"

namespace rubble::test {

// The alpha ramp transfer function (alpha = value / 255) as the octree reads it.
inline octree::AlphaLut ramp_lut() {
  return octree::AlphaLut::from_transfer_function8(voxel::TransferFunction::ramp());
}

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

// One random edit: carve, fill or clip; returns its dirty box.
inline voxel::DirtyBox random_edit(voxel::Volume8& v, Rng& rng) {
  const glm::ivec3 d = v.dims();
  const glm::vec3 c(rng.uniform(-3, static_cast<float>(d.x) + 3), rng.uniform(-3, static_cast<float>(d.y) + 3),
                    rng.uniform(-3, static_cast<float>(d.z) + 3));
  switch (rng.uniform_int(0, 3)) {
    case 0: return voxel::carve_sphere(v, c, rng.uniform(0.5f, 9.0f));
    case 1: return voxel::set_sphere(v, c, rng.uniform(0.5f, 6.0f), static_cast<std::uint8_t>(rng.uniform_int(1, 255)));
    case 2: {
      const glm::ivec3 lo(c);
      const glm::ivec3 size(static_cast<int>(rng.uniform_int(1, 12)), static_cast<int>(rng.uniform_int(1, 12)),
                            static_cast<int>(rng.uniform_int(1, 12)));
      return voxel::set_box(v, voxel::DirtyBox{lo, lo + size}, static_cast<std::uint8_t>(rng.uniform_int(0, 255)));
    }
    default:
      return voxel::clip_along_axis(v, static_cast<voxel::Axis>(rng.uniform_int(0, 2)), rng.uniform(0, 30));
  }
}

}  // namespace rubble::test
