#include "rubble/octree/rotation.hpp"

#include <cmath>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "rubble/core/clock.hpp"
#include "rubble/octree/inspect.hpp"

namespace rubble::octree {
namespace {

struct Cube {
  glm::vec3 centre;
  float size;
};

std::vector<Cube> leaf_cubes(const Octree& tree) {
  std::vector<Cube> cubes;
  for_each_filled_leaf(tree, [&](const NodeRecord& r) {
    const float size = static_cast<float>(tree.side() >> r.level);
    cubes.push_back({(glm::vec3(r.cell) + 0.5f) * size, size});
  });
  return cubes;
}

// Adds 1 to every voxel (of the volume's grid) whose centre lies in the axis-aligned cube.
void splat(const Cube& c, glm::ivec3 dims, std::vector<std::uint8_t>& counts) {
  const glm::vec3 lo = c.centre - c.size * 0.5f, hi = c.centre + c.size * 0.5f;
  const glm::ivec3 a = glm::max(glm::ivec3(glm::ceil(lo - 0.5f)), glm::ivec3(0));
  const glm::ivec3 b = glm::min(glm::ivec3(glm::ceil(hi - 0.5f)), dims);
  for (int z = a.z; z < b.z; ++z)
    for (int y = a.y; y < b.y; ++y)
      for (int x = a.x; x < b.x; ++x) {
        std::uint8_t& n = counts[(static_cast<std::size_t>(z) * dims.y + y) * dims.x + x];
        if (n < 255) ++n;
      }
}

template <class T>
voxel::DenseVolume<T> rotated_copy(const voxel::DenseVolume<T>& v, const glm::quat& q) {
  auto out = voxel::DenseVolume<T>::create(v.dims(), v.spacing()).value();
  const glm::vec3 centre = glm::vec3(v.dims()) * 0.5f;
  const glm::quat inv = glm::inverse(q);
  auto data = out.mutable_data();
  const glm::ivec3 d = v.dims();
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x) {
        const glm::vec3 src = inv * (glm::vec3(x, y, z) + 0.5f - centre) + centre;
        const glm::ivec3 s(glm::floor(src));
        if (v.contains(s.x, s.y, s.z)) data[out.index(x, y, z)] = v.get(s.x, s.y, s.z);
      }
  return out;
}

}  // namespace

template <class T>
RotationError measure_rotation(const voxel::DenseVolume<T>& volume, const AlphaLut& alpha,
                               const BuildSettings& settings, float angle_deg, glm::vec3 axis) {
  RotationError r;
  r.angle_deg = angle_deg;
  const glm::quat q = glm::angleAxis(glm::radians(angle_deg), glm::normalize(axis));
  const glm::vec3 centre = glm::vec3(volume.dims()) * 0.5f;

  std::vector<Cube> cubes = leaf_cubes(build_octree(volume, alpha, settings));
  r.leaves = cubes.size();
  const std::int64_t t0 = now_ns();
  for (Cube& c : cubes) c.centre = q * (c.centre - centre) + centre;  // the study's adaptation
  r.rotate_ms = ns_to_ms(now_ns() - t0);

  const std::int64_t t1 = now_ns();
  const auto rotated = rotated_copy(volume, q);
  const Octree rebuilt = build_octree(rotated, alpha, settings);
  r.rebuild_ms = ns_to_ms(now_ns() - t1);

  const glm::ivec3 d = volume.dims();
  std::vector<std::uint8_t> rotated_cover(volume.voxel_count(), 0), reference(volume.voxel_count(), 0);
  for (const Cube& c : cubes) splat(c, d, rotated_cover);
  for (const Cube& c : leaf_cubes(rebuilt)) splat(c, d, reference);
  std::uint64_t covered = 0, gaps = 0, overlaps = 0;
  for (std::size_t i = 0; i < reference.size(); ++i) {
    covered += reference[i] ? 1 : 0;
    gaps += (reference[i] && rotated_cover[i] == 0) ? 1 : 0;
    overlaps += rotated_cover[i] >= 2 ? 1 : 0;
  }
  if (covered > 0) {
    r.gap_fraction = static_cast<double>(gaps) / static_cast<double>(covered);
    r.overlap_fraction = static_cast<double>(overlaps) / static_cast<double>(covered);
  }
  return r;
}

template RotationError measure_rotation(const voxel::Volume8&, const AlphaLut&, const BuildSettings&, float, glm::vec3);
template RotationError measure_rotation(const voxel::Volume16&, const AlphaLut&, const BuildSettings&, float, glm::vec3);

}  // namespace rubble::octree
