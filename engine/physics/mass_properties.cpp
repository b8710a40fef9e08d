#include "rubble/physics/mass_properties.hpp"

namespace rubble::physics {

void MassSums::add(double m, glm::dvec3 c, glm::dvec3 s) {
  mass += m;
  first += m * c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) second[i][j] += m * c[i] * c[j];
  // Covariance of a uniform box about its centre: m s_i^2 / 12 on the diagonal.
  for (int i = 0; i < 3; ++i) second[i][i] += m * s[i] * s[i] / 12.0;
}

void MassSums::add_box(const VoxelBox& b, double voxel_size, double density) {
  const glm::dvec3 s = glm::dvec3(b.size()) * voxel_size;
  add(density * s.x * s.y * s.z, (glm::dvec3(b.min) + glm::dvec3(b.max)) * 0.5 * voxel_size, s);
  voxels += static_cast<std::uint64_t>(b.voxel_count());
}

MassSums& MassSums::operator+=(const MassSums& o) {
  mass += o.mass;
  first += o.first;
  second += o.second;
  voxels += o.voxels;
  return *this;
}

MassProperties MassSums::finish() const {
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

MassProperties mass_from_voxels(const voxel::Volume8& volume, double voxel_size, double density) {
  MassSums sums;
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
  MassSums sums;
  for (const VoxelBox& b : boxes) sums.add_box(b, voxel_size, density);
  return sums.finish();
}

}  // namespace rubble::physics
