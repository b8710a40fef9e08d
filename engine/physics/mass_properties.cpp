#include "rubble/physics/mass_properties.hpp"

namespace rubble::physics {
namespace {

// Adds a uniform cuboid of mass m, centre c and side lengths s (about the origin of the sums):
// first and second moments, so the tensor about the final centre follows at the end.
struct MomentSums {
  double mass = 0.0;
  glm::dvec3 first{0.0};   // sum m c
  glm::dmat3 second{0.0};  // sum of m c c^T + own covariance
  std::uint64_t voxels = 0;

  void add(double m, glm::dvec3 c, glm::dvec3 s) {
    mass += m;
    first += m * c;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) second[i][j] += m * c[i] * c[j];
    // Covariance of a uniform box about its centre: m s_i^2 / 12 on the diagonal.
    for (int i = 0; i < 3; ++i) second[i][i] += m * s[i] * s[i] / 12.0;
  }

  MassProperties finish() const {
    MassProperties p;
    p.mass = mass;
    p.voxels = voxels;
    if (mass <= 0.0) return p;
    p.centre = first / mass;
    // Covariance about the centre, then I = tr(C) 1 - C.
    glm::dmat3 cov(0.0);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) cov[i][j] = second[i][j] - mass * p.centre[i] * p.centre[j];
    const double trace = cov[0][0] + cov[1][1] + cov[2][2];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) p.inertia[i][j] = (i == j ? trace : 0.0) - cov[i][j];
    return p;
  }
};

}  // namespace

MassProperties mass_from_voxels(const voxel::Volume8& volume, double voxel_size, double density) {
  MomentSums sums;
  const double m = density * voxel_size * voxel_size * voxel_size;
  const glm::ivec3 d = volume.dims();
  const auto data = volume.data();
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x) {
        if (data[volume.index(x, y, z)] == 0) continue;
        sums.add(m, (glm::dvec3(x, y, z) + 0.5) * voxel_size, glm::dvec3(voxel_size));
        ++sums.voxels;
      }
  return sums.finish();
}

MassProperties mass_from_boxes(std::span<const VoxelBox> boxes, double voxel_size, double density) {
  MomentSums sums;
  for (const VoxelBox& b : boxes) {
    const glm::dvec3 s = glm::dvec3(b.size()) * voxel_size;
    const double m = density * s.x * s.y * s.z;
    sums.add(m, (glm::dvec3(b.min) + glm::dvec3(b.max)) * 0.5 * voxel_size, s);
    sums.voxels += static_cast<std::uint64_t>(b.voxel_count());
  }
  return sums.finish();
}

}  // namespace rubble::physics
