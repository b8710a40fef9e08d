#include "voxel_shape.hpp"

#include <algorithm>

namespace rubble::physics {

PrincipalFrame principal_frame(const MassProperties& mass) {
  btMatrix3x3 tensor;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      tensor[i][j] = static_cast<btScalar>(mass.inertia[j][i]);  // glm is column-major
  btMatrix3x3 rotation;
  rotation.setIdentity();
  // Jacobi, as btCompoundShape::calculatePrincipalAxisTransform does: tensor = R D R^T.
  tensor.diagonalize(rotation, btScalar(1e-5), 20);
  PrincipalFrame frame;
  frame.volume_from_body.setBasis(rotation);
  frame.volume_from_body.setOrigin(btVector3(static_cast<btScalar>(mass.centre.x),
                                             static_cast<btScalar>(mass.centre.y),
                                             static_cast<btScalar>(mass.centre.z)));
  frame.principal_inertia = btVector3(tensor[0][0], tensor[1][1], tensor[2][2]);
  return frame;
}

std::unique_ptr<btBoxShape> make_box_shape(const VoxelBox& b, float voxel_size, float margin) {
  const glm::vec3 half = glm::vec3(b.size()) * (0.5f * voxel_size);
  auto box = std::make_unique<btBoxShape>(btVector3(half.x, half.y, half.z));
  box->setMargin(std::min(margin, 0.25f * std::min({half.x, half.y, half.z})));
  return box;
}

btTransform box_in_volume(const VoxelBox& b, float voxel_size) {
  const glm::vec3 centre = (glm::vec3(b.min) + glm::vec3(b.max)) * (0.5f * voxel_size);
  btTransform local;
  local.setIdentity();
  local.setOrigin(btVector3(centre.x, centre.y, centre.z));
  return local;
}

VoxelCompound build_voxel_compound(std::span<const VoxelBox> boxes, float voxel_size,
                                   const btTransform& volume_from_body, float margin) {
  VoxelCompound out;
  // The dynamic AABB tree pays off only with many children.
  out.shape = std::make_unique<btCompoundShape>(boxes.size() > 8, static_cast<int>(boxes.size()));
  out.boxes.reserve(boxes.size());
  const btTransform body_from_volume = volume_from_body.inverse();
  for (const VoxelBox& b : boxes) {
    auto box = make_box_shape(b, voxel_size, margin);
    out.shape->addChildShape(body_from_volume * box_in_volume(b, voxel_size), box.get());
    out.boxes.push_back(std::move(box));
  }
  out.shape->recalculateLocalAabb();
  return out;
}

}  // namespace rubble::physics
