#pragma once
// Mass, centre of mass and inertia tensor of a voxel object from the voxel sums (uniform
// density). Bullet's btCompoundShape::calculateLocalInertia only approximates with the AABB,
// so bodies take these exact values instead.

#include <cstdint>
#include <span>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "rubble/physics/voxel_boxes.hpp"

namespace rubble::physics {

struct MassProperties {
  double mass = 0.0;            // kg
  glm::dvec3 centre{0.0};       // metres, in the volume's frame (corner of voxel 0,0,0 at 0)
  glm::dmat3 inertia{0.0};      // kg m^2 about `centre`, volume axes
  std::uint64_t voxels = 0;
};

// First and second moments of uniform cuboids about the volume's origin: sums of parts add up,
// so a prop keeps one per chunk of its volume and re-sums only the chunks a carve touched.
struct MassSums {
  double mass = 0.0;
  glm::dvec3 first{0.0};   // sum m c
  glm::dmat3 second{0.0};  // sum of m c c^T + each cuboid's own covariance
  std::uint64_t voxels = 0;

  // A uniform cuboid of mass m, centre c and side lengths s.
  void add(double m, glm::dvec3 c, glm::dvec3 s);
  // A merged box of voxels (density in kg/m^3).
  void add_box(const VoxelBox& box, double voxel_size, double density);
  MassSums& operator+=(const MassSums& other);
  // Mass, centre and the inertia tensor about the centre.
  MassProperties finish() const;
};

// Direct sum over every solid voxel: the reference the box form is tested against.
MassProperties mass_from_voxels(const voxel::Volume8& volume, double voxel_size, double density);

// The same from merged boxes (each box a uniform cuboid, shifted by the parallel-axis theorem).
MassProperties mass_from_boxes(std::span<const VoxelBox> boxes, double voxel_size, double density);

}  // namespace rubble::physics
