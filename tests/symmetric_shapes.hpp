#pragma once
// Objects centred in their box with the symmetry of the eight octants (the checkerboard: with
// eight octants of equal content, shifted by one voxel): the shapes the 2011 study's
// subdivision rule collapses into one root node, since its 8 children have equal averages.
// The octree and render tests draw them where they are, in the middle.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "rubble/voxel/dense_volume.hpp"

namespace rubble::test {

struct SymmetricShape {
  std::string name;
  // Whether voxel (x, y, z) of a cube of side n is inside.
  std::function<bool(int x, int y, int z, int n)> inside;
};

// Offsets of a voxel centre from the cube's centre, in units of the side.
struct Centred {
  float x, y, z;
  Centred(int px, int py, int pz, int n)
      : x((float(px) + 0.5f) / float(n) - 0.5f), y((float(py) + 0.5f) / float(n) - 0.5f),
        z((float(pz) + 0.5f) / float(n) - 0.5f) {}
  float r() const { return std::sqrt(x * x + y * y + z * z); }
  float linf() const { return std::max({std::abs(x), std::abs(y), std::abs(z)}); }
};

// Ball, shell, 3D cross, 3D checkerboard, hollow box, barrel.
inline std::vector<SymmetricShape> symmetric_shapes() {
  return {
      {"ball", [](int x, int y, int z, int n) { return Centred(x, y, z, n).r() <= 0.42f; }},
      {"shell",
       [](int x, int y, int z, int n) {
         const float r = Centred(x, y, z, n).r();
         return r <= 0.44f && r >= 0.32f;
       }},
      {"cross",
       [](int x, int y, int z, int n) {
         const Centred c(x, y, z, n);
         const float ax = std::abs(c.x), ay = std::abs(c.y), az = std::abs(c.z), w = 0.1f, l = 0.46f;
         return (ax < l && ay < w && az < w) || (ay < l && ax < w && az < w) || (az < l && ax < w && ay < w);
       }},
      {"checkerboard", [](int x, int y, int z, int) { return ((x + y + z) & 1) != 0; }},
      {"hollow_box",
       [](int x, int y, int z, int n) {
         const float d = Centred(x, y, z, n).linf();
         return d <= 0.42f && d >= 0.3f;
       }},
      {"barrel",
       [](int x, int y, int z, int n) {
         // Bulging staves around the y axis, closed by two lids.
         const Centred c(x, y, z, n);
         const float h = std::abs(c.y) / 0.44f;
         if (h > 1.0f) return false;
         const float outer = 0.3f + 0.1f * (1.0f - h * h), rr = std::sqrt(c.x * c.x + c.z * c.z);
         return rr <= outer && (rr >= outer - 0.07f || h >= 0.85f);
       }},
  };
}

// The shape in a cube of side n: `value` inside, 0 outside.
inline voxel::Volume8 shape_volume(const SymmetricShape& shape, int n, std::uint8_t value = 255) {
  auto v = voxel::Volume8::create(glm::ivec3(n)).value();
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        if (shape.inside(x, y, z, n)) v.set(x, y, z, value);
  return v;
}

// Mirrors the octant at the origin into the other seven (any dims): afterwards voxel p and its
// mirror dims - 1 - p on any axis hold the same value. In a power-of-two cube that is symmetry
// about the centre of every node; elsewhere, about the volume's centre only.
inline void mirror_first_octant(voxel::Volume8& v) {
  const glm::ivec3 d = v.dims();
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x)
        v.set(x, y, z, v.get(std::min(x, d.x - 1 - x), std::min(y, d.y - 1 - y), std::min(z, d.z - 1 - z)));
}

}  // namespace rubble::test
