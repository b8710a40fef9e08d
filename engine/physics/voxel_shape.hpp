#pragma once
// Private: turns merged voxel boxes into a Bullet compound whose frame is the principal frame
// of the voxel mass (centre of mass at its origin, inertia diagonal), children shifted.

#include <memory>
#include <vector>

#include <btBulletDynamicsCommon.h>

#include "rubble/physics/mass_properties.hpp"
#include "rubble/physics/voxel_boxes.hpp"

namespace rubble::physics {

// A compound and the child boxes it points at (btCompoundShape does not own children).
struct VoxelCompound {
  std::unique_ptr<btCompoundShape> shape;
  std::vector<std::unique_ptr<btBoxShape>> boxes;
};

// The principal frame of `mass`: volume_from_body maps body (principal) coordinates to the
// volume's metres; principal_inertia is the diagonal of the inertia tensor in that frame.
struct PrincipalFrame {
  btTransform volume_from_body;
  btVector3 principal_inertia;
};

PrincipalFrame principal_frame(const MassProperties& mass);

// One merged box as a Bullet box (half extents in metres, margin capped at a quarter of the
// smallest half extent) and where its centre sits in the volume's metres.
std::unique_ptr<btBoxShape> make_box_shape(const VoxelBox& box, float voxel_size, float margin);
btTransform box_in_volume(const VoxelBox& box, float voxel_size);

// Children are placed so that body coordinates = volume_from_body^-1 * volume coordinates.
VoxelCompound build_voxel_compound(std::span<const VoxelBox> boxes, float voxel_size,
                                   const btTransform& volume_from_body, float margin);

}  // namespace rubble::physics
